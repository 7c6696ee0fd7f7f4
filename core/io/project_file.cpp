// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/project_file.h"

#include "io/file_access.h"
#include "io/json.h"
#include "io/projection.h"
#include "io/reading.h"
#include "model/names.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>

namespace furrow {

namespace {

// Words of the format that are not enumerations of the model.
constexpr const char *kAuto = "auto";            // headland_width_m, band_width_m, direction
constexpr const char *kGuidingEdge = "edge";     // direction
constexpr const char *kObstacleMarginKey = "margin_m"; // of an obstacle in field/obstacles

// The machine's numbers, in the order validate(Machine) checks them; one table for reading
// and writing so that the two cannot drift apart.
struct MachineNumber {
    const char *key;
    double Machine::*member;
};
constexpr std::array<MachineNumber, 11> kMachineNumbers {{
    {"tractor_length_m", &Machine::tractorLength},
    {"tractor_width_m", &Machine::tractorWidth},
    {"forward_speed_mps", &Machine::forwardSpeed},
    {"reverse_speed_mps", &Machine::reverseSpeed},
    {"turning_speed_mps", &Machine::turningSpeed},
    {"gear_shift_time_s", &Machine::gearShiftTime},
    {"turning_radius_m", &Machine::turningRadius},
    {"implement_width_m", &Machine::implementWidth},
    {"pass_spacing_m", &Machine::passSpacing},
    {"implement_offset_m", &Machine::implementOffset},
    {"kinematic_length_m", &Machine::kinematicLength},
}};
// Files from before the objective of the automatic choices (issue 9 part 4) lack it: the default.
constexpr const char *kUnworkedSetUpKey = "unworked_setup_time_s";
struct OptionalMachineNumber {
    const char *key;
    std::optional<double> Machine::*member;
};
constexpr std::array<OptionalMachineNumber, 2> kOptionalMachineNumbers {{
    {"curve_speed_mps", &Machine::curveSpeed},
    {"straight_speed_mps", &Machine::straightSpeed},
}};

bool sameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// --- The driving direction: radians inside, degrees in the file, and still exact. ---------
//
// A double number of degrees cannot reach every double number of radians, so a text of up
// to 17 digits is read as a double and converted with radians() as everywhere in Furrow,
// and a longer text through long double, whose finer steps reach every double. The writer
// picks the shortest text that reads back to the very same bits: "30" for radians(30.0).
constexpr int kDoubleDigits = 17;

double angleFromDegreesText(std::string_view text)
{
    int digits = 0;
    for (const char c : text) {
        if (c == 'e' || c == 'E')
            break;
        digits += (c >= '0' && c <= '9') ? 1 : 0;
    }
    if (digits <= kDoubleDigits) {
        double degreesValue = 0.0;
        std::from_chars(text.data(), text.data() + text.size(), degreesValue);
        return radians(degreesValue);
    }
    long double degreesValue = 0.0L;
    std::from_chars(text.data(), text.data() + text.size(), degreesValue);
    return double(degreesValue * (std::numbers::pi_v<long double> / 180.0L));
}

std::string degreesText(double angle)
{
    if (!std::isfinite(angle))
        return json::formatNumber(angle); // written as null: JSON has no NaN
    std::string best;
    double candidate = degrees(angle);
    for (int step = 0; step < 4; ++step)
        candidate = std::nextafter(candidate, -INFINITY);
    for (int step = -4; step <= 4; ++step, candidate = std::nextafter(candidate, INFINITY)) {
        for (int precision = 1; precision <= kDoubleDigits; ++precision) {
            char buffer[64];
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, candidate, std::chars_format::general, precision).ptr;
            const std::string text(buffer, end);
            if ((best.empty() || text.size() < best.size()) && json::parseNumber(text)
                && sameBits(angleFromDegreesText(text), angle))
                best = text;
        }
    }
    if (!best.empty())
        return best;
    long double wide = (long double)angle * (180.0L / std::numbers::pi_v<long double>);
    for (int step = 0; step < 64; ++step) {
        char buffer[64];
        const auto end = std::to_chars(buffer, buffer + sizeof buffer, wide, std::chars_format::scientific, kDoubleDigits + 3).ptr;
        const std::string text(buffer, end);
        const double back = angleFromDegreesText(text);
        if (sameBits(back, angle))
            return text;
        wide = std::nextafter(wide, back < angle ? (long double)INFINITY : -(long double)INFINITY);
    }
    return json::formatNumber(degrees(angle)); // not reached for finite angles
}

// --- Writing -------------------------------------------------------------------------------

json::Value widthToJson(const std::optional<double> &width)
{
    return width ? json::Value(*width) : json::Value(kAuto);
}

json::Value ringToJson(const std::vector<Vec2> &ring)
{
    json::Value corners = json::Value::array();
    for (const Vec2 &p : ring) {
        json::Value corner = json::Value::array();
        corner.append(json::Value(p.x()));
        corner.append(json::Value(p.y()));
        corners.append(std::move(corner));
    }
    return corners;
}

json::Value fieldToJson(const Field &field)
{
    json::Value out = json::Value::object();
    out.insert("name", json::Value(field.name));
    out.insert("boundary", ringToJson(field.boundary));
    // Only when there are any, so that a field without obstacles is written as before them.
    if (!field.obstacles.empty()) {
        json::Value obstacles = json::Value::array();
        for (const Obstacle &obstacle : field.obstacles) {
            json::Value item = json::Value::object();
            item.insert("name", json::Value(obstacle.name));
            item.insert(kObstacleMarginKey, json::Value(obstacle.margin));
            item.insert("ring", ringToJson(obstacle.ring));
            obstacles.append(std::move(item));
        }
        out.insert("obstacles", std::move(obstacles));
    }
    if (field.geo) {
        json::Value geo = json::Value::object();
        geo.insert("origin_longitude_deg", json::Value(field.geo->originLongitude));
        geo.insert("origin_latitude_deg", json::Value(field.geo->originLatitude));
        geo.insert("projection", json::Value(field.geo->projection));
        out.insert("geo_reference", std::move(geo));
    }
    return out;
}

json::Value machineToJson(const Machine &machine)
{
    json::Value out = json::Value::object();
    out.insert("name", json::Value(machine.name));
    for (const MachineNumber &number : kMachineNumbers) {
        out.insert(number.key, json::Value(machine.*number.member));
        if (std::string_view(number.key) == "implement_offset_m")
            out.insert("hitch", json::Value(name(machine.hitch)));
    }
    for (const OptionalMachineNumber &number : kOptionalMachineNumbers)
        if (machine.*number.member)
            out.insert(number.key, json::Value(*(machine.*number.member)));
    out.insert(kUnworkedSetUpKey, json::Value(machine.unworkedSetUpTime));
    return out;
}

json::Value settingsToJson(const PlanSettings &settings)
{
    json::Value out = json::Value::object();
    out.insert("method", json::Value(name(settings.method)));
    out.insert("headland_width_m", widthToJson(settings.headlandWidth));
    out.insert("band_width_m", widthToJson(settings.bandWidth));
    json::Value zones = json::Value::array();
    for (ZoneMethod zone : settings.zones)
        zones.append(json::Value(name(zone)));
    out.insert("zones", std::move(zones));
    out.insert("start_node", json::Value(settings.startNode));
    out.insert("continuous_turns", json::Value(name(settings.continuousTurns)));
    out.insert("return_turns", json::Value(name(settings.returnTurns)));
    out.insert("policy", json::Value(name(settings.policy)));
    out.insert("cover_remainder", json::Value(settings.coverRemainder));
    out.insert("boundary", json::Value(name(settings.boundary)));
    out.insert("boundary_margin_m", json::Value(settings.boundaryMargin));
    out.insert("cell_directions", json::Value(name(settings.cellDirections)));
    switch (settings.direction.mode) {
    case DrivingDirection::Mode::GuidingEdge: out.insert("direction", json::Value(kGuidingEdge)); break;
    case DrivingDirection::Mode::Auto: out.insert("direction", json::Value(kAuto)); break;
    case DrivingDirection::Mode::Angle: {
        const std::string text = degreesText(settings.direction.angle);
        out.insert("direction", json::Value::numberWithText(degrees(settings.direction.angle), text));
        break;
    }
    }
    return out;
}

// --- Reading -------------------------------------------------------------------------------

struct Place {
    std::string path;
    json::Position position;
};

class ProjectReader {
public:
    explicit ProjectReader(ProblemList &problems) : problems_(problems) {}

