// SPDX-License-Identifier: GPL-3.0-or-later
// The planner against Shieh (1993): Table 1 (the hexagon, continuous method with a sequencing
// centre) and the invariants of Table 2 (the rectangle, return method), and the paper's rules
// for choosing turns.
#include "geometry/convex_polygon.h"
#include "geometry/path_piece.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/shieh_tables.h"

#include <QTest>

#include <algorithm>

using namespace furrow;

namespace {

double relative(double value, double reference) { return std::abs(value - reference) / reference; }

int countOf(const Plan &plan, const char *turn)
{
    const auto it = plan.statistics.turns.find(turn);
    return it == plan.statistics.turns.end() ? 0 : it->second;
}

Plan planOrFail(const Field &field, const Machine &machine, const PlanSettings &settings)
{
    auto plan = planField(field, machine, settings);
    if (!plan.ok())
        qFatal("planning failed with code %d", int(plan.error().front().code));
    return std::move(plan).value();
}

} // namespace

class TestPlannerShieh : public QObject {
    Q_OBJECT

private slots:
    void table1_data();
    void table1();
    void table2Invariants();
    void zoningCutsTurning();
    void rule4PicksTheTurn();
    void restrictionsAreObeyed();
    void fastestIsNeverSlower();
    void autoDirectionIsTheQuickest();
    void autoHeadlandIsTheLeastThatFits();
    void clockwiseFieldMirrorsTheTurns();
    void connectorsWhereNoTurnFits();
    void gatheringZoneTurnsAcrossTheField();
    void badInputIsRefused();
};

void TestPlannerShieh::table1_data()
{
    QTest::addColumn<int>("example");
    // Shieh (1993), Table 1, as cleaned in shieh-1993.md (planning/shieh_tables.h).
    for (const ShiehTable1Row &row : shiehTable1())
        QTest::addRow("%d: band %g, start node %d", row.example, row.bandWidth, row.startNode) << row.example;
}

void TestPlannerShieh::table1()
{
    QFETCH(int, example);
    const auto &rows = shiehTable1();
    const auto it = std::find_if(rows.begin(), rows.end(), [example](const ShiehTable1Row &r) { return r.example == example; });
    QVERIFY(it != rows.end());
    const ShiehTable1Row &row = *it;
    const Preset preset = shiehPreset();
    PlanSettings settings = preset.settings;
    settings.startNode = row.startNode;
    settings.bandWidth = row.bandWidth;
    const Plan plan = planOrFail(shiehHexagonField(), preset.machine, settings);
    const PlanStatistics &s = plan.statistics;
    if (row.counts) {
        QCOMPARE(s.loops, row.counts->loops);
        QCOMPARE(s.passes, row.counts->passes);
        QCOMPARE(countOf(plan, "u"), row.counts->uTurns);
    }
    // With R <= s/2 every pass-end turn is a U turn; alpha turns on every loop but the
    // outermost, which turns with the Fig. 1 sequence.
    QCOMPARE(countOf(plan, "u"), s.passes - 1);
    QCOMPARE(countOf(plan, "outer_corner"), 6);
    QCOMPARE(countOf(plan, "delta") + countOf(plan, "l"), 0);
    constexpr double kTolerance = 0.02; // the 2 %
    QVERIFY2(relative(s.netTime, row.paper.netTime) < kTolerance, qPrintable(QString::number(s.netTime)));
    QVERIFY2(relative(s.turningTime, row.paper.turningTime) < kTolerance, qPrintable(QString::number(s.turningTime)));
    QVERIFY2(relative(s.netLength, row.paper.netLength) < kTolerance, qPrintable(QString::number(s.netLength)));
    QVERIFY2(relative(s.turningLength, row.paper.turningLength) < kTolerance, qPrintable(QString::number(s.turningLength)));
    // The paper's booking: net is the working speed.
    QVERIFY(std::abs(s.netTime - s.netLength / preset.machine.forwardSpeed) < 1e-6);
    QVERIFY(std::abs(s.totalTime - s.netTime - s.turningTime) < 1e-9);
    QVERIFY(s.coverageRatio > 0.998);
    QVERIFY(s.unworkedArea - s.unworkedExplained < 0.01);
}

