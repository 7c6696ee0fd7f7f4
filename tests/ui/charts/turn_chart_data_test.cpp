// SPDX-License-Identifier: GPL-3.0-or-later
// turn_chart_data: the charts' series taken from core. Curves break where Trendafilov's
// eight-shaped turn changes form (alpha = asin(s / 2R), the paper's vertical line) and stop
// where the turn library has no turn, keeping the library's reason; the plan's bars add up
// to its total time and its gear shifts; the pass ends are the plan's.
#include "charts/turn_chart_data.h"

#include "model/presets.h"
#include "planning/planner.h"
#include "turns/turn_catalogue.h"

#include <QTest>

#include <cmath>

using namespace furrow;

namespace {

Machine longDrawbarMachine()
{
    Machine m = trendafilovPreset().machine;
    m.implementWidth = 6.0;
    m.passSpacing = 6.0;
    m.kinematicLength = 5.0;
    m.turningRadius = 4.5;
    return m;
}

int pointCount(const TurnCurve &curve)
{
    int count = 0;
    for (const QList<QPointF> &run : curve.runs)
        count += int(run.size());
    return count;
}

} // namespace

class TurnChartDataTest : public QObject {
    Q_OBJECT

private slots:
    void anglesAreTrendafilovsRange();
    void pointsAreTheLibrarysFigures_data();
    void pointsAreTheLibrarysFigures();
    void eightBreaksWhereItChangesForm();
    void curveStopsWithTheLibrarysReason();
    void timeBarsAddUpToTheTotal_data();
    void timeBarsAddUpToTheTotal();
};

void TurnChartDataTest::anglesAreTrendafilovsRange()
{
    const std::vector<double> angles = chartAngles();
    QCOMPARE(int(angles.size()), 71);
    QCOMPARE(angles.front(), 20.0);
    QCOMPARE(angles.back(), 90.0);
}

void TurnChartDataTest::pointsAreTheLibrarysFigures_data()
{
    QTest::addColumn<int>("figure");
    for (const TurnFigure figure : {TurnFigure::Length, TurnFigure::CurvedLength, TurnFigure::StraightLength,
                                    TurnFigure::HeadlandDepth, TurnFigure::HeadlandWidth, TurnFigure::Time})
        QTest::newRow(name(figure)) << int(figure);
}

void TurnChartDataTest::pointsAreTheLibrarysFigures()
{
    QFETCH(int, figure);
    const TurnFigure which = TurnFigure(figure);
    QCOMPARE(parseTurnFigure(name(which)), std::optional<TurnFigure>(which));
    const Machine machine = trendafilovPreset().machine;
    // Trendafilov's worked example, alpha 60 degrees: the shortened pear-shaped left turn
    // is S 1.4, L 60, S 4.1569, L 210, R 90 (Table 1 as geometry).
    const Expected<Turn, Problem> shortened = buildTurn(TurnType::ShortenedPear, machine, radians(60.0), TurnSide::Left);
    QVERIFY(shortened.ok());
    QVERIFY(std::abs(shortened->straightLength - (1.4 + 3.6 / std::sin(radians(60.0)))) < 1e-3);
    QVERIFY(std::abs(shortened->curvedLength - 2.0 * kPi * 3.7) < 1e-9);

    for (const ChartTurn &turn : trendafilovTurns()) {
        const TurnCurve curve = turnCurve(sampleTurn(turn, machine, chartAngles()), which);
        QCOMPARE(pointCount(curve), 71); // every one of the six exists at every alpha for this unit
        for (const QList<QPointF> &run : curve.runs)
            for (const QPointF &point : run) {
                const Expected<Turn, Problem> built = buildTurn(turn.type, machine, radians(point.x()), turn.side);
                QVERIFY(built.ok());
                QCOMPARE(point.y(), figureOf(*built, which));
            }
    }
}

void TurnChartDataTest::eightBreaksWhereItChangesForm()
{
    for (const Machine &machine : {trendafilovPreset().machine, longDrawbarMachine()}) {
        // Trendafilov (2018): the eight-shaped turn changes form at alpha = asin(B / 2R).
        const double change = degrees(std::asin(machine.passSpacing / (2.0 * machine.turningRadius)));
        QVERIFY(change > 20.0 && change < 90.0);
        for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            const TurnCurve curve = turnCurve(sampleTurn({TurnType::Eight, side}, machine, chartAngles()), TurnFigure::Length);
            QCOMPARE(curve.runs.size(), 2);
            QVERIFY(curve.runs[0].last().x() < change);
            QVERIFY(curve.runs[1].first().x() > change);
            QVERIFY(curve.runs[1].first().x() - curve.runs[0].last().x() <= 1.0);
            QVERIFY(!curve.problem);
        }
        // The right eight goes round one circle more above the change: its length jumps.
        const TurnCurve right = turnCurve(sampleTurn({TurnType::Eight, TurnSide::Right}, machine, chartAngles()),
                                          TurnFigure::CurvedLength);
        const double jump = right.runs[1].first().y() - right.runs[0].last().y();
        QVERIFY(jump > kPi * machine.turningRadius);
    }
    // The pear-shaped turns keep one form over the whole range.
    const TurnCurve oblong = turnCurve(sampleTurn({TurnType::OblongPear, TurnSide::Left}, trendafilovPreset().machine,
                                                  chartAngles()), TurnFigure::Length);
    QCOMPARE(oblong.runs.size(), 1);
}

