// SPDX-License-Identifier: GPL-3.0-or-later
// The whole machine's swept envelope (stats/envelope.h): a straight pass sweeps the
// rectangle from the outline's rear at the start to its front at the end; in a U turn the
// tractor's outer front corner swings out to the radius sqrt(f^2 + (R + h)^2) about the
// turn's centre; the clearance is exact where a corner's arc touches an edge between the
// ends of the piece; a trailed implement's corners come from its track.
#include "model/presets.h"
#include "stats/envelope.h"
#include "turns/pass_end_turns.h"

#include <QTest>

using namespace furrow;

namespace {

constexpr double kTolerance = 1e-9; // [m]

Machine tractorOfTheIssue(Hitch hitch)
{
    Machine m;
    m.tractorLength = 3.5;
    m.tractorWidth = 2.0;
    m.implementWidth = 2.0;
    m.passSpacing = 2.0;
    m.implementOffset = 0.6;
    m.turningRadius = 1.4;
    m.hitch = hitch;
    m.kinematicLength = hitch == Hitch::Trailed ? 3.0 : 0.0;
    return m;
}

ConvexPolygon square(double half)
{
    return makeConvexPolygon({{-half, -half}, {half, -half}, {half, half}, {-half, half}});
}

double polygonArea(const std::vector<Vec2> &polygon)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i)
        twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
    return 0.5 * twice;
}

PathPiece straight(const Vec2 &start, double heading, double length)
{
    PathPiece piece;
    piece.start = start;
    piece.heading = heading;
    piece.length = length;
    piece.kind = PieceKind::Work;
    piece.speed = SpeedClass::Working;
    return piece;
}

} // namespace

class EnvelopeTest : public QObject {
    Q_OBJECT

private slots:
    void shapeFollowsTheHitch();
    void straightSweepsTheRectangle();
    void uTurnFrontSwingsOut_data();
    void uTurnFrontSwingsOut();
    void arcTouchesEdgeBetweenItsEnds();
    void reversingArcTurnsTheBodyTheSameWay();
    void trailedImplementRunsOnItsTrack();
};

void EnvelopeTest::shapeFollowsTheHitch()
{
    const MachineShape mounted = machineShape(tractorOfTheIssue(Hitch::Mounted));
    QCOMPARE(mounted.tractor.rear, 0.6);
    QCOMPARE(mounted.tractor.front, 0.6 + 3.5);
    QCOMPARE(mounted.tractor.halfWidth, 1.0);
    QCOMPARE(mounted.implement.halfWidth, 1.0);
    QVERIFY(!mounted.trailed);
    QCOMPARE(mounted.reach(), std::hypot(4.1, 1.0));
    const MachineShape trailed = machineShape(tractorOfTheIssue(Hitch::Trailed));
    QCOMPARE(trailed.tractor.rear, 0.0);
    QCOMPARE(trailed.tractor.front, 3.5);
    QCOMPARE(trailed.trail, 3.0);
}

void EnvelopeTest::straightSweepsTheRectangle()
{
    const Machine m = tractorOfTheIssue(Hitch::Mounted);
    const double length = 20.0;
    const PathPiece pass = straight({0.0, 0.0}, 0.0, length);
    const SweptEnvelope envelope = sweptEnvelope(m, {pass});
    QCOMPARE(envelope.tractor.size(), std::size_t(1));
    QCOMPARE(envelope.implement.size(), std::size_t(1));
    // From the tractor's rear at the start to its front at the end, as wide as it is.
    QVERIFY(std::abs(polygonArea(envelope.tractor[0]) - (length + m.tractorLength) * m.tractorWidth) < 1e-9);
    QVERIFY(std::abs(polygonArea(envelope.implement[0]) - (length + kImplementDepth) * m.implementWidth) < 1e-9);
    QCOMPARE(kImplementDepth, 0.0); // the working width's segment: the sweep is the worked strip
    // Against a line 30 m ahead of the start, the tractor's front stops 30 - 20 - 4.1 short.
    const ConvexPolygon field = makeConvexPolygon({{-50, -50}, {30, -50}, {30, 50}, {-50, 50}});
    const BoundaryClearance c = boundaryClearance(field, m, {pass});
    QVERIFY(std::abs(c.clearance - (30.0 - length - 4.1)) < kTolerance);
    QCOMPARE(c.part, BoundaryClearance::Part::Tractor);
    QCOMPARE(c.piece, 0);
    QCOMPARE(c.excursion(), 0.0);
    // 3 m past the line the other way round: the excursion is positive and named.
    const ConvexPolygon tight = makeConvexPolygon({{-50, -50}, {21.1, -50}, {21.1, 50}, {-50, 50}});
    const BoundaryClearance past = boundaryClearance(tight, m, {pass});
    QVERIFY(std::abs(past.excursion() - 3.0) < kTolerance);
    QVERIFY(std::abs(past.point.x() - 24.1) < kTolerance);
}

void EnvelopeTest::uTurnFrontSwingsOut_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("spacing");
    QTest::newRow("R 1.4, spacing 3") << 1.4 << 3.0;
    QTest::newRow("R 3, spacing 6") << 3.0 << 6.0;
    QTest::newRow("R 5, spacing 12") << 5.0 << 12.0;
}

