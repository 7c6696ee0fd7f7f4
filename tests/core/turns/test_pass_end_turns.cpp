// SPDX-License-Identifier: GPL-3.0-or-later
// Pass-end turns of return plowing against Shieh (1993): U = pi R + s - 2R, the figure-8
// length, the reference values of the paper, feasibility, slanted headlands (rule 5).
#include "core/turns/turn_invariants.h"
#include "model/field.h"
#include "model/machine.h"
#include "model/presets.h"
#include "model/timing.h"
#include "turns/pass_end_turns.h"

#include <QTest>

#include <cmath>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::TurnType)

namespace {

constexpr double kMillimetre = 1e-3; // [m]

Machine shieh(double R, double s)
{
    Machine m = shiehPreset().machine;
    m.turningRadius = R;
    m.passSpacing = s;
    return m;
}

Turn build(TurnType type, const Machine &m, TurnSide side = TurnSide::Left, double offset = 0.0)
{
    const auto turn = passEndTurn(type, m, side, offset);
    if (!turn)
        qFatal("%s not built", name(type));
    return *turn;
}

QString invariantAt(const Turn &turn, const Machine &m, TurnSide side, double offset)
{
    const auto [start, end] = test::passEndPoses(m, side, offset);
    return test::invariantFailure(turn, m, start, end);
}

double halfWidth(const Machine &m) { return std::max(0.5 * m.implementWidth, 0.5 * m.tractorWidth); }

// Shieh (1993): figure-8 = R (pi + 4a), a = atan2(2h, 2R - s), h = sqrt(4R^2 - ((2R - s)/2)^2).
double figure8Length(double R, double s)
{
    const double h = std::sqrt(std::max(0.0, 4 * R * R - std::pow((2 * R - s) / 2, 2))); // 0 at s = 6R
    return R * (kPi + 4 * std::atan2(2 * h, 2 * R - s));
}

} // namespace

class TestPassEndTurns : public QObject {
    Q_OBJECT

private slots:
    void shiehReferenceValues_data();
    void shiehReferenceValues();
    void uTurn_data();
    void uTurn();
    void reverseTurn();
    void figure8Formula();
    void feasibility_data();
    void feasibility();
    void slantedHeadland_data();
    void slantedHeadland();
    void rightMirrorsLeft();
    void zoneSpacingWiderThanAMachine();
};

void TestPassEndTurns::shiehReferenceValues_data()
{
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<double>("R");
    QTest::addColumn<double>("s");
    QTest::addColumn<double>("lengthMm");
    QTest::addColumn<double>("reverseMm");
    QTest::addColumn<int>("shifts");
    // shieh-1993.md, turn geometry; mm as printed (rounded to the millimetre).
    QTest::newRow("U R1400 s3000") << TurnType::U << 1.4 << 3.0 << 4598.0 << 0.0 << 0;
    QTest::newRow("figure-8 R1400 s3000") << TurnType::Figure8 << 1.4 << 3.0 << 13395.0 << 0.0 << 0;
    QTest::newRow("reverse R1600 s3000") << TurnType::Reverse << 1.6 << 3.0 << 5227.0 << 200.0 << 2;
    QTest::newRow("omega R1600 s3000") << TurnType::Omega << 1.6 << 3.0 << 6631.0 << 0.0 << 0;
    QTest::newRow("figure-8 R1600 s3000") << TurnType::Figure8 << 1.6 << 3.0 << 14880.0 << 0.0 << 0;
}

void TestPassEndTurns::shiehReferenceValues()
{
    QFETCH(TurnType, type);
    QFETCH(double, R);
    QFETCH(double, s);
    QFETCH(double, lengthMm);
    QFETCH(double, reverseMm);
    QFETCH(int, shifts);
    const Machine m = shieh(R, s);
    const Turn turn = build(type, m);
    QVERIFY2(std::abs(turn.length / kMillimetre - lengthMm) <= 0.5, qPrintable(QString::number(turn.length / kMillimetre)));
    QVERIFY(std::abs(turn.reverseLength / kMillimetre - reverseMm) <= 0.5);
    QCOMPARE(turn.gearShifts, shifts);
    const QString failure = invariantAt(turn, m, TurnSide::Left, 0.0);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
}

void TestPassEndTurns::uTurn_data()
{
    QTest::addColumn<double>("R");
    QTest::addColumn<double>("s");
    for (const double R : {0.5, 1.4, 3.7, 8.0})
        for (const double factor : {2.0, 2.01, 2.5, 4.0, 10.0})
            QTest::addRow("R %g s %g R", R, factor) << R << factor * R;
}