void TurnChartDataTest::curveStopsWithTheLibrarysReason()
{
    const Machine machine = longDrawbarMachine();
    // R < l_a: no shortened pear-shaped turn at any alpha.
    const TurnCurve shortened = turnCurve(sampleTurn({TurnType::ShortenedPear, TurnSide::Left}, machine, chartAngles()),
                                          TurnFigure::Length);
    QVERIFY(shortened.runs.isEmpty());
    QVERIFY(!shortened.exists);
    QVERIFY(shortened.problem);
    QCOMPARE(shortened.problem->code, ProblemCode::TurnRadiusBelowKinematicLength);

    // l_a sin(alpha) <= R: the oblong pear-shaped turns exist only up to asin(R / l_a).
    const double limit = degrees(std::asin(machine.turningRadius / machine.kinematicLength));
    for (const TurnSide side : {TurnSide::Left, TurnSide::Right}) {
        const TurnCurve oblong = turnCurve(sampleTurn({TurnType::OblongPear, side}, machine, chartAngles()),
                                           TurnFigure::Length);
        QVERIFY(oblong.exists);
        QCOMPARE(oblong.runs.size(), 1);
        QCOMPARE(oblong.runs[0].first().x(), 20.0);
        QVERIFY(oblong.runs[0].last().x() <= limit);
        QVERIFY(oblong.runs[0].last().x() > limit - 1.0);
        QVERIFY(oblong.problem);
        QCOMPARE(oblong.problem->code, ProblemCode::TurnKinematicLengthTooLong);
        // The reason is the one where the curve stops, the first alpha without the turn.
        QCOMPARE(oblong.problemAngle, oblong.runs[0].last().x() + 1.0);
    }

    // Shieh's U turn needs s >= 2R: none for either machine.
    const TurnCurve u = turnCurve(sampleTurn({TurnType::U, TurnSide::Any}, machine, chartAngles()), TurnFigure::Time);
    QVERIFY(!u.exists);
    QCOMPARE(u.problem->code, ProblemCode::TurnNeedsWiderSpacing);
}

void TurnChartDataTest::timeBarsAddUpToTheTotal_data()
{
    QTest::addColumn<int>("method");
    QTest::newRow("Shieh 1993, continuous") << int(Method::Continuous);
    QTest::newRow("Trendafilov 2018, return") << int(Method::Return);
}

void TurnChartDataTest::timeBarsAddUpToTheTotal()
{
    QFETCH(int, method);
    const Preset preset = Method(method) == Method::Continuous ? shiehPreset() : trendafilovPreset();
    Field field = shiehHexagonField();
    if (Method(method) == Method::Return)
        field.boundary = {{0.0, 0.0}, {160.0, 0.0}, {130.0, 90.0}, {25.0, 80.0}};
    const Expected<Plan, Problems> plan = planField(field, preset.machine, preset.settings);
    QVERIFY(plan.ok());
    const PlanStatistics &stats = plan->statistics;

    const std::vector<TimeBar> bars = timeBars(*plan);
    double sum = 0.0;
    double turns = 0.0;
    for (const TimeBar &bar : bars) {
        QVERIFY(bar.seconds >= 0.0);
        sum += bar.seconds;
        if (bar.kind == TimeBar::Kind::Turns) {
            turns += bar.seconds;
            // A bar for every turn type the plan uses, and only those.
            QVERIFY(stats.turns.count(name(bar.type)) == 1);
        }
        if (bar.kind == TimeBar::Kind::GearShifts)
            QCOMPARE(bar.seconds, stats.gearShifts * preset.machine.gearShiftTime);
    }
    QVERIFY(std::abs(sum - stats.totalTime) < 1e-9 * stats.totalTime);
    QCOMPARE(bars.front().kind, TimeBar::Kind::Work);
    QCOMPARE(bars.back().kind, TimeBar::Kind::Transits);
    QVERIFY(turns > 0.0);

    // The pass ends are the plan's pass-end turns, with their signed alpha.
    int passEnds = 0;
    for (const PlanTurn &turn : plan->turns)
        passEnds += turn.pass >= 0 ? 1 : 0;
    int shown = 0;
    for (const PassEndSeries &series : passEndAngles(*plan)) {
        for (const QPointF &point : series.points) {
            bool found = false;
            for (const PlanTurn &turn : plan->turns)
                found = found || (turn.pass + 1 == qRound(point.x()) && degrees(turn.angle) == point.y() && turn.type == series.turn.type);
            QVERIFY(found);
        }
        shown += int(series.points.size());
    }
    QCOMPARE(shown, passEnds);
    if (Method(method) == Method::Return)
        QVERIFY(passEnds > 10);
}

QTEST_MAIN(TurnChartDataTest)
#include "turn_chart_data_test.moc"
