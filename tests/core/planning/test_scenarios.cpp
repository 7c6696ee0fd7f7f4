// SPDX-License-Identifier: GPL-3.0-or-later
// Making scenarios (core/planning/scenarios.h): one per value, a grid with the second
// parameter fastest, every change applied to a copy of the base, bad lists refused, ranges
// with both ends, and the ready-made comparisons holding the papers' rows.
#include "model/presets.h"
#include "planning/scenarios.h"
#include "planning/shieh_tables.h"

#include <QTest>

using namespace furrow;

class TestScenarios : public QObject {
    Q_OBJECT

private slots:
    void onePerValue();
    void gridVariesTheSecondFastest();
    void everyParameterApplies();
    void badListsAreRefused();
    void ranges_data();
    void ranges();
    void table1Comparison();
    void table2Comparison();
};

void TestScenarios::onePerValue()
{
    const Preset preset = shiehPreset();
    const auto made = scenarios(preset.machine, preset.settings,
                                {ScenarioParameter::BandWidth, {15.0, 21.0, ScenarioValue {ScenarioKeyword::Auto}}});
    QVERIFY(made.ok());
    QCOMPARE(made->size(), std::size_t(3));
    QCOMPARE(made->at(0).settings.bandWidth, std::optional<double>(15.0));
    QCOMPARE(made->at(1).settings.bandWidth, std::optional<double>(21.0));
    QVERIFY(!made->at(2).settings.bandWidth.has_value());
    // Only the band changed: everything else is the base's.
    PlanSettings expected = preset.settings;
    expected.bandWidth = 15.0;
    QVERIFY(made->at(0).settings == expected);
    QVERIFY(made->at(0).machine == preset.machine);
    QCOMPARE(made->at(0).changes.size(), std::size_t(1));
    QCOMPARE(made->at(0).changes.front().parameter, ScenarioParameter::BandWidth);
}

void TestScenarios::gridVariesTheSecondFastest()
{
    const Preset preset = shiehPreset();
    const auto made = scenarios(preset.machine, preset.settings, {ScenarioParameter::TurningRadius, {1.4, 1.6}},
                                {ScenarioParameter::Policy, {TurnPolicy::Paper, TurnPolicy::Fastest}});
    QVERIFY(made.ok());
    QCOMPARE(made->size(), std::size_t(4));
    const double radii[] = {1.4, 1.4, 1.6, 1.6};
    const TurnPolicy policies[] = {TurnPolicy::Paper, TurnPolicy::Fastest, TurnPolicy::Paper, TurnPolicy::Fastest};
    for (std::size_t i = 0; i < 4; ++i) {
        QCOMPARE(made->at(i).machine.turningRadius, radii[i]);
        QCOMPARE(made->at(i).settings.policy, policies[i]);
        QCOMPARE(made->at(i).changes.size(), std::size_t(2));
    }
}

void TestScenarios::everyParameterApplies()
{
    Machine machine;
    PlanSettings settings;
    apply({ScenarioParameter::HeadlandWidth, 9.0}, machine, settings);
    QCOMPARE(settings.headlandWidth, std::optional<double>(9.0));
    apply({ScenarioParameter::HeadlandWidth, ScenarioKeyword::Auto}, machine, settings);
    QVERIFY(!settings.headlandWidth);
    apply({ScenarioParameter::StartNode, 3.0}, machine, settings);
    QCOMPARE(settings.startNode, 3);
    apply({ScenarioParameter::Zones, std::vector<ZoneMethod> {ZoneMethod::Casting, ZoneMethod::Gathering}}, machine,
          settings);
    QCOMPARE(settings.zones, (std::vector<ZoneMethod> {ZoneMethod::Casting, ZoneMethod::Gathering}));
    apply({ScenarioParameter::Direction, 90.0}, machine, settings);
    QCOMPARE(settings.direction.mode, DrivingDirection::Mode::Angle);
    QVERIFY(std::abs(settings.direction.angle - kPi / 2) < 1e-12);
    apply({ScenarioParameter::Direction, ScenarioKeyword::Auto}, machine, settings);
    QCOMPARE(settings.direction.mode, DrivingDirection::Mode::Auto);
    apply({ScenarioParameter::Direction, ScenarioKeyword::GuidingEdge}, machine, settings);
    QCOMPARE(settings.direction.mode, DrivingDirection::Mode::GuidingEdge);
    apply({ScenarioParameter::Policy, TurnPolicy::Fastest}, machine, settings);
    QCOMPARE(settings.policy, TurnPolicy::Fastest);
    apply({ScenarioParameter::Method, Method::Return}, machine, settings);
    QCOMPARE(settings.method, Method::Return);
    apply({ScenarioParameter::TurningRadius, 2.5}, machine, settings);
    QCOMPARE(machine.turningRadius, 2.5);
    QVERIFY(!affects(ScenarioParameter::BandWidth, settings));
    QVERIFY(affects(ScenarioParameter::HeadlandWidth, settings));
}

