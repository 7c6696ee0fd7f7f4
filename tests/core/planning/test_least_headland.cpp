// SPDX-License-Identifier: GPL-3.0-or-later
// A return-method headland that the user fixed and the planner refuses (no turn fits it, or
// it leaves no room for passes): the refusal carries the least headland that fits, found by
// the automatic headland's own search, and ProblemText says it.
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/shieh_tables.h"
#include "text/problem_text.h"

#include <QTest>

#include <algorithm>

using namespace furrow;

namespace {

// The first problem with that code, or nullptr.
const Problem *find(const Problems &problems, ProblemCode code)
{
    const auto it = std::find_if(problems.begin(), problems.end(), [code](const Problem &p) { return p.code == code; });
    return it == problems.end() ? nullptr : &*it;
}

// The machine of Shieh's Fig. 10 with wide turns: a 3 m headland holds none of them.
Machine wideTurningMachine()
{
    Machine machine = shiehPreset().machine;
    machine.turningRadius = 4.0;
    return machine;
}

PlanSettings returnSettings(std::optional<double> headland)
{
    PlanSettings settings;
    settings.method = Method::Return;
    settings.policy = TurnPolicy::Fastest;
    settings.headlandWidth = headland;
    return settings;
}

bool hasConnector(const Plan &plan)
{
    return std::any_of(plan.warnings.begin(), plan.warnings.end(),
                       [](const Problem &p) { return p.code == ProblemCode::PlanConnectorUsed; });
}

} // namespace

class TestLeastHeadland : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void turnDoesNotFitGivesTheLeastHeadland();
    void tooWideGivesTheLeastHeadland();
    void withoutALeastHeadlandTheWordingStays();
    void automaticHeadlandAddsNothing();
    void implementTooWideForAnyHeadlandSaysSo();
    void leastHeadlandWithTheQuickestDirection();
};

