// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/pass_end_turns.h"

#include "turns/turn_checks.h"

#include <algorithm>
#include <cmath>

namespace furrow {

using turn_checks::kLengthTolerance;
using turn_checks::turnProblem;

namespace {

constexpr PieceKind kKind = PieceKind::Turn;

void arc(PathBuilder &path, double radius, double angle)
{
    path.arc(radius, angle, Gear::Forward, kKind, SpeedClass::Curve);
}

void forward(PathBuilder &path, double length)
{
    if (length > kLengthTolerance)
        path.straight(length, Gear::Forward, kKind, SpeedClass::Straight);
}

// The square turn from the origin (yaw 0) to (0, s) (yaw pi), left, or the reason it cannot
// be built.
std::optional<Problem> squareTurn(PathBuilder &path, TurnType type, double s, double R)
{
    switch (type) {
    case TurnType::U:
        // Shieh (1993): U = pi R + s - 2R, possible only when s >= 2R.
        if (s < 2.0 * R - kLengthTolerance)
            return turnProblem(ProblemCode::TurnNeedsWiderSpacing, type, {s, 2.0 * R});
        arc(path, R, kPi / 2.0);
        forward(path, s - 2.0 * R);
        arc(path, R, kPi / 2.0);
        return std::nullopt;
    case TurnType::Reverse:
        // Shieh (1993): the U turn's points with the middle driven in reverse,
        // pi R forward + (2R - s) reverse; for s >= 2R it is the U turn.
        arc(path, R, kPi / 2.0);
        if (s < 2.0 * R - kLengthTolerance)
            path.straight(2.0 * R - s, Gear::Reverse, kKind, SpeedClass::Reverse);
        else
            forward(path, s - 2.0 * R);
        arc(path, R, kPi / 2.0);
        return std::nullopt;
    case TurnType::Figure8: {
        // Shieh (1993): R (pi + 4a), a = atan2(2h, 2R - s), h = sqrt(4R^2 - ((2R - s)/2)^2).
        // The head circle can touch both side circles only while they are at most 4R apart.
        if (s > 6.0 * R + kLengthTolerance)
            return turnProblem(ProblemCode::TurnNeedsNarrowerSpacing, type, {s, 6.0 * R});
        const double half = R - 0.5 * s;
        const double h = std::sqrt(std::max(0.0, 4.0 * R * R - half * half));
        const double a = std::atan2(2.0 * h, 2.0 * R - s);
        arc(path, R, a);
        arc(path, R, -(kPi + 2.0 * a));
        arc(path, R, a);
        return std::nullopt;
    }
    case TurnType::Omega: {
        // Shieh (1993): like the figure-8 with the side circles outside the strip and the head
        // turning the other way; the head circle touches both only when s <= 2R.
        if (s > 2.0 * R + kLengthTolerance)
            return turnProblem(ProblemCode::TurnNeedsNarrowerSpacing, type, {s, 2.0 * R});
        const double rise = R + 0.5 * s;
        const double x = std::sqrt(std::max(0.0, 4.0 * R * R - rise * rise));
        const double b = std::atan2(x, rise);
        arc(path, R, -b);
        arc(path, R, kPi + 2.0 * b);
        arc(path, R, -b);
        return std::nullopt;
    }
    default:
        break;
    }
    Problem problem = turnProblem(ProblemCode::TurnWrongFamily, type, {});
    problem.subject = "pass_end";
    return problem;
}

} // namespace

Expected<Turn, Problem> passEndTurn(TurnType type, const Machine &m, TurnSide side, double offset)
{
    if (const auto problem = turn_checks::machineError(m))
        return *problem;
    if (!std::isfinite(offset)) {
        Problem problem {ProblemCode::ParameterNotFinite};
        problem.subject = "turn_offset_m";
        problem.values = {offset};
        return problem;
    }
    const double s = m.passSpacing;
    const double R = m.turningRadius;
    PathBuilder path({0.0, 0.0}, 0.0);
    forward(path, offset); // rule 5: the worked pass is the shorter one
    if (const auto problem = squareTurn(path, type, s, R))
        return *problem;
    forward(path, -offset); // rule 5: the next pass is the shorter one
    std::vector<PathPiece> pieces = path.take();

    const double halfWidth = std::max(0.5 * m.implementWidth, 0.5 * m.tractorWidth);
    const double depth = reach(pieces, {1.0, 0.0}) - std::max(0.0, offset) + halfWidth;
    const TurnSide built = side == TurnSide::Right ? TurnSide::Right : TurnSide::Left;
    if (built == TurnSide::Right)
        pieces = placed(pieces, Placement {{0.0, 0.0}, 0.0, true});
    return turnFromPieces(type, built, std::move(pieces), depth, m);
}

} // namespace furrow