    std::optional<Project> read(const json::Value &root)
    {
        if (!root.isObject()) {
            wrongType(root, "", "an object holding the project (schema_version, name, field, machine, plan)");
            return std::nullopt;
        }
        if (!readSchemaVersion(root))
            return std::nullopt;
        unknownKeys(root, "", {"schema_version", "name", "field", "machine", "plan"});

        Project project;
        readString(root, "", "name", project.name, true);

        const std::size_t beforeField = problems_.errorCount();
        bool fieldRead = false;
        if (const json::Value *field = member(root, "", "field", true))
            fieldRead = readField(*field, "/field", project.field);
        const bool fieldOk = fieldRead && problems_.errorCount() == beforeField;

        const std::size_t beforeMachine = problems_.errorCount();
        machinePlace_ = Place {"", root.position()};
        if (const json::Value *machine = member(root, "", "machine", true))
            readMachine(*machine, "/machine", project.machine);
        else
            machinePlace_.path.clear();
        const bool machineOk = problems_.errorCount() == beforeMachine && root.find("machine");

        const std::size_t beforePlan = problems_.errorCount();
        planPlace_ = Place {"", root.position()};
        if (const json::Value *plan = member(root, "", "plan", false))
            readSettings(*plan, "/plan", project.settings);
        const bool planOk = problems_.errorCount() == beforePlan;

        // The model's own checks, each placed where its subject stands in the file.
        if (fieldOk) {
            for (Problem p : validate(project.field)) {
                const Place place = fieldPlaceOf(p);
                problems_.add(placed(std::move(p), place));
            }
        }
        if (machineOk)
            for (Problem p : validate(project.machine)) {
                // Looked up before p is moved: the order of a call's arguments is unspecified
                // (clang read the moved-from subject and placed every machine problem at /machine).
                const Place place = placeOf(machinePlaces_, p.subject, machinePlace_);
                problems_.add(placed(std::move(p), place));
            }
        if (planOk) {
            for (Problem p : validate(project.settings, fieldOk ? &project.field : nullptr)) {
                const std::string key = p.subject == "direction_deg" ? "direction" : p.subject;
                problems_.add(placed(std::move(p), placeOf(planPlaces_, key, planPlace_)));
            }
        }
        if (problems_.hasErrors())
            return std::nullopt;
        return project;
    }

private:
    static Problem placed(Problem p, const Place &place)
    {
        p.jsonPath = place.path;
        p.line = place.position.line;
        p.column = place.position.column;
        return p;
    }

