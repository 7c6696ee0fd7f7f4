// SPDX-License-Identifier: GPL-3.0-or-later
// Properties of every plan over 1 000 random convex fields and machines (fixed seed), both
// methods and both policies: the path is continuous, drivable and inside the field, and
// every part of the field is worked but what the plan reports unworked and why.
#include "geometry/convex_polygon.h"
#include "planning/planner.h"
#include "random_fields.h"
#include "test_scale.h"

#include <QTest>

using namespace furrow;

class TestPlannerProperties : public QObject {
    Q_OBJECT

private slots:
    void randomFields();
};

void TestPlannerProperties::randomFields()
{
    const int kFields = testing::scaledCount(1000, 50); // 50 (200 plans) under the sanitizers
    constexpr unsigned kSeed = 1993;
    // Gaps nobody explains: rounding of the union, slivers where swaths meet at angles.
    constexpr double kUnexplainedShare = 0.01;
    std::mt19937 random(kSeed);
    int planned = 0, refused = 0;
    double worstUnexplained = 0.0;
    for (int i = 0; i < kFields; ++i) {
        const Field field = testing::randomConvexField(random, 60.0, 400.0);
        const Machine machine = testing::randomMachine(random);
        std::vector<Vec2> ccw = field.boundary;
        if (field.orientation() == Orientation::Clockwise)
            std::reverse(ccw.begin(), ccw.end());
        const ConvexPolygon polygon = makeConvexPolygon(ccw);
        for (int combination = 0; combination < 4; ++combination) {
            PlanSettings settings;
            settings.method = combination < 2 ? Method::Continuous : Method::Return;
            settings.policy = combination % 2 ? TurnPolicy::Fastest : TurnPolicy::Paper;
            settings.bandWidth.reset();
            settings.headlandWidth.reset(); // auto
            settings.startNode = 1 + i % int(field.boundary.size());
            const QByteArray where = QByteArray("field ") + QByteArray::number(i) + " combination "
                + QByteArray::number(combination);
            const auto plan = planField(field, machine, settings);
            if (!plan.ok()) {
                // A machine too large for the field: refused with a planning reason, never
                // with a problem of the (valid) input.
                const ProblemCode code = plan.error().back().code;
                QVERIFY2(code == ProblemCode::PlanNoAutoHeadland || code == ProblemCode::PlanCornerDoesNotFit
                             || code == ProblemCode::PlanTurnDoesNotFit || code == ProblemCode::PlanTransitionLeavesField
                             || code == ProblemCode::PlanHeadlandTooWide,
                         where.constData());
                ++refused;
                continue;
            }
            ++planned;
            const Plan &p = plan.value();
            QVERIFY2(!p.pieces.empty(), where.constData());
            for (const Problem &w : p.warnings)
                QVERIFY2(w.code != ProblemCode::PlanInternalError, where.constData());
            // Continuous: every piece starts where the last ended, with the same yaw (yaw is
            // the tractor's facing, continuous across reverse cusps too).
            const Continuity c = continuity(p.pieces);
            QVERIFY2(c.maxPositionGap < 1e-6, where.constData());
            QVERIFY2(c.maxHeadingGap < 1e-6, where.constData());
            double length = 0.0;
            for (const PathPiece &piece : p.pieces) {
                QVERIFY2(std::abs(piece.curvature) <= 1.0 / machine.turningRadius + 1e-12, where.constData());
                QVERIFY2(piece.length >= 0.0 && std::isfinite(piece.length), where.constData());
                length += piece.length;
            }
            // Inside the field, arcs taken exactly.
            QVERIFY2(insideMargin(polygon, p.pieces) > -1e-6, where.constData());
            // The figures add up.
            QVERIFY2(std::abs(p.statistics.netLength + p.statistics.turningLength - length) < 1e-6 * length, where.constData());
            QVERIFY2(std::abs(p.statistics.totalTime - p.statistics.netTime - p.statistics.turningTime) < 1e-6, where.constData());
            QVERIFY2(p.statistics.efficiency > 0.0 && p.statistics.efficiency <= 1.0, where.constData());
            if (machine.hitch == Hitch::Trailed)
                QVERIFY2(p.statistics.reverseLength == 0.0, where.constData()); // a trailed unit does not reverse
            // Worked, or reported with a reason.
            const double unexplained = p.statistics.unworkedArea - p.statistics.unworkedExplained;
            worstUnexplained = std::max(worstUnexplained, unexplained / p.statistics.fieldArea);
            QVERIFY2(unexplained <= kUnexplainedShare * p.statistics.fieldArea, where.constData());
            QVERIFY2(std::abs(p.statistics.workedArea + p.statistics.unworkedArea - p.statistics.fieldArea)
                         < 1e-6 * p.statistics.fieldArea,
                     where.constData());
            double listed = 0.0;
            for (const UnworkedArea &area : p.unworked)
                listed += area.area;
            QVERIFY2(std::abs(listed - p.statistics.unworkedArea) < 0.01 * p.statistics.fieldArea + 0.1, where.constData());
        }
    }
    qInfo("planned %d, refused %d (machine too large for the field), worst unexplained gap %.4f %% of a field",
          planned, refused, 100.0 * worstUnexplained);
    // Refusals are the exception: at most one in fifty (the sanitized suite's tenth of the
    // fields refuses exactly 8 of 400).
    QVERIFY2(refused <= (planned + refused) / 50, QByteArray::number(refused).constData());
}

QTEST_APPLESS_MAIN(TestPlannerProperties)
#include "test_planner_properties.moc"
