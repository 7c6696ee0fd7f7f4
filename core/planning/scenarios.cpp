// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/scenarios.h"

#include "geometry/vec2.h"
#include "model/presets.h"
#include "planning/shieh_tables.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// Node numbers beyond this are not a field's vertices (and would overflow an int).
constexpr double kLargestNodeNumber = 1e6;
// A range's last number is kept when the steps miss it by this fraction of a step (rounding).
constexpr double kRangeEndTolerance = 1e-9;

bool isNumber(const ScenarioValue &value) { return std::holds_alternative<double>(value); }

bool isKeyword(const ScenarioValue &value, ScenarioKeyword keyword)
{
    const auto *k = std::get_if<ScenarioKeyword>(&value);
    return k && *k == keyword;
}

std::optional<double> widthOf(const ScenarioValue &value)
{
    if (isNumber(value))
        return std::get<double>(value);
    return std::nullopt; // auto
}

} // namespace

const std::vector<ScenarioParameter> &scenarioParameters()
{
    static const std::vector<ScenarioParameter> all {
        ScenarioParameter::HeadlandWidth, ScenarioParameter::BandWidth, ScenarioParameter::StartNode,
        ScenarioParameter::Zones,         ScenarioParameter::Direction, ScenarioParameter::Policy,
        ScenarioParameter::Method,        ScenarioParameter::TurningRadius,
    };
    return all;
}

const char *name(ScenarioParameter parameter)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
        return "headland_width_m";
    case ScenarioParameter::BandWidth:
        return "band_width_m";
    case ScenarioParameter::StartNode:
        return "start_node";
    case ScenarioParameter::Zones:
        return "zones";
    case ScenarioParameter::Direction:
        return "direction_deg";
    case ScenarioParameter::Policy:
        return "policy";
    case ScenarioParameter::Method:
        return "method";
    case ScenarioParameter::TurningRadius:
        return "turning_radius_m";
    }
    return "unknown";
}

bool accepts(ScenarioParameter parameter, const ScenarioValue &value)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
    case ScenarioParameter::BandWidth:
        return isNumber(value) || isKeyword(value, ScenarioKeyword::Auto);
    case ScenarioParameter::StartNode: {
        if (!isNumber(value))
            return false;
        const double node = std::get<double>(value);
        return std::isfinite(node) && std::abs(node) < kLargestNodeNumber && node == std::floor(node);
    }
    case ScenarioParameter::Zones:
        return std::holds_alternative<std::vector<ZoneMethod>>(value);
    case ScenarioParameter::Direction:
        return isNumber(value) || std::holds_alternative<ScenarioKeyword>(value);
    case ScenarioParameter::Policy:
        return std::holds_alternative<TurnPolicy>(value);
    case ScenarioParameter::Method:
        return std::holds_alternative<Method>(value);
    case ScenarioParameter::TurningRadius:
        return isNumber(value);
    }
    return false;
}

bool affects(ScenarioParameter parameter, const PlanSettings &settings)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
        return settings.method == Method::Return;
    case ScenarioParameter::BandWidth:
        return settings.method == Method::Continuous;
    default:
        return true;
    }
}

void apply(const ScenarioChange &change, Machine &machine, PlanSettings &settings)
{
    const ScenarioValue &value = change.value;
    switch (change.parameter) {
    case ScenarioParameter::HeadlandWidth:
        settings.headlandWidth = widthOf(value);
        break;
    case ScenarioParameter::BandWidth:
        settings.bandWidth = widthOf(value);
        break;
    case ScenarioParameter::StartNode:
        settings.startNode = int(std::get<double>(value));
        break;
    case ScenarioParameter::Zones:
        settings.zones = std::get<std::vector<ZoneMethod>>(value);
        break;
    case ScenarioParameter::Direction:
        if (isNumber(value)) {
            settings.direction.mode = DrivingDirection::Mode::Angle;
            settings.direction.angle = radians(std::get<double>(value));
        } else if (isKeyword(value, ScenarioKeyword::Auto)) {
            settings.direction.mode = DrivingDirection::Mode::Auto;
        } else {
            settings.direction.mode = DrivingDirection::Mode::GuidingEdge;
        }
        break;
    case ScenarioParameter::Policy:
        settings.policy = std::get<TurnPolicy>(value);
        break;
    case ScenarioParameter::Method:
        settings.method = std::get<Method>(value);
        break;
    case ScenarioParameter::TurningRadius:
        machine.turningRadius = std::get<double>(value);
        break;
    }
}

