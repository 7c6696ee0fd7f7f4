// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/trailed_turns.h"

#include "turns/turn_checks.h"

#include <algorithm>
#include <cmath>

namespace furrow {

using turn_checks::kLengthTolerance;
using turn_checks::turnProblem;

namespace {

constexpr PieceKind kKind = PieceKind::Turn;
// Relative slack on the feasibility limits, so that a limit met exactly is not refused.
constexpr double kLimitRounding = 1e-12;

// A chain of forward arcs of one radius and forward straights.
class Chain {
public:
    Chain(Vec2 start, double heading, double radius) : path_(start, heading), radius_(radius) {}
    Chain &left(double angle) { path_.arc(radius_, angle, Gear::Forward, kKind, SpeedClass::Curve); return *this; }
    Chain &right(double angle) { path_.arc(radius_, -angle, Gear::Forward, kKind, SpeedClass::Curve); return *this; }
    Chain &straight(double length)
    {
        if (length > kLengthTolerance)
            path_.straight(length, Gear::Forward, kKind, SpeedClass::Straight);
        return *this;
    }
    std::vector<PathPiece> take() { return path_.take(); }

private:
    PathBuilder path_;
    double radius_;
};

} // namespace

Expected<Turn, Problem> trailedTurn(TurnType type, const Machine &m, double alpha, TurnSide side)
{
    if (type != TurnType::OblongPear && type != TurnType::ShortenedPear && type != TurnType::Eight) {
        Problem problem = turnProblem(ProblemCode::TurnWrongFamily, type, {});
        problem.subject = "trailed";
        return problem;
    }
    if (const auto problem = turn_checks::machineError(m))
        return *problem;
    if (const auto problem = turn_checks::angleProblem("alpha_deg", alpha, kPi / 2.0, true))
        return *problem;

    const TurnSide requested = side == TurnSide::Right ? TurnSide::Right : TurnSide::Left;
    // Trendafilov (2018): for alpha < 0 use |alpha| and swap left and right, then mirror.
    const bool mirrored = alpha < 0.0;
    const bool left = (requested == TurnSide::Left) != mirrored;
    const double a = std::abs(alpha);
    const double B = m.implementWidth;
    const double s = m.passSpacing;
    const double R = m.turningRadius;
    const double la = m.kinematicLength;
    const double sinA = std::sin(a);
    const double d = s / sinA; // along the boundary between the two passes

    const Vec2 h {-std::cos(a), sinA};
    const double yaw = kPi - a;
    const Vec2 p0 = (0.5 * B * std::cos(a) / sinA) * h;
    Chain chain(p0 + la * h, yaw, R);

    switch (type) {
    case TurnType::OblongPear: {
        // The loop circle and the last circle touch; their centres differ in depth by
        // 2 l_a sin a, which fixes delta and the boundary straight.
        const double slack = left ? std::asin(std::min(1.0, s / (2.0 * R))) : kPi / 2.0;
        const double longest = R * std::sin(std::min(kPi / 2.0, a + slack)) / sinA;
        if (la > longest * (1.0 + kLimitRounding) + kLengthTolerance)
            return turnProblem(ProblemCode::TurnKinematicLengthTooLong, type, {la, longest, degrees(alpha)});
        const double delta = std::asin(std::min(1.0, la * sinA / R));
        if (left)
            chain.left(a).straight(d + 2.0 * R * std::sin(a - delta) / sinA).left(1.5 * kPi - delta).right(kPi / 2.0 + a - delta);
        else
            chain.right(kPi - a).straight(d + 2.0 * R * std::sin(a + delta) / sinA).right(1.5 * kPi - delta).left(1.5 * kPi - a - delta);
        break;
    }
    case TurnType::ShortenedPear:
        // The loop circle sits 2R deeper than the exit circle: the first run is 2(R - l_a).
        if (R < la * (1.0 - kLimitRounding) - kLengthTolerance)
            return turnProblem(ProblemCode::TurnRadiusBelowKinematicLength, type, {R, la});
        chain.straight(2.0 * (R - la));
        if (left)
            chain.left(a).straight(d).left(1.5 * kPi - a).right(kPi / 2.0);
        else
            chain.right(kPi - a).straight(d).right(kPi / 2.0 + a).left(kPi / 2.0);
        break;
    case TurnType::Eight:
        if (d < 2.0 * R) {
            // The first and exit circles overlap: go round one more circle.
            if (left)
                chain.left(a + kPi / 2.0).right(1.5 * kPi).straight(2.0 * R - d).right(a);
            else
                chain.right(1.5 * kPi - a).left(1.5 * kPi).straight(2.0 * R - d).left(kPi - a);
        } else {
            if (left)
                chain.left(a).straight(d - 2.0 * R).left(kPi / 2.0).right(1.5 * kPi + a);
            else
                chain.right(kPi - a).straight(d - 2.0 * R).right(kPi / 2.0).left(kPi / 2.0 - a);
        }
        chain.straight(2.0 * la);
        break;
    default:
        break;
    }

    std::vector<PathPiece> pieces = chain.take();
    const double depth = reach(pieces, {0.0, 1.0}) + 0.5 * B; // Trendafilov's E
    if (mirrored)
        pieces = placed(pieces, Placement {{0.0, 0.0}, kPi, true}); // x -> -x
    return turnFromPieces(type, requested, std::move(pieces), depth, m);
}

} // namespace furrow