    // Where a problem of validate(Field) stands in the file: the boundary's corner, or the
    // obstacle's corner, margin or whole entry.
    Place fieldPlaceOf(const Problem &p) const
    {
        if (p.subject != "obstacles")
            return p.index >= 0 && std::size_t(p.index) < vertexPlaces_.size() ? vertexPlaces_[std::size_t(p.index)]
                                                                               : boundaryPlace_;
        if (p.index < 0 || std::size_t(p.index) >= obstaclePlaces_.size())
            return obstaclesPlace_;
        const ObstaclePlaces &obstacle = obstaclePlaces_[std::size_t(p.index)];
        switch (p.code) {
        case ProblemCode::ObstacleMarginOutOfRange:
            return obstacle.margin;
        case ProblemCode::ObstacleCoordinateNotFinite:
        case ProblemCode::ObstacleRepeatedVertex:
        case ProblemCode::ObstacleSelfIntersection:
        case ProblemCode::ObstacleOutsideField:
            if (p.otherIndex >= 0 && std::size_t(p.otherIndex) < obstacle.corners.size())
                return obstacle.corners[std::size_t(p.otherIndex)];
            return obstacle.ring;
        default:
            return obstacle.whole;
        }
    }

    static const Place &placeOf(const std::map<std::string, Place> &places, const std::string &key, const Place &fallback)
    {
        const auto it = places.find(key);
        return it == places.end() ? fallback : it->second;
    }

    void wrongType(const json::Value &value, const std::string &path, std::string expected)
    {
        Problem p = problemAt(ProblemCode::JsonWrongType, value, path);
        p.detail = std::move(expected);
        problems_.add(std::move(p));
    }

    void unknownValue(const json::Value &value, const std::string &path, std::string allowed)
    {
        Problem p = problemAt(ProblemCode::JsonUnknownValue, value, path);
        p.detail = value.isString() ? json::printable(value.string()) : json::printable(json::write(value));
        if (!p.detail.empty() && p.detail.back() == '\n')
            p.detail.pop_back();
        p.subject = std::move(allowed);
        problems_.add(std::move(p));
    }

