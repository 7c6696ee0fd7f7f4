// SPDX-License-Identifier: GPL-3.0-or-later
// ScenarioRunner: every result is exactly core's planField() of the scenario, announced in
// order off the GUI thread with progress; a scenario that cannot be planned says why; cancel()
// stops at the next scenario and nothing is announced after it.
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/scenarios.h"
#include "planning/shieh_tables.h"
#include "scenarios/scenario_runner.h"

#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>

using namespace furrow;

namespace {

constexpr int kPlanTimeout = 120'000; // [ms] a slow, shared machine

std::vector<Scenario> rectangleScenarios()
{
    // Widths the rectangle fits, and one (80 m) it does not.
    const PlanSettings base = shiehTable2Settings(shiehTable2().back());
    auto made = scenarios(shiehPreset().machine, base, {ScenarioParameter::HeadlandWidth, {12.0, 80.0, 18.0}});
    if (!made.ok())
        qFatal("the scenarios cannot be made");
    return made.value();
}

} // namespace

class ScenarioRunnerTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void resultsArePlanFieldsOwn();
    void cancelStopsAtTheNextScenario();
};

void ScenarioRunnerTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-scenario-runner"));
    qRegisterMetaType<ScenarioResult>();
}

void ScenarioRunnerTest::resultsArePlanFieldsOwn()
{
    ScenarioRunner runner;
    QSignalSpy results(&runner, &ScenarioRunner::resultReady);
    QSignalSpy progress(&runner, &ScenarioRunner::progressChanged);
    QSignalSpy finished(&runner, &ScenarioRunner::finished);
    const std::vector<Scenario> list = rectangleScenarios();
    const Field field = shiehRectangleField();
    runner.run(field, list);
    QVERIFY(runner.isRunning());
    QCOMPARE(runner.total(), 3);
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(finished.front().front().toBool(), false);
    QVERIFY(!runner.isRunning());
    QCOMPARE(results.size(), 3);
    QCOMPARE(runner.done(), 3);
    QCOMPARE(progress.back().at(0).toInt(), 3);
    for (int i = 0; i < 3; ++i) {
        const auto result = results.at(i).front().value<ScenarioResult>();
        QCOMPARE(result.index, i);
        const auto direct = planField(field, list[std::size_t(i)].machine, list[std::size_t(i)].settings);
        QCOMPARE(result.statistics.has_value(), direct.ok());
        if (!direct.ok()) {
            QCOMPARE(result.problems.front().code, direct.error().front().code);
            QCOMPARE(result.problems.front().code, ProblemCode::PlanHeadlandTooWide);
            continue;
        }
        const PlanStatistics &a = *result.statistics;
        const PlanStatistics &b = direct.value().statistics;
        QCOMPARE(a.passes, b.passes);
        QCOMPARE(a.loops, b.loops);
        QCOMPARE(a.netLength, b.netLength);
        QCOMPARE(a.netTime, b.netTime);
        QCOMPARE(a.turningLength, b.turningLength);
        QCOMPARE(a.turningTime, b.turningTime);
        QCOMPARE(a.totalTime, b.totalTime);
        QCOMPARE(a.coverageRatio, b.coverageRatio);
        QCOMPARE(a.efficiency, b.efficiency);
        QCOMPARE(a.turns, b.turns);
        QCOMPARE(result.headlandWidth, direct.value().headlandWidth);
    }
}

void ScenarioRunnerTest::cancelStopsAtTheNextScenario()
{
    ScenarioRunner runner;
    QSignalSpy results(&runner, &ScenarioRunner::resultReady);
    QSignalSpy finished(&runner, &ScenarioRunner::finished);
    // Many scenarios: the run cannot end between the first result and cancel().
    std::vector<Scenario> list;
    for (int i = 0; i < 100; ++i)
        for (const Scenario &scenario : rectangleScenarios())
            list.push_back(scenario);
    runner.run(shiehRectangleField(), list);
    QVERIFY(results.wait(kPlanTimeout));
    runner.cancel();
    const qsizetype atCancel = results.size();
    QVERIFY(runner.isRunning()); // until the scenario being planned ends
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY(!runner.isRunning());
    // The worker has ended: nothing is left to announce.
    QVERIFY(QThreadPool::globalInstance()->waitForDone(kPlanTimeout));
    QCoreApplication::processEvents();
    QCOMPARE(results.size(), atCancel);
    QCOMPARE(runner.done(), int(atCancel));
    QVERIFY(runner.done() < runner.total());
    // It runs again afterwards.
    runner.run(shiehRectangleField(), rectangleScenarios());
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(finished.back().front().toBool(), false);
    QCOMPARE(runner.done(), 3);
}

QTEST_GUILESS_MAIN(ScenarioRunnerTest)
#include "scenario_runner_test.moc"
