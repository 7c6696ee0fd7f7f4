// SPDX-License-Identifier: GPL-3.0-or-later
// The whole machine against a hard boundary (issue 9, part 3): on random convex fields,
// mounted and trailed, both methods, the plan's outline (tractor and implement, from
// stats/envelope.h, computed here afresh from the plan's path) stays inside the boundary by
// the margin within 1 mm, or the plan is refused with a reason. A soft boundary keeps
// today's behaviour, where the tractor's front swings out at the corners.
#include "planning/planner.h"
#include "random_fields.h"
#include "stats/envelope.h"
#include "test_scale.h"

#include <QTest>

#include <map>

using namespace furrow;

namespace {

constexpr double kExcursionTolerance = 1e-3; // [m] the issue's "within 1 mm"
constexpr unsigned kSeed = 20260916;

ConvexPolygon counterClockwise(const Field &field)
{
    std::vector<Vec2> boundary = field.boundary;
    if (field.orientation() == Orientation::Clockwise)
        std::reverse(boundary.begin(), boundary.end());
    return makeConvexPolygon(boundary);
}

// The issue's machine: a 3.5 m x 2 m tractor, the implement 0.6 m behind it, l_a 3 m.
Machine issueMachine(Hitch hitch, double implementWidth, double radius)
{
    Machine m;
    m.tractorLength = 3.5;
    m.tractorWidth = 2.0;
    m.implementOffset = 0.6;
    m.implementWidth = implementWidth;
    m.passSpacing = implementWidth;
    m.turningRadius = radius;
    m.hitch = hitch;
    m.kinematicLength = hitch == Hitch::Trailed ? 3.0 : 0.0;
    return m;
}

} // namespace

class EnvelopePlanningTest : public QObject {
    Q_OBJECT

private slots:
    void softBoundaryLetsTheFrontSwingOut();
    void hardBoundaryKeepsTheMachineInside_data();
    void hardBoundaryKeepsTheMachineInside();
    void statisticsNameTheExcursion();
};

void EnvelopePlanningTest::softBoundaryLetsTheFrontSwingOut()
{
    // The issue's measurement: 35 random fields of 0.2-1.2 ha; with a soft boundary (the
    // path alone checked, as before) the outline leaves the field on them.
    std::mt19937 random(kSeed);
    int outside = 0, planned = 0;
    double worstMounted = 0.0, worstWide = 0.0, worstTrailed = 0.0;
    const int fields = testing::scaledCount(35, 8); // the sanitized suite tries fewer
    for (int i = 0; i < fields; ++i) {
        const Field field = testing::randomConvexField(random, 30.0, 70.0);
        for (const auto &[hitch, width, radius, worst] :
             {std::tuple {Hitch::Mounted, 3.0, 1.4, &worstMounted}, std::tuple {Hitch::Mounted, 6.0, 1.4, &worstWide},
              std::tuple {Hitch::Trailed, 4.0, 5.0, &worstTrailed}}) {
            PlanSettings settings;
            settings.boundary = BoundaryKind::Soft;
            const auto plan = planField(field, issueMachine(hitch, width, radius), settings);
            if (!plan.ok())
                continue;
            ++planned;
            const double excursion = plan.value().statistics.boundaryExcursion;
            // The statistics are the envelope's figure for the plan's path.
            const BoundaryClearance c = boundaryClearance(counterClockwise(field), plan.value().machine, plan.value().pieces);
            QVERIFY(std::abs(c.excursion() - excursion) < 1e-9);
            *worst = std::max(*worst, excursion);
            if (excursion > kExcursionTolerance)
                ++outside;
        }
    }
    qInfo("soft boundary: %d of %d plans leave the field; worst excursion mounted R 1.4 m, 3 m implement %.2f m, "
          "6 m implement %.2f m; trailed R 5 m, 4 m implement %.2f m",
          outside, planned, worstMounted, worstWide, worstTrailed);
    QVERIFY(planned > fields * 3 * 6 / 7); // 90 of 105
    QVERIFY(worstMounted > 1.0); // the tractor's front at the outer corners
}

void EnvelopePlanningTest::hardBoundaryKeepsTheMachineInside_data()
{
    QTest::addColumn<bool>("trailed");
    QTest::addColumn<double>("margin");
    QTest::newRow("mounted") << false << 0.0;
    QTest::newRow("trailed") << true << 0.0;
    QTest::newRow("mounted, margin 0.5 m") << false << 0.5;
}