    void unknownKeys(const json::Value &object, const std::string &path, const std::vector<std::string_view> &known)
    {
        for (const json::Member &m : object.members()) {
            if (std::find(known.begin(), known.end(), m.key) != known.end())
                continue;
            Problem p {ProblemCode::JsonUnknownKey};
            p.severity = Severity::Warning;
            p.subject = json::printable(m.key);
            p.jsonPath = json::pointer(path, m.key);
            p.line = m.keyPosition.line;
            p.column = m.keyPosition.column;
            problems_.add(std::move(p));
        }
    }

    // The member `key` of `object`; reports it missing when required.
    const json::Value *member(const json::Value &object, const std::string &path, const char *key, bool required)
    {
        const json::Value *value = object.find(key);
        if (!value && required) {
            Problem p = problemAt(ProblemCode::JsonMissingKey, object, path);
            p.subject = key;
            problems_.add(std::move(p));
        }
        return value;
    }

    // An object at `path`; reports a wrong type.
    bool expectObject(const json::Value &value, const std::string &path, const char *what)
    {
        if (value.isObject())
            return true;
        wrongType(value, path, what);
        return false;
    }

    bool readSchemaVersion(const json::Value &root)
    {
        const json::Value *version = root.find("schema_version");
        if (!version) {
            problems_.add(problemAt(ProblemCode::SchemaVersionMissing, root, ""));
            return false;
        }
        if (!version->isNumber()) {
            wrongType(*version, "/schema_version", "a whole number (the version of the Furrow format)");
            return false;
        }
        const double v = version->number();
        if (v != std::floor(v) || v < 1.0) {
            Problem p = problemAt(ProblemCode::SchemaVersionUnknown, *version, "/schema_version");
            p.values = {v};
            problems_.add(std::move(p));
            return false;
        }
        if (v > kProjectSchemaVersion) {
            Problem p = problemAt(ProblemCode::SchemaVersionUnsupported, *version, "/schema_version");
            p.values = {v, double(kProjectSchemaVersion)};
            problems_.add(std::move(p));
            return false;
        }
        return true;
    }

    bool readString(const json::Value &object, const std::string &path, const char *key, std::string &out, bool required)
    {
        const json::Value *value = member(object, path, key, required);
        if (!value)
            return !required;
        if (!value->isString()) {
            wrongType(*value, json::pointer(path, key), "a string (text in quotes)");
            return false;
        }
        out = value->string();
        return true;
    }

    bool readNumber(const json::Value &object, const std::string &path, const char *key, double &out, bool required,
                    const char *expected = "a number")
    {
        const json::Value *value = member(object, path, key, required);
        if (!value)
            return !required;
        if (!value->isNumber()) {
            wrongType(*value, json::pointer(path, key), expected);
            return false;
        }
        out = value->number();
        return true;
    }

    // An enumeration by its name in model/names.h.
    template <typename E>
    void readName(const json::Value &object, const std::string &path, const char *key,
                  std::optional<E> (*parse)(std::string_view), std::string (*allowed)(), E &out, bool required)
    {
        const json::Value *value = member(object, path, key, required);
        if (!value)
            return;
        const std::string at = json::pointer(path, key);
        if (!value->isString()) {
            wrongType(*value, at, "one of the names " + allowed());
            return;
        }
        if (const std::optional<E> parsed = parse(value->string()))
            out = *parsed;
        else
            unknownValue(*value, at, allowed());
    }

    bool readField(const json::Value &value, const std::string &path, Field &field)
    {
        if (!expectObject(value, path, "an object with the field (name, boundary)"))
            return false;
        unknownKeys(value, path, {"name", "boundary", "obstacles", "geo_reference"});
        readString(value, path, "name", field.name, true);
        boundaryPlace_ = Place {path, value.position()};
        const json::Value *boundary = member(value, path, "boundary", true);
        if (!boundary)
            return false;
        const std::string boundaryPath = json::pointer(path, "boundary");
        boundaryPlace_ = Place {boundaryPath, boundary->position()};
        // A boundary that is no ring at all stops the field here, as it always has.
        const bool isRing = boundary->isArray() && boundary->items().size() <= kMaximumFieldVertices;
        bool ok = readRing(*boundary, boundaryPath, field.boundary, vertexPlaces_);
        if (!isRing)
            return false;
        if (const json::Value *obstacles = member(value, path, "obstacles", false))
            ok = readObstacles(*obstacles, json::pointer(path, "obstacles"), field.obstacles) && ok;
        if (const json::Value *geo = member(value, path, "geo_reference", false))
            ok = readGeoReference(*geo, json::pointer(path, "geo_reference"), field) && ok;
        return ok;
    }

