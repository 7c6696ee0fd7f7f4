// SPDX-License-Identifier: GPL-3.0-or-later
// PlanRunner through ProjectDocument: every change of the field, machine or settings
// re-plans off the GUI thread; the plan is exactly core's planField() of the same inputs;
// a newer request always wins over an older one still running; a project that cannot be
// planned says why and keeps the last good plan; opening another project forgets the old plan.
#include "io/project_file.h"
#include "planning/planner.h"
#include "widgets/plan_runner.h"
#include "widgets/project_document.h"

#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

// Plans of the same inputs are computed the same way; allow only rounding. [m], [s]
constexpr double kFigureTolerance = 1e-9;

// The bundled example project (Shieh 1993, Table 1), as the window opens it.
Project exampleProject()
{
    QFile file(QStringLiteral(":/examples/shieh1993-hexagon.furrow"));
    if (!file.open(QIODevice::ReadOnly))
        qFatal("the example project is not bundled");
    const QByteArray text = file.readAll();
    const Loaded<Project> loaded =
        projectFromJson(std::string_view(text.constData(), std::size_t(text.size())), "shieh1993-hexagon.furrow");
    if (!loaded.ok())
        qFatal("the example project does not load");
    return *loaded.value;
}

bool sameFigures(const PlanStatistics &a, const PlanStatistics &b)
{
    const auto near = [](double x, double y) { return std::abs(x - y) <= kFigureTolerance * std::max(1.0, std::abs(x)); };
    return near(a.netLength, b.netLength) && near(a.netTime, b.netTime) && near(a.turningLength, b.turningLength)
        && near(a.turningTime, b.turningTime) && near(a.totalTime, b.totalTime) && a.passes == b.passes
        && a.loops == b.loops && a.turns == b.turns && a.gearShifts == b.gearShifts
        && near(a.workedArea, b.workedArea);
}

// Waits (on events, not the clock) until the document has answered the newest request.
bool waitForPlan(ProjectDocument &document)
{
    return QTest::qWaitFor([&document] { return !document.isPlanning(); }, 60'000);
}

} // namespace

class PlanRunnerTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();

    void plansOffTheGuiThreadAsCoreDoes();
    void machineChangeReplans();
    void newerRequestWins();
    void failureSaysWhyAndKeepsLastPlan_data();
    void failureSaysWhyAndKeepsLastPlan();
    void anotherProjectForgetsThePlan();
};

void PlanRunnerTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-plan-runner-test"));
}

