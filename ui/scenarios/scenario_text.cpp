// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenarios/scenario_text.h"

#include "model/names.h"

#include <QLocale>
#include <QRegularExpression>
#include <QStringList>

#include <cmath>

namespace furrow {

namespace {

const QChar kItemSeparator = QLatin1Char(';');
const QChar kRangeSeparator = QLatin1Char(':');
// A range without a step counts in ones (start nodes: "1:6").
constexpr double kDefaultRangeStep = 1.0;
// Digits shown for a typed value: enough for any width typed by hand, no trailing zeros.
constexpr int kValueDigits = 6;

bool isNumeric(ScenarioParameter parameter)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
    case ScenarioParameter::BandWidth:
    case ScenarioParameter::StartNode:
    case ScenarioParameter::Direction:
    case ScenarioParameter::TurningRadius:
        return true;
    default:
        return false;
    }
}

// A word typed by a person: as shown (translated) or as in files, in any case.
bool matches(const QString &typed, const QString &shown, const char *fileName)
{
    return typed.compare(shown, Qt::CaseInsensitive) == 0
        || typed.compare(QLatin1String(fileName), Qt::CaseInsensitive) == 0;
}

} // namespace

QString ScenarioText::parameterLabel(ScenarioParameter parameter)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
        return tr("Headland width");
    case ScenarioParameter::BandWidth:
        return tr("Band width");
    case ScenarioParameter::StartNode:
        return tr("Start node");
    case ScenarioParameter::Zones:
        return tr("Zones");
    case ScenarioParameter::Direction:
        return tr("Direction");
    case ScenarioParameter::Policy:
        return tr("Turn policy");
    case ScenarioParameter::Method:
        return tr("Method");
    case ScenarioParameter::TurningRadius:
        return tr("Turning radius");
    }
    return QString();
}

QString ScenarioText::defaultValues(ScenarioParameter parameter, const QLocale &locale)
{
    const auto numbers = [&locale](std::initializer_list<double> values) {
        QStringList items;
        for (double value : values)
            items << locale.toString(value, 'g', kValueDigits);
        return items.join(QStringLiteral("; "));
    };
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
    case ScenarioParameter::BandWidth:
        return numbers({12.0, 18.0, 24.0});
    case ScenarioParameter::StartNode:
        return QStringLiteral("%1:%2").arg(locale.toString(1), locale.toString(4));
    case ScenarioParameter::Zones:
        return QStringLiteral("%1; %2, %3, %2")
            .arg(zoneMethodName(ZoneMethod::Sequencing), zoneMethodName(ZoneMethod::Casting),
                 zoneMethodName(ZoneMethod::Gathering));
    case ScenarioParameter::Direction:
        return QStringLiteral("%1:%2:%3; %4")
            .arg(locale.toString(0), locale.toString(150), locale.toString(30), tr("auto"));
    case ScenarioParameter::Policy:
        return QStringLiteral("%1; %2").arg(policyName(TurnPolicy::Paper), policyName(TurnPolicy::Fastest));
    case ScenarioParameter::Method:
        return QStringLiteral("%1; %2").arg(methodName(Method::Continuous), methodName(Method::Return));
    case ScenarioParameter::TurningRadius:
        return numbers({1.4, 1.6, 2.0});
    }
    return QString();
}

QString ScenarioText::valuesHint(ScenarioParameter parameter, const QLocale &locale)
{
    switch (parameter) {
    case ScenarioParameter::HeadlandWidth:
    case ScenarioParameter::BandWidth:
        return tr("Metres separated by “;”, ranges as first:last:step (%1), or “auto”.")
            .arg(QStringLiteral("%1:%2:%3").arg(locale.toString(12), locale.toString(24), locale.toString(6)));
    case ScenarioParameter::TurningRadius:
        return tr("Metres separated by “;”, ranges as first:last:step (%1).")
            .arg(QStringLiteral("%1:%2:%3").arg(locale.toString(1.4), locale.toString(2.2), locale.toString(0.2)));
    case ScenarioParameter::StartNode:
        return tr("Corner numbers separated by “;”, or a range such as %1.")
            .arg(QStringLiteral("%1:%2").arg(locale.toString(1), locale.toString(6)));
    case ScenarioParameter::Direction:
        return tr("Degrees separated by “;”, ranges as first:last:step, “edge” (the guiding edge) or “auto”.");
    case ScenarioParameter::Zones:
        return tr("Zone plans separated by “;”, each a list of %1, %2 or %3 separated by “,”.")
            .arg(zoneMethodName(ZoneMethod::Gathering), zoneMethodName(ZoneMethod::Casting),
                 zoneMethodName(ZoneMethod::Sequencing));
    case ScenarioParameter::Policy:
        return tr("%1 and/or %2, separated by “;”.").arg(policyName(TurnPolicy::Paper), policyName(TurnPolicy::Fastest));
    case ScenarioParameter::Method:
        return tr("%1 and/or %2, separated by “;”.").arg(methodName(Method::Continuous), methodName(Method::Return));
    }
    return QString();
}