namespace {

std::optional<ScenarioError> check(const ScenarioAxis &axis)
{
    if (axis.values.empty())
        return ScenarioError::NoValues;
    for (const ScenarioValue &value : axis.values)
        if (!accepts(axis.parameter, value))
            return ScenarioError::ValueNotAccepted;
    return std::nullopt;
}

Scenario scenarioOf(const Machine &machine, const PlanSettings &settings, std::vector<ScenarioChange> changes)
{
    Scenario scenario {std::move(changes), 0, machine, settings};
    for (const ScenarioChange &change : scenario.changes)
        apply(change, scenario.machine, scenario.settings);
    return scenario;
}

} // namespace

Expected<std::vector<Scenario>, ScenarioError> scenarios(const Machine &machine, const PlanSettings &settings,
                                                         const ScenarioAxis &axis)
{
    if (const auto error = check(axis))
        return *error;
    if (axis.values.size() > kMaximumScenarios)
        return ScenarioError::TooMany;
    std::vector<Scenario> result;
    result.reserve(axis.values.size());
    for (const ScenarioValue &value : axis.values)
        result.push_back(scenarioOf(machine, settings, {{axis.parameter, value}}));
    return result;
}

Expected<std::vector<Scenario>, ScenarioError> scenarios(const Machine &machine, const PlanSettings &settings,
                                                         const ScenarioAxis &first, const ScenarioAxis &second)
{
    if (first.parameter == second.parameter)
        return ScenarioError::SameParameterTwice;
    if (const auto error = check(first))
        return *error;
    if (const auto error = check(second))
        return *error;
    // Divided rather than multiplied: two long axes must not overflow.
    if (first.values.size() > kMaximumScenarios / second.values.size())
        return ScenarioError::TooMany;
    std::vector<Scenario> result;
    result.reserve(first.values.size() * second.values.size());
    for (const ScenarioValue &a : first.values)
        for (const ScenarioValue &b : second.values)
            result.push_back(scenarioOf(machine, settings, {{first.parameter, a}, {second.parameter, b}}));
    return result;
}

std::optional<std::vector<double>> numberRange(double first, double last, double step, std::size_t limit)
{
    if (!std::isfinite(first) || !std::isfinite(last) || !std::isfinite(step) || step == 0.0)
        return std::nullopt;
    if ((last - first) * step < 0.0)
        return std::nullopt;
    const double steps = std::floor((last - first) / step + kRangeEndTolerance);
    if (steps + 1.0 > double(limit))
        return std::nullopt;
    std::vector<double> result;
    // Each number from the start, not by adding steps up: no creeping rounding error.
    for (int i = 0; i <= int(steps); ++i)
        result.push_back(first + i * step);
    return result;
}

Comparison shiehTable1Comparison()
{
    const Preset preset = shiehPreset();
    Comparison comparison {"shieh1993-table1", shiehHexagonField(), preset.machine, preset.settings, {}};
    for (const ShiehTable1Row &row : shiehTable1()) {
        Scenario scenario = scenarioOf(preset.machine, preset.settings,
                                       {{ScenarioParameter::StartNode, double(row.startNode)},
                                        {ScenarioParameter::BandWidth, row.bandWidth}});
        scenario.paperExample = row.example;
        comparison.scenarios.push_back(std::move(scenario));
    }
    return comparison;
}

Comparison shiehTable2Comparison()
{
    const Machine machine = shiehPreset().machine;
    // The base is the table's simplest plan: example 11, one gathering zone, 12 m.
    constexpr int kBaseExample = 11;
    const auto &rows = shiehTable2();
    const auto baseRow = std::find_if(rows.begin(), rows.end(), [](const ShiehTable2Row &row) { return row.example == kBaseExample; });
    const PlanSettings base = shiehTable2Settings(*baseRow);
    Comparison comparison {"shieh1993-table2", shiehRectangleField(), machine, base, {}};
    for (const ShiehTable2Row &row : shiehTable2()) {
        Scenario scenario = scenarioOf(machine, base,
                                       {{ScenarioParameter::Zones, row.zones},
                                        {ScenarioParameter::HeadlandWidth, row.headlandWidth},
                                        {ScenarioParameter::StartNode, double(row.startNode)}});
        scenario.paperExample = row.example;
        comparison.scenarios.push_back(std::move(scenario));
    }
    return comparison;
}

std::vector<Comparison> readyMadeComparisons() { return {shiehTable1Comparison(), shiehTable2Comparison()}; }

} // namespace furrow