void PlanRunnerTest::plansOffTheGuiThreadAsCoreDoes()
{
    ProjectDocument document;
    QSignalSpy started(&document, &ProjectDocument::planStarted);
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    const Project project = exampleProject();
    document.setProject(project, QString());
    // Asked for, not computed here: setProject returned before any plan exists.
    QCOMPARE(started.count(), 1);
    QVERIFY(document.isPlanning());
    QVERIFY(!document.plan());
    QVERIFY(ready.wait(60'000));
    QCOMPARE(ready.count(), 1);
    QVERIFY(!document.isPlanning());
    QVERIFY(document.isPlanCurrent());
    QVERIFY(document.planProblems().empty());

    const std::shared_ptr<const Plan> plan = document.plan();
    QVERIFY(plan);
    const Expected<Plan, Problems> direct = planField(project.field, project.machine, project.settings);
    QVERIFY(direct.ok());
    QVERIFY(sameFigures(plan->statistics, direct->statistics));
    QCOMPARE(plan->pieces.size(), direct->pieces.size());
    // Shieh (1993), Table 1: the continuous method on the hexagon, 7 loops and 25 passes.
    QCOMPARE(plan->statistics.loops, 7);
    QCOMPARE(plan->statistics.passes, 25);
}

void PlanRunnerTest::machineChangeReplans()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QVERIFY(waitForPlan(document));
    const std::shared_ptr<const Plan> before = document.plan();
    QVERIFY(before);

    Machine machine = document.machine();
    machine.turningRadius = 2.2;
    QSignalSpy started(&document, &ProjectDocument::planStarted);
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    document.setMachine(machine);
    QCOMPARE(started.count(), 1);
    // The old plan stays to be shown, marked out of date.
    QCOMPARE(document.plan(), before);
    QVERIFY(!document.isPlanCurrent());
    QVERIFY(ready.wait(60'000));
    QVERIFY(document.isPlanCurrent());
    QVERIFY(document.plan() != before);
    QCOMPARE(document.plan()->machine.turningRadius, 2.2);

    const Expected<Plan, Problems> direct = planField(document.field(), machine, document.settings());
    QVERIFY(direct.ok());
    QVERIFY(sameFigures(document.plan()->statistics, direct->statistics));
    // A larger radius makes longer turns (the example's α and U turns grow with R).
    QVERIFY(document.plan()->statistics.turningLength > before->statistics.turningLength);
}

void PlanRunnerTest::newerRequestWins()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QVERIFY(waitForPlan(document));
    const int droppedBefore = document.planRunner()->droppedResults();

    QSignalSpy started(&document, &ProjectDocument::planStarted);
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    QSignalSpy failed(&document, &ProjectDocument::planFailed);
    // The first starts at once; the second waits and is replaced by the third. Nothing
    // runs the event loop in between, so the first cannot have been delivered yet.
    Machine machine = document.machine();
    for (const double radius : {1.6, 1.8, 2.0}) {
        machine.turningRadius = radius;
        document.setMachine(machine);
    }
    QCOMPARE(started.count(), 3);
    QTRY_VERIFY_WITH_TIMEOUT(!document.isPlanning(), 60'000);
    // Only the newest request is announced; the first one's result was dropped unseen, the
    // second was never planned.
    QCOMPARE(ready.count(), 1);
    QCOMPARE(failed.count(), 0);
    QCOMPARE(document.planRunner()->droppedResults(), droppedBefore + 1);
    QCOMPARE(document.plan()->machine.turningRadius, 2.0);
    QVERIFY(document.isPlanCurrent());
    const Expected<Plan, Problems> direct = planField(document.field(), machine, document.settings());
    QVERIFY(direct.ok());
    QVERIFY(sameFigures(document.plan()->statistics, direct->statistics));
}

void PlanRunnerTest::failureSaysWhyAndKeepsLastPlan_data()
{
    QTest::addColumn<bool>("editMachine");
    QTest::addColumn<double>("value");
    QTest::addColumn<ProblemCode>("code");
    // The hexagon is 150 m by 120 m: a 200 m headland leaves nothing for the passes.
    QTest::newRow("headland wider than the field") << false << 200.0 << ProblemCode::PlanHeadlandTooWide;
    QTest::newRow("negative turning radius") << true << -1.0 << ProblemCode::ParameterNotPositive;
}

void PlanRunnerTest::failureSaysWhyAndKeepsLastPlan()
{
    QFETCH(bool, editMachine);
    QFETCH(double, value);
    QFETCH(ProblemCode, code);
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QVERIFY(waitForPlan(document));
    const std::shared_ptr<const Plan> good = document.plan();
    QVERIFY(good);

    QSignalSpy failed(&document, &ProjectDocument::planFailed);
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    if (editMachine) {
        Machine machine = document.machine();
        machine.turningRadius = value;
        document.setMachine(machine);
    } else {
        PlanSettings settings = document.settings();
        settings.method = Method::Return;
        settings.headlandWidth = value;
        document.setSettings(settings);
    }
    QVERIFY(failed.wait(60'000));
    QCOMPARE(ready.count(), 0);
    const Problems problems = failed.first().first().value<Problems>();
    QVERIFY(!problems.empty());
    QCOMPARE(problems.front().code, code);
    QCOMPARE(document.planProblems().front().code, code);
    QCOMPARE(document.plan(), good);
    QVERIFY(!document.isPlanCurrent());
    QVERIFY(!document.isPlanning());

    // Undoing the edit plans again; the problems go.
    document.setProject(exampleProject(), QString());
    QVERIFY(ready.wait(60'000));
    QVERIFY(document.planProblems().empty());
    QVERIFY(document.isPlanCurrent());
    QVERIFY(sameFigures(document.plan()->statistics, good->statistics));
}

void PlanRunnerTest::anotherProjectForgetsThePlan()
{
    ProjectDocument document;
    document.setProject(exampleProject(), QString());
    QVERIFY(waitForPlan(document));
    QVERIFY(document.plan());

    Project other = exampleProject();
    other.settings.method = Method::Return;
    other.settings.headlandWidth = 9.0;
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    document.setProject(other, QString());
    // The hexagon's continuous plan must not be drawn as the return plan's.
    QVERIFY(!document.plan());
    QVERIFY(ready.wait(60'000));
    QCOMPARE(document.plan()->settings.method, Method::Return);
    QCOMPARE(document.plan()->settings.headlandWidth, std::optional<double>(9.0));
    QVERIFY(document.plan()->statistics.passes > 0);
}

QTEST_MAIN(PlanRunnerTest)
#include "plan_runner_test.moc"