QString ScenarioText::zoneMethodName(ZoneMethod zone)
{
    switch (zone) {
    case ZoneMethod::Gathering:
        return tr("gathering");
    case ZoneMethod::Casting:
        return tr("casting");
    case ZoneMethod::Sequencing:
        return tr("sequencing");
    }
    return QString();
}

QString ScenarioText::methodName(Method method)
{
    return method == Method::Continuous ? tr("continuous") : tr("return");
}

QString ScenarioText::policyName(TurnPolicy policy)
{
    return policy == TurnPolicy::Paper ? tr("paper") : tr("fastest");
}

QString ScenarioText::comparisonName(const std::string &key)
{
    if (key == "shieh1993-table1")
        return tr("Shieh 1993 Table 1");
    if (key == "shieh1993-table2")
        return tr("Shieh 1993 Table 2");
    return QString::fromStdString(key);
}

QString ScenarioText::valueText(ScenarioParameter parameter, const ScenarioValue &value, const QLocale &locale)
{
    if (const auto *keyword = std::get_if<ScenarioKeyword>(&value))
        return *keyword == ScenarioKeyword::Auto ? tr("auto") : tr("guiding edge");
    if (const auto *method = std::get_if<Method>(&value))
        return methodName(*method);
    if (const auto *policy = std::get_if<TurnPolicy>(&value))
        return policyName(*policy);
    if (const auto *zones = std::get_if<std::vector<ZoneMethod>>(&value)) {
        QStringList names;
        for (ZoneMethod zone : *zones)
            names << zoneMethodName(zone);
        return names.join(QStringLiteral(", "));
    }
    const double number = std::get<double>(value);
    switch (parameter) {
    case ScenarioParameter::StartNode:
        return tr("node %1").arg(locale.toString(number, 'g', kValueDigits));
    case ScenarioParameter::Direction:
        return tr("%1°").arg(locale.toString(number, 'g', kValueDigits));
    default:
        return tr("%1 m").arg(locale.toString(number, 'g', kValueDigits));
    }
}

QString ScenarioText::changeText(const ScenarioChange &change, const QLocale &locale)
{
    // "Start node: 2" rather than "Start node: node 2".
    const QString value = change.parameter == ScenarioParameter::StartNode && std::holds_alternative<double>(change.value)
        ? locale.toString(std::get<double>(change.value), 'g', kValueDigits)
        : valueText(change.parameter, change.value, locale);
    return tr("%1: %2").arg(parameterLabel(change.parameter), value);
}

QString ScenarioText::scenarioName(const Scenario &scenario, const QLocale &locale)
{
    QStringList changes;
    for (const ScenarioChange &change : scenario.changes)
        changes << changeText(change, locale);
    const QString joined = changes.join(QStringLiteral("; "));
    if (scenario.paperExample > 0)
        return tr("Example %1 (%2)").arg(locale.toString(scenario.paperExample), joined);
    return joined;
}

QString ScenarioText::tableName(const Scenario &scenario, const QLocale &locale)
{
    QStringList values;
    for (const ScenarioChange &change : scenario.changes)
        values << valueText(change.parameter, change.value, locale);
    const QString joined = values.join(QStringLiteral("; "));
    if (scenario.paperExample > 0)
        return tr("Ex. %1: %2").arg(locale.toString(scenario.paperExample), joined);
    return joined;
}

QString ScenarioText::shortName(const Scenario &scenario, const QLocale &locale)
{
    if (scenario.paperExample > 0)
        return locale.toString(scenario.paperExample);
    QStringList values;
    for (const ScenarioChange &change : scenario.changes) {
        if (const auto *number = std::get_if<double>(&change.value))
            values << locale.toString(*number, 'g', kValueDigits);
        else
            values << valueText(change.parameter, change.value, locale);
    }
    return values.join(QStringLiteral(" / "));
}

QString ScenarioText::axisTitle(const Scenario &scenario)
{
    if (scenario.paperExample > 0)
        return tr("Example");
    QStringList titles;
    for (const ScenarioChange &change : scenario.changes) {
        const QString label = parameterLabel(change.parameter);
        switch (change.parameter) {
        case ScenarioParameter::HeadlandWidth:
        case ScenarioParameter::BandWidth:
        case ScenarioParameter::TurningRadius:
            titles << tr("%1 [m]").arg(label);
            break;
        case ScenarioParameter::Direction:
            titles << tr("%1 [°]").arg(label);
            break;
        default:
            titles << label;
        }
    }
    return titles.join(QStringLiteral(" / "));
}

