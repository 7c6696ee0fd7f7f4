// SPDX-License-Identifier: GPL-3.0-or-later
// The turn catalogue: names, families, dispatch; every turn over random machines and angles
// (fixed seed) is drivable geometry; bad input is a clear problem, never NaN.
#include "core/turns/turn_invariants.h"
#include "model/machine.h"
#include "model/presets.h"
#include "text/problem_text.h"
#include "turns/corner_turns.h"
#include "turns/pass_end_turns.h"
#include "turns/trailed_turns.h"
#include "turns/turn_catalogue.h"

#include <QTest>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>

using namespace furrow;

using MachineEdit = std::function<void(Machine &)>;
Q_DECLARE_METATYPE(MachineEdit)
Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

constexpr unsigned kSeed = 20180603;
constexpr int kRandomMachines = 400;

std::vector<TurnSide> sidesOf(const TurnCatalogueEntry &entry)
{
    if (entry.sided)
        return {TurnSide::Left, TurnSide::Right};
    return {TurnSide::Any, TurnSide::Left, TurnSide::Right};
}

// Where buildTurn()'s turn must start and end (turn_catalogue.h and the family headers).
std::pair<test::Pose, test::Pose> expectedPoses(TurnType type, const Machine &m, double alpha, TurnSide side)
{
    switch (familyOf(type)) {
    case TurnFamily::PassEnd: {
        const double ends = m.passSpacing * std::cos(alpha) / std::sin(alpha);
        return test::passEndPoses(m, side, side == TurnSide::Right ? -ends : ends);
    }
    case TurnFamily::Corner:
        return test::cornerPoses(type, alpha, side, m.turningRadius);
    case TurnFamily::Trailed:
        return test::trailedPoses(alpha, side, m);
    }
    return {};
}

// Whether the papers say the turn exists, and if not, the problem they name; `margin` is
// how far from that limit the machine is (the test avoids the rounding at the limit itself).
struct Verdict {
    bool feasible;
    ProblemCode code;
    double margin;
};

Verdict expectedVerdict(TurnType type, const Machine &m, double alpha, TurnSide side)
{
    const double R = m.turningRadius, s = m.passSpacing, la = m.kinematicLength;
    const double a = std::abs(alpha);
    switch (type) {
    case TurnType::U: // Shieh: s >= 2R
        return {s >= 2 * R, ProblemCode::TurnNeedsWiderSpacing, s - 2 * R};
    case TurnType::Omega: // Shieh: s <= 2R
        return {s <= 2 * R, ProblemCode::TurnNeedsNarrowerSpacing, 2 * R - s};
    case TurnType::Figure8: // the head circle reaches both side circles: s <= 6R
        return {s <= 6 * R, ProblemCode::TurnNeedsNarrowerSpacing, 6 * R - s};
    case TurnType::ShortenedPear: // trendafilov-2018.md: R >= l_a
        return {R >= la, ProblemCode::TurnRadiusBelowKinematicLength, R - la};
    case TurnType::OblongPear: {
        // trendafilov-2018.md: l_a sin(alpha) <= R; the left turn (the right one's mirror
        // for alpha < 0) also needs its boundary straight s + 2R sin(alpha - delta) >= 0.
        double margin = R - la * std::sin(a);
        const bool left = (side == TurnSide::Right) == (alpha < 0);
        if (left && margin >= 0)
            margin = std::min(margin, s + 2 * R * std::sin(a - std::asin(la * std::sin(a) / R)));
        return {margin >= 0, ProblemCode::TurnKinematicLengthTooLong, margin};
    }
    default:
        return {true, ProblemCode::AngleOutOfRange, 1.0};
    }
}

} // namespace

class TestTurnCatalogue : public QObject {
    Q_OBJECT

private slots:
    void names();
    void catalogue();
    void dispatch();
    void passEndEndsOnSlantedBoundary();
    void randomTurnsAreDrivable();
    void badMachine_data();
    void badMachine();
    void badAngles();
    void wording();
};

