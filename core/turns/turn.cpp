// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/turn.h"

#include "model/field.h"
#include "model/timing.h"
#include "turns/turn_checks.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace furrow {

namespace {

constexpr std::array<std::pair<TurnType, const char *>, 12> kTurnTypes {{
    {TurnType::U, "u"},
    {TurnType::Reverse, "reverse"},
    {TurnType::Figure8, "figure8"},
    {TurnType::Omega, "omega"},
    {TurnType::L, "l"},
    {TurnType::Delta, "delta"},
    {TurnType::Alpha, "alpha"},
    {TurnType::OuterCorner, "outer_corner"},
    {TurnType::OblongPear, "oblong_pear"},
    {TurnType::ShortenedPear, "shortened_pear"},
    {TurnType::Eight, "eight"},
    {TurnType::Keyhole, "keyhole"},
}};

constexpr std::array<std::pair<TurnSide, const char *>, 3> kTurnSides {{
    {TurnSide::Left, "left"},
    {TurnSide::Right, "right"},
    {TurnSide::Any, "any"},
}};

// Relative slack of passesFor(): a depth that is k * B up to rounding needs k passes.
constexpr double kPassRounding = 1e-9;

} // namespace

const char *name(TurnType type)
{
    for (const auto &[value, text] : kTurnTypes)
        if (value == type)
            return text;
    return "";
}

const char *name(TurnSide side)
{
    for (const auto &[value, text] : kTurnSides)
        if (value == side)
            return text;
    return "";
}

std::optional<TurnType> parseTurnType(std::string_view text)
{
    for (const auto &[value, name] : kTurnTypes)
        if (text == name)
            return value;
    return std::nullopt;
}

std::optional<TurnSide> parseTurnSide(std::string_view text)
{
    for (const auto &[value, name] : kTurnSides)
        if (text == name)
            return value;
    return std::nullopt;
}

std::string allowedTurnTypes()
{
    std::string out;
    for (const auto &[value, text] : kTurnTypes) {
        if (!out.empty())
            out += ", ";
        out += text;
    }
    return out;
}

int passesFor(double depth, double implementWidth)
{
    if (!(depth > 0.0) || !(implementWidth > 0.0))
        return 0;
    return int(std::ceil(depth / implementWidth - kPassRounding));
}

Turn turnFromPieces(TurnType type, TurnSide side, std::vector<PathPiece> pieces, double headlandDepth,
                    const Machine &machine)
{
    Turn turn;
    turn.type = type;
    turn.side = side;
    turn.pieces = std::move(pieces);
    for (const PathPiece &piece : turn.pieces) {
        (piece.isArc() ? turn.curvedLength : turn.straightLength) += piece.length;
        if (piece.gear == Gear::Reverse)
            turn.reverseLength += piece.length;
    }
    turn.length = totalLength(turn.pieces);
    int boundaryShifts = 0;
    if (!turn.pieces.empty()) {
        boundaryShifts += turn.pieces.front().gear == Gear::Reverse ? 1 : 0;
        boundaryShifts += turn.pieces.back().gear == Gear::Reverse ? 1 : 0;
    }
    turn.gearShifts = gearChanges(turn.pieces) + boundaryShifts;
    turn.time = travelTime(turn.pieces, machine) + boundaryShifts * machine.gearShiftTime;
    turn.headlandDepth = headlandDepth;
    turn.passes = passesFor(headlandDepth, machine.implementWidth);
    turn.headlandWidth = turn.passes * machine.implementWidth;
    return turn;
}

double reach(const std::vector<PathPiece> &pieces, const Vec2 &direction)
{
    double best = -std::numeric_limits<double>::infinity();
    for (const PathPiece &piece : pieces) {
        best = std::max({best, piece.start.dot(direction), piece.end().dot(direction)});
        if (!piece.isArc())
            continue;
        // The point of the arc's circle farthest along `direction` is centre + r * direction;
        // it belongs to the arc when its polar angle lies inside the swept range.
        const double radius = 1.0 / std::abs(piece.curvature);
        const double turnSign = piece.curvature > 0.0 ? 1.0 : -1.0;
        const double motion = piece.motionHeading();
        const Vec2 centre = piece.start + turnSign * radius * leftNormal(unitVector(motion));
        const double startPolar = motion - turnSign * kPi / 2.0;
        const double targetPolar = std::atan2(direction.y(), direction.x());
        // Angle still to sweep, in the arc's own sense of rotation, from its start to the target.
        double ahead = std::fmod(turnSign * (targetPolar - startPolar), kTwoPi);
        if (ahead < 0.0)
            ahead += kTwoPi;
        if (ahead <= std::abs(piece.sweep()))
            best = std::max(best, centre.dot(direction) + radius);
    }
    return best;
}

namespace turn_checks {

std::optional<Problem> machineError(const Machine &machine)
{
    for (const Problem &problem : validate(machine)) {
        if (!problem.isError() || problem.code == ProblemCode::SpacingWiderThanImplement)
            continue;
        // A turn's spacing is the distance between the two passes it joins: in a gathering
        // or casting zone that is up to the field's width, not a size of the machine.
        const bool wideSpacing = problem.code == ProblemCode::ParameterTooLarge && problem.subject == "pass_spacing_m";
        if (wideSpacing && machine.passSpacing <= kMaximumFieldExtent)
            continue;
        if (wideSpacing) {
            Problem tooWide = problem;
            tooWide.values = {machine.passSpacing, kMaximumFieldExtent};
            return tooWide;
        }
        return problem;
    }
    return std::nullopt;
}

std::optional<Problem> angleProblem(const char *subject, double angle, double maxSize, bool maxIncluded)
{
    const double size = std::abs(angle);
    const bool allowed = size > 0.0 && (maxIncluded ? size <= maxSize : size < maxSize);
    if (allowed)
        return std::nullopt;
    Problem problem {ProblemCode::AngleOutOfRange};
    problem.subject = subject;
    problem.values = {degrees(angle), degrees(maxSize), maxIncluded ? 1.0 : 0.0};
    return problem;
}

Problem turnProblem(ProblemCode code, TurnType type, std::vector<double> values)
{
    Problem problem {code};
    problem.detail = name(type);
    problem.values = std::move(values);
    return problem;
}

} // namespace turn_checks

} // namespace furrow
