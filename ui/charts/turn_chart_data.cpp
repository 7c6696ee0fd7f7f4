// SPDX-License-Identifier: GPL-3.0-or-later
#include "charts/turn_chart_data.h"

#include "geometry/vec2.h"
#include "stats/time_budget.h"
#include "turns/turn_catalogue.h"

#include <algorithm>
#include <map>

namespace furrow {

namespace {

// Trendafilov (2018) analyses 20 <= alpha <= 90 degrees; 1 degree shows every bend.
constexpr int kFirstAngle = 20; // [deg]
constexpr int kLastAngle = 90;  // [deg]
constexpr int kAngleStep = 1;   // [deg]

// The turning directions of a turn's arcs in order: what makes it one manoeuvre. Straights
// are left out, so that one of zero length at a limit does not count as a change of form.
std::vector<bool> arcDirections(const Turn &turn)
{
    std::vector<bool> directions;
    for (const PathPiece &piece : turn.pieces)
        if (piece.isArc())
            directions.push_back(piece.curvature > 0.0);
    return directions;
}

bool isSided(TurnType type)
{
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        if (entry.type == type)
            return entry.sided;
    return false;
}

} // namespace

const std::vector<ChartTurn> &trendafilovTurns()
{
    static const std::vector<ChartTurn> turns {
        {TurnType::OblongPear, TurnSide::Left}, {TurnType::OblongPear, TurnSide::Right},
        {TurnType::Eight, TurnSide::Left},      {TurnType::Eight, TurnSide::Right},
        {TurnType::ShortenedPear, TurnSide::Left}, {TurnType::ShortenedPear, TurnSide::Right},
    };
    return turns;
}

const std::vector<ChartTurn> &shiehTurns()
{
    static const std::vector<ChartTurn> turns {
        {TurnType::U, TurnSide::Any},
        {TurnType::Reverse, TurnSide::Any},
        {TurnType::Figure8, TurnSide::Any},
        {TurnType::Omega, TurnSide::Any},
    };
    return turns;
}

double figureOf(const Turn &turn, TurnFigure figure)
{
    switch (figure) {
    case TurnFigure::Length: return turn.length;
    case TurnFigure::CurvedLength: return turn.curvedLength;
    case TurnFigure::StraightLength: return turn.straightLength;
    case TurnFigure::HeadlandDepth: return turn.headlandDepth;
    case TurnFigure::HeadlandWidth: return turn.headlandWidth;
    case TurnFigure::Time: return turn.time;
    }
    return turn.length;
}

const char *name(TurnFigure figure)
{
    switch (figure) {
    case TurnFigure::Length: return "length";
    case TurnFigure::CurvedLength: return "curved_length";
    case TurnFigure::StraightLength: return "straight_length";
    case TurnFigure::HeadlandDepth: return "headland_depth";
    case TurnFigure::HeadlandWidth: return "headland_width";
    case TurnFigure::Time: return "time";
    }
    return "";
}

std::optional<TurnFigure> parseTurnFigure(std::string_view text)
{
    for (const TurnFigure figure : {TurnFigure::Length, TurnFigure::CurvedLength, TurnFigure::StraightLength,
                                    TurnFigure::HeadlandDepth, TurnFigure::HeadlandWidth, TurnFigure::Time})
        if (text == name(figure))
            return figure;
    return std::nullopt;
}

std::vector<double> chartAngles()
{
    std::vector<double> angles;
    for (int degree = kFirstAngle; degree <= kLastAngle; degree += kAngleStep)
        angles.push_back(double(degree));
    return angles;
}

TurnSamples sampleTurn(ChartTurn turn, const Machine &machine, const std::vector<double> &angles)
{
    TurnSamples samples;
    samples.turn = turn;
    samples.angles = angles;
    samples.turns.reserve(angles.size());
    // The pass-end turns' Any is their left turn; the charts name it so.
    const TurnSide side = turn.side == TurnSide::Any ? TurnSide::Left : turn.side;
    for (const double angle : angles)
        samples.turns.push_back(buildTurn(turn.type, machine, radians(angle), side));
    return samples;
}

TurnCurve turnCurve(const TurnSamples &samples, TurnFigure figure)
{
    TurnCurve curve;
    const std::size_t count = samples.turns.size();
    std::vector<bool> form;
    bool inRun = false;
    bool problemAtLimit = false; // the problem kept is where the turn stops existing
    for (std::size_t i = 0; i < count; ++i) {
        const Expected<Turn, Problem> &turn = samples.turns[i];
        if (!turn.ok()) {
            inRun = false;
            const bool nextToTurn = (i > 0 && samples.turns[i - 1].ok()) || (i + 1 < count && samples.turns[i + 1].ok());
            if (!curve.problem || (nextToTurn && !problemAtLimit)) {
                curve.problem = turn.error();
                curve.problemAngle = samples.angles[i];
                problemAtLimit = nextToTurn;
            }
            continue;
        }
        std::vector<bool> directions = arcDirections(*turn);
        if (!inRun || directions != form)
            curve.runs.append(QList<QPointF>());
        form = std::move(directions);
        inRun = true;
        curve.exists = true;
        curve.runs.last().append(QPointF(samples.angles[i], figureOf(*turn, figure)));
    }
    return curve;
}

std::vector<PassEndSeries> passEndAngles(const Plan &plan)
{
    auto key = [](const PlanTurn &turn) {
        return std::pair(int(turn.type), isSided(turn.type) ? int(turn.side) : int(TurnSide::Any));
    };
    std::map<std::pair<int, int>, PassEndSeries> byTurn;
    for (const PlanTurn &turn : plan.turns) {
        if (turn.pass < 0)
            continue; // a corner of a loop, not a pass end
        PassEndSeries &series = byTurn[key(turn)];
        series.turn = {turn.type, isSided(turn.type) ? turn.side : TurnSide::Any};
        series.points.append(QPointF(turn.pass + 1, degrees(turn.angle)));
    }
    std::vector<PassEndSeries> result;
    for (auto &[k, series] : byTurn)
        result.push_back(std::move(series));
    return result;
}

std::vector<TimeBar> timeBars(const Plan &plan)
{
    const TimeBudget budget = timeBudget(plan);
    std::vector<TimeBar> bars;
    bars.push_back({TimeBar::Kind::Work, TurnType::U, budget.work});
    for (const auto &[type, seconds] : budget.turns)
        bars.push_back({TimeBar::Kind::Turns, type, seconds});
    bars.push_back({TimeBar::Kind::Reversing, TurnType::U, budget.reversing});
    bars.push_back({TimeBar::Kind::GearShifts, TurnType::U, budget.gearShifts});
    bars.push_back({TimeBar::Kind::Transits, TurnType::U, budget.transits});
    return bars;
}

} // namespace furrow