void TestTurnCatalogue::names()
{
    // The names used in files and on the command line (issue 3).
    const std::vector<std::pair<TurnType, std::string>> expected {
        {TurnType::U, "u"}, {TurnType::Reverse, "reverse"}, {TurnType::Figure8, "figure8"},
        {TurnType::Omega, "omega"}, {TurnType::L, "l"}, {TurnType::Delta, "delta"},
        {TurnType::Alpha, "alpha"}, {TurnType::OuterCorner, "outer_corner"},
        {TurnType::OblongPear, "oblong_pear"}, {TurnType::ShortenedPear, "shortened_pear"},
        {TurnType::Eight, "eight"}, {TurnType::Keyhole, "keyhole"}};
    std::string allowed;
    for (const auto &[type, text] : expected) {
        QCOMPARE(std::string(name(type)), text);
        QCOMPARE(parseTurnType(text), std::optional<TurnType>(type));
        allowed += (allowed.empty() ? "" : ", ") + text;
    }
    QCOMPARE(allowedTurnTypes(), allowed);
    for (const char *bad : {"U", "", "omega ", "figure-8", "oblong"})
        QVERIFY(!parseTurnType(bad));
    for (const TurnSide side : {TurnSide::Left, TurnSide::Right, TurnSide::Any})
        QCOMPARE(parseTurnSide(name(side)), std::optional<TurnSide>(side));
    QCOMPARE(std::string(name(TurnSide::Left)), std::string("left"));
    QCOMPARE(std::string(name(TurnSide::Right)), std::string("right"));
    QCOMPARE(std::string(name(TurnSide::Any)), std::string("any"));
    QVERIFY(!parseTurnSide("Left"));
}

void TestTurnCatalogue::catalogue()
{
    const auto &entries = turnCatalogue();
    QCOMPARE(entries.size(), std::size_t(11));
    std::set<TurnType> seen;
    for (const TurnCatalogueEntry &entry : entries) {
        QVERIFY(seen.insert(entry.type).second);
        QCOMPARE(familyOf(entry.type), entry.family);
        QCOMPARE(entry.sided, entry.family == TurnFamily::Trailed);
    }
    QCOMPARE(familyOf(TurnType::Omega), TurnFamily::PassEnd);
    QCOMPARE(familyOf(TurnType::OuterCorner), TurnFamily::Corner);
    QCOMPARE(familyOf(TurnType::Eight), TurnFamily::Trailed);
    QCOMPARE(std::string(name(TurnFamily::PassEnd)), std::string("pass_end"));
    QCOMPARE(std::string(name(TurnFamily::Corner)), std::string("corner"));
    QCOMPARE(std::string(name(TurnFamily::Trailed)), std::string("trailed"));
}

void TestTurnCatalogue::dispatch()
{
    // At 90 degrees buildTurn() is the family's builder with its plain arguments.
    Machine m = trendafilovPreset().machine;
    m.turningRadius = 1.6; // s 3.6: the U turn exists, the omega does not; both outcomes
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            const auto built = buildTurn(entry.type, m, kPi / 2, side);
            Expected<Turn, Problem> direct = entry.family == TurnFamily::PassEnd ? passEndTurn(entry.type, m, side, 0.0)
                                           : entry.family == TurnFamily::Corner  ? cornerTurn(entry.type, m, kPi / 2, side)
                                                                                 : trailedTurn(entry.type, m, kPi / 2, side);
            QCOMPARE(built.ok(), direct.ok());
            if (!built.ok()) {
                QCOMPARE(built.error().code, direct.error().code);
                continue;
            }
            QCOMPARE(built->type, entry.type);
            QCOMPARE(built->pieces.size(), direct->pieces.size());
            QVERIFY(std::abs(built->length - direct->length) < 1e-12);
            QVERIFY(std::abs(built->headlandDepth - direct->headlandDepth) < 1e-12);
        }
    // And at other angles it is the builder at that angle.
    const double alpha = radians(35.0);
    QVERIFY(std::abs(buildTurn(TurnType::Delta, m, alpha, TurnSide::Left)->length
                     - cornerTurn(TurnType::Delta, m, alpha, TurnSide::Left)->length) < 1e-12);
    QVERIFY(std::abs(buildTurn(TurnType::Eight, m, -alpha, TurnSide::Right)->length
                     - trailedTurn(TurnType::Eight, m, -alpha, TurnSide::Right)->length) < 1e-12);
}

