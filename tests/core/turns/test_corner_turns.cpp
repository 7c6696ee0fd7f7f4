// SPDX-License-Identifier: GPL-3.0-or-later
// Corner turns of continuous plowing against Shieh (1993): L = R phi, alpha = 2t + (2 pi - phi) R,
// delta = 2t + R phi with reversing, the outer-corner sequence of Fig. 1; t = R tan(phi/2).
#include "core/turns/turn_invariants.h"
#include "model/machine.h"
#include "model/presets.h"
#include "turns/corner_turns.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::TurnType)

namespace {

constexpr double kMillimetre = 1e-3; // [m]

Turn build(TurnType type, const Machine &m, double phi, TurnSide side = TurnSide::Left)
{
    const auto turn = cornerTurn(type, m, phi, side);
    if (!turn)
        qFatal("%s not built", name(type));
    return *turn;
}

} // namespace

class TestCornerTurns : public QObject {
    Q_OBJECT

private slots:
    void shiehReferenceValues_data();
    void shiehReferenceValues();
    void outerCornerTime();
    void formulas_data();
    void formulas();
    void alphaNeedsShiehsRoom();
    void negativeAngleMirrors();
    void badAngles();
};

void TestCornerTurns::shiehReferenceValues_data()
{
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<double>("lengthMm");
    QTest::addColumn<double>("reverseMm");
    QTest::addColumn<int>("shifts");
    // shieh-1993.md: 90-degree corners with R = 1400 mm; the outer corner with the Shieh
    // preset (implement 3000 mm, implement-to-tractor 600 mm).
    QTest::newRow("L") << TurnType::L << 2199.0 << 0.0 << 0;
    QTest::newRow("alpha") << TurnType::Alpha << 9397.0 << 0.0 << 0;
    QTest::newRow("delta") << TurnType::Delta << 4999.0 << 2199.0 << 2;
    QTest::newRow("outer corner") << TurnType::OuterCorner << 6799.0 << 3700.0 << 4;
}

void TestCornerTurns::shiehReferenceValues()
{
    QFETCH(TurnType, type);
    QFETCH(double, lengthMm);
    QFETCH(double, reverseMm);
    QFETCH(int, shifts);
    const Machine m = shiehPreset().machine;
    const Turn turn = build(type, m, kPi / 2);
    QVERIFY2(std::abs(turn.length / kMillimetre - lengthMm) <= 0.5, qPrintable(QString::number(turn.length / kMillimetre)));
    QVERIFY2(std::abs(turn.reverseLength / kMillimetre - reverseMm) <= 0.5, qPrintable(QString::number(turn.reverseLength)));
    QCOMPARE(turn.gearShifts, shifts);
    const auto [start, end] = test::cornerPoses(type, kPi / 2, TurnSide::Left, m.turningRadius);
    const QString failure = test::invariantFailure(turn, m, start, end);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
}

void TestCornerTurns::outerCornerTime()
{
    // shieh-1993.md: about 32.6 s at 90 degrees: reverses at 500 mm/s, the fillet and the
    // re-entry straight at the turning speed 600 mm/s, four gear shifts of 5 s.
    const Machine m = shiehPreset().machine;
    const Turn turn = build(TurnType::OuterCorner, m, kPi / 2);
    QVERIFY2(std::abs(turn.time - 32.6) < 0.05, qPrintable(QString::number(turn.time)));
    const double time = 3.7 / 0.5 + (1.4 * kPi / 2) / 0.6 + 0.9 / 0.6 + 4 * 5.0;
    QVERIFY(std::abs(turn.time - time) < 1e-9);
    QCOMPARE(turn.pieces.back().speed, SpeedClass::Turning);
}

void TestCornerTurns::formulas_data()
{
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<double>("phiDeg");
    QTest::addColumn<double>("R");
    for (const TurnType type : {TurnType::L, TurnType::Alpha, TurnType::Delta, TurnType::OuterCorner})
        for (const double phi : {5.0, 30.0, 60.0, 90.0, 120.0, 150.0, 175.0})
            for (const double R : {1.4, 3.7})
                QTest::addRow("%s %g deg R %g", name(type), phi, R) << type << phi << R;
}

