// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/scenarios.h"
#include "util/expected.h"

#include <QCoreApplication>
#include <QString>

#include <vector>

class QLocale;

namespace furrow {

/// Scenarios in people's words, and the values people type, read with their locale.
class ScenarioText {
    Q_DECLARE_TR_FUNCTIONS(ScenarioText)

public:
    /// "Headland width".
    static QString parameterLabel(ScenarioParameter parameter);
    /// What to type for a parameter, as an example: "12; 18; 24 or 12:24:6".
    static QString valuesHint(ScenarioParameter parameter, const QLocale &locale);
    /// A sensible list to start from, in the line edit's syntax: "12; 18; 24".
    static QString defaultValues(ScenarioParameter parameter, const QLocale &locale);
    /// "12 m", "30°", "node 2", "casting, gathering, casting", "fastest", "auto".
    static QString valueText(ScenarioParameter parameter, const ScenarioValue &value, const QLocale &locale);
    /// "Headland width 12 m".
    static QString changeText(const ScenarioChange &change, const QLocale &locale);
    /// The table's name of a scenario: "Headland width 12 m, turning radius 1.4 m", or for
    /// a paper's row "Example 4: start node 1, band width 15 m".
    static QString scenarioName(const Scenario &scenario, const QLocale &locale);
    /// The table's name: the values only, "12 m; fastest", or "Ex. 4: node 1; 15 m".
    static QString tableName(const Scenario &scenario, const QLocale &locale);
    /// The chart's short name, numbers without their unit: "12 / 1.4", or a paper's example "4".
    static QString shortName(const Scenario &scenario, const QLocale &locale);
    /// The chart's title for the short names: "Headland width [m] / Turn policy", "Example".
    static QString axisTitle(const Scenario &scenario);

    static QString zoneMethodName(ZoneMethod zone);
    static QString methodName(Method method);
    static QString policyName(TurnPolicy policy);
    /// "Shieh 1993 Table 1" for "shieh1993-table1".
    static QString comparisonName(const std::string &key);

    /// Reads a list of values separated by ";": numbers in `locale` with ranges
    /// "first:last:step" (or "first:last", step 1), "auto", "edge" (direction), zone plans
    /// "casting, gathering, casting", method and policy names (as shown or as in files).
    /// The error says which item is wrong and why.
    static Expected<std::vector<ScenarioValue>, QString> parseValues(ScenarioParameter parameter, const QString &text,
                                                                     const QLocale &locale);
};

} // namespace furrow