void TestTurnCatalogue::passEndEndsOnSlantedBoundary()
{
    // With the pass-end turns at alpha the two pass ends lie on one straight boundary at the
    // angle alpha to the passes, y = x tan(alpha), on either side, and the turn is longer
    // than the square turn by exactly s / |tan(alpha)|.
    const Machine m = shiehPreset().machine;
    for (const double deg : {-80.0, -45.0, -20.0, 20.0, 45.0, 60.0, 80.0, 90.0})
        for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            const double alpha = radians(deg);
            const auto turn = buildTurn(TurnType::Figure8, m, alpha, side);
            QVERIFY(turn.ok());
            const Vec2 end = turn->pieces.back().end();
            QVERIFY(std::abs(end.y() - end.x() * std::tan(alpha)) < 1e-9 || deg == 90.0);
            const double square = passEndTurn(TurnType::Figure8, m, side)->length;
            QVERIFY(std::abs(turn->length - square - m.passSpacing * std::abs(std::cos(alpha) / std::sin(alpha))) < 1e-9);
        }
}

void TestTurnCatalogue::randomTurnsAreDrivable()
{
    std::mt19937 random(kSeed);
    const auto uniform = [&random](double low, double high) { return std::uniform_real_distribution<double>(low, high)(random); };
    int built = 0, refused = 0;
    for (int i = 0; i < kRandomMachines; ++i) {
        Machine m = trendafilovPreset().machine;
        m.turningRadius = uniform(0.5, 10.0);
        m.implementWidth = uniform(0.5, 15.0);
        m.passSpacing = m.implementWidth * uniform(0.3, 1.0);
        m.kinematicLength = uniform(0.01, 8.0);
        m.tractorWidth = uniform(0.5, 4.0);
        m.implementOffset = uniform(0.0, 3.0);
        m.gearShiftTime = uniform(0.0, 10.0);
        const double size = i % 10 == 0 ? kPi / 2 : radians(uniform(0.5, 90.0));
        const double alpha = i % 3 == 0 ? -size : size;
        for (const TurnCatalogueEntry &entry : turnCatalogue())
            for (const TurnSide side : sidesOf(entry)) {
                const auto turn = buildTurn(entry.type, m, alpha, side);
                const QString where = QStringLiteral("machine %1: %2 %3 at %4 deg (R %5, B %6, s %7, l_a %8)")
                                          .arg(i).arg(name(entry.type), name(side)).arg(degrees(alpha))
                                          .arg(m.turningRadius).arg(m.implementWidth).arg(m.passSpacing).arg(m.kinematicLength);
                const Verdict verdict = expectedVerdict(entry.type, m, alpha, side);
                if (turn.ok()) {
                    ++built;
                    const auto [start, end] = expectedPoses(entry.type, m, alpha, side);
                    const QString failure = test::invariantFailure(*turn, m, start, end);
                    QVERIFY2(failure.isEmpty(), qPrintable(where + QStringLiteral(": ") + failure));
                    if (std::abs(verdict.margin) > 1e-9)
                        QVERIFY2(verdict.feasible, qPrintable(where + QStringLiteral(": built although the papers say no")));
                } else {
                    ++refused;
                    if (std::abs(verdict.margin) > 1e-9)
                        QVERIFY2(!verdict.feasible, qPrintable(where + QStringLiteral(": refused although the papers say yes")));
                    QCOMPARE(turn.error().code, verdict.code);
                    QCOMPARE(turn.error().detail, std::string(name(entry.type)));
                    for (const double value : turn.error().values)
                        QVERIFY(std::isfinite(value));
                }
            }
    }
    // Both outcomes occur often enough for the checks above to mean something.
    QVERIFY2(built > 5000 && refused > 300, qPrintable(QStringLiteral("%1 built, %2 refused").arg(built).arg(refused)));
}

