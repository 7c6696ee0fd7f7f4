// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/field_import.h"

#include "io/file_access.h"
#include "io/gis_import.h"
#include "io/isoxml.h"
#include "io/json.h"
#include "io/project_file.h"
#include "io/projection.h"
#include "io/reading.h"
#include "model/presets.h"

#include <charconv>
#include <cmath>
#include <filesystem>

namespace furrow {

namespace {

Loaded<Field> finish(ProblemList &problems, std::optional<Field> field)
{
    Loaded<Field> result;
    if (!problems.hasErrors())
        result.value = std::move(field);
    result.problems = problems.take();
    return result;
}

Loaded<Field> emptyFile(ProblemList &problems)
{
    problems.add(Problem {ProblemCode::FileEmpty});
    return finish(problems, std::nullopt);
}

// Drops a last vertex that repeats the first: closed rings are common in exported files,
// and Furrow's boundaries are implicitly closed.
template <typename Point>
void dropClosingVertex(std::vector<Point> &points)
{
    if (points.size() >= 2 && points.back() == points.front())
        points.pop_back();
}

// --- CSV -----------------------------------------------------------------------------------

struct Cell {
    std::string_view text;
    int column; // 1-based, in characters
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

std::string_view trimmed(std::string_view text, std::size_t &offset)
{
    std::size_t begin = 0;
    while (begin < text.size() && isSpace(text[begin]))
        ++begin;
    std::size_t end = text.size();
    while (end > begin && isSpace(text[end - 1]))
        --end;
    offset += begin;
    return text.substr(begin, end - begin);
}

// The cells of a line: the first few kept, all of them counted. Columns are counted as the
// line is walked, so a single line of 50 MB costs no more than fifty lines of 1 MB.
struct Cells {
    static constexpr std::size_t kKept = 3;
    std::vector<Cell> kept;
    std::size_t count {0};
};

Cells splitCells(std::string_view line, char separator)
{
    Cells cells;
    std::size_t start = 0;
    std::size_t counted = 0; // bytes of the line whose characters are in `column`
    int column = 1;
    while (true) {
        const std::size_t end = std::min(line.find(separator, start), line.size());
        if (cells.kept.size() < Cells::kKept) {
            std::size_t offset = start;
            std::string_view cell = trimmed(line.substr(start, end - start), offset);
            // Spreadsheets may quote numbers: "12.5".
            if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') {
                ++offset;
                cell = trimmed(cell.substr(1, cell.size() - 2), offset);
            }
            column += json::characterCount(line.substr(counted, offset - counted));
            counted = offset;
            cells.kept.push_back(Cell {cell, column});
        }
        ++cells.count;
        if (end == line.size())
            return cells;
        start = end + 1;
    }
}

// A coordinate in the C locale; with ';' between the values a decimal comma is allowed too.
std::optional<double> csvNumber(std::string_view text, char separator)
{
    std::string number(text);
    if (separator == ';' && number.find('.') == std::string::npos)
        for (char &c : number)
            if (c == ',')
                c = '.';
    std::string_view digits = number;
    if (!digits.empty() && digits.front() == '+') {
        digits.remove_prefix(1);
        if (!digits.empty() && digits.front() == '-')
            return std::nullopt;
    }
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (digits.empty() || ec != std::errc() || ptr != digits.data() + digits.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

char chooseSeparator(std::string_view line)
{
    if (line.find(';') != std::string_view::npos)
        return ';';
    if (line.find(',') != std::string_view::npos)
        return ',';
    if (line.find('\t') != std::string_view::npos)
        return '\t';
    return ',';
}

bool isContent(std::string_view line)
{
    for (const char c : line)
        if (!isSpace(c))
            return true;
    return false;
}

// --- GeoJSON -------------------------------------------------------------------------------

struct FoundPolygon {
    const json::Value *coordinates;
    std::string path;
    std::string name;
};

class GeoJsonReader {
public:
    GeoJsonReader(ProblemList &problems, bool holesAsObstacles, std::optional<int> part)
        : problems_(problems), holesAsObstacles_(holesAsObstacles), part_(part)
    {
    }

    std::vector<FoundPolygon> polygons;
    std::optional<Problem> unsupported; ///< the first geometry that cannot be a field

    void visit(const json::Value &value, const std::string &path, const std::string &name, bool top)
    {
        if (problems_.full())
            return;
        if (!value.isObject()) {
            wrongType(value, path, "a GeoJSON object");
            return;
        }
        const json::Value *type = value.find("type");
        if (!type) {
            Problem p = problemAt(ProblemCode::JsonMissingKey, value, path);
            p.subject = "type";
            problems_.add(std::move(p));
            return;
        }
        const std::string typePath = json::pointer(path, "type");
        if (!type->isString()) {
            wrongType(*type, typePath, "a GeoJSON type name (a string)");
            return;
        }
        const std::string &kind = type->string();
        if (kind == "FeatureCollection") {
            const json::Value *features = required(value, path, "features");
            if (!features)
                return;
            if (!features->isArray()) {
                wrongType(*features, json::pointer(path, "features"), "an array of features");
                return;
            }
            for (std::size_t i = 0; i < features->items().size(); ++i)
                visit(features->items()[i], json::pointer(json::pointer(path, "features"), i), name, false);
        } else if (kind == "Feature") {
            std::string featureName = name;
            if (const json::Value *properties = value.find("properties"))
                if (const json::Value *n = properties->find("name"); n && n->isString())
                    featureName = n->string();
            const json::Value *geometry = required(value, path, "geometry");
            if (geometry && !geometry->isNull()) // a Feature without geometry is allowed and holds no field
                visit(*geometry, json::pointer(path, "geometry"), featureName, false);
        } else if (kind == "GeometryCollection") {
            const json::Value *geometries = required(value, path, "geometries");
            if (!geometries)
                return;
            if (!geometries->isArray()) {
                wrongType(*geometries, json::pointer(path, "geometries"), "an array of geometries");
                return;
            }
            for (std::size_t i = 0; i < geometries->items().size(); ++i)
                visit(geometries->items()[i], json::pointer(json::pointer(path, "geometries"), i), name, false);
        } else if (kind == "Polygon") {
            const json::Value *coordinates = required(value, path, "coordinates");
            if (!coordinates)
                return;
            if (part_ && *part_ != 0) { // a polygon is its own only part
                partNotFound(*coordinates, json::pointer(path, "coordinates"), 1);
                return;
            }
            polygons.push_back(FoundPolygon {coordinates, json::pointer(path, "coordinates"), name});
        } else if (kind == "MultiPolygon") {
            const json::Value *coordinates = required(value, path, "coordinates");
            if (!coordinates)
                return;
            const std::string at = json::pointer(path, "coordinates");
            if (!coordinates->isArray()) {
                wrongType(*coordinates, at, "an array of polygons");
                return;
            }
            if (part_) {
                // The part chosen is the field; the others are fields of their own.
                if (*part_ < 0 || std::size_t(*part_) >= coordinates->items().size()) {
                    partNotFound(*coordinates, at, coordinates->items().size());
                    return;
                }
                const std::size_t k = std::size_t(*part_);
                polygons.push_back(FoundPolygon {&coordinates->items()[k], json::pointer(at, k), name});
                return;
            }
            if (coordinates->items().size() > 1) {
                // Parts apart are fields apart: one plan cannot drive from one to the other.
                Problem p = problemAt(ProblemCode::GeoJsonMultiPolygon, coordinates->items()[1], json::pointer(at, 1));
                p.values = {double(coordinates->items().size())};
                problems_.add(std::move(p));
                return;
            }
            for (std::size_t i = 0; i < coordinates->items().size(); ++i)
                polygons.push_back(FoundPolygon {&coordinates->items()[i], json::pointer(at, i), name});
        } else {
            Problem p = problemAt(ProblemCode::GeoJsonUnsupportedType, *type, typePath);
            p.detail = json::printable(kind);
            if (top)
                problems_.add(p);
            else if (!unsupported)
                unsupported = p;
        }
    }

    // The outer ring of a polygon as longitude/latitude; where each vertex stands in the file.
    std::vector<Vec2> outerRing(const FoundPolygon &polygon, std::vector<const json::Value *> &places)
    {
        const json::Value &rings = *polygon.coordinates;
        if (!rings.isArray() || rings.items().empty()) {
            wrongType(rings, polygon.path, "an array of linear rings [[[longitude, latitude], ...]]");
            return {};
        }
        if (rings.items().size() > 1 && !holesAsObstacles_) {
            // A hole is a pond or a building: planning over it is worse than not planning.
            Problem p = problemAt(ProblemCode::GeoJsonHoles, rings.items()[1], json::pointer(polygon.path, 1));
            p.values = {double(rings.items().size() - 1)};
            problems_.add(std::move(p));
        }
        return ring(rings.items()[0], json::pointer(polygon.path, 0), places);
    }

    // Linear ring `h` (from 1) of a polygon, a hole, as longitude/latitude; where each vertex stands.
    std::vector<Vec2> hole(const FoundPolygon &polygon, std::size_t h, std::vector<const json::Value *> &places)
    {
        return ring(polygon.coordinates->items()[h], json::pointer(polygon.path, h), places);
    }

private:
    std::vector<Vec2> ring(const json::Value &ring, const std::string &ringPath, std::vector<const json::Value *> &places)
    {
        if (!ring.isArray()) {
            wrongType(ring, ringPath, "a linear ring [[longitude, latitude], ...]");
            return {};
        }
        std::vector<Vec2> points;
        for (std::size_t i = 0; i < ring.items().size() && !problems_.full(); ++i) {
            const json::Value &position = ring.items()[i];
            const std::string at = json::pointer(ringPath, i);
            bool ok = position.isArray() && position.items().size() >= 2;
            for (std::size_t k = 0; ok && k < position.items().size(); ++k)
                ok = position.items()[k].isNumber();
            if (!ok) {
                wrongType(position, at, "a position [longitude, latitude] in degrees");
                continue;
            }
            const double longitude = position.items()[0].number();
            const double latitude = position.items()[1].number();
            if (std::abs(longitude) > 180.0 || std::abs(latitude) > 90.0) {
                Problem p = problemAt(ProblemCode::GeoJsonCoordinateOutOfRange, position, at);
                p.values = {longitude, latitude};
                problems_.add(std::move(p));
                continue;
            }
            points.emplace_back(longitude, latitude);
            places.push_back(&position);
        }
        return points;
    }

    const json::Value *required(const json::Value &object, const std::string &path, const char *key)
    {
        const json::Value *value = object.find(key);
        if (!value) {
            Problem p = problemAt(ProblemCode::JsonMissingKey, object, path);
            p.subject = key;
            problems_.add(std::move(p));
        }
        return value;
    }

    void partNotFound(const json::Value &coordinates, const std::string &path, std::size_t parts)
    {
        Problem p = problemAt(ProblemCode::MultiPolygonPartNotFound, coordinates, path);
        p.index = *part_;
        p.values = {double(parts)};
        problems_.add(std::move(p));
    }

    void wrongType(const json::Value &value, const std::string &path, const char *expected)
    {
        Problem p = problemAt(ProblemCode::JsonWrongType, value, path);
        p.detail = expected;
        problems_.add(std::move(p));
    }

    ProblemList &problems_;
    bool holesAsObstacles_;
    std::optional<int> part_;
};

bool isFieldExtension(const std::string &extension)
{
    return extension == ".csv" || extension == ".geojson" || extension == ".json" || extension == ".xml"
        || isGisExtension(extension);
}

Problem unknownFormat(const std::string &path)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        Problem p {ProblemCode::FileUnreadable};
        p.file = path;
        p.detail = std::make_error_code(std::errc::is_a_directory).message();
        return p;
    }
    Problem p {ProblemCode::FileFormatUnknown};
    p.file = path;
    const std::string extension = fileExtension(path);
    p.detail = json::printable(extension.empty() ? std::filesystem::path(path).filename().string() : extension);
    return p;
}

} // namespace

Loaded<Field> fieldFromCsv(std::string_view text, const std::string &fileName)
{
    ProblemList problems(fileName);
    if (isBlank(text))
        return emptyFile(problems);
    if (text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);

    Field field;
    field.name = fileStem(fileName);
    std::vector<int> vertexLines;
    std::optional<char> separator;
    int lineNumber = 0;
    std::size_t extraVertices = 0;
    int firstExtraLine = 0;
    for (std::size_t start = 0; start < text.size() && !problems.full();) {
        // Lines end with \n, \r\n or a lone \r.
        std::size_t end = text.find_first_of("\r\n", start);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end;
        if (start < text.size())
            start += (text[start] == '\r' && start + 1 < text.size() && text[start + 1] == '\n') ? 2 : 1;
        ++lineNumber;
        if (!isContent(line))
            continue;

        const bool first = !separator;
        if (first)
            separator = chooseSeparator(line);
        const Cells split = splitCells(line, *separator);
        const std::vector<Cell> &cells = split.kept;
        if (first) {
            // A first line in which nothing is a number is a header: "x;y", "East,North".
            bool anyNumber = false;
            for (const Cell &cell : cells)
                anyNumber = anyNumber || csvNumber(cell.text, *separator).has_value();
            if (!anyNumber)
                continue;
        }
        auto at = [&](ProblemCode code, int column) {
            Problem p {code};
            p.line = lineNumber;
            p.column = column;
            return p;
        };
        if (split.count != 2) {
            Problem p = at(ProblemCode::CsvWrongColumnCount, split.count > 2 ? cells[2].column : 1);
            p.values = {double(split.count)};
            problems.add(std::move(p));
            continue;
        }
        const std::optional<double> x = csvNumber(cells[0].text, *separator);
        const std::optional<double> y = csvNumber(cells[1].text, *separator);
        for (int k = 0; k < 2; ++k) {
            if ((k == 0 ? x : y).has_value())
                continue;
            Problem p = at(ProblemCode::CsvBadNumber, cells[std::size_t(k)].column);
            p.detail = json::printable(cells[std::size_t(k)].text);
            problems.add(std::move(p));
        }
        if (!x || !y)
            continue;
        if (field.boundary.size() == kMaximumFieldVertices) {
            // Count the rest without keeping it, so the message can say how many there are.
            if (extraVertices++ == 0)
                firstExtraLine = lineNumber;
            continue;
        }
        field.boundary.emplace_back(*x, *y);
        vertexLines.push_back(lineNumber);
    }
    if (extraVertices > 0) {
        Problem p {ProblemCode::TooManyVertices};
        p.line = firstExtraLine;
        p.column = 1;
        p.values = {double(kMaximumFieldVertices + extraVertices), double(kMaximumFieldVertices)};
        problems.add(std::move(p));
    }
    if (problems.hasErrors())
        return finish(problems, std::nullopt);
    if (field.boundary.empty()) {
        problems.add(Problem {ProblemCode::CsvNoVertices});
        return finish(problems, std::nullopt);
    }
    dropClosingVertex(field.boundary);
    for (Problem p : validate(field)) {
        if (p.index >= 0 && std::size_t(p.index) < vertexLines.size()) {
            p.line = vertexLines[std::size_t(p.index)];
            p.column = 1;
        }
        problems.add(std::move(p));
    }
    return finish(problems, std::move(field));
}

Loaded<Field> fieldFromGeoJson(std::string_view text, const std::string &fileName, const FieldFileChoice &choice)
{
    ProblemList problems(fileName);
    if (isBlank(text))
        return emptyFile(problems);
    Expected<json::Value, Problem> root = json::parse(text);
    if (!root) {
        problems.add(root.error());
        return finish(problems, std::nullopt);
    }
    GeoJsonReader reader(problems, choice.holesAsObstacles, choice.part);
    reader.visit(root.value(), "", fileStem(fileName), true);
    if (problems.hasErrors())
        return finish(problems, std::nullopt);
    if (reader.polygons.empty()) {
        if (reader.unsupported)
            problems.add(*reader.unsupported);
        else
            problems.add(problemAt(ProblemCode::GeoJsonNoPolygon, root.value(), ""));
        return finish(problems, std::nullopt);
    }
    if (reader.polygons.size() > 1) {
        const FoundPolygon &second = reader.polygons[1];
        Problem p = problemAt(ProblemCode::GeoJsonSeveralPolygons, *second.coordinates, second.path);
        p.severity = Severity::Warning;
        p.values = {double(reader.polygons.size())};
        problems.add(std::move(p));
    }

    const FoundPolygon &polygon = reader.polygons.front();
    std::vector<const json::Value *> places;
    std::vector<Vec2> lonLat = reader.outerRing(polygon, places);
    if (problems.hasErrors())
        return finish(problems, std::nullopt);
    if (lonLat.size() >= 2 && lonLat.back() == lonLat.front()) {
        lonLat.pop_back();
        places.pop_back();
    }
    const std::string ringPath = json::pointer(polygon.path, 0);
    if (lonLat.size() > kMaximumFieldVertices) {
        Problem p = problemAt(ProblemCode::TooManyVertices, polygon.coordinates->items()[0], ringPath);
        p.values = {double(lonLat.size()), double(kMaximumFieldVertices)};
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }
    auto placeAtVertex = [&](Problem p) {
        if (p.index >= 0 && std::size_t(p.index) < places.size()) {
            const json::Value &at = *places[std::size_t(p.index)];
            p.jsonPath = json::pointer(ringPath, std::size_t(p.index));
            p.line = at.position().line;
            p.column = at.position().column;
        } else {
            const json::Value &ring = polygon.coordinates->items()[0];
            p.jsonPath = ringPath;
            p.line = ring.position().line;
            p.column = ring.position().column;
        }
        return p;
    };
    Loaded<Projected> projected = projectToLocal(lonLat);
    for (Problem &p : projected.problems)
        problems.add(placeAtVertex(std::move(p)));
    if (!projected.ok())
        return finish(problems, std::nullopt);

    Field field;
    field.name = polygon.name;
    field.boundary = std::move(projected.value->points);
    field.geo = std::move(projected.value->reference);

    // The holes (rings after the first, when asked) become obstacles, margin 0, on the
    // boundary's plane; where each corner stands in the file, for their problems.
    const std::size_t holes = choice.holesAsObstacles ? polygon.coordinates->items().size() - 1 : 0;
    std::vector<std::vector<const json::Value *>> holePlaces;
    if (holes > kMaximumObstacles) {
        Problem p = problemAt(ProblemCode::TooManyObstacles, polygon.coordinates->items()[1], json::pointer(polygon.path, 1));
        p.subject = "obstacles";
        p.values = {double(holes), double(kMaximumObstacles)};
        problems.add(std::move(p));
        return finish(problems, std::nullopt);
    }
    std::size_t corners = field.boundary.size();
    for (std::size_t h = 1; h <= holes && !problems.full(); ++h) {
        std::vector<const json::Value *> at;
        std::vector<Vec2> ring = reader.hole(polygon, h, at);
        if (ring.size() >= 2 && ring.back() == ring.front()) {
            ring.pop_back();
            at.pop_back();
        }
        corners += ring.size();
        if (corners > kMaximumFieldVertices) { // boundary and holes together
            Problem p = problemAt(ProblemCode::TooManyVertices, polygon.coordinates->items()[h], json::pointer(polygon.path, h));
            p.values = {double(corners), double(kMaximumFieldVertices)};
            problems.add(std::move(p));
            return finish(problems, std::nullopt);
        }
        Loaded<std::vector<Vec2>> local = projectToPlane(ring, *field.geo);
        for (Problem p : local.problems) {
            if (p.index >= 0 && std::size_t(p.index) < at.size()) {
                p.jsonPath = json::pointer(json::pointer(polygon.path, h), std::size_t(p.index));
                p.line = at[std::size_t(p.index)]->position().line;
                p.column = at[std::size_t(p.index)]->position().column;
            }
            problems.add(std::move(p));
        }
        if (!local.ok())
            continue;
        field.obstacles.push_back(Obstacle {"", std::move(*local.value), 0.0});
        holePlaces.push_back(std::move(at));
    }
    if (problems.hasErrors())
        return finish(problems, std::nullopt);
    // An obstacle's problem is placed at its corner (otherIndex) in its ring, else at the ring.
    const auto place = [&](Problem p) {
        if (p.subject != "obstacles")
            return placeAtVertex(std::move(p));
        if (p.index < 0 || std::size_t(p.index) >= holePlaces.size())
            return p;
        const std::size_t h = std::size_t(p.index) + 1;
        const std::vector<const json::Value *> &at = holePlaces[std::size_t(p.index)];
        const bool corner = p.otherIndex >= 0 && std::size_t(p.otherIndex) < at.size()
            && p.code != ProblemCode::ObstaclesOverlap; // there otherIndex is the other obstacle
        const json::Value &where = corner ? *at[std::size_t(p.otherIndex)] : polygon.coordinates->items()[h];
        p.jsonPath = corner ? json::pointer(json::pointer(polygon.path, h), std::size_t(p.otherIndex))
                            : json::pointer(polygon.path, h);
        p.line = where.position().line;
        p.column = where.position().column;
        return p;
    };
    for (Problem p : validate(field))
        problems.add(place(std::move(p)));
    return finish(problems, std::move(field));
}

Loaded<Field> loadField(const std::string &path, const FieldFileChoice &choice)
{
    const std::string extension = fileExtension(path);
    if (!isFieldExtension(extension))
        return Loaded<Field> {std::nullopt, {unknownFormat(path)}};
    if (isGisExtension(extension)) { // through GDAL/OGR: the file's only polygon
        GisChoice gisChoice;
        gisChoice.holesAsObstacles = choice.holesAsObstacles;
        gisChoice.part = choice.part;
        GisImport gis = importGisField(path, gisChoice);
        return Loaded<Field> {std::move(gis.field), std::move(gis.problems)};
    }
    Expected<std::string, Problem> text = readFileContents(path);
    if (!text)
        return Loaded<Field> {std::nullopt, {text.error()}};
    if (extension == ".csv")
        return fieldFromCsv(text.value(), path);
    if (extension == ".xml") { // ISOXML TASKDATA.XML; another root is refused by name
        IsoxmlChoice isoxml;
        isoxml.obstacles = choice.holesAsObstacles;
        isoxml.index = choice.partfieldIndex;
        isoxml.name = choice.partfieldName;
        return fieldFromIsoxml(text.value(), path, isoxml);
    }
    return fieldFromGeoJson(text.value(), path, choice);
}

Loaded<Project> openFile(const std::string &path, const FieldFileChoice &choice)
{
    const std::string extension = fileExtension(path);
    if (extension == ".furrow")
        return loadProject(path);
    if (!isFieldExtension(extension))
        return Loaded<Project> {std::nullopt, {unknownFormat(path)}};
    Loaded<Field> field = loadField(path, choice);
    Loaded<Project> result;
    result.problems = std::move(field.problems);
    if (field.ok())
        result.value = projectOfField(std::move(*field.value));
    return result;
}

Project projectOfField(Field field)
{
    const Preset preset = shiehPreset();
    Project project;
    project.name = field.name;
    project.field = std::move(field);
    project.machine = preset.machine;
    project.settings = preset.settings;
    return project;
}

} // namespace furrow
