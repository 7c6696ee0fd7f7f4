// SPDX-License-Identifier: GPL-3.0-or-later
// Trailed turns against Trendafilov (2018): Table 1, eqs. (1) to (5), the switch of the
// eight-shaped turn, and the paper's conclusions. The formulas live here, as checks.
#include "core/turns/turn_invariants.h"
#include "model/machine.h"
#include "model/presets.h"
#include "turns/trailed_turns.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::TurnType)
Q_DECLARE_METATYPE(furrow::TurnSide)

namespace {

constexpr double kFormulaTolerance = 1e-9; // [m] geometry against Table 1
constexpr double kCurveSpeed = 3.0;        // [km/h] the paper's worked example
constexpr double kStraightSpeed = 7.0;     // [km/h]

struct TrailedMachine {
    const char *name;
    double B;  // [m] working width
    double la; // [m] kinematic length
    double R;  // [m] turning radius
};

// The paper's machine and three others: B = 2R exactly, a narrow unit with a wide radius,
// and B > 2R (the eight-shaped turns then never take their first form).
const TrailedMachine kMachines[] = {
    {"paper", 3.6, 3.0, 3.7},
    {"B=2R", 6.0, 2.0, 3.0},
    {"narrow", 3.0, 1.0, 4.0},
    {"B>2R", 9.0, 3.0, 4.0},
};

Machine machineOf(double B, double la, double R)
{
    Machine m = trendafilovPreset().machine;
    m.implementWidth = B;
    m.passSpacing = B; // Table 1: the passes are B apart
    m.kinematicLength = la;
    m.turningRadius = R;
    m.curveSpeed = fromKmh(kCurveSpeed);
    m.straightSpeed = fromKmh(kStraightSpeed);
    return m;
}

Machine machineOf(const TrailedMachine &t) { return machineOf(t.B, t.la, t.R); }

// Trendafilov (2018), Table 1 (as cleaned in trendafilov-2018.md), alpha > 0 in radians.
struct Formula {
    double E;  // minimum headland width [m]
    double lc; // curved part [m]
    double ls; // straight part [m]
};

Formula tableOne(TurnType type, TurnSide side, double a, double B, double la, double R)
{
    const double nearE = 0.5 * B * (std::cos(a) + 1.0) + R * (1.0 - std::cos(a));
    const double farE = (0.5 * B + R) * (std::cos(a) + 1.0);
    const bool left = side == TurnSide::Left;
    const double pi = kPi;
    switch (type) {
    case TurnType::OblongPear:
        if (left) {
            const double beta = a - std::asin(la * std::sin(a) / R);
            return {nearE + la * std::sin(a), (2 * pi + 2 * beta) * R, (2 * R * std::sin(beta) + B) / std::sin(a)};
        } else {
            const double beta = std::acos(la * std::sin(a) / R) - a;
            return {farE + la * std::sin(a), (3 * pi + 2 * beta) * R, (2 * R * std::cos(beta) + B) / std::sin(a)};
        }
    case TurnType::ShortenedPear:
        return {(left ? nearE : farE) + (2 * R - la) * std::sin(a), 2 * pi * R, 2 * (R - la) + B / std::sin(a)};
    case TurnType::Eight: {
        const bool firstForm = a > std::asin(std::min(1.0, B / (2 * R)));
        const double E = (left ? nearE : farE) + la * std::sin(a);
        if (left)
            return firstForm ? Formula {E, (2 * pi + 2 * a) * R, 2 * (R + la) - B / std::sin(a)}
                             : Formula {E, (2 * pi + 2 * a) * R, -2 * (R - la) + B / std::sin(a)};
        return firstForm ? Formula {E, (4 * pi - 2 * a) * R, 2 * (R + la) - B / std::sin(a)}
                         : Formula {E, (2 * pi - 2 * a) * R, -2 * (R - la) + B / std::sin(a)};
    }
    default:
        break;
    }
    return {std::numeric_limits<double>::quiet_NaN(), 0, 0};
}

// Eq. (1): k is the least whole number with k B >= E.
int passesOf(double E, double B) { return int(std::ceil(E / B - 1e-12)); }

// Eqs. (2) and (4): left turns; (3) and (5): right turns; l is l_a for the oblong and
// 2R - l_a for the shortened pear-shaped turns.
double switchLeft(double B, double l, double R, int k)
{
    return 2.0 * std::atan((l - std::sqrt(l * l - B * (k * B - 2 * R) * (k - 1))) / (k * B - 2 * R));
}
double switchRight(double B, double l, double R, int k)
{
    return 2.0 * std::atan((l + std::sqrt(l * l - k * B * (k * B - B - 2 * R))) / (k * B));
}

Turn build(TurnType type, const Machine &m, double alpha, TurnSide side)
{
    const auto turn = trailedTurn(type, m, alpha, side);
    if (!turn)
        qFatal("trailed turn %s at %f deg not built", name(type), degrees(alpha));
    return *turn;
}

double curvedShare(const Turn &t) { return t.curvedLength / t.length; }

} // namespace