void TestTurnCatalogue::badMachine_data()
{
    QTest::addColumn<MachineEdit>("edit");
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<QString>("subject");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    using C = ProblemCode;
    const auto row = [](const char *name, MachineEdit edit, ProblemCode code, const char *subject) {
        QTest::newRow(name) << edit << code << QString::fromLatin1(subject);
    };
    row("R zero", [](Machine &m) { m.turningRadius = 0.0; }, C::ParameterNotPositive, "turning_radius_m");
    row("R negative", [](Machine &m) { m.turningRadius = -3.7; }, C::ParameterNotPositive, "turning_radius_m");
    row("R NaN", [=](Machine &m) { m.turningRadius = nan; }, C::ParameterNotFinite, "turning_radius_m");
    row("R infinite", [=](Machine &m) { m.turningRadius = inf; }, C::ParameterNotFinite, "turning_radius_m");
    row("width zero", [](Machine &m) { m.implementWidth = 0.0; }, C::ParameterNotPositive, "implement_width_m");
    row("width negative", [](Machine &m) { m.implementWidth = -3.6; }, C::ParameterNotPositive, "implement_width_m");
    row("width NaN", [=](Machine &m) { m.implementWidth = nan; }, C::ParameterNotFinite, "implement_width_m");
    row("spacing zero", [](Machine &m) { m.passSpacing = 0.0; }, C::ParameterNotPositive, "pass_spacing_m");
    row("kinematic length negative", [](Machine &m) { m.kinematicLength = -1.0; }, C::ParameterNegative, "kinematic_length_m");
    row("kinematic length NaN", [=](Machine &m) { m.kinematicLength = nan; }, C::ParameterNotFinite, "kinematic_length_m");
    row("curve speed zero", [](Machine &m) { m.curveSpeed = 0.0; }, C::ParameterNotPositive, "curve_speed_mps");
    row("reverse speed NaN", [=](Machine &m) { m.reverseSpeed = nan; }, C::ParameterNotFinite, "reverse_speed_mps");
    row("tractor width zero", [](Machine &m) { m.tractorWidth = 0.0; }, C::ParameterNotPositive, "tractor_width_m");
    row("radius in mm", [](Machine &m) { m.turningRadius = 3700.0; }, C::ParameterTooLarge, "turning_radius_m");
}

void TestTurnCatalogue::badMachine()
{
    QFETCH(MachineEdit, edit);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(QString, subject);
    Machine m = trendafilovPreset().machine;
    edit(m);
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        for (const TurnSide side : sidesOf(entry)) {
            const auto turn = buildTurn(entry.type, m, radians(60.0), side);
            QVERIFY2(!turn.ok(), name(entry.type));
            QCOMPARE(turn.error().code, code);
            QCOMPARE(QString::fromStdString(turn.error().subject), subject);
            QVERIFY(!ProblemText::message(turn.error()).isEmpty());
        }
}