void TestPlannerShieh::table2Invariants()
{
    // Table 2, rows 11-13: one gathering zone, headlands 12, 18 and 24 m.
    const Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.zones = {ZoneMethod::Gathering};
    std::vector<double> net, turning;
    for (double headland : {12.0, 18.0, 24.0}) {
        settings.headlandWidth = headland;
        const Plan plan = planOrFail(shiehRectangleField(), machine, settings);
        net.push_back(plan.statistics.netLength);
        turning.push_back(plan.statistics.turningLength);
        QVERIFY(plan.statistics.coverageRatio > 0.998);
    }
    const double netSecond = net[2] - 2.0 * net[1] + net[0];
    const double turningSecond = turning[2] - 2.0 * turning[1] + turning[0];
    QVERIFY2(std::abs(netSecond) < 0.5, qPrintable(QString::number(netSecond)));
    // The paper: 1 026 526, 802 912, 627 297 mm: a second difference of +48 000 mm.
    QVERIFY2(std::abs(turningSecond - 48.0) < 2.0, qPrintable(QString::number(turningSecond)));
    // Net path barely moves with the headland (the paper: 4 657, 4 676, 4 694 m).
    QVERIFY(relative(net[2], net[0]) < 0.01);
}

void TestPlannerShieh::zoningCutsTurning()
{
    // The paper: zoning cuts turning; gathering over the whole centre turns the most.
    const Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    settings.zones = {ZoneMethod::Gathering};
    const double one = planOrFail(shiehRectangleField(), machine, settings).statistics.turningLength;
    settings.zones = {ZoneMethod::Casting, ZoneMethod::Gathering, ZoneMethod::Casting};
    const double three = planOrFail(shiehRectangleField(), machine, settings).statistics.turningLength;
    settings.zones = {ZoneMethod::Sequencing};
    const double sequencing = planOrFail(shiehRectangleField(), machine, settings).statistics.turningLength;
    QVERIFY(three < one);
    QVERIFY(sequencing < three);
}

void TestPlannerShieh::rule4PicksTheTurn()
{
    Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    // R <= s/2: U turns.
    Plan plan = planOrFail(shiehRectangleField(), machine, settings);
    QVERIFY(countOf(plan, "u") > 0);
    for (const PlanTurn &turn : plan.turns)
        if (turn.pass >= 0)
            QCOMPARE(turn.reason, TurnReason::RuleU);
    // R = 1.6 m > s/2, headland 12 m >= 3R + w/2 = 6.3 m: omega.
    machine.turningRadius = 1.6;
    plan = planOrFail(shiehRectangleField(), machine, settings);
    QVERIFY(countOf(plan, "omega") > 0);
    QCOMPARE(countOf(plan, "u"), 0);
    // Headland 6 m < 6.3 m: the reverse turn.
    settings.headlandWidth = 6.0;
    plan = planOrFail(shiehRectangleField(), machine, settings);
    QVERIFY(countOf(plan, "reverse") > 0);
    QCOMPARE(countOf(plan, "omega"), 0);
    for (const PlanTurn &turn : plan.turns)
        if (turn.type == TurnType::Reverse)
            QCOMPARE(turn.reason, TurnReason::RuleReverse);
    QVERIFY(plan.statistics.reverseLength > 0.0);
    QVERIFY(plan.statistics.gearShifts >= 2 * countOf(plan, "reverse"));
}

void TestPlannerShieh::restrictionsAreObeyed()
{
    const Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 15.0;
    settings.returnTurns = ReturnTurns::Figure8;
    Plan plan = planOrFail(shiehRectangleField(), machine, settings);
    int passEnds = 0;
    for (const PlanTurn &turn : plan.turns) {
        if (turn.pass < 0)
            continue;
        ++passEnds;
        QCOMPARE(turn.type, TurnType::Figure8);
        QCOMPARE(turn.reason, TurnReason::Restricted);
        // Figure 8 at R 1.4, s 3: 13 395 mm (Shieh 1993).
        QVERIFY(std::abs(turn.length - 13.395) < 0.001);
    }
    QCOMPARE(passEnds, plan.statistics.passes - 1);
    // Continuous method restricted to delta turns: no alpha anywhere; the outermost loop's
    // corners too turn with a delta.
    PlanSettings continuous = shiehPreset().settings;
    continuous.continuousTurns = ContinuousTurns::Delta;
    plan = planOrFail(shiehHexagonField(), machine, continuous);
    QCOMPARE(countOf(plan, "alpha"), 0);
    QVERIFY(countOf(plan, "delta") > 0);
    // L only: every corner an L, and the corners it leaves are reported.
    continuous.continuousTurns = ContinuousTurns::L;
    plan = planOrFail(shiehHexagonField(), machine, continuous);
    QVERIFY(countOf(plan, "l") > 30);
    double lArea = 0.0;
    for (const UnworkedArea &area : plan.unworked)
        if (area.reason == UnworkedArea::Reason::LTurnCorner)
            lArea += area.area;
    QVERIFY(lArea > 1.0);
    QVERIFY(plan.statistics.unworkedArea - plan.statistics.unworkedExplained < 0.01);
    // The L turn is the shortest corner turn (the paper's conclusion).
    QVERIFY(plan.statistics.turningLength < planOrFail(shiehHexagonField(), machine, shiehPreset().settings).statistics.turningLength);
}