void TestCornerTurns::formulas()
{
    QFETCH(TurnType, type);
    QFETCH(double, phiDeg);
    QFETCH(double, R);
    Machine m = shiehPreset().machine;
    m.turningRadius = R;
    const double phi = radians(phiDeg);
    const double t = R * std::tan(phi / 2);
    const Turn turn = build(type, m, phi);
    const double e = (0.5 * m.implementWidth - m.implementOffset) / std::sin(phi);
    double length = 0.0, reverse = 0.0, cut = 0.0;
    double time = 0.0;
    switch (type) {
    case TurnType::L:
        length = R * phi;
        cut = t;
        time = R * phi / m.turningSpeed;
        break;
    case TurnType::Alpha: // straights booked as net, at the forward (working) speed
        length = 2 * t + (kTwoPi - phi) * R;
        time = 2 * t / m.forwardSpeed + (kTwoPi - phi) * R / m.turningSpeed;
        break;
    case TurnType::Delta:
        length = 2 * t + R * phi;
        reverse = R * phi;
        time = 2 * t / m.forwardSpeed + R * phi / m.reverseSpeed + 2 * m.gearShiftTime;
        break;
    case TurnType::OuterCorner:
        length = t + R * phi + (t + e) + e;
        reverse = 2 * t + e;
        time = (2 * t + e) / m.reverseSpeed + R * phi / m.turningSpeed + e / m.turningSpeed + 4 * m.gearShiftTime;
        break;
    default:
        QFAIL("not a corner turn");
    }
    QVERIFY2(std::abs(turn.length - length) < 1e-9, qPrintable(QString::number(turn.length - length)));
    QVERIFY(std::abs(turn.reverseLength - reverse) < 1e-9);
    QVERIFY(std::abs(turn.time - time) < 1e-9);
    QCOMPARE(turn.entryCut, cut);
    QCOMPARE(turn.exitCut, cut);
    const auto [start, end] = test::cornerPoses(type, phi, TurnSide::Left, R);
    const QString failure = test::invariantFailure(turn, m, start, end);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    const Turn right = build(type, m, phi, TurnSide::Right);
    QCOMPARE(right.side, TurnSide::Right);
    QVERIFY(std::abs(right.length - length) < 1e-9);
    const auto [rightStart, rightEnd] = test::cornerPoses(type, phi, TurnSide::Right, R);
    const QString rightFailure = test::invariantFailure(right, m, rightStart, rightEnd);
    QVERIFY2(rightFailure.isEmpty(), qPrintable(rightFailure));
}

void TestCornerTurns::alphaNeedsShiehsRoom()
{
    // Shieh (1993), rule 3: the alpha turn needs 2R + max(implement/2, tractor/2) beyond the
    // program paths before and after the corner, at any corner.
    Machine m = shiehPreset().machine;
    for (const double tractorWidth : {1.0, 4.0}) {
        m.tractorWidth = tractorWidth;
        for (const double phi : {20.0, 45.0, 90.0, 135.0, 170.0}) {
            const Turn turn = build(TurnType::Alpha, m, radians(phi));
            const double room = 2 * m.turningRadius + std::max(0.5 * m.implementWidth, 0.5 * m.tractorWidth);
            QVERIFY2(std::abs(turn.headlandDepth - room) < 1e-9, qPrintable(QString::number(turn.headlandDepth)));
        }
    }
    // The L fillet stays inside: only the half width (here the 4 m tractor's) reaches beyond
    // the program lines.
    m.tractorWidth = 4.0;
    QVERIFY(std::abs(build(TurnType::L, m, kPi / 2).headlandDepth - 2.0) < 1e-12);
}

void TestCornerTurns::negativeAngleMirrors()
{
    const Machine m = shiehPreset().machine;
    for (const TurnType type : {TurnType::L, TurnType::Alpha, TurnType::Delta, TurnType::OuterCorner}) {
        const Turn negative = build(type, m, -radians(70), TurnSide::Left);
        const Turn right = build(type, m, radians(70), TurnSide::Right);
        QCOMPARE(negative.side, TurnSide::Right);
        QCOMPARE(negative.pieces.size(), right.pieces.size());
        for (std::size_t i = 0; i < right.pieces.size(); ++i)
            QVERIFY((negative.pieces[i].start - right.pieces[i].start).norm() < 1e-12);
        QCOMPARE(negative.length, right.length);
    }
}

void TestCornerTurns::badAngles()
{
    const Machine m = shiehPreset().machine;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const double phi : {0.0, kPi, -kPi, radians(200.0), nan, std::numeric_limits<double>::infinity()}) {
        const auto turn = cornerTurn(TurnType::Alpha, m, phi, TurnSide::Left);
        QVERIFY(!turn.ok());
        QCOMPARE(turn.error().code, ProblemCode::AngleOutOfRange);
        QCOMPARE(turn.error().subject, std::string("exterior_angle_deg"));
        QCOMPARE(turn.error().values.at(1), 180.0);
        QCOMPARE(turn.error().values.at(2), 0.0); // 180 degrees itself is not allowed
    }
    // A corner builder asked for a pass-end turn says so.
    const auto wrong = cornerTurn(TurnType::U, m, kPi / 2, TurnSide::Left);
    QVERIFY(!wrong.ok());
    QCOMPARE(wrong.error().code, ProblemCode::TurnWrongFamily);
}

QTEST_GUILESS_MAIN(TestCornerTurns)
#include "test_corner_turns.moc"