void EnvelopeTest::uTurnFrontSwingsOut()
{
    QFETCH(double, radius);
    QFETCH(double, spacing);
    Machine m = tractorOfTheIssue(Hitch::Mounted);
    m.turningRadius = radius;
    m.passSpacing = spacing; // the implement stays 2 m wide: the tractor's front is the outermost
    const auto built = passEndTurn(TurnType::U, m, TurnSide::Left);
    QVERIFY(built.ok());
    const Turn &turn = built.value();
    const PathPiece &first = turn.pieces.front();
    const Vec2 ahead = unitVector(first.heading);
    // The first quarter arc turns about start + R n; the tractor's right front corner
    // (f, -h) is sqrt(f^2 + (R + h)^2) from there and points straight ahead halfway round.
    const double f = m.implementOffset + m.tractorLength;
    const double h = 0.5 * m.tractorWidth;
    const double swing = std::hypot(f, radius + h);
    // A boundary line across the heading 10 m ahead of the turn's start.
    const double distance = 10.0;
    const Vec2 onLine = first.start + distance * ahead;
    const Vec2 side = leftNormal(ahead);
    const ConvexPolygon field = makeConvexPolygon(
        {onLine - 100.0 * side, onLine + 100.0 * side, onLine + 100.0 * side - 200.0 * ahead,
         onLine - 100.0 * side - 200.0 * ahead});
    const BoundaryClearance c = boundaryClearance(field, m, turn.pieces);
    QVERIFY2(std::abs(c.clearance - (distance - swing)) < 1e-9,
             qPrintable(QStringLiteral("clearance %1, expected %2").arg(c.clearance).arg(distance - swing)));
    QCOMPARE(c.part, BoundaryClearance::Part::Tractor);
    // The reference point alone swings out by R only: the outline reaches farther.
    QVERIFY(swing > radius + 1.0);
}

void EnvelopeTest::arcTouchesEdgeBetweenItsEnds()
{
    // A quarter arc from (0,0) heading +x, left, R = 2, centre (0,2): the corner at the
    // reference point's own place runs the same arc and comes nearest x = 2.5 at (2, 2).
    PathPiece arc = straight({0.0, 0.0}, 0.0, 0.5 * kPi * 2.0);
    arc.curvature = 0.5;
    const TrackClearance c = trackClearance(square(2.5), arc);
    QVERIFY(std::abs(c.clearance - 0.5) < kTolerance);
    QVERIFY((c.point - Vec2(2.0, 2.0)).norm() < kTolerance);
    // The track of a body point is concentric: a point 1 m to the right runs R = 3.
    const PathPiece outer = bodyPointTrack(arc, Vec2(0.0, -1.0));
    QVERIFY(std::abs(1.0 / outer.curvature - 3.0) < kTolerance);
    QVERIFY((outer.end() - Vec2(3.0, 2.0)).norm() < kTolerance);
}

void EnvelopeTest::reversingArcTurnsTheBodyTheSameWay()
{
    // Reversing with the nose at +x on a right-curving (seen backwards) arc: the yaw grows
    // by curvature * length, and a body point rotates with it about the same centre.
    PathPiece arc = straight({0.0, 0.0}, 0.0, 1.0);
    arc.gear = Gear::Reverse;
    arc.curvature = 0.5;
    const Vec2 bodyPoint(3.0, 0.5);
    const PathPiece track = bodyPointTrack(arc, bodyPoint);
    const double yaw = arc.endHeading();
    const Vec2 expected = arc.end() + Vec2(std::cos(yaw) * bodyPoint.x() - std::sin(yaw) * bodyPoint.y(),
                                           std::sin(yaw) * bodyPoint.x() + std::cos(yaw) * bodyPoint.y());
    QVERIFY((track.end() - expected).norm() < kTolerance);
}

void EnvelopeTest::trailedImplementRunsOnItsTrack()
{
    // On a long arc of R = 5 with l_a = 3 the implement settles on sqrt(R^2 - l_a^2) = 4:
    // the envelope's implement corners come from that track, not from the tractor's arc.
    Machine m = tractorOfTheIssue(Hitch::Trailed);
    m.turningRadius = 5.0;
    PathPiece arc = straight({0.0, -5.0}, 0.0, 4.0 * kPi * 5.0); // two full circles about (0,0)
    arc.curvature = 0.2;
    arc.kind = PieceKind::Turn;
    const std::vector<ImplementPose> track = trailedImplementTrack(m, {arc});
    QVERIFY(track.size() > 100);
    QVERIFY(std::abs(track.back().centre.norm() - 4.0) < 1e-3);
    // In a square of half-side 7.5 about the centre the tractor's right front corner, at
    // hypot(3.5, 6) from the centre, is the nearest part (the implement's ring is 5).
    const BoundaryClearance c = boundaryClearance(square(7.5), m, {arc});
    QCOMPARE(c.part, BoundaryClearance::Part::Tractor);
    QVERIFY(std::abs(c.clearance - (7.5 - std::hypot(3.5, 6.0))) < 1e-9);
    // A small tractor: the implement is nearest, at its aligned start (outer end of its
    // width at (-3, -6), 1.5 from the bottom edge) or on its way in, never beyond that radius.
    Machine small = m;
    small.tractorLength = 0.5;
    small.tractorWidth = 0.5;
    const BoundaryClearance i = boundaryClearance(square(7.5), small, {arc});
    QCOMPARE(i.part, BoundaryClearance::Part::Implement);
    QVERIFY(i.clearance <= 1.5 + 1e-9);
    QVERIFY(i.clearance >= 7.5 - std::hypot(3.0, 6.0) - 1e-9);
    const SweptEnvelope envelope = sweptEnvelope(m, {arc});
    QCOMPARE(envelope.implement.size(), track.size() - 1);
}

QTEST_APPLESS_MAIN(EnvelopeTest)
#include "test_envelope.moc"
