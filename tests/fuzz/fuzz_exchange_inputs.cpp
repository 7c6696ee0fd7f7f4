// SPDX-License-Identifier: GPL-3.0-or-later
// The fuzz checks of the exchange readers that issue 8 added: ISOXML task data (pugixml) and
// GIS files through GDAL/OGR, read from GDAL's memory file system (/vsimem/).
#include "fuzz_inputs.h"
#include "fuzz_loaded.h"

#include "io/gis_import.h"
#include "io/isoxml.h"
#include "model/field.h"
#include "model/problem.h"

#include <cpl_conv.h>
#include <cpl_vsi.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

namespace furrow::fuzz {

namespace {

constexpr const char *kFileName = "fuzz-input";
// Partfields found are read again on their own, the first few of them: enough to reach the
// choice code, few enough to keep an input fast.
constexpr std::size_t kMostChoicesTried = 3;
// Of a GIS file only the first polygon listed is imported again by its layer and position:
// each import opens the file anew, and GDAL identifies an odd .prj's CRS in PROJ's database
// at every open (0.4 s without sanitizers, found by fuzz_gis_import); list, import and one
// chosen import are what the import dialog does.
constexpr std::size_t kMostGisChoicesTried = 1;

bool hasCode(const Problems &problems, ProblemCode code)
{
    return std::any_of(problems.begin(), problems.end(), [code](const Problem &p) { return p.code == code; });
}

/// What an imported field must be: a boundary of finite corners that validates.
std::string checkField(const Field &field)
{
    if (field.boundary.size() < 3)
        return "a field came in with fewer than 3 corners";
    for (const Vec2 &corner : field.boundary)
        if (!std::isfinite(corner.x()) || !std::isfinite(corner.y()))
            return "a field came in with a corner that is not finite";
    if (!field.geo)
        return "a field read in longitude/latitude came in without its GeoReference";
    if (hasErrors(validate(field)))
        return "a field came in that validate() refuses";
    return {};
}

// --- ISOXML --------------------------------------------------------------------------------

std::string checkIsoxmlField(const Loaded<Field> &loaded)
{
    if (std::string failure = checkLoaded(loaded); !failure.empty())
        return failure;
    return loaded.ok() ? checkField(*loaded.value) : std::string();
}

// --- GIS through GDAL ----------------------------------------------------------------------

// The formats the first byte picks, by letter in the seeds; any other byte picks by its value
// modulo their count. A Shapefile is several files: the rest of the input holds them in the
// order of `parts`, each but the last ended by kPartSeparator.
struct GisFormat {
    char letter;
    std::vector<const char *> parts; // extensions
};
const GisFormat kGisFormats[] = {
    {'J', {".geojson"}},
    {'K', {".kml"}},
    {'G', {".gml"}},
    {'P', {".gpkg"}},
    {'S', {".shp", ".shx", ".dbf", ".prj"}},
};
constexpr std::string_view kPartSeparator = "\n--furrow-fuzz-part--\n";
constexpr const char *kMemoryFolder = "/vsimem/furrow-fuzz";

const GisFormat &gisFormat(std::uint8_t selector)
{
    for (const GisFormat &format : kGisFormats)
        if (format.letter == char(selector))
            return format;
    return kGisFormats[selector % std::size(kGisFormats)];
}

void configureGdalOnce()
{
    static std::once_flag once;
    std::call_once(once, [] {
        // An input may name a remote XML schema: a fuzz run never waits on the network.
        CPLSetConfigOption("GML_DOWNLOAD_WFS_SCHEMA", "NO");
        CPLSetConfigOption("GDAL_HTTP_TIMEOUT", "1");
        CPLSetConfigOption("GDAL_HTTP_MAX_RETRY", "0");
    });
}

/// The input's files in GDAL's memory file system while it lives; all of them (and whatever
/// a driver wrote beside them, a GML's .gfs) removed afterwards.
class MemoryFiles {
public:
    MemoryFiles(const GisFormat &format, std::string_view bytes)
    {
        VSIMkdir(kMemoryFolder, 0755);
        for (std::size_t i = 0; i < format.parts.size(); ++i) {
            std::string_view part = bytes;
            if (i + 1 < format.parts.size()) {
                const std::size_t end = bytes.find(kPartSeparator);
                part = bytes.substr(0, end);
                bytes = end == std::string_view::npos ? std::string_view() : bytes.substr(end + kPartSeparator.size());
            }
            const std::string path = std::string(kMemoryFolder) + "/input" + format.parts[i];
            if (i == 0)
                mainPath_ = path;
            if (i > 0 && part.empty())
                continue; // that part is missing, as when a Shapefile comes without its .prj
            // GDAL takes its own copy (bTakeOwnership) so the input stays untouched.
            auto *copy = static_cast<GByte *>(CPLMalloc(std::max<std::size_t>(part.size(), 1)));
            std::copy(part.begin(), part.end(), copy);
            VSIFCloseL(VSIFileFromMemBuffer(path.c_str(), copy, vsi_l_offset(part.size()), TRUE));
        }
    }
    ~MemoryFiles() { VSIRmdirRecursive(kMemoryFolder); }
    MemoryFiles(const MemoryFiles &) = delete;
    MemoryFiles &operator=(const MemoryFiles &) = delete;

