// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"
#include "planning/plan.h"
#include "turns/turn.h"
#include "util/expected.h"

#include <QList>
#include <QPointF>

#include <optional>
#include <string_view>
#include <vector>

namespace furrow {

/// The series of the charts, taken from core's results: the turn library's turns at sample
/// angles and the plan's turns and time. Plain functions and values, no widgets, so that
/// what a chart draws can be checked against core directly.

/// A turn as the charts tell them apart: Trendafilov's turns differ left and right, the
/// other families only mirror (side Any).
struct ChartTurn {
    TurnType type {TurnType::U};
    TurnSide side {TurnSide::Any};

    bool operator==(const ChartTurn &) const = default;
};

/// Trendafilov's six turns in the order of his Fig. 2 (a-f): oblong pear-shaped left and
/// right, eight-shaped left and right, shortened pear-shaped left and right.
const std::vector<ChartTurn> &trendafilovTurns();
/// Shieh's four pass-end turns: U, reverse (the inverted triangle), figure-8, omega.
const std::vector<ChartTurn> &shiehTurns();

/// A figure of a turn that a chart plots against alpha.
enum class TurnFigure {
    Length,         ///< l_T [m]
    CurvedLength,   ///< l_c [m]
    StraightLength, ///< l_s [m]
    HeadlandDepth,  ///< E [m], the least headland the turn needs
    HeadlandWidth,  ///< k * B [m], that headland in whole passes
    Time,           ///< t [s]
};

/// The figure's value for a turn, as the turn library computed it.
double figureOf(const Turn &turn, TurnFigure figure);
/// "length", "curved_length", "straight_length", "headland_depth", "headland_width", "time".
const char *name(TurnFigure figure);
std::optional<TurnFigure> parseTurnFigure(std::string_view text);

/// Trendafilov's range of alpha, 20 to 90 degrees, in steps of 1 degree. [deg]
std::vector<double> chartAngles();

/// One turn built by the catalogue (buildTurn) at every sample angle.
struct TurnSamples {
    ChartTurn turn;
    std::vector<double> angles;                 // [deg]
    std::vector<Expected<Turn, Problem>> turns; ///< one per angle
};

TurnSamples sampleTurn(ChartTurn turn, const Machine &machine, const std::vector<double> &angles);

/// One figure of a turn against alpha as a chart draws it.
struct TurnCurve {
    /// Points (alpha [deg], the figure in its unit). A run ends where the turn does not exist
    /// or changes its form (the sequence of its arcs' directions: the eight-shaped turn goes
    /// round one more circle below asin(s / 2R)), so no line joins two different manoeuvres.
    QList<QList<QPointF>> runs;
    /// Why the curve stops: the problem at the sample next to the feasible range (at the
    /// first sample when the turn exists at none); empty when it exists at every sample.
    std::optional<Problem> problem;
    double problemAngle {0.0}; // [deg] the sample of that problem
    bool exists {false};       ///< the turn exists at one sample at least
};

TurnCurve turnCurve(const TurnSamples &samples, TurnFigure figure);

/// The headland angle at every pass end of a plan, grouped by the turn chosen there: points
/// (pass number from 1, alpha [deg], signed as Trendafilov's Fig. 1), in the order of the
/// turn types, then left before right.
struct PassEndSeries {
    ChartTurn turn;
    QList<QPointF> points;
};

std::vector<PassEndSeries> passEndAngles(const Plan &plan);

/// One bar of where a plan's time goes (timeBudget() of core, in this order: work, the
/// turns by type, reversing, gear shifts, transits). Work, reversing, gear shifts and
/// transits are always there, a turn type when the plan uses it.
struct TimeBar {
    enum class Kind { Work, Turns, Reversing, GearShifts, Transits };
    Kind kind {Kind::Work};
    TurnType type {TurnType::U}; ///< Kind::Turns: which turns
    double seconds {0.0};        // [s]
};

std::vector<TimeBar> timeBars(const Plan &plan);

} // namespace furrow