void TestTurnCatalogue::badAngles()
{
    const Machine m = trendafilovPreset().machine;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    // Pass-end and trailed turns: 0 < |alpha| <= 90 degrees.
    for (const double alpha : {0.0, radians(90.0001), radians(-91.0), radians(180.0), nan, inf, -inf})
        for (const TurnType type : {TurnType::U, TurnType::Reverse, TurnType::OblongPear, TurnType::Eight}) {
            const auto turn = buildTurn(type, m, alpha, TurnSide::Left);
            QVERIFY(!turn.ok());
            QCOMPARE(turn.error().code, ProblemCode::AngleOutOfRange);
            QCOMPARE(turn.error().subject, std::string("alpha_deg"));
            QCOMPARE(turn.error().values.at(1), 90.0);
            QCOMPARE(turn.error().values.at(2), 1.0);
        }
    // Exactly 90 and -90 degrees are allowed.
    QVERIFY(buildTurn(TurnType::ShortenedPear, m, radians(90.0), TurnSide::Left).ok());
    QVERIFY(buildTurn(TurnType::ShortenedPear, m, radians(-90.0), TurnSide::Left).ok());
    // Corner turns: 0 < |phi| < 180 degrees.
    QVERIFY(buildTurn(TurnType::Alpha, m, radians(120.0), TurnSide::Left).ok());
    const auto straightOn = buildTurn(TurnType::Alpha, m, 0.0, TurnSide::Left);
    QVERIFY(!straightOn.ok());
    QCOMPARE(straightOn.error().subject, std::string("exterior_angle_deg"));
    // A NaN offset of the pass ends is refused too.
    const auto offset = passEndTurn(TurnType::Reverse, m, TurnSide::Left, nan);
    QVERIFY(!offset.ok());
    QCOMPARE(offset.error().code, ProblemCode::ParameterNotFinite);
    QCOMPARE(offset.error().subject, std::string("turn_offset_m"));
    // Each builder refuses the others' turns.
    QCOMPARE(passEndTurn(TurnType::Eight, m, TurnSide::Left).error().code, ProblemCode::TurnWrongFamily);
    QCOMPARE(trailedTurn(TurnType::U, m, 1.0, TurnSide::Left).error().code, ProblemCode::TurnWrongFamily);
}

void TestTurnCatalogue::wording()
{
    // Every turn problem is worded with its numbers, in the units people read.
    Machine m = trendafilovPreset().machine; // s 3.6, R 3.7, l_a 3
    const QString u = ProblemText::message(buildTurn(TurnType::U, m, kPi / 2, TurnSide::Any).error());
    QVERIFY2(u.contains(QStringLiteral("U turn")) && u.contains(QStringLiteral("7.4 m")) && u.contains(QStringLiteral("3.6 m")), qPrintable(u));
    m.turningRadius = 1.5;
    const QString omega = ProblemText::message(buildTurn(TurnType::Omega, m, kPi / 2, TurnSide::Any).error());
    QVERIFY2(omega.contains(QStringLiteral("Ω turn")) && omega.contains(QStringLiteral("3 m")), qPrintable(omega));
    const QString shortened = ProblemText::message(buildTurn(TurnType::ShortenedPear, m, kPi / 2, TurnSide::Left).error());
    QVERIFY2(shortened.contains(QStringLiteral("shortened pear-shaped")) && shortened.contains(QStringLiteral("1.5 m")), qPrintable(shortened));
    const QString oblong = ProblemText::message(buildTurn(TurnType::OblongPear, m, kPi / 2, TurnSide::Right).error());
    QVERIFY2(oblong.contains(QStringLiteral("90°")) && oblong.contains(QStringLiteral("3 m")) && oblong.contains(QStringLiteral("1.5 m")), qPrintable(oblong));
    const QString angle = ProblemText::message(buildTurn(TurnType::Eight, m, radians(120.0), TurnSide::Left).error());
    QVERIFY2(angle.contains(QStringLiteral("headland angle")) && angle.contains(QStringLiteral("120°"))
                 && angle.contains(QStringLiteral("at most 90°")), qPrintable(angle));
    const QString corner = ProblemText::message(cornerTurn(TurnType::L, m, kPi, TurnSide::Left).error());
    QVERIFY2(corner.contains(QStringLiteral("less than 180°")), qPrintable(corner));
}

QTEST_GUILESS_MAIN(TestTurnCatalogue)
#include "test_turn_catalogue.moc"