void TestPlannerShieh::fastestIsNeverSlower()
{
    Machine machine = shiehPreset().machine;
    machine.turningRadius = 1.6; // U impossible: the policies differ
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    const Plan paper = planOrFail(shiehRectangleField(), machine, settings);
    settings.policy = TurnPolicy::Fastest;
    const Plan fastest = planOrFail(shiehRectangleField(), machine, settings);
    QVERIFY(fastest.statistics.totalTime <= paper.statistics.totalTime + 1e-9);
    for (const PlanTurn &turn : fastest.turns) {
        if (turn.pass < 0)
            continue;
        QCOMPARE(turn.reason, TurnReason::Fastest);
        for (const TurnCandidate &c : turn.candidates)
            if (c.fits)
                QVERIFY(turn.time <= c.time + 1e-9);
    }
}

void TestPlannerShieh::autoDirectionIsTheQuickest()
{
    const Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    settings.direction.mode = DrivingDirection::Mode::Auto;
    const Plan best = planOrFail(shiehHexagonField(), machine, settings);
    settings.direction.mode = DrivingDirection::Mode::Angle;
    // Quickest by the automatic choices' objective (stats/objective.h): the time and the
    // time to work the land left afterwards, which needs each plan's coverage.
    for (int degree = 0; degree < 180; degree += 15) {
        settings.direction.angle = radians(degree + 0.37);
        const auto other = planField(shiehHexagonField(), machine, settings);
        if (other.ok())
            QVERIFY2(best.statistics.objective <= other.value().statistics.objective + 1e-6, qPrintable(QString::number(degree)));
    }
    // The paper: guiding the passes along the longest edge needs the fewest turns and the
    // least time. On the rectangle that is along the 180 m edges rather than the 120 m ones,
    // and the quickest direction found lies within a few degrees of it.
    settings.direction.angle = 0.0;
    const Plan alongLong = planOrFail(shiehRectangleField(), machine, settings);
    settings.direction.angle = kPi / 2;
    const Plan alongShort = planOrFail(shiehRectangleField(), machine, settings);
    QVERIFY(alongLong.statistics.turns.at("u") < alongShort.statistics.turns.at("u"));
    QVERIFY(alongLong.statistics.totalTime < alongShort.statistics.totalTime);
    settings.direction.mode = DrivingDirection::Mode::Auto;
    const Plan rectangle = planOrFail(shiehRectangleField(), machine, settings);
    const double d = degrees(rectangle.direction);
    QVERIFY2(d < 5.0 || d > 175.0, qPrintable(QString::number(d)));
    QVERIFY(rectangle.statistics.totalTime <= alongLong.statistics.totalTime + 1e-9);
}

void TestPlannerShieh::autoHeadlandIsTheLeastThatFits()
{
    Machine machine = shiehPreset().machine;
    machine.turningRadius = 4.0; // wide turns: the headland must grow
    PlanSettings settings;
    settings.method = Method::Return;
    settings.policy = TurnPolicy::Fastest;
    const Plan plan = planOrFail(shiehRectangleField(), machine, settings);
    const double k = plan.headlandWidth / machine.implementWidth;
    QVERIFY(std::abs(k - std::round(k)) < 1e-9);
    for (const PlanTurn &turn : plan.turns)
        if (turn.pass >= 0)
            QVERIFY(turn.headlandDepth <= plan.headlandWidth + 1e-9);
    // One pass less of headland does not fit every turn.
    settings.headlandWidth = plan.headlandWidth - machine.implementWidth;
    if (*settings.headlandWidth > 0.0)
        QVERIFY(!planField(shiehRectangleField(), machine, settings).ok());
}

void TestPlannerShieh::clockwiseFieldMirrorsTheTurns()
{
    const Preset preset = shiehPreset();
    Field reversed = shiehHexagonField();
    std::reverse(reversed.boundary.begin(), reversed.boundary.end());
    PlanSettings settings = preset.settings;
    settings.startNode = 6; // the same start node as node 1 of the original order
    const Plan cw = planOrFail(reversed, preset.machine, settings);
    for (const PlanTurn &turn : cw.turns)
        if (turn.loop >= 0)
            QCOMPARE(turn.side, TurnSide::Right);
    QCOMPARE(cw.statistics.loops, 7);
    QVERIFY(cw.statistics.coverageRatio > 0.998);
}