class TestTrailedTurns : public QObject {
    Q_OBJECT

private slots:
    void table1_data();
    void table1();
    void negativeAlphaMirrors_data() { table1_data(); }
    void negativeAlphaMirrors();
    void workedExamplePieces();
    void switchingAngles_data();
    void switchingAngles();
    void paperSwitchingAngles();
    void eightChangesForm();
    void shortenedPearConclusions();
    void shortestAndFastest();
    void eightNotRecommended();
    void oblongConclusions();
    void leftTurnsNeedNarrowerHeadlands();
    void spacingOtherThanWidth();
    void limits();
};

void TestTrailedTurns::table1_data()
{
    QTest::addColumn<double>("B");
    QTest::addColumn<double>("la");
    QTest::addColumn<double>("R");
    QTest::addColumn<double>("alphaDeg");
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<TurnSide>("side");
    for (const TrailedMachine &machine : kMachines)
        for (int alpha = 20; alpha <= 90; alpha += 5)
            for (const TurnType type : {TurnType::OblongPear, TurnType::ShortenedPear, TurnType::Eight})
                for (const TurnSide side : {TurnSide::Left, TurnSide::Right})
                    QTest::addRow("%s %d %s %s", machine.name, alpha, name(type), name(side))
                        << machine.B << machine.la << machine.R << double(alpha) << type << side;
}

void TestTrailedTurns::table1()
{
    QFETCH(double, B);
    QFETCH(double, la);
    QFETCH(double, R);
    QFETCH(double, alphaDeg);
    QFETCH(TurnType, type);
    QFETCH(TurnSide, side);
    const Machine m = machineOf(B, la, R);
    const double alpha = radians(alphaDeg);
    const Turn turn = build(type, m, alpha, side);
    const Formula f = tableOne(type, side, alpha, B, la, R);

    QCOMPARE(turn.type, type);
    QCOMPARE(turn.side, side);
    QVERIFY2(std::abs(turn.curvedLength - f.lc) < kFormulaTolerance, qPrintable(QString::number(turn.curvedLength - f.lc)));
    QVERIFY2(std::abs(turn.straightLength - f.ls) < kFormulaTolerance, qPrintable(QString::number(turn.straightLength - f.ls)));
    QVERIFY(std::abs(turn.length - (f.lc + f.ls)) < kFormulaTolerance);
    QVERIFY2(std::abs(turn.headlandDepth - f.E) < kFormulaTolerance, qPrintable(QString::number(turn.headlandDepth - f.E)));
    QCOMPARE(turn.passes, passesOf(f.E, B));
    QVERIFY(std::abs(turn.headlandWidth - passesOf(f.E, B) * B) < kFormulaTolerance);
    // Time: curved parts at the curve speed, straight parts at the straight speed.
    const double time = f.lc / fromKmh(kCurveSpeed) + f.ls / fromKmh(kStraightSpeed);
    QVERIFY(std::abs(turn.time - time) < 1e-8);
    QCOMPARE(turn.reverseLength, 0.0);
    QCOMPARE(turn.gearShifts, 0);

    const auto [start, end] = test::trailedPoses(alpha, side, m);
    const QString failure = test::invariantFailure(turn, m, start, end);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
    for (const PathPiece &piece : turn.pieces)
        QCOMPARE(piece.speed, piece.isArc() ? SpeedClass::Curve : SpeedClass::Straight);
}

