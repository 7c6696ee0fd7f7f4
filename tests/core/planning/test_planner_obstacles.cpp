// SPDX-License-Identifier: GPL-3.0-or-later
// A field with obstacles (issue 11) is refused by the planner with the reason until the
// decomposition into cells plans around them: never planned as if the holes were not there.
#include "model/presets.h"
#include "planning/planner.h"
#include "text/problem_text.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace furrow;

namespace {

// A pond in the middle of Shieh's hexagon, 20 m across, with a 2 m margin.
Field hexagonWithPond()
{
    Field field = shiehHexagonField();
    field.obstacles.push_back(Obstacle {"pond", {{90.0, 60.0}, {110.0, 60.0}, {110.0, 80.0}, {90.0, 80.0}}, 2.0});
    return field;
}

bool hasCode(const Problems &problems, ProblemCode code)
{
    return std::any_of(problems.begin(), problems.end(), [code](const Problem &p) { return p.code == code; });
}

} // namespace

class TestPlannerObstacles : public QObject {
    Q_OBJECT

private slots:
    void refusedWithTheReason();
    void otherProblemsStillReported();
    void boundsRefuseToo();
};

void TestPlannerObstacles::refusedWithTheReason()
{
    const Preset preset = shiehPreset();
    const Field field = hexagonWithPond();
    QVERIFY(validate(field).empty()); // a well-formed field: only the planner cannot take it yet
    QVERIFY(planField(shiehHexagonField(), preset.machine, preset.settings).ok());

    const auto plan = planField(field, preset.machine, preset.settings);
    QVERIFY(!plan.ok());
    QCOMPARE(plan.error().size(), std::size_t(1));
    const Problem &p = plan.error().front();
    QCOMPARE(p.code, ProblemCode::PlanObstaclesNotPlanned);
    QVERIFY(p.isError());
    QCOMPARE(p.values, std::vector<double> {1.0});
    const QString message = ProblemText::message(p);
    QVERIFY2(message.contains(QStringLiteral("obstacle")), qPrintable(message));

    PlanSettings automatic = preset.settings;
    automatic.direction.mode = DrivingDirection::Mode::Auto;
    automatic.headlandWidth.reset();
    const auto searched = planField(field, preset.machine, automatic);
    QVERIFY(!searched.ok());
    QVERIFY(hasCode(searched.error(), ProblemCode::PlanObstaclesNotPlanned));
}

void TestPlannerObstacles::otherProblemsStillReported()
{
    const Preset preset = shiehPreset();
    Field field = hexagonWithPond();
    field.obstacles.front().margin = -1.0;
    Machine machine = preset.machine;
    machine.implementWidth = -3.0;
    const auto plan = planField(field, machine, preset.settings);
    QVERIFY(!plan.ok());
    QVERIFY(hasCode(plan.error(), ProblemCode::ObstacleMarginOutOfRange));
    QVERIFY(hasCode(plan.error(), ProblemCode::ParameterNotPositive));
    QVERIFY(hasCode(plan.error(), ProblemCode::PlanObstaclesNotPlanned));
}

void TestPlannerObstacles::boundsRefuseToo()
{
    const Preset preset = shiehPreset();
    QVERIFY(std::isfinite(planTimeLowerBound(shiehHexagonField(), preset.machine, preset.settings, 0.0)));
    QVERIFY(std::isinf(planTimeLowerBound(hexagonWithPond(), preset.machine, preset.settings, 0.0)));
    QVERIFY(std::isnan(planTimeQuickBound(hexagonWithPond(), preset.machine, preset.settings, 0.0)));
}

QTEST_APPLESS_MAIN(TestPlannerObstacles)
#include "test_planner_obstacles.moc"