void EnvelopePlanningTest::hardBoundaryKeepsTheMachineInside()
{
    QFETCH(bool, trailed);
    QFETCH(double, margin);
    std::mt19937 random(kSeed + (trailed ? 1u : 0u) + unsigned(margin * 10));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int planned = 0, refused = 0, inside = 0;
    double worst = 0.0;
    std::map<int, int> refusals; // problem code -> plans refused with it first
    const int fields = testing::scaledCount(200, 30);
    for (int i = 0; i < fields; ++i) {
        const Field field = testing::randomConvexField(random, 30.0, 90.0);
        Machine m = testing::randomMachine(random);
        if (trailed && m.hitch != Hitch::Trailed) {
            m.hitch = Hitch::Trailed;
            m.kinematicLength = 0.5 + unit(random) * m.turningRadius;
        } else if (!trailed) {
            m.hitch = Hitch::Mounted;
            m.kinematicLength = 0.0;
        }
        PlanSettings settings;
        settings.method = unit(random) < 0.5 ? Method::Continuous : Method::Return;
        settings.policy = unit(random) < 0.5 ? TurnPolicy::Paper : TurnPolicy::Fastest;
        settings.boundary = BoundaryKind::Hard;
        settings.boundaryMargin = margin;
        const auto plan = planField(field, m, settings, PlanOptions {false, false});
        if (!plan.ok()) {
            ++refused;
            QVERIFY2(!plan.error().empty(), "a refused plan says why");
            ++refusals[int(plan.error().front().code)];
            continue;
        }
        ++planned;
        const BoundaryClearance c = boundaryClearance(counterClockwise(field), m, plan.value().pieces);
        const auto &warnings = plan.value().warnings;
        QVERIFY2(std::none_of(warnings.begin(), warnings.end(),
                              [](const Problem &p) { return p.code == ProblemCode::PlanMachineLeavesField; }),
                 "a plan the machine leaves the field in is refused, not warned about");
        worst = std::max(worst, margin - c.clearance);
        // A hard boundary holds: the machine inside by the margin, within 1 mm.
        QVERIFY2(c.clearance >= margin - kExcursionTolerance,
                 qPrintable(QStringLiteral("field %1: the %2 comes %3 m inside at (%4, %5), piece %6")
                                .arg(i)
                                .arg(c.part == BoundaryClearance::Part::Tractor ? "tractor" : "implement")
                                .arg(c.clearance)
                                .arg(c.point.x())
                                .arg(c.point.y())
                                .arg(c.piece)));
        ++inside;
    }
    qInfo("hard boundary: %d planned (%d with the machine inside), %d refused; the machine at most %.4f m "
          "past the margin",
          planned, inside, refused, worst);
    for (const auto &[code, count] : refusals)
        qInfo("  refused with problem code %d: %d", code, count);
    QVERIFY(planned > fields / 2);
    QCOMPARE(inside, planned);
}

void EnvelopePlanningTest::statisticsNameTheExcursion()
{
    // The Fig. 1 sequence on a square with a soft boundary: the excursion is the tractor's,
    // at a corner, past the boundary by what the statistics say.
    Field field;
    field.boundary = {{0, 0}, {60, 0}, {60, 60}, {0, 60}};
    PlanSettings settings;
    settings.boundary = BoundaryKind::Soft;
    const auto plan = planField(field, issueMachine(Hitch::Mounted, 3.0, 1.4), settings);
    QVERIFY(plan.ok());
    const PlanStatistics &s = plan.value().statistics;
    QVERIFY(s.boundaryExcursion > 1.0);
    QCOMPARE(s.boundaryExcursion, -s.boundaryClearance);
    QVERIFY(!s.excursionByImplement);
    // At a corner: in its turn, or at the end of the work that runs into it (the same pose,
    // the first in the path is named).
    const auto &pieces = plan.value().pieces;
    const std::size_t at = std::size_t(s.excursionPiece);
    QVERIFY(at < pieces.size());
    if (pieces[at].kind == PieceKind::Turn)
        QCOMPARE(s.excursionTurn, pieces[at].group);
    else
        QVERIFY(at + 1 < pieces.size() && pieces[at + 1].kind == PieceKind::Turn && s.excursionTurn == -1);
    const double outside = std::max({-s.excursionAt.x(), -s.excursionAt.y(), s.excursionAt.x() - 60.0, s.excursionAt.y() - 60.0});
    QVERIFY(std::abs(outside - s.boundaryExcursion) < 1e-9);
    // The same field with a hard boundary: the corners cut early, the machine inside.
    PlanSettings hardSettings;
    hardSettings.boundary = BoundaryKind::Hard;
    const auto hard = planField(field, issueMachine(Hitch::Mounted, 3.0, 1.4), hardSettings);
    QVERIFY2(hard.ok(), hard.ok() ? "" : qPrintable(QStringLiteral("refused: code %1, index %2, values %3 %4 %5")
                                                       .arg(int(hard.error().front().code))
                                                       .arg(hard.error().front().index)
                                                       .arg(hard.error().front().values.size() > 0 ? hard.error().front().values[0] : 0.0)
                                                       .arg(hard.error().front().values.size() > 1 ? hard.error().front().values[1] : 0.0)
                                                       .arg(hard.error().front().values.size() > 2 ? hard.error().front().values[2] : 0.0)));
    QVERIFY(hard.value().statistics.boundaryExcursion <= kExcursionTolerance);
}

QTEST_APPLESS_MAIN(EnvelopePlanningTest)
#include "test_envelope_planning.moc"