void TestTrailedTurns::negativeAlphaMirrors()
{
    QFETCH(double, B);
    QFETCH(double, la);
    QFETCH(double, R);
    QFETCH(double, alphaDeg);
    QFETCH(TurnType, type);
    QFETCH(TurnSide, side);
    const Machine m = machineOf(B, la, R);
    const double alpha = radians(alphaDeg);
    const TurnSide other = side == TurnSide::Left ? TurnSide::Right : TurnSide::Left;
    // Trendafilov (2018): for alpha < 0 the rows hold with |alpha| and the directions swapped.
    const Turn mirrored = build(type, m, -alpha, side);
    const Turn original = build(type, m, alpha, other);
    QCOMPARE(mirrored.side, side);
    QVERIFY(std::abs(mirrored.length - original.length) < kFormulaTolerance);
    QVERIFY(std::abs(mirrored.curvedLength - original.curvedLength) < kFormulaTolerance);
    QVERIFY(std::abs(mirrored.headlandDepth - original.headlandDepth) < kFormulaTolerance);
    QCOMPARE(mirrored.passes, original.passes);
    QCOMPARE(mirrored.pieces.size(), original.pieces.size());
    for (std::size_t i = 0; i < original.pieces.size(); ++i) {
        const Vec2 p = original.pieces[i].start;
        QVERIFY((mirrored.pieces[i].start - Vec2(-p.x(), p.y())).norm() < 1e-12);
        QCOMPARE(mirrored.pieces[i].curvature, -original.pieces[i].curvature);
    }
    const auto [start, end] = test::trailedPoses(-alpha, side, m);
    const QString failure = test::invariantFailure(mirrored, m, start, end);
    QVERIFY2(failure.isEmpty(), qPrintable(failure));
}

void TestTrailedTurns::workedExamplePieces()
{
    // trendafilov-2018.md: B 3.6, l_a 3, R 3.7, alpha 60: shortened pear left = S 1.4, A L 60,
    // S 4.1569, A L 210, A R 90; oblong pear left = A L 60, S 6.4257, A L 225.398, A R 105.398.
    const Machine m = machineOf(3.6, 3.0, 3.7);
    struct PieceValue { bool arc; double value; }; // arc: signed angle [deg], else length [m]
    const auto check = [&](TurnType type, const std::vector<PieceValue> &expected) {
        const Turn turn = build(type, m, radians(60.0), TurnSide::Left);
        QCOMPARE(turn.pieces.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            const PathPiece &piece = turn.pieces[i];
            QCOMPARE(piece.isArc(), expected[i].arc);
            const double value = expected[i].arc ? degrees(piece.sweep()) : piece.length;
            QVERIFY2(std::abs(value - expected[i].value) < 1e-3, qPrintable(QStringLiteral("%1 piece %2: %3").arg(name(type)).arg(i).arg(value)));
        }
    };
    check(TurnType::ShortenedPear, {{false, 1.4}, {true, 60.0}, {false, 4.1569}, {true, 210.0}, {true, -90.0}});
    check(TurnType::OblongPear, {{true, 60.0}, {false, 6.4257}, {true, 225.398}, {true, -105.398}});
}

