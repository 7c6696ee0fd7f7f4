// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/isoxml.h"

#include "geometry/convex_polygon.h"
#include "io/file_access.h"
#include "io/json.h"
#include "io/plan_export.h"
#include "io/projection.h"
#include "io/reading.h"

#include <pugixml.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

namespace furrow {

namespace {

// ISO 11783-10 codes used here (ISO11783_Common_V4-3.xsd).
constexpr const char *kRoot = "ISO11783_TaskData";
constexpr const char *kPolygonBoundary = "1";    // PLN A: PartfieldBoundary
constexpr const char *kPolygonObstacle = "6";    // PLN A: Obstacle
constexpr const char *kPolygonHeadland = "10";   // PLN A: Headland
constexpr const char *kLineExterior = "1";       // LSG A: PolygonExterior
constexpr const char *kLineInterior = "2";       // LSG A: PolygonInterior
constexpr const char *kLineGuidance = "5";       // LSG A: GuidancePattern
constexpr const char *kPointOther = "2";         // PNT A: other
constexpr const char *kPointGuidanceA = "6";     // PNT A: Guidance Reference A
constexpr const char *kPointGuidanceB = "7";     // PNT A: Guidance Reference B
constexpr const char *kPatternAb = "1";          // GPN C: AB (each pass is a straight A-B line)
constexpr const char *kNoPropagation = "4";      // GPN E: the passes are all given, none derived
constexpr const char *kNoExtension = "4";        // GPN F: a pass ends where the implement is lifted
constexpr const char *kDesktopGenerated = "16";  // GPN I: GNSS method "desktop generated data"
constexpr const char *kFromFmis = "1";           // root DataTransferOrigin: FMIS

constexpr std::size_t kMaximumDesignator = 32;   // characters, every designator of the schema
constexpr double kLargestUnsigned = 4294967294.0; // the schema's bound on areas and lengths
constexpr int kCoordinateDecimals = 9;           // the schema's fractionDigits: 1e-9 deg is 0.1 mm
constexpr double kMillimetresPerMetre = 1000.0;

// --- writing -------------------------------------------------------------------------------

// A designator the schema accepts: at most 32 characters, without the control characters
// XML 1.0 cannot hold. Cut between UTF-8 sequences, never inside one.
std::string designator(const std::string &text)
{
    std::string out;
    std::size_t characters = 0;
    for (std::size_t i = 0; i < text.size();) {
        const unsigned char lead = static_cast<unsigned char>(text[i]);
        const std::size_t length = lead < 0x80 ? 1 : lead >= 0xF0 ? 4 : lead >= 0xE0 ? 3 : lead >= 0xC0 ? 2 : 1;
        if (characters == kMaximumDesignator)
            break;
        if (lead < 0x20)
            out += ' ';
        else
            out.append(text, i, length);
        ++characters;
        i += length;
    }
    return out;
}

std::string fixed(double value, int decimals)
{
    char buffer[64];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
    return ec == std::errc() ? std::string(buffer, end) : std::string("0");
}

// A whole number for the schema's unsignedLong attributes (areas in m2, lengths in mm).
std::string whole(double value) { return fixed(std::clamp(std::round(value), 0.0, kLargestUnsigned), 0); }

void set(pugi::xml_node node, const char *name, const std::string &value)
{
    node.append_attribute(name).set_value(value.c_str());
}

pugi::xml_node point(pugi::xml_node parent, const char *type, const Vec2 &longitudeLatitude)
{
    pugi::xml_node pnt = parent.append_child("PNT");
    set(pnt, "A", type);
    set(pnt, "C", fixed(longitudeLatitude.y(), kCoordinateDecimals)); // PointNorth: latitude
    set(pnt, "D", fixed(longitudeLatitude.x(), kCoordinateDecimals)); // PointEast: longitude
    return pnt;
}

// A closed ring: ISO 11783-10 repeats the first point at the end of a polygon's line string.
void ring(pugi::xml_node polygon, const char *type, const std::vector<Vec2> &longitudeLatitude)
{
    pugi::xml_node lsg = polygon.append_child("LSG");
    set(lsg, "A", type);
    for (const Vec2 &p : longitudeLatitude)
        point(lsg, kPointOther, p);
    if (!longitudeLatitude.empty())
        point(lsg, kPointOther, longitudeLatitude.front());
}

Expected<GeoReference, Problems> exportReference(const Field &field, const IsoxmlExportOptions &options)
{
    if (field.geo)
        return *field.geo;
    if (!options.referencePoint) {
        Problem p {ProblemCode::ExportNeedsGeoReference};
        p.detail = "ISOXML";
        return Problems {p};
    }
    return geoReferenceAt(*options.referencePoint);
}

// --- reading -------------------------------------------------------------------------------

// A number as the schema writes it, in the C locale whatever the process's locale is
// (pugixml's as_double() goes through strtod, which reads "42,15" in a German locale).
std::optional<double> decimal(std::string_view text)
{
    // xs:decimal collapses white space and allows a leading "+".
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t' || text.front() == '\n' || text.front() == '\r'))
        text.remove_prefix(1);
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\n' || text.back() == '\r'))
        text.remove_suffix(1);
    if (text.size() > 1 && text.front() == '+' && text[1] != '-')
        text.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

// Where a byte offset of the text is: 1-based line and column (in characters). Lines end
// with \n, \r\n or a lone \r, as XML 1.0 reads them.
void placeAt(Problem &p, std::string_view text, std::ptrdiff_t offset)
{
    const std::size_t at = std::min(text.size(), std::size_t(std::max<std::ptrdiff_t>(offset, 0)));
    int line = 1;
    std::size_t lineStart = 0;
    for (std::size_t i = 0; i < at; ++i) {
        if (text[i] == '\n' || (text[i] == '\r' && (i + 1 >= text.size() || text[i + 1] != '\n'))) {
            ++line;
            lineStart = i + 1;
        }
    }
    p.line = line;
    p.column = json::characterCount(text.substr(lineStart, at - lineStart)) + 1;
}

class TaskDataReader {
public:
    TaskDataReader(std::string_view text, const std::string &fileName) : problems(fileName), text_(text) {}

    ProblemList problems;

    // Parses the text; false (with the problem) if it is not XML or not task data.
    bool parse()
    {
        if (isBlank(text_)) {
            problems.add(Problem {ProblemCode::FileEmpty});
            return false;
        }
        const pugi::xml_parse_result result = document_.load_buffer(text_.data(), text_.size());
        if (!result) {
            Problem p {ProblemCode::XmlSyntax};
            p.detail = result.description();
            placeAt(p, text_, result.offset);
            problems.add(std::move(p));
            return false;
        }
        root_ = document_.document_element();
        if (std::string_view(root_.name()) != kRoot) {
            Problem p = at(ProblemCode::IsoxmlNotTaskData, root_);
            p.detail = json::printable(root_.name());
            problems.add(std::move(p));
            return false;
        }
        return true;
    }

    std::vector<pugi::xml_node> partfields() const
    {
        std::vector<pugi::xml_node> found;
        for (pugi::xml_node pfd : root_.children("PFD"))
            found.push_back(pfd);
        return found;
    }

    pugi::xml_node root() const { return root_; }

    Problem at(ProblemCode code, pugi::xml_node node) const
    {
        Problem p {code};
        placeAt(p, text_, node.offset_debug());
        return p;
    }

    static std::vector<pugi::xml_node> boundaries(pugi::xml_node partfield)
    {
        std::vector<pugi::xml_node> found;
        for (pugi::xml_node pln : partfield.children("PLN"))
            if (std::string_view(pln.attribute("A").value()) == kPolygonBoundary)
                found.push_back(pln);
        return found;
    }

    // A PNT's coordinate: a decimal number of degrees within `limit`.
    std::optional<double> coordinate(pugi::xml_node pnt, const char *name, double limit)
    {
        const pugi::xml_attribute attribute = pnt.attribute(name);
        const std::string_view text = attribute.value();
        if (const std::optional<double> value = decimal(text); attribute && value && std::abs(*value) <= limit)
            return value;
        Problem p = at(ProblemCode::IsoxmlBadAttribute, pnt);
        p.subject = std::string("PNT ") + name;
        p.detail = attribute ? json::printable(text) : std::string();
        problems.add(std::move(p));
        return std::nullopt;
    }

private:
    std::string_view text_;
    pugi::xml_document document_;
    pugi::xml_node root_;
};

constexpr double kMaximumLatitude = 90.0;   // [deg]
constexpr double kMaximumLongitude = 180.0; // [deg]

Loaded<Field> finish(ProblemList &problems, std::optional<Field> field)
{
    Loaded<Field> result;
    if (!problems.hasErrors())
        result.value = std::move(field);
    result.problems = problems.take();
    return result;
}

} // namespace

Expected<std::string, Problems> isoxmlTaskData(const Plan &plan, const IsoxmlExportOptions &options)
{
    const Expected<GeoReference, Problems> reference = exportReference(plan.field, options);
    if (!reference)
        return reference.error();

    // Every point goes back to WGS 84 in one call: the boundary, the headland's inner edge,
    // each pass's start and end, then the obstacles' corners.
    const ConvexPolygon innerLocal = headlandInnerEdge(plan);
    const std::vector<Vec2> &inner = innerLocal.vertices;
    std::vector<Vec2> local = plan.field.boundary;
    local.insert(local.end(), inner.begin(), inner.end());
    for (const PlanPass &pass : plan.passes) {
        local.push_back(pass.start);
        local.push_back(pass.end);
    }
    for (const Obstacle &obstacle : plan.field.obstacles)
        local.insert(local.end(), obstacle.ring.begin(), obstacle.ring.end());
    const Loaded<std::vector<Vec2>> wgs84 = projectToWgs84(local, reference.value());
    if (!wgs84.ok())
        return wgs84.problems;
    const std::vector<Vec2> &all = *wgs84.value;
    const auto boundaryEnd = all.begin() + std::ptrdiff_t(plan.field.boundary.size());
    const auto innerEnd = boundaryEnd + std::ptrdiff_t(inner.size());
    const std::vector<Vec2> boundary(all.begin(), boundaryEnd);
    const std::vector<Vec2> innerEdge(boundaryEnd, innerEnd);

    pugi::xml_document document;
    pugi::xml_node declaration = document.append_child(pugi::node_declaration);
    set(declaration, "version", "1.0");
    set(declaration, "encoding", "UTF-8");

    pugi::xml_node root = document.append_child(kRoot);
    set(root, "VersionMajor", "4");
    set(root, "VersionMinor", "3");
    set(root, "ManagementSoftwareManufacturer", "Furrow");
    set(root, "ManagementSoftwareVersion", designator(FURROW_VERSION));
    set(root, "DataTransferOrigin", kFromFmis);

    pugi::xml_node customer = root.append_child("CTR");
    set(customer, "A", "CTR1");
    set(customer, "B", designator(options.customer));

    pugi::xml_node farm = root.append_child("FRM");
    set(farm, "A", "FRM1");
    set(farm, "B", designator(options.farm));
    set(farm, "I", "CTR1");

    const double area = plan.field.area();
    pugi::xml_node partfield = root.append_child("PFD");
    set(partfield, "A", "PFD1");
    set(partfield, "C", designator(plan.field.name.empty() ? std::string("Field") : plan.field.name));
    set(partfield, "D", whole(plan.field.netArea())); // the land to work: the obstacles left out
    set(partfield, "E", "CTR1");
    set(partfield, "F", "FRM1");

    pugi::xml_node outline = partfield.append_child("PLN");
    set(outline, "A", kPolygonBoundary);
    set(outline, "B", "Boundary");
    set(outline, "C", whole(area));
    set(outline, "E", "PLN1");
    ring(outline, kLineExterior, boundary);

    if (innerEdge.size() >= 3) {
        pugi::xml_node headland = partfield.append_child("PLN");
        set(headland, "A", kPolygonHeadland);
        set(headland, "B", "Headland");
        set(headland, "C", whole(area - innerLocal.area()));
        set(headland, "E", "PLN2");
        ring(headland, kLineExterior, boundary);
        ring(headland, kLineInterior, innerEdge);
    }

    // Each obstacle a PLN of type 6 with its exterior ring (the margin has no place in ISOXML).
    auto obstacleCorners = innerEnd + std::ptrdiff_t(2 * plan.passes.size());
    for (std::size_t i = 0; i < plan.field.obstacles.size(); ++i) {
        const Obstacle &obstacle = plan.field.obstacles[i];
        const std::vector<Vec2> corners(obstacleCorners, obstacleCorners + std::ptrdiff_t(obstacle.ring.size()));
        obstacleCorners += std::ptrdiff_t(obstacle.ring.size());
        Field shape;
        shape.boundary = obstacle.ring;
        pugi::xml_node pln = partfield.append_child("PLN");
        set(pln, "A", kPolygonObstacle);
        if (!obstacle.name.empty()) // the designator is optional: an unnamed obstacle reads back unnamed
            set(pln, "B", designator(obstacle.name));
        set(pln, "C", whole(shape.area()));
        set(pln, "E", "PLN" + std::to_string(i + 3)); // PLN1 the boundary, PLN2 the headland
        ring(pln, kLineExterior, corners);
    }

    // The schema wants at least one pattern in a group and one line in a pattern: a plan of
    // loops only has no guidance group.
    if (!plan.passes.empty()) {
        pugi::xml_node group = partfield.append_child("GGP");
        set(group, "A", "GGP1");
        set(group, "B", "Furrow passes");
        pugi::xml_node pattern = group.append_child("GPN");
        set(pattern, "A", "GPN1");
        set(pattern, "B", "Passes");
        set(pattern, "C", kPatternAb);
        set(pattern, "E", kNoPropagation);
        set(pattern, "F", kNoExtension);
        set(pattern, "I", kDesktopGenerated);
        auto ends = innerEnd;
        for (std::size_t i = 0; i < plan.passes.size(); ++i) {
            const PlanPass &pass = plan.passes[i];
            pugi::xml_node line = pattern.append_child("LSG");
            set(line, "A", kLineGuidance);
            set(line, "B", "Pass " + std::to_string(i + 1));
            set(line, "C", whole(plan.machine.implementWidth * kMillimetresPerMetre)); // LineStringWidth [mm]
            set(line, "D", whole((pass.end - pass.start).norm() * kMillimetresPerMetre)); // LineStringLength [mm]
            point(line, kPointGuidanceA, *ends++);
            point(line, kPointGuidanceB, *ends++);
        }
    }

    std::ostringstream out;
    document.save(out, "\t", pugi::format_default, pugi::encoding_utf8);
    return out.str();
}

Problems writeIsoxml(const std::string &directory, const Plan &plan, const IsoxmlExportOptions &options)
{
    Expected<std::string, Problems> text = isoxmlTaskData(plan, options);
    if (!text)
        return text.error();
    namespace fs = std::filesystem;
    auto failed = [&](const std::error_code &ec) {
        Problem p {ProblemCode::FileWriteFailed};
        p.file = directory;
        p.detail = ec.message();
        return Problems {p};
    };
    if (directory.empty()) // not the working directory by accident
        return failed(std::make_error_code(std::errc::no_such_file_or_directory));
    std::error_code ec;
    if (fs::exists(directory, ec) && !fs::is_directory(directory, ec))
        return failed(std::make_error_code(std::errc::not_a_directory));
    fs::create_directories(directory, ec);
    if (ec)
        return failed(ec);
    return writeFileAtomically((fs::path(directory) / kTaskDataFileName).string(), text.value());
}

bool isIsoxmlTaskData(std::string_view text)
{
    // pugixml keeps what it read before an error, so a file broken further on still shows
    // its root; the task data reader then says where it breaks.
    pugi::xml_document document;
    document.load_buffer(text.data(), text.size());
    const pugi::xml_node root = document.document_element();
    return root && std::string_view(root.name()) == kRoot;
}

Loaded<std::vector<IsoxmlPartfield>> isoxmlPartfields(std::string_view text, const std::string &fileName)
{
    TaskDataReader reader(text, fileName);
    Loaded<std::vector<IsoxmlPartfield>> result;
    if (reader.parse()) {
        std::vector<IsoxmlPartfield> list;
        for (pugi::xml_node pfd : reader.partfields()) {
            IsoxmlPartfield partfield;
            partfield.name = pfd.attribute("C").value();
            partfield.id = pfd.attribute("A").value();
            partfield.area = decimal(pfd.attribute("D").value()).value_or(0.0);
            const std::vector<pugi::xml_node> outlines = TaskDataReader::boundaries(pfd);
            partfield.hasBoundary = !outlines.empty();
            for (pugi::xml_node outline : outlines)
                for (pugi::xml_node lsg : outline.children("LSG"))
                    partfield.holes += std::string_view(lsg.attribute("A").value()) == kLineInterior ? 1 : 0;
            for (pugi::xml_node pln : pfd.children("PLN"))
                partfield.obstacles += std::string_view(pln.attribute("A").value()) == kPolygonObstacle ? 1 : 0;
            list.push_back(std::move(partfield));
        }
        result.value = std::move(list);
    }
    result.problems = reader.problems.take();
    return result;
}

Loaded<Field> fieldFromIsoxml(std::string_view text, const std::string &fileName, const IsoxmlChoice &choice)
{
    TaskDataReader reader(text, fileName);
    ProblemList &problems = reader.problems;
    if (!reader.parse())
        return finish(problems, std::nullopt);

    const std::vector<pugi::xml_node> partfields = reader.partfields();
    if (partfields.empty()) {
        problems.add(reader.at(ProblemCode::IsoxmlNoPartfield, reader.root()));
        return finish(problems, std::nullopt);
    }
    std::optional<std::size_t> chosen;
    if (choice.name) {
        for (std::size_t i = 0; i < partfields.size() && !chosen; ++i)
            if (partfields[i].attribute("C").value() == *choice.name)
                chosen = i;
    } else {
        chosen = choice.index.value_or(0);
        if (*chosen >= partfields.size())
            chosen.reset();
    }
    if (!chosen) {
        Problem p = reader.at(ProblemCode::IsoxmlPartfieldNotFound, reader.root());
        if (choice.name)
            p.subject = *choice.name;
        p.values = {choice.index ? double(*choice.index + 1) : 0.0, double(partfields.size())};
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }
    const pugi::xml_node partfield = partfields[*chosen];
    const std::string name = partfield.attribute("C").value();
    if (partfields.size() > 1 && !choice.index && !choice.name) {
        Problem p = reader.at(ProblemCode::IsoxmlSeveralPartfields, partfields[1]);
        p.severity = Severity::Warning;
        p.values = {double(partfields.size())};
        p.detail = name;
        problems.add(std::move(p));
    }

    const std::vector<pugi::xml_node> outlines = TaskDataReader::boundaries(partfield);
    if (outlines.empty()) {
        Problem p = reader.at(ProblemCode::IsoxmlNoBoundary, partfield);
        p.subject = name;
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }
    std::vector<pugi::xml_node> exteriors;
    // The obstacles' line strings and names: the boundary's holes, then the PLNs of type 6.
    std::vector<std::pair<pugi::xml_node, std::string>> obstacleLines;
    for (pugi::xml_node outline : outlines) {
        for (pugi::xml_node lsg : outline.children("LSG")) {
            const std::string_view type = lsg.attribute("A").value();
            if (type == kLineExterior)
                exteriors.push_back(lsg);
            else if (type == kLineInterior && choice.obstacles)
                obstacleLines.emplace_back(lsg, std::string()); // the PLN's designator names the boundary
            else if (type == kLineInterior)
                problems.add(reader.at(ProblemCode::IsoxmlHoles, lsg));
        }
    }
    if (choice.obstacles) {
        for (pugi::xml_node pln : partfield.children("PLN")) {
            if (std::string_view(pln.attribute("A").value()) != kPolygonObstacle)
                continue;
            pugi::xml_node exterior = pln;
            for (pugi::xml_node lsg : pln.children("LSG")) {
                if (std::string_view(lsg.attribute("A").value()) == kLineExterior) {
                    exterior = lsg;
                    break;
                }
            }
            // Without an exterior line the PLN itself stands for a ring of no corners.
            obstacleLines.emplace_back(exterior, pln.attribute("B").value());
        }
    }
    if (exteriors.size() > 1) {
        Problem p = reader.at(ProblemCode::IsoxmlSeveralBoundaries, exteriors[1]);
        p.values = {double(exteriors.size())};
        problems.add(std::move(p));
    }
    if (exteriors.empty()) {
        Problem p = reader.at(ProblemCode::IsoxmlNoBoundary, outlines.front());
        p.subject = name;
        problems.add(std::move(p));
    }
    if (problems.hasErrors())
        return finish(problems, std::nullopt);

    if (obstacleLines.size() > kMaximumObstacles) {
        Problem p = reader.at(ProblemCode::TooManyObstacles, partfield);
        p.subject = "obstacles";
        p.values = {double(obstacleLines.size()), double(kMaximumObstacles)};
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }

    // A line string's points, longitude first, without the closing one, and their nodes.
    auto readLine = [&](pugi::xml_node lsg, std::vector<Vec2> &longitudeLatitude, std::vector<pugi::xml_node> &nodes) {
        std::size_t pointCount = 0;
        for (pugi::xml_node pnt : lsg.children("PNT")) {
            if (problems.full())
                break;
            if (++pointCount > kMaximumFieldVertices + 1) // +1: the closing point
                continue;
            const std::optional<double> latitude = reader.coordinate(pnt, "C", kMaximumLatitude);
            const std::optional<double> longitude = reader.coordinate(pnt, "D", kMaximumLongitude);
            if (latitude && longitude) {
                longitudeLatitude.emplace_back(*longitude, *latitude);
                nodes.push_back(pnt);
            }
        }
        if (pointCount > kMaximumFieldVertices + 1) {
            Problem p = reader.at(ProblemCode::TooManyVertices, lsg);
            p.values = {double(pointCount), double(kMaximumFieldVertices)};
            problems.add(std::move(p));
        }
        if (longitudeLatitude.size() >= 2 && longitudeLatitude.back() == longitudeLatitude.front()) {
            longitudeLatitude.pop_back();
            nodes.pop_back();
        }
    };

    const pugi::xml_node exterior = exteriors.front();
    std::vector<Vec2> longitudeLatitude;
    std::vector<pugi::xml_node> places;
    readLine(exterior, longitudeLatitude, places);
    std::vector<std::vector<Vec2>> obstacleLongitudeLatitude(obstacleLines.size());
    std::vector<std::vector<pugi::xml_node>> obstaclePlaces(obstacleLines.size());
    for (std::size_t i = 0; i < obstacleLines.size() && !problems.full(); ++i)
        readLine(obstacleLines[i].first, obstacleLongitudeLatitude[i], obstaclePlaces[i]);
    if (problems.hasErrors())
        return finish(problems, std::nullopt);
    if (longitudeLatitude.size() < 3) {
        Problem p = reader.at(ProblemCode::FieldTooFewVertices, exterior);
        p.values = {double(longitudeLatitude.size())};
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }

    auto placeAtVertex = [&](Problem p) {
        pugi::xml_node node = p.index >= 0 && std::size_t(p.index) < places.size() ? places[std::size_t(p.index)]
                                                                                    : exterior;
        if (p.subject == "obstacles" && p.index >= 0 && std::size_t(p.index) < obstacleLines.size()) {
            // At the obstacle's corner where the problem names one, else at its line string.
            const std::vector<pugi::xml_node> &corners = obstaclePlaces[std::size_t(p.index)];
            const bool atCorner = p.code != ProblemCode::ObstaclesOverlap && p.otherIndex >= 0
                               && std::size_t(p.otherIndex) < corners.size();
            node = atCorner ? corners[std::size_t(p.otherIndex)] : obstacleLines[std::size_t(p.index)].first;
        }
        Problem placed = reader.at(p.code, node);
        p.line = placed.line;
        p.column = placed.column;
        return p;
    };
    Loaded<Projected> projected = projectToLocal(longitudeLatitude);
    for (Problem &p : projected.problems)
        problems.add(placeAtVertex(std::move(p)));
    if (!projected.ok())
        return finish(problems, std::nullopt);

    Field field;
    field.name = name.empty() ? fileStem(fileName) : name;
    field.boundary = std::move(projected.value->points);
    field.geo = std::move(projected.value->reference);
    for (std::size_t i = 0; i < obstacleLines.size(); ++i) {
        Obstacle obstacle;
        obstacle.name = obstacleLines[i].second;
        if (!obstacleLongitudeLatitude[i].empty()) {
            // On the boundary's plane; a point off the Earth is placed at its PNT.
            Loaded<std::vector<Vec2>> ring = projectToPlane(obstacleLongitudeLatitude[i], *field.geo);
            for (Problem p : ring.problems) {
                const pugi::xml_node node = p.index >= 0 && std::size_t(p.index) < obstaclePlaces[i].size()
                                              ? obstaclePlaces[i][std::size_t(p.index)]
                                              : obstacleLines[i].first;
                const Problem placed = reader.at(p.code, node);
                p.line = placed.line;
                p.column = placed.column;
                problems.add(std::move(p));
            }
            if (!ring.ok())
                return finish(problems, std::nullopt);
            obstacle.ring = std::move(*ring.value);
        }
        field.obstacles.push_back(std::move(obstacle));
    }
    for (Problem p : validate(field))
        problems.add(placeAtVertex(std::move(p)));
    return finish(problems, std::move(field));
}

} // namespace furrow
