// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/gis_export.h"

#include "geometry/convex_polygon.h"
#include "io/file_access.h"
#include "io/gdal_support.h"
#include "io/json.h"
#include "io/pass_table.h"
#include "io/plan_export.h"
#include "io/projection.h"
#include "model/timing.h"
#include "turns/turn.h"

#include <cpl_string.h>
#include <cpl_vsi.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <clocale>
#include <cmath>
#include <filesystem>
#include <functional>
#include <system_error>

#include <locale.h>
#include <unistd.h>

namespace furrow {

const char *const kGisLocalCrsWkt
    = "ENGCRS[\"Furrow field plane (local metres)\",EDATUM[\"Furrow field origin\"],CS[Cartesian,2],"
      "AXIS[\"easting (X)\",east,ORDER[1],LENGTHUNIT[\"metre\",1]],"
      "AXIS[\"northing (Y)\",north,ORDER[2],LENGTHUNIT[\"metre\",1]]]";

const char *gisExtension(GisFormat format)
{
    switch (format) {
    case GisFormat::Kml: return ".kml";
    case GisFormat::GeoJson: return ".geojson";
    case GisFormat::Shapefile: return ".shp";
    case GisFormat::GeoPackage: return ".gpkg";
    }
    return ".geojson";
}

namespace {

// Distances a pass's working piece may lie off the pass's line and still be that pass. [m]
constexpr double kOnPassTolerance = 0.01;
// Points closer than this along a line are one point. [m]
constexpr double kSamePoint = 1e-9;
// The longest step along an arc, however large its radius (a quarter turn). [rad]
constexpr double kLargestArcStep = kPi / 2.0;
// Decimals of the coordinates GeoJSON writes: 1e-9 deg is 0.1 mm on the ground, and 1e-4 m
// the same for a field in local metres.
constexpr int kDegreeDecimals = 9;
constexpr int kMetreDecimals = 4;
// Significant figures of the properties' numbers in GeoJSON (a double's 17 show its binary
// noise, 123.45600000000001).
constexpr int kPropertyFigures = 15;

constexpr const char *kShapefileParts[] = {".shp", ".shx", ".dbf", ".prj", ".cpg"};

// The layers, in the order every format writes them.
enum class Layer { Boundary, Headland, Passes, Turns, Path };
constexpr std::array kLayers {Layer::Boundary, Layer::Headland, Layer::Passes, Layer::Turns, Layer::Path};

const char *layerName(Layer layer)
{
    switch (layer) {
    case Layer::Boundary: return "boundary";
    case Layer::Headland: return "headland";
    case Layer::Passes: return "passes";
    case Layer::Turns: return "turns";
    case Layer::Path: return "path";
    }
    return "path";
}

// The "kind" property of the layer's features.
const char *kindOf(Layer layer)
{
    switch (layer) {
    case Layer::Boundary: return "boundary";
    case Layer::Headland: return "headland";
    case Layer::Passes: return "pass";
    case Layer::Turns: return "turn";
    case Layer::Path: return "path";
    }
    return "path";
}

bool isPolygonLayer(Layer layer) { return layer == Layer::Boundary || layer == Layer::Headland; }

struct Column {
    const char *key;
    OGRFieldType type;
};

// Each layer's properties, in the order the files list them.
std::vector<Column> columnsOf(Layer layer)
{
    std::vector<Column> columns {{"kind", OFTString}, {"name", OFTString}};
    auto add = [&](std::initializer_list<Column> more) { columns.insert(columns.end(), more); };
    switch (layer) {
    case Layer::Boundary: add({{"area_m2", OFTReal}}); break;
    case Layer::Headland: add({{"width_m", OFTReal}, {"area_m2", OFTReal}}); break;
    case Layer::Passes:
        add({{"pass", OFTInteger}, {"zone", OFTInteger}, {"position", OFTInteger}, {"length_m", OFTReal},
             {"time_s", OFTReal}});
        break;
    case Layer::Turns:
        add({{"turn_no", OFTInteger}, {"turn", OFTString}, {"side", OFTString}, {"alpha_deg", OFTReal},
             {"reason", OFTString}, {"pass", OFTInteger}, {"loop", OFTInteger}, {"length_m", OFTReal},
             {"time_s", OFTReal}});
        break;
    case Layer::Path:
        add({{"path_kind", OFTString}, {"gear", OFTString}, {"pass", OFTInteger}, {"loop", OFTInteger},
             {"turn_no", OFTInteger}, {"length_m", OFTReal}, {"time_s", OFTReal}});
        break;
    }
    return columns;
}

// Every layer's properties once, for GeoJSON's single collection.
std::vector<Column> allColumns()
{
    std::vector<Column> all;
    for (Layer layer : kLayers)
        for (const Column &column : columnsOf(layer))
            if (std::none_of(all.begin(), all.end(), [&](const Column &c) { return std::string_view(c.key) == column.key; }))
                all.push_back(column);
    return all;
}

// A property's value: an integer, a number or a text, as its column's type says.
struct Property {
    const char *key;
    OGRFieldType type {OFTString};
    int integer {0};
    double real {0.0};
    std::string text;
};

struct Feature {
    Layer layer {Layer::Path};
    std::vector<Vec2> points; ///< [m] local, then where the file puts them: a polygon's ring
                              ///< (not closed) or a line
    std::vector<std::vector<Vec2>> holes; ///< a polygon's interior rings (not closed), as points
    std::vector<Property> properties;
    const char *style {""};   ///< KML style id

