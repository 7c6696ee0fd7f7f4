// SPDX-License-Identifier: GPL-3.0-or-later
// The corner turn that carries a trailed implement to the swath's corner (issue 9, part 1):
// what it must reach, and the turn built: forward only, continuous, within the turning
// radius, working on the straights past and before the corner, lifted in between; outwards an
// alpha turn with a longer overshoot, a keyhole inwards where outwards is refused.
#include "turns/overshoot_corner.h"

#include <QTest>

#include <cmath>

using namespace furrow;

namespace {

constexpr double kMillimetre = 1e-3; // [m]

Machine trailedMachine()
{
    Machine m;
    m.implementWidth = 6.0;
    m.passSpacing = 6.0;
    m.turningRadius = 5.0;
    m.hitch = Hitch::Trailed;
    m.kinematicLength = 3.0;
    return m;
}

double sweepOf(const Turn &turn)
{
    double sweep = 0.0;
    for (const PathPiece &piece : turn.pieces)
        sweep += piece.sweep();
    return sweep;
}

} // namespace

class TestOvershootCorner : public QObject {
    Q_OBJECT

private slots:
    void reachOfTrailedAndMounted();
    void outwardsIsALongerAlpha();
    void inwardsIsAKeyhole();
    void cutsWhereTheCornerIsOutOfReach();
    void refusedWhenNothingFits();
};

void TestOvershootCorner::reachOfTrailedAndMounted()
{
    const double phi = kPi / 2.0;
    Machine m = trailedMachine();
    // (B/2) tan(phi/2) = 3 m to the swath's corner, l_a = 3 m behind; 1.5 l_a more on the way out.
    const CornerReach trailed = cornerReach(m, phi, 1.5);
    QCOMPARE_LE(std::abs(trailed.beyond - 6.0), 1e-9);
    QCOMPARE_LE(std::abs(trailed.before - 10.5), 1e-9);
    m.hitch = Hitch::Mounted;
    m.implementOffset = 0.6;
    const CornerReach mounted = cornerReach(m, phi, 1.5);
    QCOMPARE_LE(std::abs(mounted.beyond - 3.6), 1e-9);
    QCOMPARE_LE(std::abs(mounted.before - 3.6), 1e-9);
}

void TestOvershootCorner::outwardsIsALongerAlpha()
{
    const Machine m = trailedMachine();
    const double phi = kPi / 2.0;
    const Vec2 vertex(10.0, 20.0);
    const auto turn = overshootCornerTurn(m, vertex, 0.0, phi, 6.0, 10.5, nullptr);
    QVERIFY(turn);
    QCOMPARE(turn->type, TurnType::Alpha);
    // Clockwise by 2 pi - phi, as Shieh's alpha turn's loop.
    QCOMPARE_LE(std::abs(sweepOf(*turn) + (kTwoPi - phi)), 1e-9);
    const PathPiece &first = turn->pieces.front();
    const PathPiece &last = turn->pieces.back();
    QCOMPARE_LE((first.start - vertex).norm(), kMillimetre);
    QCOMPARE(first.speed, SpeedClass::Working);
    QCOMPARE_LE(std::abs(first.length - 6.0), kMillimetre);
    QCOMPARE(last.speed, SpeedClass::Working);
    QCOMPARE_LE(std::abs(last.length - 10.5), kMillimetre);
    QCOMPARE_LE((last.end() - vertex).norm(), kMillimetre);
    QCOMPARE_LE(std::abs(wrapAngle(last.endHeading() - phi)), 1e-9);
    const Continuity c = continuity(turn->pieces);
    QCOMPARE_LE(c.maxPositionGap, 1e-6);
    QCOMPARE_LE(c.maxHeadingGap, 1e-6);
    for (std::size_t k = 0; k < turn->pieces.size(); ++k) {
        const PathPiece &piece = turn->pieces[k];
        QCOMPARE(piece.gear, Gear::Forward);
        QCOMPARE_LE(std::abs(piece.curvature), 1.0 / m.turningRadius + 1e-12);
        if (k > 0 && k + 1 < turn->pieces.size())
            QVERIFY(piece.speed != SpeedClass::Working); // lifted between
    }
    // Longer than Shieh's alpha turn, 2t + (2 pi - phi) R with t = R tan(phi/2).
    QVERIFY(turn->length > 2.0 * m.turningRadius + (kTwoPi - phi) * m.turningRadius);
    QVERIFY(turn->time > 0.0);
    QCOMPARE(turn->entryCut, 0.0);
    QCOMPARE(turn->exitCut, 0.0);
}

void TestOvershootCorner::inwardsIsAKeyhole()
{
    const Machine m = trailedMachine();
    const double phi = kPi / 2.0;
    // A loop's corner 8 m from both edges of a square field corner at (8, -8): the field is
    // y >= -8 and x <= 8, so the alpha turn's loop outwards (2R = 10 m deep) does not fit.
    constexpr double kEdge = 8.0; // [m]
    const auto inside = [&](const std::vector<PathPiece> &pieces) {
        for (const PathPiece &piece : pieces)
            for (double s : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                const Vec2 p = piece.pointAt(s * piece.length);
                if (p.y() < -kEdge - kMillimetre || p.x() > kEdge + kMillimetre)
                    return false;
            }
        return true;
    };
    const auto turn = overshootCornerTurn(m, Vec2(0.0, 0.0), 0.0, phi, 2.0, 2.0, inside);
    QVERIFY(turn);
    QCOMPARE(turn->type, TurnType::Keyhole);
    QVERIFY(sweepOf(*turn) > 0.0); // anticlockwise: a loop inwards, over land still to be worked
    QVERIFY(inside(turn->pieces));
    QCOMPARE_LE(turn->pieces.back().end().norm(), kMillimetre);
}

void TestOvershootCorner::cutsWhereTheCornerIsOutOfReach()
{
    const Machine m = trailedMachine();
    const double phi = kPi / 2.0;
    const auto turn = overshootCornerTurn(m, Vec2(0.0, 0.0), 0.0, phi, -4.0, -3.0, nullptr);
    QVERIFY(turn);
    QCOMPARE_LE(std::abs(turn->entryCut - 4.0), 1e-12);
    QCOMPARE_LE(std::abs(turn->exitCut - 3.0), 1e-12);
    // It leaves the incoming edge 4 m before the corner and joins the next 3 m after it.
    QCOMPARE_LE((turn->pieces.front().start - Vec2(-4.0, 0.0)).norm(), kMillimetre);
    QCOMPARE_LE((turn->pieces.back().end() - Vec2(0.0, 3.0)).norm(), kMillimetre);
    for (const PathPiece &piece : turn->pieces)
        QVERIFY(piece.speed != SpeedClass::Working);
}

void TestOvershootCorner::refusedWhenNothingFits()
{
    const auto none = overshootCornerTurn(trailedMachine(), Vec2(0.0, 0.0), 0.0, kPi / 2.0, 6.0, 10.5,
                                          [](const std::vector<PathPiece> &) { return false; });
    QVERIFY(!none);
}

QTEST_APPLESS_MAIN(TestOvershootCorner)
#include "test_overshoot_corner.moc"