void TestScenarios::badListsAreRefused()
{
    const Machine machine;
    const PlanSettings settings;
    auto made = scenarios(machine, settings, {ScenarioParameter::HeadlandWidth, {}});
    QVERIFY(!made.ok());
    QCOMPARE(made.error(), ScenarioError::NoValues);
    made = scenarios(machine, settings, {ScenarioParameter::HeadlandWidth, {Method::Return}});
    QCOMPARE(made.error(), ScenarioError::ValueNotAccepted);
    made = scenarios(machine, settings, {ScenarioParameter::StartNode, {1.5}});
    QCOMPARE(made.error(), ScenarioError::ValueNotAccepted);
    made = scenarios(machine, settings, {ScenarioParameter::Policy, {TurnPolicy::Paper}},
                     {ScenarioParameter::Policy, {TurnPolicy::Fastest}});
    QCOMPARE(made.error(), ScenarioError::SameParameterTwice);
    std::vector<ScenarioValue> many;
    for (int i = 0; i < 30; ++i)
        many.emplace_back(double(i + 1));
    made = scenarios(machine, settings, {ScenarioParameter::HeadlandWidth, many},
                     {ScenarioParameter::TurningRadius, many});
    QCOMPARE(made.error(), ScenarioError::TooMany);
}

void TestScenarios::ranges_data()
{
    QTest::addColumn<double>("first");
    QTest::addColumn<double>("last");
    QTest::addColumn<double>("step");
    QTest::addColumn<QList<double>>("expected"); // empty: refused
    QTest::newRow("12:24:6") << 12.0 << 24.0 << 6.0 << QList<double> {12.0, 18.0, 24.0};
    QTest::newRow("end missed by rounding") << 1.4 << 2.0 << 0.2 << QList<double> {1.4, 1.6, 1.8, 2.0};
    QTest::newRow("end not on a step") << 0.0 << 10.0 << 4.0 << QList<double> {0.0, 4.0, 8.0};
    QTest::newRow("downwards") << 24.0 << 12.0 << -6.0 << QList<double> {24.0, 18.0, 12.0};
    QTest::newRow("one number") << 5.0 << 5.0 << 1.0 << QList<double> {5.0};
    QTest::newRow("zero step") << 1.0 << 2.0 << 0.0 << QList<double> {};
    QTest::newRow("wrong way") << 1.0 << 2.0 << -1.0 << QList<double> {};
    QTest::newRow("too many") << 0.0 << 1000.0 << 0.001 << QList<double> {};
    QTest::newRow("not finite") << 0.0 << qInf() << 1.0 << QList<double> {};
}

void TestScenarios::ranges()
{
    QFETCH(double, first);
    QFETCH(double, last);
    QFETCH(double, step);
    QFETCH(QList<double>, expected);
    const auto range = numberRange(first, last, step);
    if (expected.isEmpty()) {
        QVERIFY(!range);
        return;
    }
    QVERIFY(range);
    QCOMPARE(range->size(), std::size_t(expected.size()));
    for (qsizetype i = 0; i < expected.size(); ++i)
        QVERIFY2(std::abs(range->at(std::size_t(i)) - expected[i]) < 1e-9, qPrintable(QString::number(range->at(std::size_t(i)))));
}

void TestScenarios::table1Comparison()
{
    const Comparison comparison = shiehTable1Comparison();
    QCOMPARE(comparison.field, shiehHexagonField());
    QCOMPARE(comparison.scenarios.size(), shiehTable1().size());
    for (std::size_t i = 0; i < comparison.scenarios.size(); ++i) {
        const Scenario &scenario = comparison.scenarios[i];
        const ShiehTable1Row &row = shiehTable1()[i];
        PlanSettings expected = shiehPreset().settings;
        expected.startNode = row.startNode;
        expected.bandWidth = row.bandWidth;
        QCOMPARE(scenario.paperExample, row.example);
        QVERIFY(scenario.settings == expected);
        QVERIFY(scenario.machine == shiehPreset().machine);
    }
}

void TestScenarios::table2Comparison()
{
    const Comparison comparison = shiehTable2Comparison();
    QCOMPARE(comparison.field, shiehRectangleField());
    QCOMPARE(comparison.scenarios.size(), shiehTable2().size());
    for (std::size_t i = 0; i < comparison.scenarios.size(); ++i) {
        QCOMPARE(comparison.scenarios[i].paperExample, shiehTable2()[i].example);
        QVERIFY(comparison.scenarios[i].settings == shiehTable2Settings(shiehTable2()[i]));
    }
}

QTEST_APPLESS_MAIN(TestScenarios)
#include "test_scenarios.moc"
