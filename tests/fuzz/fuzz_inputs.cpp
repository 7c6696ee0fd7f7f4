// SPDX-License-Identifier: GPL-3.0-or-later
#include "fuzz_inputs.h"
#include "fuzz_loaded.h"

#include "geometry/convex_polygon.h"
#include "io/field_import.h"
#include "io/project_file.h"
#include "model/problem.h"
#include "planning/planner.h"
#include "stats/envelope.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
#include <vector>

namespace furrow::fuzz {

namespace {

constexpr const char *kFileName = "fuzz-input";

std::string_view asText(const std::uint8_t *data, std::size_t size)
{
    return {reinterpret_cast<const char *>(data), size};
}

/// Reads the fuzz input as a stream of bounded numbers; past its end every read gives the
/// lowest value, so any input decodes to something.
class ByteReader {
public:
    ByteReader(const std::uint8_t *data, std::size_t size) : data_(data), size_(size) {}

    /// A fraction in [0, 1] from two bytes.
    double unit()
    {
        const unsigned high = byte();
        const unsigned low = byte();
        return double((high << 8U) | low) / 65535.0;
    }
    double inRange(double lowest, double highest) { return lowest + (highest - lowest) * unit(); }
    int inRange(int lowest, int highest) { return lowest + int(byte() % unsigned(highest - lowest + 1)); }
    bool flag() { return (byte() & 1U) != 0; }
    /// Mostly `usual`; now and then one of the values validation must refuse.
    double sometimesBad(double usual)
    {
        switch (byte() % 16U) {
        case 0: return 0.0;
        case 1: return -usual;
        case 2: return std::nan("");
        case 3: return 1e9;
        default: return usual;
        }
    }

private:
    std::uint8_t byte() { return position_ < size_ ? data_[position_++] : 0; }

