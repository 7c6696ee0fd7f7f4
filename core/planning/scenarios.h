// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Scenario comparison (the papers' tables as a feature): a scenario is a named change of the
// machine and the plan settings applied to a base. This file makes the list of scenarios from
// one parameter and its values, or from two as a grid; planning them is planField's work.

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "util/expected.h"

#include <cstddef>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace furrow {

/// What a comparison varies.
enum class ScenarioParameter {
    HeadlandWidth, ///< [m] return method
    BandWidth,     ///< [m] continuous method: the band of loops
    StartNode,     ///< 1-based vertex
    Zones,         ///< the zone plan of the return-plowed part
    Direction,     ///< [deg] of the passes, or the guiding edge, or auto
    Policy,        ///< paper or fastest
    Method,        ///< continuous or return
    TurningRadius, ///< [m] of the machine
};

/// Every parameter, in the order a list shows them.
const std::vector<ScenarioParameter> &scenarioParameters();
/// The parameter's name as in files and on the command line: "headland_width_m".
const char *name(ScenarioParameter parameter);

/// A value without a number: `auto` (headland, band, direction) or the guiding edge (direction).
enum class ScenarioKeyword { Auto, GuidingEdge };

/// One value of a parameter. Numbers are in the unit the parameter names: metres, degrees
/// of direction, a node number.
using ScenarioValue = std::variant<double, ScenarioKeyword, Method, TurnPolicy, std::vector<ZoneMethod>>;

/// Whether `value` is a value of `parameter` at all (a number for a width, a zone plan for
/// the zones). Whether the number is sensible is validate()'s and planField()'s to say.
bool accepts(ScenarioParameter parameter, const ScenarioValue &value);

/// Whether changing `parameter` can change the plan of these settings: the headland width
/// does nothing for the continuous method, the band width nothing for the return method.
bool affects(ScenarioParameter parameter, const PlanSettings &settings);

/// One change of a scenario.
struct ScenarioChange {
    ScenarioParameter parameter {ScenarioParameter::HeadlandWidth};
    ScenarioValue value {0.0};
    bool operator==(const ScenarioChange &) const = default;
};

/// A base with changes applied: what to plan, and what was changed (so a view can name it).
struct Scenario {
    std::vector<ScenarioChange> changes;
    int paperExample {0};   ///< a ready-made comparison's row: the paper's example number; else 0
    Machine machine;
    PlanSettings settings;
};

/// A parameter with the values to try.
struct ScenarioAxis {
    ScenarioParameter parameter {ScenarioParameter::HeadlandWidth};
    std::vector<ScenarioValue> values;
};

/// More scenarios than this are refused: each is a whole plan.
inline constexpr std::size_t kMaximumScenarios = 400;

/// Why a list of scenarios could not be made.
enum class ScenarioError {
    NoValues,           ///< an axis has no values
    ValueNotAccepted,   ///< a value is not one of its parameter (see accepts())
    SameParameterTwice, ///< a grid of a parameter with itself
    TooMany,            ///< more than kMaximumScenarios
};

/// Applies one change to a machine and settings. The value must be accepted by the parameter.
void apply(const ScenarioChange &change, Machine &machine, PlanSettings &settings);

/// The scenarios of one parameter: one per value, in order.
Expected<std::vector<Scenario>, ScenarioError> scenarios(const Machine &machine, const PlanSettings &settings,
                                                         const ScenarioAxis &axis);

/// The scenarios of a grid: every value of `first` with every value of `second`, `second`
/// varying fastest.
Expected<std::vector<Scenario>, ScenarioError> scenarios(const Machine &machine, const PlanSettings &settings,
                                                         const ScenarioAxis &first, const ScenarioAxis &second);

/// The numbers from `first` to `last` by `step`, both ends included ("12:24:6" is 12, 18,
/// 24); the end is kept when the step overshoots it by rounding only. Nothing when the step
/// is zero, points away from `last`, or would give more than `limit` numbers.
std::optional<std::vector<double>> numberRange(double first, double last, double step,
                                               std::size_t limit = kMaximumScenarios);

/// A ready-made comparison: the field it is planned on, the base, and its scenarios.
struct Comparison {
    std::string key; ///< "shieh1993-table1"
    Field field;
    Machine machine;
    PlanSettings settings;
    std::vector<Scenario> scenarios;
};

/// Shieh (1993), Table 1: the hexagon with shiehPreset(), one scenario per example (start
/// node and band width changed).
Comparison shiehTable1Comparison();
/// Shieh (1993), Table 2: the rectangle, return method, one scenario per example of
/// shiehTable2() (zones, headland width and start node changed).
Comparison shiehTable2Comparison();
/// Both, Table 1 first.
std::vector<Comparison> readyMadeComparisons();

} // namespace furrow
