// SPDX-License-Identifier: GPL-3.0-or-later
// ScenarioRunner: every result is exactly core's planField() of the scenario, announced in
// order off the GUI thread with progress; a scenario that cannot be planned says why; cancel()
// stops at the next scenario and nothing is announced after it.
#include "cell_fields.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/scenarios.h"
#include "planning/shieh_tables.h"
#include "scenarios/scenario_runner.h"

#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>

#include <algorithm>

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
    void countsTheCellsOfAFieldPlannedOnCells();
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

void ScenarioRunnerTest::countsTheCellsOfAFieldPlannedOnCells()
{
    // An L is cut into convex cells; each result says how many, and how many were worked, as
    // the plan itself does (the comparison's CSV writes them).
    const Field field = test::lShapedField();
    const auto made = scenarios(test::cellMachine(), test::cellSettings(),
                                ScenarioAxis {ScenarioParameter::Method, {Method::Return, Method::Continuous}});
    QVERIFY(made.ok());
    ScenarioRunner runner;
    QSignalSpy results(&runner, &ScenarioRunner::resultReady);
    QSignalSpy finished(&runner, &ScenarioRunner::finished);
    runner.run(field, made.value());
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(results.size(), qsizetype(made.value().size()));
    for (const QList<QVariant> &announced : results) {
        const auto result = announced.front().value<ScenarioResult>();
        const auto direct = planField(field, result.scenario.machine, result.scenario.settings);
        QVERIFY(direct.ok());
        const std::vector<PlanCell> &cells = direct.value().cells;
        QVERIFY(cells.size() >= 2);
        QCOMPARE(result.cells, int(cells.size()));
        QCOMPARE(result.cellsPlanned,
                 int(std::count_if(cells.begin(), cells.end(), [](const PlanCell &cell) { return cell.order >= 0; })));
        QVERIFY(result.cellsPlanned >= 1);
    }
}

QTEST_GUILESS_MAIN(ScenarioRunnerTest)
#include "scenario_runner_test.moc"