Expected<std::vector<ScenarioValue>, QString> ScenarioText::parseValues(ScenarioParameter parameter,
                                                                        const QString &text, const QLocale &locale)
{
    std::vector<ScenarioValue> values;
    const auto number = [&locale](const QString &item, bool *ok) { return locale.toDouble(item.trimmed(), ok); };
    for (const QString &raw : text.split(kItemSeparator, Qt::SkipEmptyParts)) {
        const QString item = raw.trimmed();
        if (item.isEmpty())
            continue;
        const bool takesAuto = parameter == ScenarioParameter::HeadlandWidth || parameter == ScenarioParameter::BandWidth
            || parameter == ScenarioParameter::Direction;
        if (takesAuto && matches(item, tr("auto"), "auto")) {
            values.emplace_back(ScenarioKeyword::Auto);
            continue;
        }
        if (parameter == ScenarioParameter::Direction
            && (matches(item, tr("edge"), "edge") || matches(item, tr("guiding edge"), "guiding edge"))) {
            values.emplace_back(ScenarioKeyword::GuidingEdge);
            continue;
        }
        if (isNumeric(parameter)) {
            const QStringList parts = item.split(kRangeSeparator);
            if (parts.size() > 3)
                return tr("“%1” is not a number or a range first:last:step.").arg(item);
            const std::size_t before = values.size();
            std::vector<double> numbers;
            for (const QString &part : parts) {
                bool ok = false;
                const double value = number(part, &ok);
                if (!ok || !std::isfinite(value))
                    return tr("“%1” is not a number.").arg(part.trimmed());
                numbers.push_back(value);
            }
            if (numbers.size() == 1) {
                values.emplace_back(numbers.front());
            } else {
                const double step = numbers.size() == 3 ? numbers[2] : kDefaultRangeStep;
                const auto range = numberRange(numbers[0], numbers[1], step);
                if (!range)
                    return tr("The range “%1” gives no numbers, or more than %2.")
                        .arg(item, locale.toString(qulonglong(kMaximumScenarios)));
                values.insert(values.end(), range->begin(), range->end());
            }
            for (std::size_t i = before; i < values.size(); ++i)
                if (!accepts(parameter, values[i]))
                    return tr("“%1” is not a corner number.").arg(item);
            continue;
        }
        switch (parameter) {
        case ScenarioParameter::Zones: {
            std::vector<ZoneMethod> zones;
            static const QRegularExpression kZoneSeparators(QStringLiteral("[,+/]"));
            for (const QString &word : item.split(kZoneSeparators, Qt::SkipEmptyParts)) {
                const QString name = word.trimmed();
                bool found = false;
                for (ZoneMethod zone : {ZoneMethod::Gathering, ZoneMethod::Casting, ZoneMethod::Sequencing}) {
                    if (matches(name, zoneMethodName(zone), furrow::name(zone))) {
                        zones.push_back(zone);
                        found = true;
                    }
                }
                if (!found)
                    return tr("“%1” is not a zone method: use %2, %3 or %4.")
                        .arg(name, zoneMethodName(ZoneMethod::Gathering), zoneMethodName(ZoneMethod::Casting),
                             zoneMethodName(ZoneMethod::Sequencing));
            }
            values.emplace_back(std::move(zones));
            break;
        }
        case ScenarioParameter::Policy:
            if (matches(item, policyName(TurnPolicy::Paper), furrow::name(TurnPolicy::Paper)))
                values.emplace_back(TurnPolicy::Paper);
            else if (matches(item, policyName(TurnPolicy::Fastest), furrow::name(TurnPolicy::Fastest)))
                values.emplace_back(TurnPolicy::Fastest);
            else
                return tr("“%1” is not a turn policy: use %2 or %3.")
                    .arg(item, policyName(TurnPolicy::Paper), policyName(TurnPolicy::Fastest));
            break;
        case ScenarioParameter::Method:
            if (matches(item, methodName(Method::Continuous), furrow::name(Method::Continuous)))
                values.emplace_back(Method::Continuous);
            else if (matches(item, methodName(Method::Return), furrow::name(Method::Return)))
                values.emplace_back(Method::Return);
            else
                return tr("“%1” is not a method: use %2 or %3.")
                    .arg(item, methodName(Method::Continuous), methodName(Method::Return));
            break;
        default:
            break;
        }
        if (values.size() > kMaximumScenarios)
            return tr("More than %1 values.").arg(locale.toString(qulonglong(kMaximumScenarios)));
    }
    if (values.empty())
        return tr("Type at least one value.");
    if (values.size() > kMaximumScenarios)
        return tr("More than %1 values.").arg(locale.toString(qulonglong(kMaximumScenarios)));
    return values;
}

} // namespace furrow