    const std::string &mainPath() const { return mainPath_; }

private:
    std::string mainPath_;
};

/// importGisField's promise: a field (that validates) and warnings at most, or an error.
std::string checkImport(const GisImport &imported)
{
    if (imported.ok() && hasErrors(imported.problems))
        return "an imported field came together with an error";
    if (!imported.ok() && !hasErrors(imported.problems))
        return "no field was imported and no error says why";
    return imported.ok() ? checkField(*imported.field) : std::string();
}

} // namespace

std::string checkIsoxmlInput(const std::uint8_t *data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char *>(data), size);
    const Loaded<std::vector<IsoxmlPartfield>> partfields = isoxmlPartfields(text, kFileName);
    if (std::string failure = checkLoaded(partfields); !failure.empty())
        return "isoxmlPartfields: " + failure;
    const Loaded<Field> first = fieldFromIsoxml(text, kFileName);
    if (std::string failure = checkIsoxmlField(first); !failure.empty())
        return "fieldFromIsoxml: " + failure;
    // The file-type test the open dialog uses must agree with the reader.
    if ((partfields.ok() || first.ok()) && !isIsoxmlTaskData(text))
        return "task data was read from a text that isIsoxmlTaskData does not take for task data";
    if (!partfields.ok())
        return first.ok() ? "a field was read from a text whose partfields cannot be listed" : std::string();
    if (partfields.value->empty() && !hasCode(first.problems, ProblemCode::IsoxmlNoPartfield))
        return "a task data without partfields is not refused with IsoxmlNoPartfield";

    for (std::size_t i = 0; i < std::min(partfields.value->size(), kMostChoicesTried); ++i) {
        const IsoxmlPartfield &listed = (*partfields.value)[i];
        const Loaded<Field> byIndex = fieldFromIsoxml(text, kFileName, IsoxmlChoice {i, std::nullopt});
        if (std::string failure = checkIsoxmlField(byIndex); !failure.empty())
            return "fieldFromIsoxml by position: " + failure;
        if (!listed.hasBoundary && byIndex.ok())
            return "a partfield listed without a boundary was read as a field";
        if (hasCode(byIndex.problems, ProblemCode::IsoxmlPartfieldNotFound))
            return "a listed partfield was not found by its position";
        const Loaded<Field> byName = fieldFromIsoxml(text, kFileName, IsoxmlChoice {std::nullopt, listed.name});
        if (std::string failure = checkIsoxmlField(byName); !failure.empty())
            return "fieldFromIsoxml by designator: " + failure;
        if (hasCode(byName.problems, ProblemCode::IsoxmlPartfieldNotFound))
            return "a listed partfield was not found by its designator";
    }
    return {};
}

std::string checkGisImportInput(const std::uint8_t *data, std::size_t size)
{
    configureGdalOnce();
    if (size == 0)
        return {};
    const GisFormat &format = gisFormat(data[0]);
    const MemoryFiles files(format, std::string_view(reinterpret_cast<const char *>(data) + 1, size - 1));
    const std::string &path = files.mainPath();

    const Loaded<GisContents> listing = listGisFile(path);
    if (std::string failure = checkLoaded(listing); !failure.empty())
        return "listGisFile: " + failure;
    const GisImport only = importGisField(path);
    if (std::string failure = checkImport(only); !failure.empty())
        return "importGisField: " + failure;
    if (!listing.ok())
        return only.ok() ? "a field was imported from a file that cannot be listed" : std::string();

    // Without a choice the import takes the file's only polygon, as the listing counts them.
    const std::size_t polygons = listing.value->polygonCount();
    if (!listing.value->truncated) {
        if (polygons == 0 && !hasCode(only.problems, ProblemCode::GisNoPolygon))
            return "a file listed without polygons is not refused with GisNoPolygon";
        if (polygons > 1 && !hasCode(only.problems, ProblemCode::GisSeveralPolygons))
            return "a file listed with several polygons is not refused with GisSeveralPolygons";
        if (polygons == 1 && !only.feature)
            return "the only polygon listed was not the one read";
    }

    // What the import dialog does: each listed polygon by its layer and position.
    std::size_t tried = 0;
    for (const GisLayer &layer : listing.value->layers) {
        for (const GisFeature &listed : layer.polygons) {
            if (tried++ == kMostGisChoicesTried)
                return {};
            GisChoice choice;
            choice.layer = listed.layer;
            choice.featureIndex = listed.featureIndex;
            const GisImport chosen = importGisField(path, choice);
            if (std::string failure = checkImport(chosen); !failure.empty())
                return "importGisField by layer and position: " + failure;
            if (!chosen.feature || chosen.feature->featureIndex != listed.featureIndex
                || chosen.feature->geometryType != listed.geometryType || chosen.feature->corners != listed.corners)
                return "a listed polygon, asked for by its layer and position, is not the feature read";
            // And each part of a multipolygon, as the dialog lists them.
            for (const GisPart &part : listed.partList) {
                if (tried++ == kMostGisChoicesTried)
                    return {};
                choice.part = part.partIndex;
                const GisImport partRead = importGisField(path, choice);
                if (std::string failure = checkImport(partRead); !failure.empty())
                    return "importGisField by part: " + failure;
                if (partRead.ok() && partRead.part != part.partIndex)
                    return "a listed part, asked for, is not the part read";
            }
        }
    }
    return {};
}

} // namespace furrow::fuzz