    Feature(Layer layer_, std::vector<Vec2> points_, const char *style_, std::string name)
        : layer(layer_), points(std::move(points_)), style(style_)
    {
        set("kind", std::string(kindOf(layer_)));
        set("name", std::move(name));
    }
    void set(const char *key, int value) { properties.push_back(Property {key, OFTInteger, value, 0.0, {}}); }
    void set(const char *key, double value) { properties.push_back(Property {key, OFTReal, 0, value, {}}); }
    void set(const char *key, std::string value) { properties.push_back(Property {key, OFTString, 0, 0.0, std::move(value)}); }
};

// KML styles in the colours and widths of the screen's FieldStyle (ui/widgets/field_painter.h)
// as OGR style strings (#RRGGBBAA, pixels). OGR's KML driver writes a pen's colour and width
// and draws polygons as outlines, so the imagery shows through the field.
struct Style {
    const char *id;
    const char *definition;
};
constexpr Style kStyles[] = {
    {"style_boundary", "PEN(c:#3d5a25ff,w:2px)"},
    {"style_headland", "PEN(c:#3d5a25ff,w:1px)"},
    {"style_pass", "PEN(c:#1d4e89ff,w:2px)"},
    {"style_turn", "PEN(c:#9b2faeff,w:1.4px)"},
    {"style_path_work", "PEN(c:#1d4e89ff,w:1.6px)"},
    {"style_path_headland_loop", "PEN(c:#1d4e89ff,w:1.6px)"},
    {"style_path_turn", "PEN(c:#9b2faeff,w:1.4px)"},
    {"style_path_transit", "PEN(c:#555555ff,w:1px)"},
};

const char *styleDefinition(std::string_view id)
{
    for (const Style &style : kStyles)
        if (id == style.id)
            return style.definition;
    return "";
}

// Appends the piece's points to a line: straights by their ends, arcs by chords that stay
// within kGisArcChordError of the arc (sagitta R (1 - cos(step / 2))).
void appendPiece(std::vector<Vec2> &line, const PathPiece &piece)
{
    int steps = 1;
    if (piece.isArc() && piece.length > 0.0) {
        const double radius = 1.0 / std::abs(piece.curvature);
        const double step = kGisArcChordError < radius ? 2.0 * std::acos(1.0 - kGisArcChordError / radius) : kLargestArcStep;
        steps = std::max(1, int(std::ceil(std::abs(piece.sweep()) / std::min(step, kLargestArcStep))));
    }
    for (int k = 0; k <= steps; ++k) {
        const Vec2 p = piece.pointAt(piece.length * k / steps);
        if (line.empty() || (p - line.back()).norm() > kSamePoint)
            line.push_back(p);
    }
    if (line.size() == 1) // a piece of no length still makes a line
        line.push_back(line.front());
}

std::string numbered(const char *what, int number) { return std::string(what) + " " + std::to_string(number); }

// Whether a working piece runs along the pass: the tractor works a pass along its line,
// beyond its ends by the trail.
bool onPass(const PlanPass &pass, const PathPiece &piece)
{
    if (piece.isArc())
        return false;
    const Vec2 along = pass.end - pass.start;
    const double length = along.norm();
    auto offLine = [&](const Vec2 &p) {
        return length > kSamePoint ? std::abs(cross(along, p - pass.start)) / length : (p - pass.start).norm();
    };
    return offLine(piece.start) <= kOnPassTolerance && offLine(piece.end()) <= kOnPassTolerance;
}

// What a piece of the path is part of. Work pieces name their pass or loop by the same
// number (PathPiece::group): a piece on the pass's line is the pass's, else the loop's.
struct Run {
    const char *pathKind {"transit"};
    Gear gear {Gear::Forward};
    int pass {-1};
    int loop {-1};
    int turn {-1};
    bool operator==(const Run &) const = default;
};

Run runOf(const Plan &plan, const PathPiece &piece)
{
    Run run;
    run.gear = piece.gear;
    const int group = piece.group;
    switch (piece.kind) {
    case PieceKind::Turn:
        run.pathKind = "turn";
        run.turn = group >= 0 && std::size_t(group) < plan.turns.size() ? group : -1;
        break;
    case PieceKind::Transit:
        run.pathKind = "transit";
        break;
    case PieceKind::Work:
        run.pathKind = "work";
        if (group >= 0 && std::size_t(group) < plan.passes.size() && onPass(plan.passes[std::size_t(group)], piece)) {
            run.pass = group;
        } else if (group >= 0 && std::size_t(group) < plan.loops.size()) {
            run.pathKind = "headland_loop";
            run.loop = group;
        }
        break;
    }
    return run;
}

// The plan's features in its local metres.
std::vector<Feature> planFeatures(const Plan &plan)
{
    std::vector<Feature> features;

    Feature boundary(Layer::Boundary, plan.field.boundary, "style_boundary",
                     plan.field.name.empty() ? std::string("boundary") : plan.field.name);
    // The obstacles are the field polygon's holes; its area is theirs less (as a GIS measures it).
    for (const Obstacle &obstacle : plan.field.obstacles)
        boundary.holes.push_back(obstacle.ring);
    boundary.set("area_m2", plan.field.netArea());
    features.push_back(std::move(boundary));

    if (const ConvexPolygon inner = headlandInnerEdge(plan); !inner.empty()) {
        Feature headland(Layer::Headland, inner.vertices, "style_headland", "headland");
        headland.set("width_m", plan.headlandWidth);
        headland.set("area_m2", inner.area());
        features.push_back(std::move(headland));
    }

    const double workingSpeed = speedOf(SpeedClass::Working, plan.machine); // [m/s]
    for (const PassRow &row : passTable(plan)) {
        const PlanPass &pass = plan.passes[std::size_t(row.number - 1)];
        Feature line(Layer::Passes, {pass.start, pass.end}, "style_pass", numbered("pass", row.number));
        line.set("pass", row.number);
        line.set("zone", row.zone);
        line.set("position", row.position);
        line.set("length_m", row.length);
        line.set("time_s", workingSpeed > 0.0 ? row.length / workingSpeed : 0.0);
        features.push_back(std::move(line));
    }

    for (std::size_t t = 0; t < plan.turns.size(); ++t) {
        const PlanTurn &turn = plan.turns[t];
        const int number = int(t) + 1;
        Feature line(Layer::Turns, {}, "style_turn", numbered("turn", number) + ": " + name(turn.type));
        for (int i = 0; i < turn.pieceCount; ++i) {
            const std::size_t piece = std::size_t(turn.firstPiece + i);
            if (piece < plan.pieces.size())
                appendPiece(line.points, plan.pieces[piece]);
        }
        if (line.points.empty())
            line.points = {turn.at, turn.at};
        line.set("turn_no", number);
        line.set("turn", std::string(name(turn.type)));
        line.set("side", std::string(name(turn.side)));
        line.set("alpha_deg", degrees(turn.angle));
        line.set("reason", std::string(reasonKey(turn.reason)));
        if (turn.pass >= 0)
            line.set("pass", turn.pass + 1);
        if (turn.loop >= 0)
            line.set("loop", turn.loop + 1);
        line.set("length_m", turn.length);
        line.set("time_s", turn.time);
        features.push_back(std::move(line));
    }

    // The path in runs of consecutive pieces of one kind, gear, and pass, loop or turn.
    for (std::size_t first = 0; first < plan.pieces.size();) {
        const Run run = runOf(plan, plan.pieces[first]);
        std::size_t end = first + 1;
        while (end < plan.pieces.size() && runOf(plan, plan.pieces[end]) == run)
            ++end;
        const std::vector<PathPiece> pieces(plan.pieces.begin() + std::ptrdiff_t(first), plan.pieces.begin() + std::ptrdiff_t(end));
        first = end;
        const double length = totalLength(pieces);
        if (length <= kSamePoint)
            continue;
        const std::string kind = run.pathKind;
        std::string label = run.pass >= 0 ? numbered("pass", run.pass + 1)
                          : run.loop >= 0 ? numbered("headland loop", run.loop + 1)
                          : run.turn >= 0 ? numbered("turn", run.turn + 1)
                                          : kind;
        if (run.gear == Gear::Reverse)
            label += " (reverse)";
        const char *style = kind == "work" ? "style_path_work" : kind == "headland_loop" ? "style_path_headland_loop"
                          : kind == "turn" ? "style_path_turn" : "style_path_transit";
        Feature line(Layer::Path, {}, style, std::move(label));
        for (const PathPiece &piece : pieces)
            appendPiece(line.points, piece);
        line.set("path_kind", kind);
        line.set("gear", std::string(run.gear == Gear::Forward ? "forward" : "reverse"));
        if (run.pass >= 0)
            line.set("pass", run.pass + 1);
        if (run.loop >= 0)
            line.set("loop", run.loop + 1);
        if (run.turn >= 0)
            line.set("turn_no", run.turn + 1);
        line.set("length_m", length);
        line.set("time_s", travelTime(pieces, plan.machine));
        features.push_back(std::move(line));
    }
    return features;
}

Problem fileProblem(ProblemCode code, const std::string &path, std::string detail)
{
    Problem p {code};
    p.file = path;
    p.detail = std::move(detail);
    return p;
}

// Moves every feature from the local plane to WGS 84 (one PROJ set-up for all points).
Problems toWgs84(std::vector<Feature> &features, const GeoReference &reference)
{
    std::vector<Vec2> all;
    for (const Feature &feature : features) {
        all.insert(all.end(), feature.points.begin(), feature.points.end());
        for (const std::vector<Vec2> &hole : feature.holes)
            all.insert(all.end(), hole.begin(), hole.end());
    }
    Loaded<std::vector<Vec2>> projected = projectToWgs84(all, reference);
    if (!projected.ok())
        return projected.problems;
    auto next = projected.value->begin();
    for (Feature &feature : features) {
        for (Vec2 &point : feature.points)
            point = *next++;
        for (std::vector<Vec2> &hole : feature.holes)
            for (Vec2 &point : hole)
                point = *next++;
    }
    return {};
}

// Numbers in the C locale on this thread while it lives (GDAL's drivers print numbers with
// the C library, and a Qt application runs in the user's locale).
class ClassicNumbers {
public:
    ClassicNumbers() : locale_(newlocale(LC_ALL_MASK, "C", locale_t(nullptr)))
    {
        if (locale_ != locale_t(nullptr))
            previous_ = uselocale(locale_);
    }
    ~ClassicNumbers()
    {
        if (locale_ != locale_t(nullptr)) {
            uselocale(previous_);
            freelocale(locale_);
        }
    }
    ClassicNumbers(const ClassicNumbers &) = delete;
    ClassicNumbers &operator=(const ClassicNumbers &) = delete;

private:
    locale_t locale_;
    locale_t previous_ {LC_GLOBAL_LOCALE};
};

// A folder in GDAL's memory file system for one export, removed with what it holds.
class MemoryFolder {
public:
    MemoryFolder()
    {
        static std::atomic<unsigned> counter {0};
        path_ = "/vsimem/furrow-gis-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        VSIMkdir(path_.c_str(), 0755);
    }
    ~MemoryFolder() { VSIRmdirRecursive(path_.c_str()); }
    MemoryFolder(const MemoryFolder &) = delete;
    MemoryFolder &operator=(const MemoryFolder &) = delete;

