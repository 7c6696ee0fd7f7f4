// SPDX-License-Identifier: GPL-3.0-or-later
// A field with obstacles (issue 11) is planned around them on convex cells: never as if the
// holes were not there.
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
    void plannedAroundThePond();
    void otherProblemsStillReported();
    void boundsRefuseToo();
};

void TestPlannerObstacles::plannedAroundThePond()
{
    // Planned around the pond: on cells, no point of the path in the pond, the pond's area not
    // counted as land.
    const Preset preset = shiehPreset();
    const Field field = hexagonWithPond();
    QVERIFY(validate(field).empty());
    for (DrivingDirection::Mode mode : {DrivingDirection::Mode::GuidingEdge, DrivingDirection::Mode::Auto}) {
        PlanSettings settings = preset.settings;
        settings.direction.mode = mode;
        const auto plan = planField(field, preset.machine, settings);
        QVERIFY(plan.ok());
        QVERIFY(plan.value().cells.size() >= 4);
        QCOMPARE(plan.value().statistics.fieldArea, field.netArea());
        const Obstacle &pond = field.obstacles.front();
        for (const PathPiece &piece : plan.value().pieces)
            for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                const Vec2 p = piece.pointAt(t * piece.length);
                QVERIFY2(!(p.x() > pond.ring[0].x() && p.x() < pond.ring[1].x() && p.y() > pond.ring[0].y() && p.y() < pond.ring[2].y()),
                         qPrintable(QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y())));
            }
        QVERIFY(std::none_of(plan.value().warnings.begin(), plan.value().warnings.end(),
                             [](const Problem &p) { return p.code == ProblemCode::PlanObstaclesNotPlanned; }));
    }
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
    QVERIFY(!hasCode(plan.error(), ProblemCode::PlanObstaclesNotPlanned));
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