    const std::uint8_t *data_;
    std::size_t size_;
    std::size_t position_ {0};
};

// Bounds that keep one planner run well under libFuzzer's 2 s timeout: a field at most this
// wide, and at most this many implement widths across it (so plans stay small).
constexpr double kLeastFuzzFieldExtent = 5.0;   // [m]
constexpr double kMostFuzzFieldExtent = 200.0;  // [m]
constexpr double kMostPassesAcross = 25.0;
constexpr int kLeastFuzzVertices = 3;
constexpr int kMostFuzzVertices = 12;
constexpr int kMostFuzzZones = 4;

Field decodeField(ByteReader &reader)
{
    Field field;
    field.name = "fuzz";
    const int vertices = reader.inRange(kLeastFuzzVertices, kMostFuzzVertices);
    const double extent = reader.inRange(kLeastFuzzFieldExtent, kMostFuzzFieldExtent);
    if (reader.flag()) {
        // Any points at all: those that cross themselves are refused by validate(), the others
    // are planned on convex cells (issue 11).
        for (int i = 0; i < vertices; ++i)
            field.boundary.push_back({reader.inRange(0.0, extent), reader.inRange(0.0, extent)});
        return field;
    }
    // Points on an ellipse in angle order: a convex field the planner gets to work on.
    const double aspect = reader.inRange(0.05, 1.0);
    std::vector<double> angles;
    for (int i = 0; i < vertices; ++i)
        angles.push_back(reader.inRange(0.0, 2.0 * std::numbers::pi));
    std::sort(angles.begin(), angles.end());
    if (reader.flag())
        std::reverse(angles.begin(), angles.end()); // clockwise fields too
    for (const double angle : angles)
        field.boundary.push_back({0.5 * extent * std::cos(angle), 0.5 * extent * aspect * std::sin(angle)});
    return field;
}

Machine decodeMachine(ByteReader &reader, double fieldExtent)
{
    Machine machine;
    machine.name = "fuzz";
    const double leastWidth = std::max(0.5, fieldExtent / kMostPassesAcross);
    machine.implementWidth = reader.sometimesBad(reader.inRange(leastWidth, std::max(leastWidth, 12.0)));
    machine.passSpacing = reader.sometimesBad(machine.implementWidth * reader.inRange(0.5, 1.0));
    machine.tractorLength = reader.sometimesBad(reader.inRange(1.0, 8.0));
    machine.tractorWidth = reader.sometimesBad(reader.inRange(0.5, 4.0));
    machine.forwardSpeed = reader.sometimesBad(reader.inRange(0.2, 5.0));
    machine.reverseSpeed = reader.sometimesBad(reader.inRange(0.2, 3.0));
    machine.turningSpeed = reader.sometimesBad(reader.inRange(0.2, 3.0));
    machine.gearShiftTime = reader.sometimesBad(reader.inRange(0.0, 20.0));
    machine.turningRadius = reader.sometimesBad(reader.inRange(0.5, 15.0));
    machine.implementOffset = reader.sometimesBad(reader.inRange(0.0, 5.0));
    machine.hitch = reader.flag() ? Hitch::Trailed : Hitch::Mounted;
    machine.kinematicLength = reader.sometimesBad(reader.inRange(0.0, 10.0));
    if (reader.flag())
        machine.curveSpeed = reader.sometimesBad(reader.inRange(0.2, 3.0));
    if (reader.flag())
        machine.straightSpeed = reader.sometimesBad(reader.inRange(0.2, 5.0));
    return machine;
}

PlanSettings decodeSettings(ByteReader &reader, const Field &field)
{
    PlanSettings settings;
    settings.method = reader.flag() ? Method::Return : Method::Continuous;
    if (reader.flag())
        settings.headlandWidth = reader.sometimesBad(reader.inRange(0.0, 0.5 * field.extent()));
    if (reader.flag())
        settings.bandWidth = reader.sometimesBad(reader.inRange(0.0, 0.5 * field.extent()));
    settings.zones.clear();
    const int zones = reader.inRange(0, kMostFuzzZones); // none is refused by validate()
    for (int i = 0; i < zones; ++i)
        settings.zones.push_back(ZoneMethod(reader.inRange(0, 2)));
    settings.startNode = reader.inRange(0, int(field.boundary.size()) + 1);
    settings.continuousTurns = ContinuousTurns(reader.inRange(0, 3));
    settings.returnTurns = ReturnTurns(reader.inRange(0, 7));
    settings.policy = reader.flag() ? TurnPolicy::Fastest : TurnPolicy::Paper;
    settings.direction.mode = DrivingDirection::Mode(reader.inRange(0, 2));
    settings.direction.angle = reader.inRange(-2.0 * std::numbers::pi, 2.0 * std::numbers::pi);
    settings.coverRemainder = reader.flag();
    return settings;
}

} // namespace

std::string checkProjectInput(const std::uint8_t *data, std::size_t size)
{
    const Loaded<Project> loaded = projectFromJson(asText(data, size), kFileName);
    if (std::string failure = checkLoaded(loaded); !failure.empty())
        return failure;
    if (!loaded.ok())
        return {};
    // What was read is written and read back unchanged (what Save then Open does).
    const Loaded<Project> again = projectFromJson(projectToJson(*loaded.value), kFileName);
    if (!again.ok())
        return "a project that was read could not be read back after writing it";
    if (!(*again.value == *loaded.value))
        return "a project changed on writing and reading it back";
    return {};
}

std::string checkCsvInput(const std::uint8_t *data, std::size_t size)
{
    return checkLoaded(fieldFromCsv(asText(data, size), kFileName));
}

std::string checkGeoJsonInput(const std::uint8_t *data, std::size_t size)
{
    return checkLoaded(fieldFromGeoJson(asText(data, size), kFileName));
}

namespace {

struct PlannerInput {
    Field field;
    Machine machine;
    PlanSettings settings;
    PlanOptions options;
};

PlannerInput decodePlannerInput(const std::uint8_t *data, std::size_t size)
{
    ByteReader reader(data, size);
    PlannerInput input;
    Field &field = input.field;
    field = decodeField(reader);
    input.machine = decodeMachine(reader, field.extent());
    PlanSettings &settings = input.settings;
    settings = decodeSettings(reader, field);
    input.options.coverage = reader.flag();
    input.options.explain = reader.flag();
    // The boundary last, so that the inputs found before it decode as they did (past the end
    // of an input every read is 0: a soft boundary without a margin).
    // A hard boundary with --direction auto is not tried: the search then plans every
    // direction (TimeBound is no lower bound where the loops move in), 180 plans and more,
    // up to a minute on a small trailed field (README.md: Hardening, what is open).
    const bool hard = reader.flag();
    if (hard && settings.direction.mode != DrivingDirection::Mode::Auto)
        settings.boundary = BoundaryKind::Hard;
    settings.boundaryMargin = reader.sometimesBad(reader.inRange(0.0, 3.0));
    // Then the cells' directions (issue 11), after the boundary for the same reason. One per
    // cell is the convex planner's auto in every cell, so not with a hard boundary either.
    if (reader.flag() && settings.boundary != BoundaryKind::Hard)
        settings.cellDirections = CellDirections::PerCell;
    return input;
}

} // namespace

std::string plannerInputAsProject(const std::uint8_t *data, std::size_t size)
{
    const PlannerInput input = decodePlannerInput(data, size);
    Project project;
    project.name = "fuzz_planner input";
    project.field = input.field;
    project.machine = input.machine;
    project.settings = input.settings;
    return projectToJson(project);
}

std::string checkPlannerInput(const std::uint8_t *data, std::size_t size)
{
    const PlannerInput input = decodePlannerInput(data, size);
    const Field &field = input.field;
    const Machine &machine = input.machine;
    const PlanSettings &settings = input.settings;
    const PlanOptions &options = input.options;
    // As the application does: plan only what validates.
    if (hasErrors(validate(field)) || hasErrors(validate(machine)) || hasErrors(validate(settings, &field)))
        return {};
    const auto plan = planField(field, machine, settings, options);
    if (!plan.ok()) {
        if (!hasErrors(plan.error())) {
            std::string failure = "planning failed without an error that says why; problems (code:severity):";
            for (const Problem &problem : plan.error())
                failure += " " + std::to_string(int(problem.code)) + ":" + std::to_string(int(problem.severity));
            return failure;
        }
        return {};
    }
    if (plan->pieces.empty())
        return "a plan without a path";
    if (!std::isfinite(plan->statistics.totalTime) || plan->statistics.totalTime < 0.0)
        return "a plan whose total time is not a finite non-negative number";
    // A hard boundary holds, or the plan is refused (issue 9, part 3): the machine's outline,
    // measured afresh from the path, stays inside the field shrunk by the margin. Not yet on a
    // field planned on convex cells (issue 11, open): there the transits between cells keep the
    // path inside and clear of the obstacles, not the whole machine's outline.
    if (settings.boundary == BoundaryKind::Hard && plan->cells.empty()) {
        constexpr double kExcursionTolerance = 1e-3; // [m]
        std::vector<Vec2> boundary = field.boundary;
        if (field.orientation() == Orientation::Clockwise)
            std::reverse(boundary.begin(), boundary.end());
        const BoundaryClearance nearest = boundaryClearance(makeConvexPolygon(boundary), machine, plan->pieces);
        if (!(nearest.clearance >= settings.boundaryMargin - kExcursionTolerance))
            return "a plan on a hard boundary whose machine comes within " + std::to_string(nearest.clearance)
                + " m of the field's boundary, inside a margin of " + std::to_string(settings.boundaryMargin) + " m";
    }
    return {};
}

} // namespace furrow::fuzz
