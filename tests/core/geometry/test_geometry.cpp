// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/convex_polygon.h"
#include "geometry/dubins.h"
#include "geometry/path_piece.h"

#include <QTest>

#include <random>

using namespace furrow;

namespace {
constexpr double kEps = 1e-9;
bool near(const Vec2 &a, const Vec2 &b, double tol = 1e-9) { return (a - b).norm() <= tol; }
} // namespace

class TestGeometry : public QObject {
    Q_OBJECT

private slots:
    void arcEndsWhereACircleSays();
    void reversePieceMovesBackwards();
    void placementMirrorsTurns();
    void offsetSquare();
    void offsetDropsVanishingEdges();
    void spanAtY();
    void insideMarginOfArc();
    void dubinsReachesTheGoal();
    void dubinsStraightAhead();
};

void TestGeometry::arcEndsWhereACircleSays()
{
    PathBuilder b({0, 0}, 0.0);
    b.arc(2.0, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    QVERIFY(near(b.position(), {2, 2}));
    QVERIFY(std::abs(b.heading() - kPi / 2) < kEps);
    const PathPiece &p = b.pieces().front();
    QVERIFY(std::abs(p.length - kPi) < kEps);
    QVERIFY(near(p.pointAt(p.length / 2), {2 * std::sin(kPi / 4), 2 - 2 * std::cos(kPi / 4)}));
    // A right turn mirrors it.
    PathBuilder r({0, 0}, 0.0);
    r.arc(2.0, -kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    QVERIFY(near(r.position(), {2, -2}));
}

void TestGeometry::reversePieceMovesBackwards()
{
    PathBuilder b({0, 0}, 0.0);
    b.straight(3.0, Gear::Reverse, PieceKind::Turn, SpeedClass::Reverse);
    QVERIFY(near(b.position(), {-3, 0}));
    QCOMPARE(b.heading(), 0.0); // the tractor still faces +x
    // Reversing on an arc turning left of the motion: the yaw turns the same way as the motion.
    b.arc(1.0, kPi / 2, Gear::Reverse, PieceKind::Turn, SpeedClass::Reverse);
    QVERIFY(near(b.position(), {-4, -1}));
    QVERIFY(std::abs(wrapAngle(b.heading() - kPi / 2)) < kEps);
    QCOMPARE(gearChanges(b.pieces()), 0);
    const Continuity c = continuity(b.pieces());
    QVERIFY(c.maxPositionGap < kEps && c.maxHeadingGap < kEps);
}

void TestGeometry::placementMirrorsTurns()
{
    PathBuilder b({0, 0}, 0.0);
    b.straight(1.0, Gear::Forward, PieceKind::Turn, SpeedClass::Straight);
    b.arc(1.0, kPi, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    Placement placement {{10, 5}, kPi / 2, true};
    const auto placed = furrow::placed(b.pieces(), placement);
    QVERIFY(near(placed[0].start, {10, 5}));
    QVERIFY(near(placed[0].end(), {10, 6}));
    // Mirrored: the left U becomes a right U, ending 2 m to the +x side after rotation.
    QVERIFY(near(placed[1].end(), {12, 6}));
    const Continuity c = continuity(placed);
    QVERIFY(c.maxPositionGap < kEps && c.maxHeadingGap < kEps);
}

void TestGeometry::offsetSquare()
{
    const ConvexPolygon square = makeConvexPolygon({{0, 0}, {100, 0}, {100, 100}, {0, 100}});
    QCOMPARE(square.size(), std::size_t(4));
    const ConvexPolygon inner = offsetInward(square, 10.0);
    QCOMPARE(inner.size(), std::size_t(4));
    QVERIFY(std::abs(inner.area() - 6400.0) < 1e-6);
    for (std::size_t i = 0; i < inner.size(); ++i) {
        // Each edge keeps the field edge it follows, 10 m inside it.
        const int source = inner.edgeSource[i];
        QVERIFY(std::abs(square.edgeDistance(std::size_t(source), inner.vertex(i)) - 10.0) < 1e-9);
        QVERIFY(std::abs(square.edgeDistance(std::size_t(source), inner.vertex(i + 1)) - 10.0) < 1e-9);
    }
    QVERIFY(offsetInward(square, 50.0).empty());
    QVERIFY(offsetInward(square, 60.0).empty());
}

void TestGeometry::offsetDropsVanishingEdges()
{
    // A square with a 2.83 m chamfer (exterior angles 45 degrees): it shrinks by
    // 2 d tan(22.5 degrees) and is gone at 4 m.
    const ConvexPolygon cut = makeConvexPolygon({{0, 0}, {98, 0}, {100, 2}, {100, 100}, {0, 100}});
    QCOMPARE(cut.size(), std::size_t(5));
    QCOMPARE(offsetInward(cut, 3.0).size(), std::size_t(5));
    const ConvexPolygon inner = offsetInward(cut, 4.0);
    QCOMPARE(inner.size(), std::size_t(4));
    for (int source : inner.edgeSource)
        QVERIFY(source != 1);
    for (const Vec2 &v : inner.vertices)
        QVERIFY(std::abs(cut.insideMargin(v) - 4.0) < 1e-9);
}

void TestGeometry::spanAtY()
{
    const ConvexPolygon triangle = makeConvexPolygon({{0, 0}, {10, 0}, {0, 10}});
    const auto span = triangle.spanAtY(4.0);
    QVERIFY(span);
    QVERIFY(std::abs(span->first - 0.0) < kEps && std::abs(span->second - 6.0) < kEps);
    QVERIFY(!triangle.spanAtY(11.0));
    QVERIFY(!triangle.spanAtY(-0.5));
}

void TestGeometry::insideMarginOfArc()
{
    const ConvexPolygon square = makeConvexPolygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    // A half circle of radius 2 from (5,5) heading +x, turning left: reaches x = 7 and y = 9.
    PathBuilder b({5, 5}, 0.0);
    b.arc(2.0, kPi, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    QVERIFY(std::abs(insideMargin(square, b.pieces().front()) - 1.0) < 1e-9); // 10 - 9
    PathBuilder outside({8, 5}, 0.0);
    outside.arc(3.0, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    QVERIFY(std::abs(insideMargin(square, outside.pieces().front()) - (-1.0)) < 1e-9); // x reaches 11
}

void TestGeometry::dubinsReachesTheGoal()
{
    std::mt19937 random(20261214);
    std::uniform_real_distribution<double> coordinate(-30, 30), angle(-kPi, kPi), radius(0.5, 8);
    for (int i = 0; i < 500; ++i) {
        const Vec2 from(coordinate(random), coordinate(random));
        const Vec2 to(coordinate(random), coordinate(random));
        const double h0 = angle(random), h1 = angle(random), r = radius(random);
        const auto candidates = dubinsCandidates(from, h0, to, h1, r, PieceKind::Transit, SpeedClass::Turning,
                                                 SpeedClass::Turning);
        QVERIFY2(!candidates.empty(), "some Dubins word always exists");
        const double straightLine = (to - from).norm();
        for (const auto &pieces : candidates) {
            QVERIFY(near(pieces.front().start, from, 1e-9));
            QVERIFY(near(pieces.back().end(), to, 1e-5 * std::max(1.0, straightLine)));
            const Continuity c = continuity(pieces);
            QVERIFY(c.maxPositionGap < 1e-9 && c.maxHeadingGap < 1e-9);
            for (const PathPiece &p : pieces)
                QVERIFY(std::abs(p.curvature) <= 1.0 / r + 1e-12);
            QVERIFY(totalLength(pieces) >= straightLine - 1e-9);
        }
    }
}

void TestGeometry::dubinsStraightAhead()
{
    const auto best = shortestDubins({0, 0}, 0.3, {10 * std::cos(0.3), 10 * std::sin(0.3)}, 0.3, 2.0,
                                     PieceKind::Transit, SpeedClass::Turning, SpeedClass::Turning, {});
    QVERIFY(best);
    QVERIFY(std::abs(totalLength(*best) - 10.0) < 1e-9);
}

QTEST_APPLESS_MAIN(TestGeometry)
#include "test_geometry.moc"