void TestPassEndTurns::uTurn()
{
    QFETCH(double, R);
    QFETCH(double, s);
    Machine m = shieh(R, s);
    m.implementWidth = s;
    const Turn turn = build(TurnType::U, m);
    // Shieh (1993): U = pi R + s - 2R: quarter arc, straight s - 2R, quarter arc.
    QVERIFY(std::abs(turn.length - (kPi * R + s - 2 * R)) < 1e-9);
    QVERIFY(std::abs(turn.curvedLength - kPi * R) < 1e-9);
    QVERIFY(std::abs(turn.straightLength - (s - 2 * R)) < 1e-9);
    QCOMPARE(turn.reverseLength, 0.0);
    QCOMPARE(turn.gearShifts, 0);
    // It reaches R beyond the pass end, plus the machine's half width.
    QVERIFY(std::abs(turn.headlandDepth - (R + halfWidth(m))) < 1e-9);
    // Arcs at the curve speed, the middle straight at the straight speed.
    const double time = kPi * R / m.effectiveCurveSpeed() + (s - 2 * R) / m.effectiveStraightSpeed();
    QVERIFY(std::abs(turn.time - time) < 1e-9);
    const QString failure = invariantAt(turn, m, TurnSide::Left, 0.0);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
}

void TestPassEndTurns::reverseTurn()
{
    // Shieh (1993): pi R forward + (2R - s) reverse, 2 gear shifts; for s >= 2R the U turn.
    for (const double s : {0.4, 1.0, 2.0, 3.0, 3.19}) {
        const Machine m = shieh(1.6, s);
        const Turn turn = build(TurnType::Reverse, m);
        QVERIFY(std::abs(turn.curvedLength - kPi * 1.6) < 1e-9);
        QVERIFY(std::abs(turn.reverseLength - (3.2 - s)) < 1e-9);
        QCOMPARE(turn.gearShifts, 2);
        const double time = kPi * 1.6 / m.turningSpeed + (3.2 - s) / m.reverseSpeed + 2 * m.gearShiftTime;
        QVERIFY(std::abs(turn.time - time) < 1e-9);
        const QString failure = invariantAt(turn, m, TurnSide::Left, 0.0);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
    for (const double s : {3.2, 4.0, 7.0}) {
        const Machine m = shieh(1.6, s);
        const Turn reverse = build(TurnType::Reverse, m);
        const Turn u = build(TurnType::U, m);
        QCOMPARE(reverse.type, TurnType::Reverse);
        QCOMPARE(reverse.gearShifts, 0);
        QVERIFY(std::abs(reverse.length - u.length) < 1e-12);
        QVERIFY(std::abs(reverse.time - u.time) < 1e-12);
    }
}

void TestPassEndTurns::figure8Formula()
{
    // R (pi + 4a) for every spacing the head circle can reach, s <= 6R.
    for (const double R : {1.4, 1.6, 3.7})
        for (const double factor : {0.1, 0.5, 1.0, 2.0, 3.0, 5.0, 6.0}) {
            const double s = factor * R;
            const Machine m = shieh(R, s);
            const Turn turn = build(TurnType::Figure8, m);
            QVERIFY2(std::abs(turn.length - figure8Length(R, s)) < 1e-9, qPrintable(QStringLiteral("R %1 s %2").arg(R).arg(s)));
            QCOMPARE(turn.straightLength, 0.0);
            const QString failure = invariantAt(turn, m, TurnSide::Left, 0.0);
            QVERIFY2(failure.isEmpty(), qPrintable(failure));
        }
}

void TestPassEndTurns::feasibility_data()
{
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<double>("R");
    QTest::addColumn<double>("s");
    QTest::addColumn<bool>("feasible");
    QTest::addColumn<int>("code");
    QTest::addColumn<double>("limit");
    const int none = -1;
    const int wider = int(ProblemCode::TurnNeedsWiderSpacing);
    const int narrower = int(ProblemCode::TurnNeedsNarrowerSpacing);
    QTest::newRow("U s < 2R") << TurnType::U << 1.6 << 3.0 << false << wider << 3.2;
    QTest::newRow("U s = 2R") << TurnType::U << 1.5 << 3.0 << true << none << 0.0;
    QTest::newRow("omega s > 2R") << TurnType::Omega << 1.4 << 3.0 << false << narrower << 2.8;
    QTest::newRow("omega s = 2R") << TurnType::Omega << 1.5 << 3.0 << true << none << 0.0;
    QTest::newRow("omega s tiny") << TurnType::Omega << 5.0 << 0.01 << true << none << 0.0;
    QTest::newRow("figure-8 s > 6R") << TurnType::Figure8 << 0.4 << 3.0 << false << narrower << 2.4;
    QTest::newRow("figure-8 s = 6R") << TurnType::Figure8 << 0.5 << 3.0 << true << none << 0.0;
    QTest::newRow("reverse s tiny") << TurnType::Reverse << 5.0 << 0.01 << true << none << 0.0;
    QTest::newRow("reverse s wide") << TurnType::Reverse << 0.3 << 3.0 << true << none << 0.0;
}

void TestPassEndTurns::feasibility()
{
    QFETCH(TurnType, type);
    QFETCH(double, R);
    QFETCH(double, s);
    QFETCH(bool, feasible);
    QFETCH(int, code);
    QFETCH(double, limit);
    const Machine m = shieh(R, s);
    const auto turn = passEndTurn(type, m, TurnSide::Left);
    QCOMPARE(turn.ok(), feasible);
    if (feasible) {
        QVERIFY(std::isfinite(turn->length));
        const QString failure = invariantAt(*turn, m, TurnSide::Left, 0.0);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        return;
    }
    QCOMPARE(int(turn.error().code), code);
    QCOMPARE(turn.error().detail, std::string(name(type)));
    QCOMPARE(turn.error().values.size(), std::size_t(2));
    QCOMPARE(turn.error().values[0], s);
    QVERIFY(std::abs(turn.error().values[1] - limit) < 1e-12);
}

void TestPassEndTurns::slantedHeadland_data()
{
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<double>("R");
    QTest::addColumn<double>("offset");
    for (const TurnType type : {TurnType::U, TurnType::Reverse, TurnType::Figure8, TurnType::Omega})
        for (const double offset : {-4.0, -0.5, 0.3, 2.0, 25.0}) {
            const double R = type == TurnType::U ? 1.4 : 1.6; // U needs s >= 2R, omega s <= 2R
            QTest::addRow("%s offset %g", name(type), offset) << type << R << offset;
        }
}

void TestPassEndTurns::slantedHeadland()
{
    QFETCH(TurnType, type);
    QFETCH(double, R);
    QFETCH(double, offset);
    const Machine m = shieh(R, 3.0);
    const Turn square = build(type, m);
    for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
        const Turn turn = build(type, m, side, offset);
        // Rule 5: the shorter leg is extended by |offset|, the rest is the square turn.
        QVERIFY(std::abs(turn.length - (square.length + std::abs(offset))) < 1e-9);
        QVERIFY(std::abs(turn.straightLength - (square.straightLength + std::abs(offset))) < 1e-9);
        QVERIFY(std::abs(turn.curvedLength - square.curvedLength) < 1e-9);
        QVERIFY(std::abs(turn.time - (square.time + std::abs(offset) / m.effectiveStraightSpeed())) < 1e-9);
        // The depth beyond the farther pass end does not change.
        QVERIFY(std::abs(turn.headlandDepth - square.headlandDepth) < 1e-9);
        // The extension is on the worked pass when it is the shorter one, else on the next.
        const PathPiece &extension = offset > 0 ? turn.pieces.front() : turn.pieces.back();
        QVERIFY(!extension.isArc());
        QVERIFY(std::abs(extension.length - std::abs(offset)) < 1e-12);
        QCOMPARE(extension.gear, Gear::Forward);
        const QString failure = invariantAt(turn, m, side, offset);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
}

void TestPassEndTurns::rightMirrorsLeft()
{
    const Machine m = shieh(1.6, 3.0);
    for (const TurnType type : {TurnType::Reverse, TurnType::Figure8, TurnType::Omega}) {
        const Turn left = build(type, m, TurnSide::Left);
        const Turn right = build(type, m, TurnSide::Right);
        const Turn any = build(type, m, TurnSide::Any);
        QCOMPARE(left.side, TurnSide::Left);
        QCOMPARE(right.side, TurnSide::Right);
        QCOMPARE(any.side, TurnSide::Left); // Any builds the left turn
        QCOMPARE(right.pieces.size(), left.pieces.size());
        for (std::size_t i = 0; i < left.pieces.size(); ++i) {
            QVERIFY((right.pieces[i].start - Vec2(left.pieces[i].start.x(), -left.pieces[i].start.y())).norm() < 1e-12);
            QCOMPARE(right.pieces[i].curvature, -left.pieces[i].curvature);
            QCOMPARE(right.pieces[i].gear, left.pieces[i].gear);
        }
        QCOMPARE(right.length, left.length);
        QCOMPARE(right.headlandDepth, left.headlandDepth);
        const QString failure = invariantAt(right, m, TurnSide::Right, 0.0);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }
}

void TestPassEndTurns::zoneSpacingWiderThanAMachine()
{
    // A gathering zone's last turn joins passes farther apart than any machine is wide
    // (Furrow issue 9: 105 m): the turn is built all the same, as Shieh's U turn.
    Machine m = shieh(1.6, 105.0);
    QVERIFY(m.passSpacing > kMaximumMachineDimension);
    const Turn turn = build(TurnType::U, m, TurnSide::Right);
    QVERIFY(std::abs(turn.length - (kPi * 1.6 + 105.0 - 2 * 1.6)) < 1e-9);
    QVERIFY(std::abs(turn.headlandDepth - (1.6 + halfWidth(m))) < 1e-9);
    const QString failure = invariantAt(turn, m, TurnSide::Right, 0.0);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    // Beyond the widest field there is no such pair of passes.
    m.passSpacing = 2.0 * kMaximumFieldExtent;
    const auto refused = passEndTurn(TurnType::U, m, TurnSide::Left);
    QVERIFY(!refused.ok());
    QCOMPARE(refused.error().code, ProblemCode::ParameterTooLarge);
    QCOMPARE(refused.error().subject, std::string("pass_spacing_m"));
    QCOMPARE(refused.error().values.at(1), kMaximumFieldExtent);
}

QTEST_GUILESS_MAIN(TestPassEndTurns)
#include "test_pass_end_turns.moc"