void TestTrailedTurns::switchingAngles_data()
{
    QTest::addColumn<double>("B");
    QTest::addColumn<double>("la");
    QTest::addColumn<double>("R");
    QTest::addColumn<TurnType>("type");
    QTest::addColumn<TurnSide>("side");
    QTest::addColumn<int>("k");
    int rows = 0;
    for (const TrailedMachine &machine : kMachines)
        for (const TurnType type : {TurnType::OblongPear, TurnType::ShortenedPear})
            for (const TurnSide side : {TurnSide::Left, TurnSide::Right})
                for (int k = 1; k <= 6; ++k) {
                    const double l = type == TurnType::OblongPear ? machine.la : 2 * machine.R - machine.la;
                    const double a = side == TurnSide::Left ? switchLeft(machine.B, l, machine.R, k)
                                                            : switchRight(machine.B, l, machine.R, k);
                    if (!std::isfinite(a) || a < radians(1.0) || a > radians(89.0))
                        continue;
                    QTest::addRow("%s %s %s k=%d", machine.name, name(type), name(side), k)
                        << machine.B << machine.la << machine.R << type << side << k;
                    ++rows;
                }
    if (rows < 10)
        qFatal("too few switching angles inside (1, 89) degrees: %d", rows);
}

void TestTrailedTurns::switchingAngles()
{
    QFETCH(double, B);
    QFETCH(double, la);
    QFETCH(double, R);
    QFETCH(TurnType, type);
    QFETCH(TurnSide, side);
    QFETCH(int, k);
    const Machine m = machineOf(B, la, R);
    const double l = type == TurnType::OblongPear ? la : 2 * R - la;
    // Eqs. (2) to (5) solve E = k B for alpha.
    const double a = side == TurnSide::Left ? switchLeft(B, l, R, k) : switchRight(B, l, R, k);
    const Turn at = build(type, m, a, side);
    QVERIFY2(std::abs(at.headlandDepth - k * B) < 1e-9, qPrintable(QString::number(at.headlandDepth - k * B)));
    // The number of passes changes there: k on one side, k + 1 on the other.
    const double step = radians(0.01);
    const int below = build(type, m, a - step, side).passes;
    const int above = build(type, m, a + step, side).passes;
    QVERIFY2(std::min(below, above) == k && std::max(below, above) == k + 1,
             qPrintable(QStringLiteral("passes %1 below, %2 above").arg(below).arg(above)));
}

void TestTrailedTurns::paperSwitchingAngles()
{
    // The paper's machine, 20 to 90 degrees: where k changes, and which way. Eq. (5)'s prose
    // in the paper says 3 passes at small alpha and 4 at large; its own E formula (and the
    // geometry) say the opposite, E falls with alpha: 4 below the angle, 3 above.
    const Machine m = machineOf(3.6, 3.0, 3.7);
    struct Row { TurnType type; TurnSide side; double l; int k; int below; int above; };
    const Row rows[] = {
        {TurnType::OblongPear, TurnSide::Left, 3.0, 2, 2, 3},     // eq. (2)
        {TurnType::OblongPear, TurnSide::Right, 3.0, 3, 4, 3},    // eq. (3)
        {TurnType::ShortenedPear, TurnSide::Left, 4.4, 2, 2, 3},  // eq. (4)
        {TurnType::ShortenedPear, TurnSide::Right, 4.4, 3, 4, 3}, // eq. (5)
    };
    for (const Row &row : rows) {
        const double a = row.side == TurnSide::Left ? switchLeft(3.6, row.l, 3.7, row.k) : switchRight(3.6, row.l, 3.7, row.k);
        QVERIFY(a > radians(20.0) && a < radians(90.0));
        QCOMPARE(build(row.type, m, a - radians(0.5), row.side).passes, row.below);
        QCOMPARE(build(row.type, m, a + radians(0.5), row.side).passes, row.above);
        // And only there between 20 and 90 degrees.
        for (int deg = 20; deg <= 90; ++deg) {
            const int passes = build(row.type, m, radians(deg), row.side).passes;
            QCOMPARE(passes, radians(deg) < a ? row.below : row.above);
        }
    }
}

