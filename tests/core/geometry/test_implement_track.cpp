// SPDX-License-Identifier: GPL-3.0-or-later
// The implement's track (core/geometry/implement_track.h) against the closed forms of
// ../shared/docs/trailed-kinematics.md and an independent pursuit integration.
#include "geometry/implement_track.h"

#include <QTest>

#include <cmath>

using namespace furrow;

namespace {

constexpr double kKinematicLength = 3.0; // [m] l_a
constexpr double kWidth = 3.0;           // [m]

Machine trailedMachine(double la = kKinematicLength)
{
    Machine m;
    m.hitch = Hitch::Trailed;
    m.kinematicLength = la;
    m.implementWidth = kWidth;
    return m;
}

PathPiece straightPiece(Vec2 start, double heading, double length, SpeedClass speed = SpeedClass::Working)
{
    PathPiece p;
    p.start = start;
    p.heading = heading;
    p.length = length;
    p.kind = speed == SpeedClass::Working ? PieceKind::Work : PieceKind::Turn;
    p.speed = speed;
    return p;
}

PathPiece arcPiece(Vec2 start, double heading, double radius, double angle)
{
    PathBuilder b(start, heading);
    b.arc(radius, angle, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    return b.pieces().front();
}

// The doc's "follow" form Q <- P - l_a (P - Q)/|P - Q| in steps of `step` metres of P: an
// integration of the same tractrix independent of the one under test.
Vec2 pursue(const std::vector<PathPiece> &pieces, double la, double step)
{
    Vec2 q = pieces.front().start - la * unitVector(pieces.front().heading);
    for (const PathPiece &piece : pieces) {
        const int n = std::max(1, int(std::ceil(piece.length / step)));
        for (int k = 1; k <= n; ++k) {
            const Vec2 p = piece.pointAt(piece.length * k / n);
            q = p - la * (p - q).normalized();
        }
    }
    return q;
}

bool finite(const ImplementPose &pose)
{
    return std::isfinite(pose.centre.x()) && std::isfinite(pose.centre.y()) && std::isfinite(pose.heading);
}

} // namespace

class TestImplementTrack : public QObject {
    Q_OBJECT

private slots:
    void straightRunDecaysAfterMisalignment();
    void arcSettlesOnInnerCircle_data();
    void arcSettlesOnInnerCircle();
    void tighterThanKinematicLengthJackKnifes();
    void drawbarKeepsItsLengthAndNoSideSlip();
    void matchesPursuitIntegration();
    void stepsAreFineEnough();
    void arcHitchAngleIsExactWhateverTheStep_data();
    void arcHitchAngleIsExactWhateverTheStep();
    void shortDrawbarTakesFewSamples();
    void mountedIsRigid();
    void reverseHoldsImplementStraight();
};

void TestImplementTrack::straightRunDecaysAfterMisalignment()
{
    // Aligned on a run east, then the path's heading steps by 60 degrees: the implement keeps
    // its heading, so the next run starts with phi0 = 60 degrees.
    const double phi0 = radians(60.0);
    const std::vector<PathPiece> path {straightPiece({0, 0}, 0.0, 10.0),
                                       straightPiece({10, 0}, phi0, 8.0 * kKinematicLength)};
    const auto track = implementTrack(path, trailedMachine(), 0.0);
    int checked = 0;
    for (const ImplementPose &pose : track) {
        if (pose.piece != 1)
            continue;
        const double s = pose.s - 10.0;
        const double expected = 2.0 * std::atan(std::tan(0.5 * phi0) * std::exp(-s / kKinematicLength));
        QVERIFY2(std::abs(pose.hitchAngle() - expected) < 1e-9,
                 qPrintable(QString("s %1: phi %2, expected %3").arg(s).arg(pose.hitchAngle()).arg(expected)));
        ++checked;
    }
    QVERIFY(checked > 70);
    // The doc's figures: about 5 degrees after 2.5 l_a, 1 degree after 4 l_a (5.4 and 1.2).
    auto phiAt = [&](double s) {
        for (const ImplementPose &pose : track)
            if (pose.piece == 1 && pose.s - 10.0 >= s - 1e-9)
                return degrees(pose.hitchAngle());
        return -1.0;
    };
    QVERIFY(std::abs(phiAt(2.5 * kKinematicLength) - 5.0) < 0.5);
    QVERIFY(std::abs(phiAt(4.0 * kKinematicLength) - 1.0) < 0.5);
}

void TestImplementTrack::arcSettlesOnInnerCircle_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("sign");
    QTest::newRow("R 5 left") << 5.0 << 1.0;   // the doc's example: 1 m inside
    QTest::newRow("R 5 right") << 5.0 << -1.0;
    QTest::newRow("R 3.7 left") << 3.7 << 1.0; // Trendafilov's worked example
    QTest::newRow("R 20 right") << 20.0 << -1.0;
}