    std::string file(const std::string &name) const { return path_ + "/" + name; }
    bool holds(const std::string &name) const
    {
        VSIStatBufL status;
        return VSIStatL(file(name).c_str(), &status) == 0;
    }

    /// The bytes GDAL wrote to `name`, if it wrote that file.
    std::optional<std::string> contents(const std::string &name) const
    {
        vsi_l_offset length = 0;
        const GByte *data = VSIGetMemFileBuffer(file(name).c_str(), &length, FALSE);
        if (data == nullptr)
            return std::nullopt;
        return std::string(reinterpret_cast<const char *>(data), std::size_t(length));
    }

private:
    std::string path_;
};

struct LayerSpec {
    std::string name;
    OGRwkbGeometryType geometry {wkbUnknown};
    std::vector<Column> columns;
    std::vector<const Feature *> features;
    CPLStringList options;
};

// One layer per kind (KML folders, GeoPackage tables, Shapefiles), named `prefix` + the kind.
std::vector<LayerSpec> layerPerKind(const std::vector<Feature> &features, const std::string &prefix)
{
    std::vector<LayerSpec> specs;
    for (Layer layer : kLayers) {
        LayerSpec spec;
        spec.name = prefix + layerName(layer);
        spec.geometry = isPolygonLayer(layer) ? wkbPolygon : wkbLineString;
        spec.columns = columnsOf(layer);
        for (const Feature &feature : features)
            if (feature.layer == layer)
                spec.features.push_back(&feature);
        specs.push_back(std::move(spec));
    }
    return specs;
}

std::unique_ptr<OGRGeometry> geometryOf(const Feature &feature)
{
    if (isPolygonLayer(feature.layer)) {
        auto polygon = std::make_unique<OGRPolygon>();
        auto addRing = [&](const std::vector<Vec2> &points) {
            auto ring = std::make_unique<OGRLinearRing>();
            for (const Vec2 &p : points)
                ring->addPoint(p.x(), p.y());
            ring->closeRings();
            polygon->addRingDirectly(ring.release());
        };
        addRing(feature.points);
        for (const std::vector<Vec2> &hole : feature.holes)
            addRing(hole);
        return polygon;
    }
    auto line = std::make_unique<OGRLineString>();
    for (const Vec2 &p : feature.points)
        line->addPoint(p.x(), p.y());
    return line;
}

// Creates the layers in `dataset` and writes their features. Empty on success, else what
// went wrong (GDAL's last error when it said one).
std::string fillDataset(GDALDataset &dataset, std::vector<LayerSpec> &specs, OGRSpatialReference &crs,
                        bool styled, const gdal::ErrorCapture &errors)
{
    auto failed = [&](const std::string &what) { return errors.lastErrorOr(what); };
    for (LayerSpec &spec : specs) {
        OGRLayer *layer = dataset.CreateLayer(spec.name.c_str(), &crs, spec.geometry, spec.options.List());
        if (layer == nullptr)
            return failed("GDAL could not create the layer " + spec.name);
        for (const Column &column : spec.columns) {
            OGRFieldDefn definition(column.key, column.type);
            if (layer->CreateField(&definition) != OGRERR_NONE)
                return failed("GDAL could not add the field " + std::string(column.key));
        }
        for (const Feature *feature : spec.features) {
            OGRFeature out(layer->GetLayerDefn());
            for (const Property &property : feature->properties) {
                const int index = out.GetFieldIndex(property.key);
                if (index < 0)
                    continue;
                if (property.type == OFTInteger)
                    out.SetField(index, property.integer);
                else if (property.type == OFTReal)
                    out.SetField(index, property.real);
                else
                    out.SetField(index, property.text.c_str());
            }
            out.SetGeometryDirectly(geometryOf(*feature).release());
            if (styled)
                out.SetStyleString(styleDefinition(feature->style));
            if (layer->CreateFeature(&out) != OGRERR_NONE)
                return failed("GDAL could not write a feature of " + spec.name);
        }
    }
    return {};
}

// Writes the dataset of `driverName` at `memoryName` in `memory`, with the layers.
std::string writeDataset(const char *driverName, const MemoryFolder &memory, const std::string &memoryName,
                         std::vector<LayerSpec> specs, OGRSpatialReference crs, bool styled)
{
    gdal::ErrorCapture errors;
    CPLErrorReset();
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName(driverName);
    if (driver == nullptr)
        return "GDAL has no " + std::string(driverName) + " driver";
    std::string problem;
    {
        gdal::DatasetPtr dataset(driver->Create(memory.file(memoryName).c_str(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!dataset)
            return errors.lastErrorOr("GDAL could not create the file");
        problem = fillDataset(*dataset, specs, crs, styled, errors);
    } // closed here: the drivers finish their files on close
    if (problem.empty() && CPLGetLastErrorType() >= CE_Failure)
        problem = errors.lastErrorOr("GDAL could not finish the file");
    return problem;
}

// The document's name: the project's, else the field's.
std::string documentName(const Plan &plan, const GisExportOptions &options)
{
    if (!options.name.empty())
        return options.name;
    return plan.field.name.empty() ? std::string("Furrow plan") : plan.field.name;
}

// GeoJSON (RFC 7946) holds only WGS 84; a field in local metres says its plane in a "crs"
// member as GeoJSON 2008 did, which GDAL reads back. GDAL writes it only for EPSG codes, so
// it goes in after the collection's type.
bool insertCrsMember(std::string &geoJson)
{
    const std::string anchor = "\"type\": \"FeatureCollection\",";
    const std::size_t at = geoJson.find(anchor);
    if (at == std::string::npos)
        return false;
    json::Value properties = json::Value::object();
    properties.insert("name", json::Value(std::string(kGisLocalCrsWkt)));
    json::Value crs = json::Value::object();
    crs.insert("type", json::Value("name"));
    crs.insert("properties", std::move(properties));
    geoJson.insert(at + anchor.size(), "\n\"crs\": " + json::write(crs) + ",");
    return true;
}

// KML's document named: OGR's KML driver writes no <name> for it.
bool insertDocumentName(std::string &kml, const std::string &name)
{
    const std::string anchor = "<Document id=\"root_doc\">";
    const std::size_t at = kml.find(anchor);
    if (at == std::string::npos)
        return false;
    std::string escaped;
    for (char c : name) {
        switch (c) {
        case '&': escaped += "&amp;"; break;
        case '<': escaped += "&lt;"; break;
        case '>': escaped += "&gt;"; break;
        default: escaped += c;
        }
    }
    kml.insert(at + anchor.size(), "\n<name>" + escaped + "</name>");
    return true;
}

// Copies a file GDAL wrote in memory to its place, atomically, after `edit` if one is given.
Problems putInPlace(const MemoryFolder &memory, const std::string &memoryName, const std::string &target,
                    const std::function<bool(std::string &)> &edit = {})
{
    std::optional<std::string> contents = memory.contents(memoryName);
    if (!contents)
        return {fileProblem(ProblemCode::FileWriteFailed, target, "GDAL wrote no " + memoryName)};
    if (edit && !edit(*contents))
        return {fileProblem(ProblemCode::FileWriteFailed, target, "GDAL wrote " + memoryName + " in an unexpected form")};
    return writeFileAtomically(target, *contents);
}

std::string systemReason(int error) { return std::error_code(error, std::generic_category()).message(); }

// Where a Shapefile export's files go: the folder and the files' common prefix.
struct ShapefilePlace {
    std::filesystem::path folder;
    std::string prefix;
    bool inFolder {false}; ///< the path names a folder to be made if missing
};

ShapefilePlace shapefilePlace(const std::string &path)
{
    std::filesystem::path p(path);
    if (fileExtension(path) == ".shp") {
        const std::filesystem::path parent = p.parent_path();
        return {parent.empty() ? std::filesystem::path(".") : parent, fileStem(path) + "_", false};
    }
    return {p, std::string(), true};
}

} // namespace

std::vector<std::string> shapefilePaths(const std::string &path)
{
    const ShapefilePlace place = shapefilePlace(path);
    std::vector<std::string> paths;
    for (Layer layer : kLayers)
        paths.push_back((place.folder / (place.prefix + layerName(layer) + ".shp")).string());
    return paths;
}

Problems writeGisExport(GisFormat format, const std::string &path, const Plan &plan, const GisExportOptions &options)
{
    auto withFile = [&](Problems problems) {
        for (Problem &p : problems)
            if (p.file.empty())
                p.file = path;
        return problems;
    };

    // Where on the Earth: the field's own reference, or the point given for its (0,0).
    std::optional<GeoReference> reference = plan.field.geo;
    if (!reference && options.referencePoint) {
        Expected<GeoReference, Problems> placed = geoReferenceAt(*options.referencePoint);
        if (!placed.ok())
            return withFile(placed.error());
        reference = placed.value();
    }
    if (!reference && format == GisFormat::Kml)
        return withFile({fileProblem(ProblemCode::ExportNeedsGeoReference, path, "KML")});

    std::vector<Feature> features = planFeatures(plan);
    if (reference)
        if (Problems problems = toWgs84(features, *reference); !problems.empty())
            return withFile(std::move(problems));

    gdal::ensureRegistered();
    const ClassicNumbers classicNumbers;
    OGRSpatialReference crs = gdal::wgs84LongitudeLatitude();
    if (!reference) {
        crs = OGRSpatialReference();
        crs.importFromWkt(kGisLocalCrsWkt);
        crs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    }
    const std::string name = documentName(plan, options);
    MemoryFolder memory;

    switch (format) {
    case GisFormat::Kml: {
        // OGR's KML driver rather than LIBKML: LIBKML copies its document over and over, some
        // 10 s of CPU for the 99.3 ha pentagon's 1 500 path runs where this takes 0.1 s.
        const std::string problem = writeDataset("KML", memory, "plan.kml", layerPerKind(features, std::string()), crs, true);
        if (!problem.empty())
            return {fileProblem(ProblemCode::FileWriteFailed, path, problem)};
        return putInPlace(memory, "plan.kml", path, [&](std::string &kml) { return insertDocumentName(kml, name); });
    }
    case GisFormat::GeoJson: {
        LayerSpec spec;
        spec.name = name;
        spec.geometry = wkbUnknown;
        spec.columns = allColumns();
        for (const Feature &feature : features)
            spec.features.push_back(&feature);
        spec.options.SetNameValue("RFC7946", reference ? "YES" : "NO");
        spec.options.SetNameValue("COORDINATE_PRECISION", std::to_string(reference ? kDegreeDecimals : kMetreDecimals).c_str());
        spec.options.SetNameValue("SIGNIFICANT_FIGURES", std::to_string(kPropertyFigures).c_str());
        const std::string problem = writeDataset("GeoJSON", memory, "plan.geojson", {spec}, crs, false);
        if (!problem.empty())
            return {fileProblem(ProblemCode::FileWriteFailed, path, problem)};
        if (reference)
            return putInPlace(memory, "plan.geojson", path);
        return putInPlace(memory, "plan.geojson", path, insertCrsMember);
    }
    case GisFormat::GeoPackage: {
        const std::string problem = writeDataset("GPKG", memory, "plan.gpkg", layerPerKind(features, std::string()), crs,
                                                 false);
        if (!problem.empty())
            return {fileProblem(ProblemCode::FileWriteFailed, path, problem)};
        return putInPlace(memory, "plan.gpkg", path);
    }
    case GisFormat::Shapefile: {
        const ShapefilePlace place = shapefilePlace(path);
        std::vector<LayerSpec> specs = layerPerKind(features, place.prefix);
        for (LayerSpec &spec : specs)
            spec.options.SetNameValue("ENCODING", "UTF-8");
        const std::string problem = writeDataset("ESRI Shapefile", memory, "shapefiles", specs, crs, false);
        if (!problem.empty())
            return {fileProblem(ProblemCode::FileWriteFailed, path, problem)};
        if (place.inFolder) {
            std::error_code ec;
            if (!std::filesystem::is_directory(place.folder, ec)) {
                if (std::filesystem::exists(place.folder, ec))
                    return {fileProblem(ProblemCode::FileWriteFailed, path, systemReason(ENOTDIR))};
                if (!std::filesystem::create_directory(place.folder, ec) && ec)
                    return {fileProblem(ProblemCode::FileWriteFailed, path, ec.message())};
            }
        }
        // Each file replaced whole: a Shapefile's parts cannot be swapped in one step.
        for (const LayerSpec &spec : specs)
            for (const char *part : kShapefileParts) {
                const std::string file = spec.name + part;
                if (!memory.holds("shapefiles/" + file))
                    continue;
                if (Problems problems = putInPlace(memory, "shapefiles/" + file, (place.folder / file).string());
                    !problems.empty())
                    return problems;
            }
        return {};
    }
    }
    return {};
}

} // namespace furrow