void TestPlannerShieh::connectorsWhereNoTurnFits()
{
    // Wide casting turns at the hexagon's slanted ends do not fit a 9 m headland. The
    // user's headland is kept and those passes are joined by plain moves, with a warning;
    // an automatic headland grows instead.
    const Machine machine = shiehPreset().machine;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.zones = {ZoneMethod::Gathering, ZoneMethod::Casting};
    settings.headlandWidth = 9.0;
    const Plan fixed = planOrFail(shiehHexagonField(), machine, settings);
    const bool warned = std::any_of(fixed.warnings.begin(), fixed.warnings.end(),
                                    [](const Problem &p) { return p.code == ProblemCode::PlanConnectorUsed; });
    QVERIFY(warned);
    QCOMPARE(fixed.headlandWidth, 9.0);
    int transits = 0;
    for (const PathPiece &piece : fixed.pieces)
        transits += piece.kind == PieceKind::Transit ? 1 : 0;
    QVERIFY(transits > 0);
    // Every pass but one ends in a turn or a connecting move: the path is one piece.
    const Continuity c = continuity(fixed.pieces);
    QVERIFY(c.maxPositionGap < 1e-6 && c.maxHeadingGap < 1e-6);
    settings.headlandWidth.reset();
    const Plan automatic = planOrFail(shiehHexagonField(), machine, settings);
    QVERIFY(automatic.headlandWidth > 9.0);
    for (const Problem &p : automatic.warnings)
        QVERIFY(p.code != ProblemCode::PlanConnectorUsed);
}

void TestPlannerShieh::gatheringZoneTurnsAcrossTheField()
{
    // Furrow issue 9: the rectangle with R 1.6 m, a 6 m headland and one gathering zone. Its
    // last two pass ends join passes 102 m and 105 m apart; the wide U turn (two quarter
    // arcs and the straight between) needs only R + max(w/2, tractor width/2) of headland,
    // so it is used there, not a plain move.
    Machine machine = shiehPreset().machine;
    machine.turningRadius = 1.6;
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 6.0;
    settings.zones = {ZoneMethod::Gathering};
    const Field field = shiehRectangleField();
    const Plan plan = planOrFail(field, machine, settings);
    for (const Problem &p : plan.warnings)
        QVERIFY2(p.code != ProblemCode::PlanConnectorUsed, "a plain move joins two passes");
    const int passes = plan.statistics.passes;
    QCOMPARE(passes, 36);
    // Every pass end but the last is a turn: U turns where R <= spacing / 2 (rule 4), one
    // reverse turn at the zone's centre, where the neighbouring passes are 3 m < 2R apart.
    QCOMPARE(countOf(plan, "u"), passes - 2);
    QCOMPARE(countOf(plan, "reverse"), 1);
    int passEndTurns = 0;
    double widest = 0.0;
    for (const PlanTurn &turn : plan.turns)
        if (turn.pass >= 0) {
            ++passEndTurns;
            widest = std::max(widest, turn.spacing);
        }
    QCOMPARE(passEndTurns, passes - 1);
    QCOMPARE(widest, 105.0);
    // Every turn's pieces stay inside the field; at pass ends by the machine's half width.
    const ConvexPolygon polygon = makeConvexPolygon(field.boundary);
    const double halfWidth = 0.5 * std::max(machine.implementWidth, machine.tractorWidth);
    for (const PlanTurn &turn : plan.turns) {
        const std::vector<PathPiece> pieces(plan.pieces.begin() + turn.firstPiece,
                                            plan.pieces.begin() + turn.firstPiece + turn.pieceCount);
        QVERIFY(!pieces.empty());
        const double margin = turn.pass >= 0 ? halfWidth : 0.0;
        QVERIFY2(insideMargin(polygon, pieces) >= margin - 1e-6,
                 qPrintable(QStringLiteral("turn at pass %1 leaves the field").arg(turn.pass + 1)));
    }
}

void TestPlannerShieh::badInputIsRefused()
{
    const Preset preset = shiehPreset();
    Machine machine = preset.machine;
    machine.turningRadius = -1.0;
    auto plan = planField(shiehHexagonField(), machine, preset.settings);
    QVERIFY(!plan.ok());
    QCOMPARE(plan.error().front().code, ProblemCode::ParameterNotPositive);
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 80.0; // wider than the hexagon's half
    plan = planField(shiehHexagonField(), preset.machine, settings);
    QVERIFY(!plan.ok());
    QCOMPARE(plan.error().front().code, ProblemCode::PlanHeadlandTooWide);
    Field bad = shiehHexagonField();
    bad.boundary[4] = {950.0, 10.0}; // Table 1 as printed
    // Not convex: validate() warns, and the planner plans it on convex cells (issue 11).
    QCOMPARE(validate(bad).front().code, ProblemCode::FieldNotConvex);
    QVERIFY(!hasErrors(validate(bad)));
    plan = planField(bad, preset.machine, preset.settings);
    QVERIFY(plan.ok());
    QVERIFY(plan.value().cells.size() > 1);
}

QTEST_APPLESS_MAIN(TestPlannerShieh)
#include "test_planner_shieh.moc"