    // Corners [[x, y], ...] in metres into `ring`, each corner's place into `places`.
    bool readRing(const json::Value &value, const std::string &ringPath, std::vector<Vec2> &ring, std::vector<Place> &places)
    {
        if (!value.isArray()) {
            wrongType(value, ringPath, "an array of corners [[x, y], ...] in metres");
            return false;
        }
        const auto &corners = value.items();
        if (corners.size() > kMaximumFieldVertices) {
            Problem p = problemAt(ProblemCode::TooManyVertices, value, ringPath);
            p.values = {double(corners.size()), double(kMaximumFieldVertices)};
            problems_.add(std::move(p));
            return false;
        }
        bool ok = true;
        for (std::size_t i = 0; i < corners.size() && !problems_.full(); ++i) {
            const json::Value &corner = corners[i];
            const std::string cornerPath = json::pointer(ringPath, i);
            places.push_back(Place {cornerPath, corner.position()});
            if (!corner.isArray() || corner.items().size() != 2) {
                wrongType(corner, cornerPath, "a corner [x, y] in metres");
                ok = false;
                continue;
            }
            bool numbers = true;
            for (std::size_t k = 0; k < 2; ++k) {
                if (!corner.items()[k].isNumber()) {
                    wrongType(corner.items()[k], json::pointer(cornerPath, k), k == 0 ? "x in metres (a number)" : "y in metres (a number)");
                    numbers = false;
                }
            }
            if (!numbers) {
                ok = false;
                continue;
            }
            ring.emplace_back(corner.items()[0].number(), corner.items()[1].number());
        }
        return ok;
    }

    // The field's obstacles: [{"name": ..., "margin_m": ..., "ring": [[x, y], ...]}, ...].
    bool readObstacles(const json::Value &value, const std::string &path, std::vector<Obstacle> &obstacles)
    {
        obstaclesPlace_ = Place {path, value.position()};
        if (!value.isArray()) {
            wrongType(value, path, "an array of obstacles [{\"name\": ..., \"margin_m\": ..., \"ring\": [[x, y], ...]}, ...]");
            return false;
        }
        const auto &items = value.items();
        if (items.size() > kMaximumObstacles) {
            Problem p = problemAt(ProblemCode::TooManyObstacles, value, path);
            p.subject = "obstacles";
            p.values = {double(items.size()), double(kMaximumObstacles)};
            problems_.add(std::move(p));
            return false;
        }
        bool ok = true;
        for (std::size_t i = 0; i < items.size() && !problems_.full(); ++i) {
            const json::Value &item = items[i];
            const std::string itemPath = json::pointer(path, i);
            ObstaclePlaces places;
            places.whole = places.ring = places.margin = Place {itemPath, item.position()};
            Obstacle obstacle;
            if (!expectObject(item, itemPath, "an obstacle {\"name\": ..., \"margin_m\": ..., \"ring\": [[x, y], ...]}")) {
                ok = false;
                obstaclePlaces_.push_back(std::move(places));
                obstacles.push_back(std::move(obstacle));
                continue;
            }
            unknownKeys(item, itemPath, {"name", kObstacleMarginKey, "ring"});
            const std::size_t before = problems_.errorCount();
            readString(item, itemPath, "name", obstacle.name, false);
            if (const json::Value *margin = item.find(kObstacleMarginKey))
                places.margin = Place {json::pointer(itemPath, kObstacleMarginKey), margin->position()};
            readNumber(item, itemPath, kObstacleMarginKey, obstacle.margin, false, "a margin in metres (a number)");
            if (const json::Value *ring = member(item, itemPath, "ring", true)) {
                places.ring = Place {json::pointer(itemPath, "ring"), ring->position()};
                readRing(*ring, places.ring.path, obstacle.ring, places.corners);
            }
            ok = ok && problems_.errorCount() == before;
            obstaclePlaces_.push_back(std::move(places));
            obstacles.push_back(std::move(obstacle));
        }
        return ok;
    }