void TestTrailedTurns::eightChangesForm()
{
    for (const TrailedMachine &machine : kMachines) {
        if (machine.B >= 2 * machine.R)
            continue; // no switch inside (0, 90]
        const Machine m = machineOf(machine);
        const double a = std::asin(machine.B / (2 * machine.R));
        const double step = 1e-7;
        const Turn leftBelow = build(TurnType::Eight, m, a - step, TurnSide::Left);
        const Turn leftAbove = build(TurnType::Eight, m, a + step, TurnSide::Left);
        const Turn rightBelow = build(TurnType::Eight, m, a - step, TurnSide::Right);
        const Turn rightAbove = build(TurnType::Eight, m, a + step, TurnSide::Right);
        // Left: both forms have the same length at the switch. Right: one whole circle more.
        QVERIFY(std::abs(leftAbove.length - leftBelow.length) < 1e-4);
        QVERIFY(std::abs(rightAbove.length - rightBelow.length - 2 * kPi * machine.R) < 1e-4);
        QVERIFY(std::abs(rightAbove.headlandDepth - rightBelow.headlandDepth) < 1e-4);
    }
}

void TestTrailedTurns::shortenedPearConclusions()
{
    // Curved part 2 pi R at every alpha; straight part falls as alpha grows; left and right
    // have the same length and differ only in headland width, which is equal at 90 degrees.
    for (const TrailedMachine &machine : kMachines) {
        const Machine m = machineOf(machine);
        double previousStraight = std::numeric_limits<double>::infinity();
        for (int deg = 20; deg <= 90; ++deg) {
            const Turn left = build(TurnType::ShortenedPear, m, radians(deg), TurnSide::Left);
            const Turn right = build(TurnType::ShortenedPear, m, radians(deg), TurnSide::Right);
            QVERIFY(std::abs(left.curvedLength - 2 * kPi * machine.R) < kFormulaTolerance);
            QVERIFY(std::abs(right.curvedLength - 2 * kPi * machine.R) < kFormulaTolerance);
            QVERIFY(std::abs(left.length - right.length) < kFormulaTolerance);
            QVERIFY(left.straightLength < previousStraight);
            previousStraight = left.straightLength;
            if (deg < 90)
                QVERIFY(left.headlandDepth < right.headlandDepth);
            else
                QVERIFY(std::abs(left.headlandDepth - right.headlandDepth) < kFormulaTolerance);
        }
    }
}

void TestTrailedTurns::shortestAndFastest()
{
    // The paper: shortened pear-shaped turns are the shortest and fastest. By its own Table 1
    // that holds from the eight's switch, asin(B/2R) = 29.1 degrees, up: below it the right
    // eight is shorter (the paper says so: shorter, but it needs a headland twice as wide),
    // and below 2 alpha R = 4 (R - l_a), 21.7 degrees, the left eight is shorter too. The
    // blanket "shortest at every alpha" is the paper's overstatement, not a geometry error:
    // geometry and formula agree there (table1()).
    const Machine m = machineOf(3.6, 3.0, 3.7);
    const double eightSwitch = degrees(std::asin(3.6 / 7.4));
    const double eightLeftEqual = degrees((4 * (3.7 - 3.0)) / (2 * 3.7));
    for (int deg = 20; deg <= 90; ++deg) {
        const double a = radians(deg);
        const Turn shortened = build(TurnType::ShortenedPear, m, a, TurnSide::Left);
        for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            const Turn oblong = build(TurnType::OblongPear, m, a, side);
            QVERIFY(shortened.length < oblong.length);
            QVERIFY(shortened.time < oblong.time);
            const Turn eight = build(TurnType::Eight, m, a, side);
            const bool eightShorter = side == TurnSide::Right ? deg < eightSwitch : deg < eightLeftEqual;
            QCOMPARE(eight.length < shortened.length, eightShorter);
            if (side == TurnSide::Right && eightShorter) {
                QVERIFY(eight.time < shortened.time);
                QVERIFY(eight.passes >= 2 * shortened.passes);
            } else {
                QVERIFY(shortened.time < eight.time);
            }
        }
    }
}