void TestImplementTrack::arcSettlesOnInnerCircle()
{
    QFETCH(double, radius);
    QFETCH(double, sign);
    // Four full circles: the hitch angle settles within e^-15 (rate cos(phi*) / l_a).
    const PathPiece arc = arcPiece({0, 0}, 0.0, radius, sign * 8.0 * kPi);
    const Vec2 centre = Vec2(0, 0) + sign * radius * Vec2(0, 1);
    const auto track = implementTrack({arc}, trailedMachine(), 0.0);
    const ImplementPose &last = track.back();
    const double expected = std::sqrt(radius * radius - kKinematicLength * kKinematicLength);
    QVERIFY2(std::abs((last.centre - centre).norm() - expected) < 1e-6,
             qPrintable(QString("radius %1, expected %2").arg((last.centre - centre).norm()).arg(expected)));
    QVERIFY(std::abs(last.hitchAngle() - sign * std::asin(kKinematicLength / radius)) < 1e-6);
    QVERIFY(!last.jackKnifed);
}

void TestImplementTrack::tighterThanKinematicLengthJackKnifes()
{
    // R < l_a: the hitch angle reaches the drawbar's stop, is held there and flagged.
    const auto tight = implementTrack({arcPiece({0, 0}, 0.0, 2.0, 4.0 * kPi)}, trailedMachine(), 0.0);
    for (const ImplementPose &pose : tight) {
        QVERIFY(finite(pose));
        QVERIFY(std::abs(pose.hitchAngle()) <= kMaximumHitchAngle + 1e-12);
    }
    QVERIFY(tight.back().jackKnifed);
    QVERIFY(std::abs(tight.back().hitchAngle() - kMaximumHitchAngle) < 1e-12);
    QVERIFY(!tight.front().jackKnifed);
    // A straight after it lets the implement swing in again.
    const PathPiece arc = arcPiece({0, 0}, 0.0, 2.0, 4.0 * kPi);
    const auto after = implementTrack({arc, straightPiece(arc.end(), arc.endHeading(), 30.0)}, trailedMachine(), 0.0);
    QVERIFY(!after.back().jackKnifed);
    QVERIFY(std::abs(after.back().hitchAngle()) < radians(0.1));
    // R = l_a: phi creeps towards 90 degrees, the implement towards the arc's centre; no NaN.
    const auto limit = implementTrack({arcPiece({0, 0}, 0.0, kKinematicLength, 20.0 * kPi)}, trailedMachine(), 0.0);
    for (const ImplementPose &pose : limit)
        QVERIFY(finite(pose));
    QVERIFY((limit.back().centre - Vec2(0, kKinematicLength)).norm() < 0.1 * kKinematicLength);
}