    bool readGeoReference(const json::Value &value, const std::string &path, Field &field)
    {
        if (!expectObject(value, path, "an object with origin_longitude_deg, origin_latitude_deg and projection"))
            return false;
        unknownKeys(value, path, {"origin_longitude_deg", "origin_latitude_deg", "projection"});
        GeoReference geo;
        const std::size_t before = problems_.errorCount();
        readNumber(value, path, "origin_longitude_deg", geo.originLongitude, true, "a longitude in degrees (a number)");
        readNumber(value, path, "origin_latitude_deg", geo.originLatitude, true, "a latitude in degrees (a number)");
        readString(value, path, "projection", geo.projection, true);
        if (problems_.errorCount() != before)
            return false;
        for (Problem p : checkGeoReference(geo)) {
            const char *key = p.code == ProblemCode::ProjectionFailed ? "projection" : "origin_longitude_deg";
            const json::Value *at = value.find(key);
            p.index = -1;
            problems_.add(placed(std::move(p), Place {json::pointer(path, key), at->position()}));
        }
        if (problems_.errorCount() != before)
            return false;
        field.geo = std::move(geo);
        return true;
    }

    void readMachine(const json::Value &value, const std::string &path, Machine &machine)
    {
        machinePlace_ = Place {path, value.position()};
        if (!expectObject(value, path, "an object with the machine's parameters"))
            return;
        std::vector<std::string_view> known {"name", "hitch", kUnworkedSetUpKey};
        for (const MachineNumber &n : kMachineNumbers)
            known.push_back(n.key);
        for (const OptionalMachineNumber &n : kOptionalMachineNumbers)
            known.push_back(n.key);
        for (const json::Member &m : value.members())
            machinePlaces_[m.key] = Place {json::pointer(path, m.key), m.value.position()};
        unknownKeys(value, path, known);

        readString(value, path, "name", machine.name, false);
        for (const MachineNumber &n : kMachineNumbers)
            readNumber(value, path, n.key, machine.*n.member, true);
        for (const OptionalMachineNumber &n : kOptionalMachineNumbers) {
            double number = 0.0;
            if (value.find(n.key) && readNumber(value, path, n.key, number, false))
                machine.*n.member = number;
        }
        readNumber(value, path, kUnworkedSetUpKey, machine.unworkedSetUpTime, false);
        readName(value, path, "hitch", &parseHitch, &allowedHitches, machine.hitch, true);
    }

    void readWidth(const json::Value &object, const std::string &path, const char *key, std::optional<double> &out)
    {
        const json::Value *value = object.find(key);
        if (!value)
            return;
        const std::string at = json::pointer(path, key);
        if (value->isNumber())
            out = value->number();
        else if (value->isString() && value->string() == kAuto)
            out = std::nullopt;
        else if (value->isString())
            unknownValue(*value, at, std::string(kAuto) + ", a number of metres");
        else
            wrongType(*value, at, "a number of metres or \"auto\"");
    }