void TestTrailedTurns::eightNotRecommended()
{
    // The paper's machine: from the switch angle up, eight-shaped turns are longer and slower
    // than the shortened pear-shaped turn and drive more of their length on slow curves. (Not
    // a law for every machine: with B 3 m, l_a 1 m, R 4 m the left eight is the shorter one
    // up to about 40 degrees, 2 alpha R + 4 l_a < 2B / sin(alpha).)
    const Machine m = machineOf(3.6, 3.0, 3.7);
    const double from = std::asin(3.6 / 7.4);
    for (int deg = 20; deg <= 90; ++deg) {
        const double a = radians(deg);
        if (a <= from)
            continue;
        const Turn shortened = build(TurnType::ShortenedPear, m, a, TurnSide::Left);
        for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            const Turn eight = build(TurnType::Eight, m, a, side);
            QVERIFY(eight.length > shortened.length);
            QVERIFY(eight.time > shortened.time);
            QVERIFY(eight.curvedLength > shortened.curvedLength);
        }
    }
    // The right eight's curved share of the path exceeds the shortened pear's wherever it
    // takes its first form and alpha <= 60 degrees.
    for (int deg = 30; deg <= 60; ++deg)
        QVERIFY(curvedShare(build(TurnType::Eight, m, radians(deg), TurnSide::Right))
                > curvedShare(build(TurnType::ShortenedPear, m, radians(deg), TurnSide::Right)));
}

void TestTrailedTurns::oblongConclusions()
{
    // Oblong left: longest at very small and very large alpha, shortest in between; its curved
    // part grows with alpha. Oblong right: its length falls steadily, always longer than the
    // left one; the two are equal at 90 degrees.
    const Machine m = machineOf(3.6, 3.0, 3.7);
    double shortest = std::numeric_limits<double>::infinity();
    int shortestAt = 0;
    double previousCurved = 0.0;
    double previousRight = std::numeric_limits<double>::infinity();
    for (int deg = 20; deg <= 90; ++deg) {
        const Turn left = build(TurnType::OblongPear, m, radians(deg), TurnSide::Left);
        const Turn right = build(TurnType::OblongPear, m, radians(deg), TurnSide::Right);
        if (left.length < shortest) {
            shortest = left.length;
            shortestAt = deg;
        }
        QVERIFY(left.curvedLength > previousCurved);
        previousCurved = left.curvedLength;
        QVERIFY(right.length < previousRight);
        previousRight = right.length;
        if (deg < 90)
            QVERIFY(right.length > left.length);
        else
            QVERIFY(std::abs(right.length - left.length) < kFormulaTolerance);
    }
    QVERIFY2(shortestAt > 35 && shortestAt < 75, qPrintable(QString::number(shortestAt)));
    const double at20 = build(TurnType::OblongPear, m, radians(20), TurnSide::Left).length;
    const double at90 = build(TurnType::OblongPear, m, radians(90), TurnSide::Left).length;
    QVERIFY(at20 > shortest + 3.0);
    QVERIFY(at90 > shortest + 3.0);
}

void TestTrailedTurns::leftTurnsNeedNarrowerHeadlands()
{
    // At small alpha the left pear-shaped turns are short and need a narrow headland: fewer
    // passes than the right ones.
    const Machine m = machineOf(3.6, 3.0, 3.7);
    for (int deg = 20; deg <= 40; ++deg)
        for (const TurnType type : {TurnType::OblongPear, TurnType::ShortenedPear}) {
            const Turn left = build(type, m, radians(deg), TurnSide::Left);
            const Turn right = build(type, m, radians(deg), TurnSide::Right);
            QVERIFY(left.passes < right.passes);
            QVERIFY(left.length <= right.length + kFormulaTolerance);
        }
}