void TestImplementTrack::drawbarKeepsItsLengthAndNoSideSlip()
{
    PathBuilder b({0, 0}, 0.3);
    b.straight(5.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    b.arc(4.0, radians(200.0), Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.arc(6.0, -radians(120.0), Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.straight(12.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    // 10 cm samples: the chord's error against the mean heading is second order in the step.
    const auto track = implementTrack(b.pieces(), trailedMachine(), 0.1);
    for (std::size_t i = 0; i < track.size(); ++i) {
        QVERIFY(std::abs((track[i].hitch - track[i].centre).norm() - kKinematicLength) < 1e-12);
        if (i == 0 || (track[i].centre - track[i - 1].centre).norm() < 1e-9)
            continue;
        // Q moves along its own heading: the chord's direction is within the heading's change.
        const Vec2 chord = (track[i].centre - track[i - 1].centre).normalized();
        const double middle = track[i - 1].heading + 0.5 * wrapAngle(track[i].heading - track[i - 1].heading);
        QVERIFY2(std::abs(cross(unitVector(middle), chord)) < 1e-3,
                 qPrintable(QString("sample %1 piece %2: %3").arg(i).arg(track[i].piece).arg(cross(unitVector(middle), chord))));
    }
}

void TestImplementTrack::matchesPursuitIntegration()
{
    // A U turn of a trailed unit and the pass after it, against 1 mm pursuit steps.
    PathBuilder b({0, 0}, 0.0);
    b.straight(20.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    b.arc(5.0, kPi, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.straight(4.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    const auto track = implementTrack(b.pieces(), trailedMachine(), 0.0);
    const Vec2 reference = pursue(b.pieces(), kKinematicLength, 1e-3);
    QVERIFY2((track.back().centre - reference).norm() < 2e-3,
             qPrintable(QString("%1 m apart").arg((track.back().centre - reference).norm())));
    // After the U turn the implement is still swinging in: not yet on the pass's line.
    QVERIFY(std::abs(track.back().hitchAngle()) > radians(5.0));
}

void TestImplementTrack::stepsAreFineEnough()
{
    PathBuilder b({0, 0}, 0.0);
    b.straight(10.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    b.arc(5.0, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    const auto track = implementTrack(b.pieces(), trailedMachine(), 0.25);
    // Each piece gives its start and end; the samples in between are <= min(0.25, l_a / 10).
    QCOMPARE(track.front().s, 0.0);
    QCOMPARE(track.back().piece, 1);
    QVERIFY(std::abs(track.back().s - totalLength(b.pieces())) < 1e-9);
    for (std::size_t i = 1; i < track.size(); ++i) {
        const double gap = track[i].s - track[i - 1].s;
        QVERIFY(gap >= 0.0 && gap <= 0.25 + 1e-9);
        if (track[i].piece == 1 && track[i - 1].piece == 1) {
            // On the arc the outer edge's chord error stays within a centimetre.
            const double outer = 5.0 + 0.5 * kWidth;
            const double angle = gap / 5.0;
            QVERIFY(outer * (1.0 - std::cos(0.5 * angle)) <= 0.01 + 1e-9);
        }
    }
    QCOMPARE(track.front().working, true);
    QCOMPARE(track.back().working, false);
    // With a limit, l_a / 10 holds even where the implement is aligned: 10 m in 34 steps.
    const auto uniform = implementTrack({straightPiece({0, 0}, 0.0, 10.0)}, trailedMachine(), 1.0);
    QCOMPARE(int(uniform.size()), 1 + 34);
    // Without one, an aligned straight needs its ends only; swinging in, l_a / 10 again.
    const auto aligned = implementTrack({straightPiece({0, 0}, 0.0, 10.0)}, trailedMachine(), 0.0);
    QCOMPARE(int(aligned.size()), 2);
    const PathPiece quarter = arcPiece({0, 0}, 0.0, 5.0, kPi / 2);
    const auto swinging = implementTrack({quarter, straightPiece(quarter.end(), kPi / 2, 100.0)}, trailedMachine(), 0.0);
    int onStraight = 0;
    double lastGap = 0.0;
    for (std::size_t i = 1; i < swinging.size(); ++i) {
        if (swinging[i].piece != 1 || swinging[i - 1].piece != 1)
            continue;
        ++onStraight;
        lastGap = swinging[i].s - swinging[i - 1].s;
        if (i + 1 < swinging.size())
            QVERIFY(lastGap <= 0.1 * kKinematicLength + 1e-9);
    }
    QVERIFY(onStraight > 20 && onStraight < 200); // about 10 l_a of swinging in, then the end
    QVERIFY(lastGap > 50.0);
    QVERIFY(std::abs(swinging.back().hitchAngle()) < 1e-4 / kKinematicLength);
}

void TestImplementTrack::arcHitchAngleIsExactWhateverTheStep_data()
{
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("sign");
    QTest::addColumn<double>("kinematicLength");
    // R > l_a settles, R = l_a creeps towards 90 degrees, R < l_a reaches the stop.
    QTest::newRow("R 5 l_a 3 left") << 5.0 << 1.0 << 3.0;
    QTest::newRow("R 5 l_a 3 right") << 5.0 << -1.0 << 3.0;
    QTest::newRow("R 3 l_a 3") << 3.0 << 1.0 << 3.0;
    QTest::newRow("R 4 l_a 6 right") << 4.0 << -1.0 << 6.0;
    QTest::newRow("R 2 l_a 0.05") << 2.0 << 1.0 << 0.05;
}

void TestImplementTrack::arcHitchAngleIsExactWhateverTheStep()
{
    QFETCH(double, radius);
    QFETCH(double, sign);
    QFETCH(double, kinematicLength);
    // The arc starts with the implement 40 degrees off (the path's heading steps there), the
    // other way from the turn, so that the hitch angle crosses zero on its way.
    const double start = -sign * radians(40.0);
    const PathPiece arc = arcPiece({6, 0}, start, radius, sign * kPi / 3);
    const std::vector<PathPiece> path {straightPiece({0, 0}, 0.0, 6.0), arc};
    const Machine m = trailedMachine(kinematicLength);
    // Against the pursuit, an integration of its own, at steps of l_a / 500.
    const Vec2 reference = pursue(path, kinematicLength, kinematicLength / 500.0);
    const auto fine = implementTrack(path, m, 0.0);
    QVERIFY2((fine.back().centre - reference).norm() < 1e-3 * kinematicLength,
             qPrintable(QString("%1 m from the pursuit").arg((fine.back().centre - reference).norm())));
    // Each sample's hitch angle is the exact solution from the one before, so the angle at the
    // arc's end does not depend on how many samples lie between.
    const auto uniform = implementTrack(path, m, 0.01);
    QVERIFY(uniform.size() > 2 * fine.size());
    QVERIFY2(std::abs(fine.back().hitchAngle() - uniform.back().hitchAngle()) < 1e-9,
             qPrintable(QString("%1 against %2").arg(fine.back().hitchAngle()).arg(uniform.back().hitchAngle())));
    for (const ImplementPose &pose : uniform) {
        QVERIFY(finite(pose));
        QVERIFY(std::abs(pose.hitchAngle()) <= kMaximumHitchAngle + 1e-12);
    }
}

void TestImplementTrack::shortDrawbarTakesFewSamples()
{
    // A drawbar of 1 mm (valid, if odd): the implement follows the tractor's yaw within
    // l_a / R, so it is sampled as finely as the arcs' chords and 0.1 m need, not every
    // tenth of a millimetre (two million samples here).
    const double la = 1e-3;
    PathBuilder b({0, 0}, 0.0);
    b.straight(100.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    b.arc(10.0, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.straight(100.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    const auto track = implementTrack(b.pieces(), trailedMachine(la), 0.0);
    QVERIFY2(track.size() < 300, qPrintable(QString("%1 samples").arg(track.size())));
    for (const ImplementPose &pose : track) {
        QVERIFY(finite(pose));
        if (pose.piece == 1 && pose.s > 100.5)
            QVERIFY(std::abs(pose.hitchAngle() - std::asin(la / 10.0)) < 1e-9);
    }
    QVERIFY(std::abs(track.back().hitchAngle()) < 1e-9);
    QVERIFY((track.back().centre - (b.pieces().back().end() - la * Vec2(0, 1))).norm() < 1e-9);
}

void TestImplementTrack::mountedIsRigid()
{
    Machine m;
    m.hitch = Hitch::Mounted;
    m.implementOffset = 0.6;
    m.kinematicLength = 3.0; // ignored when mounted
    PathBuilder b({1, 2}, 0.5);
    b.straight(7.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    b.arc(1.4, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.straight(3.0, Gear::Reverse, PieceKind::Turn, SpeedClass::Reverse);
    b.arc(1.4, -kPi / 3, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    const auto track = implementTrack(b.pieces(), m, 0.0);
    // A straight needs no samples but its ends when nothing limits the step.
    QCOMPARE(track[1].piece, 0);
    QCOMPARE(track[2].piece, 1);
    for (const ImplementPose &pose : track) {
        QCOMPARE(pose.centre, pose.hitch);
        QCOMPARE(pose.heading, pose.tractorHeading);
        QVERIFY(((pose.tractorRear - pose.hitch) - 0.6 * unitVector(pose.tractorHeading)).norm() < 1e-12);
        const WidthSegment segment = widthSegment(pose, 1.5);
        QVERIFY(std::abs((segment.left - segment.right).norm() - 3.0) < 1e-12);
        QVERIFY(std::abs((segment.left - pose.centre).dot(unitVector(pose.heading))) < 1e-12);
        QVERIFY(cross(unitVector(pose.heading), segment.left - pose.centre) > 0.0);
    }
}

void TestImplementTrack::reverseHoldsImplementStraight()
{
    PathBuilder b({0, 0}, 0.0);
    b.arc(5.0, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    b.straight(4.0, Gear::Reverse, PieceKind::Turn, SpeedClass::Reverse);
    b.straight(2.0, Gear::Forward, PieceKind::Turn, SpeedClass::Straight);
    const auto track = implementTrack(b.pieces(), trailedMachine(), 0.0);
    bool sawReverse = false;
    for (const ImplementPose &pose : track) {
        if (pose.piece == 1) {
            sawReverse = true;
            QVERIFY(std::abs(pose.hitchAngle()) < 1e-12);
            QVERIFY(((pose.hitch - pose.centre) - kKinematicLength * unitVector(pose.tractorHeading)).norm() < 1e-12);
        }
        if (pose.piece == 2)
            QVERIFY(std::abs(pose.hitchAngle()) < 1e-12); // straight ahead from aligned stays aligned
    }
    QVERIFY(sawReverse);
}

QTEST_GUILESS_MAIN(TestImplementTrack)
#include "test_implement_track.moc"