    void readSettings(const json::Value &value, const std::string &path, PlanSettings &settings)
    {
        planPlace_ = Place {path, value.position()};
        if (!expectObject(value, path, "an object with the plan settings"))
            return;
        unknownKeys(value, path, {"method", "headland_width_m", "band_width_m", "zones", "start_node", "continuous_turns",
                                  "return_turns", "policy", "direction", "cover_remainder", "boundary",
                                  "boundary_margin_m", "cell_directions"});
        for (const json::Member &m : value.members())
            planPlaces_[m.key] = Place {json::pointer(path, m.key), m.value.position()};

        readName(value, path, "method", &parseMethod, &allowedMethods, settings.method, false);
        readWidth(value, path, "headland_width_m", settings.headlandWidth);
        readWidth(value, path, "band_width_m", settings.bandWidth);
        if (const json::Value *zones = value.find("zones")) {
            const std::string at = json::pointer(path, "zones");
            if (!zones->isArray()) {
                wrongType(*zones, at, "an array of zone methods, each one of " + allowedZoneMethods());
            } else {
                settings.zones.clear();
                for (std::size_t i = 0; i < zones->items().size() && !problems_.full(); ++i) {
                    const json::Value &zone = zones->items()[i];
                    const std::string zoneAt = json::pointer(at, i);
                    if (!zone.isString())
                        wrongType(zone, zoneAt, "one of the names " + allowedZoneMethods());
                    else if (const auto parsed = parseZoneMethod(zone.string()))
                        settings.zones.push_back(*parsed);
                    else
                        unknownValue(zone, zoneAt, allowedZoneMethods());
                }
            }
        }
        if (const json::Value *start = value.find("start_node")) {
            const double n = start->isNumber() ? start->number() : 0.5;
            if (n != std::floor(n) || std::abs(n) > 1e9)
                wrongType(*start, json::pointer(path, "start_node"), "a whole number (the corner where the rotation starts)");
            else
                settings.startNode = int(n);
        }
        readName(value, path, "continuous_turns", &parseContinuousTurns, &allowedContinuousTurns, settings.continuousTurns, false);
        readName(value, path, "return_turns", &parseReturnTurns, &allowedReturnTurns, settings.returnTurns, false);
        readName(value, path, "policy", &parseTurnPolicy, &allowedTurnPolicies, settings.policy, false);
        // Files from before the boundary setting have neither: soft (as they were planned), no margin.
        readName(value, path, "boundary", &parseBoundaryKind, &allowedBoundaryKinds, settings.boundary, false);
        readNumber(value, path, "boundary_margin_m", settings.boundaryMargin, false);
        // Files from before issue 11 have none: one direction for the whole field, as they were planned.
        readName(value, path, "cell_directions", &parseCellDirections, &allowedCellDirections, settings.cellDirections,
                 false);
        if (const json::Value *cover = value.find("cover_remainder")) {
            if (cover->isBoolean())
                settings.coverRemainder = cover->boolean();
            else
                wrongType(*cover, json::pointer(path, "cover_remainder"), "true or false");
        }
        if (const json::Value *direction = value.find("direction")) {
            const std::string at = json::pointer(path, "direction");
            if (direction->isNumber()) {
                settings.direction.mode = DrivingDirection::Mode::Angle;
                settings.direction.angle = angleFromDegreesText(direction->numberText());
            } else if (direction->isString() && direction->string() == kGuidingEdge) {
                settings.direction.mode = DrivingDirection::Mode::GuidingEdge;
            } else if (direction->isString() && direction->string() == kAuto) {
                settings.direction.mode = DrivingDirection::Mode::Auto;
            } else if (direction->isString()) {
                unknownValue(*direction, at, std::string(kGuidingEdge) + ", " + kAuto + ", a number of degrees");
            } else {
                wrongType(*direction, at, "\"edge\", \"auto\" or a number of degrees");
            }
        }
    }

    struct ObstaclePlaces {
        Place whole;                // the obstacle's object
        Place ring;
        Place margin;               // its margin_m, else the object
        std::vector<Place> corners;
    };

    ProblemList &problems_;
    std::vector<Place> vertexPlaces_;
    Place boundaryPlace_;
    Place obstaclesPlace_;
    std::vector<ObstaclePlaces> obstaclePlaces_;
    Place machinePlace_;
    Place planPlace_;
    std::map<std::string, Place> machinePlaces_;
    std::map<std::string, Place> planPlaces_;
};

} // namespace

std::string projectToJson(const Project &project)
{
    json::Value root = json::Value::object();
    root.insert("schema_version", json::Value(kProjectSchemaVersion));
    root.insert("name", json::Value(project.name));
    root.insert("field", fieldToJson(project.field));
    root.insert("machine", machineToJson(project.machine));
    root.insert("plan", settingsToJson(project.settings));
    return json::write(root);
}

Loaded<Project> projectFromJson(std::string_view text, const std::string &fileName)
{
    ProblemList problems(fileName);
    Loaded<Project> result;
    if (isBlank(text)) {
        Problem p {ProblemCode::FileEmpty};
        problems.add(std::move(p));
        result.problems = problems.take();
        return result;
    }
    Expected<json::Value, Problem> root = json::parse(text);
    if (!root) {
        problems.add(root.error());
        result.problems = problems.take();
        return result;
    }
    ProjectReader reader(problems);
    result.value = reader.read(root.value());
    result.problems = problems.take();
    return result;
}

Loaded<Project> loadProject(const std::string &path)
{
    Expected<std::string, Problem> text = readFileContents(path);
    if (!text)
        return Loaded<Project> {std::nullopt, {text.error()}};
    return projectFromJson(text.value(), path);
}

Problems saveProject(const Project &project, const std::string &path)
{
    return writeFileAtomically(path, projectToJson(project));
}

} // namespace furrow