void TestTrailedTurns::spacingOtherThanWidth()
{
    // With passes s != B apart the turn still ends on the next pass (s / sin alpha along the
    // boundary); the lengths change where Table 1's B stands for the distance between passes.
    Machine m = machineOf(3.6, 3.0, 3.7);
    m.passSpacing = 3.2;
    for (int deg = 5; deg <= 90; deg += 5)
        for (const TurnType type : {TurnType::OblongPear, TurnType::ShortenedPear, TurnType::Eight})
            for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
                const Turn turn = build(type, m, radians(deg), side);
                const auto [start, end] = test::trailedPoses(radians(deg), side, m);
                const QString failure = test::invariantFailure(turn, m, start, end);
                QVERIFY2(failure.isEmpty(), qPrintable(QStringLiteral("%1 %2 %3: %4").arg(name(type)).arg(name(side)).arg(deg).arg(failure)));
            }
    const Turn shortened = build(TurnType::ShortenedPear, m, radians(60), TurnSide::Left);
    QVERIFY(std::abs(shortened.straightLength - (2 * (3.7 - 3.0) + 3.2 / std::sin(radians(60)))) < kFormulaTolerance);
}

void TestTrailedTurns::limits()
{
    // The shortened pear needs R >= l_a; the oblong pear l_a sin(alpha) <= R (and, left,
    // a boundary straight >= 0).
    Machine m = machineOf(3.6, 5.0, 3.7);
    const auto shortened = trailedTurn(TurnType::ShortenedPear, m, radians(60), TurnSide::Left);
    QVERIFY(!shortened.ok());
    QCOMPARE(shortened.error().code, ProblemCode::TurnRadiusBelowKinematicLength);
    QCOMPARE(shortened.error().detail, std::string("shortened_pear"));
    QVERIFY(shortened.error().values == (std::vector<double> {3.7, 5.0}));

    for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
        const auto oblong = trailedTurn(TurnType::OblongPear, m, radians(60), side);
        QVERIFY(!oblong.ok());
        QCOMPARE(oblong.error().code, ProblemCode::TurnKinematicLengthTooLong);
        const double limit = oblong.error().values.at(1);
        // Just inside the limit the turn exists and is sound; the left one's boundary
        // straight shrinks to nothing there, the right one's delta reaches 90 degrees.
        Machine inside = m;
        inside.kinematicLength = limit * (1.0 - 1e-9);
        const Turn turn = build(TurnType::OblongPear, inside, radians(60), side);
        const auto [start, end] = test::trailedPoses(radians(60), side, inside);
        const QString failure = test::invariantFailure(turn, inside, start, end);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
        if (side == TurnSide::Right)
            QVERIFY(std::abs(limit * std::sin(radians(60)) - 3.7) < 1e-12);
        else
            QVERIFY(turn.pieces.size() == 3 || turn.pieces[1].length < 1e-6);
        Machine outside = m;
        outside.kinematicLength = limit * (1.0 + 1e-6);
        QVERIFY(!trailedTurn(TurnType::OblongPear, outside, radians(60), side).ok());
    }
    // At 20 degrees the same unit fits the oblong pear (l_a sin alpha = 1.71 <= R).
    QVERIFY(trailedTurn(TurnType::OblongPear, m, radians(20), TurnSide::Left).ok());
    // The eight-shaped turn has no limit.
    QVERIFY(trailedTurn(TurnType::Eight, m, radians(60), TurnSide::Right).ok());
}

QTEST_GUILESS_MAIN(TestTrailedTurns)
#include "test_trailed_turns.moc"