void TestLeastHeadland::initTestCase()
{
    // Numbers in the messages as an English reader sees them, whatever the machine's locale.
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void TestLeastHeadland::turnDoesNotFitGivesTheLeastHeadland()
{
    const Field field = shiehRectangleField();
    const Machine machine = wideTurningMachine();
    const auto refused = planField(field, machine, returnSettings(3.0));
    QVERIFY(!refused.ok());
    const Problem *problem = find(refused.error(), ProblemCode::PlanTurnDoesNotFit);
    QVERIFY(problem);
    QCOMPARE(problem->values.front(), 3.0);
    QVERIFY(problem->values.size() > kLeastHeadlandValue);
    const double least = problem->values[kLeastHeadlandValue];

    // It is the automatic headland's answer: a whole number of implement widths that plans
    // with a turn at every pass end, where one width less is refused.
    const auto automatic = planField(field, machine, returnSettings(std::nullopt));
    QVERIFY(automatic.ok());
    QCOMPARE(least, automatic.value().headlandWidth);
    QVERIFY(least > 3.0);
    const double k = least / machine.implementWidth;
    QVERIFY(std::abs(k - std::round(k)) < 1e-9);
    const auto applied = planField(field, machine, returnSettings(least));
    QVERIFY(applied.ok());
    QVERIFY(!hasConnector(applied.value()));
    for (const PlanTurn &turn : applied.value().turns)
        if (turn.pass >= 0)
            QVERIFY(turn.headlandDepth <= least + 1e-9);
    QVERIFY(!planField(field, machine, returnSettings(least - machine.implementWidth)).ok());

    const QString text = ProblemText::message(*problem);
    QVERIFY2(text.contains(QStringLiteral("3 m headland")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("the least headland that fits is %1 m").arg(least)), qPrintable(text));
    QVERIFY2(!text.contains(QStringLiteral("make the headland wider")), qPrintable(text));
}

void TestLeastHeadland::tooWideGivesTheLeastHeadland()
{
    const Field field = shiehRectangleField(); // 180 m x 120 m
    const Machine machine = shiehPreset().machine;
    const auto refused = planField(field, machine, returnSettings(70.0));
    QVERIFY(!refused.ok());
    const Problem *problem = find(refused.error(), ProblemCode::PlanHeadlandTooWide);
    QVERIFY(problem);
    QVERIFY(problem->values.size() > kLeastHeadlandValue);
    const double least = problem->values[kLeastHeadlandValue];
    const auto automatic = planField(field, machine, returnSettings(std::nullopt));
    QVERIFY(automatic.ok());
    QCOMPARE(least, automatic.value().headlandWidth);
    QVERIFY(planField(field, machine, returnSettings(least)).ok());

    const QString text = ProblemText::message(*problem);
    QVERIFY2(text.contains(QStringLiteral("70 m")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("the least headland that fits is %1 m").arg(least)), qPrintable(text));
}

void TestLeastHeadland::withoutALeastHeadlandTheWordingStays()
{
    // No headland fits at all, or the continuous method's band: the message as before.
    Problem turn {ProblemCode::PlanTurnDoesNotFit};
    turn.index = 0;
    turn.values = {3.0};
    turn.detail = "u, reverse";
    const QString turnText = ProblemText::message(turn);
    QVERIFY2(turnText.contains(QStringLiteral("make the headland wider")), qPrintable(turnText));
    QVERIFY2(!turnText.contains(QStringLiteral("least headland")), qPrintable(turnText));

    Problem wide {ProblemCode::PlanHeadlandTooWide};
    wide.subject = "band_width_m";
    wide.values = {70.0};
    const QString wideText = ProblemText::message(wide);
    QVERIFY2(wideText.contains(QStringLiteral("70 m")), qPrintable(wideText));
    QVERIFY2(!wideText.contains(QStringLiteral("least headland")), qPrintable(wideText));
}

void TestLeastHeadland::automaticHeadlandAddsNothing()
{
    // An automatic headland that finds nothing says so with PlanNoAutoHeadland; the turn
    // that did not fit carries no least headland (there is none).
    Machine machine = wideTurningMachine();
    machine.turningRadius = 30.0; // wider than half the field: no headland holds its turns
    const auto refused = planField(shiehRectangleField(), machine, returnSettings(std::nullopt));
    QVERIFY(!refused.ok());
    QVERIFY(find(refused.error(), ProblemCode::PlanNoAutoHeadland));
    for (const Problem &p : refused.error())
        if (p.code == ProblemCode::PlanTurnDoesNotFit || p.code == ProblemCode::PlanHeadlandTooWide)
            QVERIFY(p.values.size() <= kLeastHeadlandValue);
}

// Found by fuzz_planner: with an implement at least half the field across, the automatic
// headland had no width to try and the plan failed without a reason.
void TestLeastHeadland::implementTooWideForAnyHeadlandSaysSo()
{
    Field field;
    field.boundary = {{0, 0}, {20, 0}, {20, 16}, {0, 16}};
    Machine machine = shiehPreset().machine;
    machine.implementWidth = 12.0;
    machine.passSpacing = 12.0;
    PlanSettings settings = shiehPreset().settings;
    settings.method = Method::Return;
    settings.headlandWidth.reset();
    const auto plan = planField(field, machine, settings);
    QVERIFY(!plan.ok());
    QVERIFY(!plan.error().empty());
    const Problem &problem = plan.error().front();
    QCOMPARE(problem.code, ProblemCode::PlanHeadlandTooWide);
    QCOMPARE(problem.values.front(), 12.0);
    QVERIFY(!ProblemText::message(problem).isEmpty());
}

// With `--direction auto` the least headland is found by asking only whether some direction
// plans at each k·B: it is still the planner's own answer, the headland the full search of
// the automatic headland picks, and it plans with the quickest direction where one B less does not.
void TestLeastHeadland::leastHeadlandWithTheQuickestDirection()
{
    const Field field = shiehRectangleField();
    const Machine machine = wideTurningMachine();
    PlanSettings settings = returnSettings(3.0);
    settings.direction.mode = DrivingDirection::Mode::Auto;
    const auto refused = planField(field, machine, settings);
    QVERIFY(!refused.ok());
    const Problem *problem = find(refused.error(), ProblemCode::PlanTurnDoesNotFit);
    QVERIFY(problem);
    QVERIFY(problem->values.size() > kLeastHeadlandValue);
    const double least = problem->values[kLeastHeadlandValue];

    PlanSettings automatic = settings;
    automatic.headlandWidth.reset();
    const auto quickest = planField(field, machine, automatic);
    QVERIFY(quickest.ok());
    QCOMPARE(least, quickest.value().headlandWidth);

    PlanSettings applied = settings;
    applied.headlandWidth = least;
    const auto plan = planField(field, machine, applied);
    QVERIFY(plan.ok());
    QVERIFY(!hasConnector(plan.value()));
    applied.headlandWidth = least - machine.implementWidth;
    // One B less: refused, or driven only with a plain move where no turn fits.
    const auto narrower = planField(field, machine, applied);
    QVERIFY(!narrower.ok() || hasConnector(narrower.value()));
}

QTEST_APPLESS_MAIN(TestLeastHeadland)
#include "test_least_headland.moc"
