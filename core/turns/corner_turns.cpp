// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/corner_turns.h"

#include "turns/turn_checks.h"

#include <algorithm>
#include <cmath>

namespace furrow {

using turn_checks::kLengthTolerance;

namespace {

constexpr PieceKind kKind = PieceKind::Turn;

TurnSide opposite(TurnSide side) { return side == TurnSide::Right ? TurnSide::Left : TurnSide::Right; }

} // namespace

Expected<Turn, Problem> cornerTurn(TurnType type, const Machine &m, double exteriorAngle, TurnSide side)
{
    if (type != TurnType::L && type != TurnType::Alpha && type != TurnType::Delta && type != TurnType::OuterCorner) {
        Problem problem = turn_checks::turnProblem(ProblemCode::TurnWrongFamily, type, {});
        problem.subject = "corner";
        return problem;
    }
    if (const auto problem = turn_checks::machineError(m))
        return *problem;
    if (const auto problem = turn_checks::angleProblem("exterior_angle_deg", exteriorAngle, kPi, false))
        return *problem;
    TurnSide built = side == TurnSide::Right ? TurnSide::Right : TurnSide::Left;
    double phi = exteriorAngle;
    if (phi < 0.0) {
        phi = -phi;
        built = opposite(built);
    }
    const double R = m.turningRadius;
    const double t = R * std::tan(0.5 * phi); // Shieh (1993): t = R tan(phi/2)

    std::vector<PathPiece> pieces;
    double cut = 0.0;
    switch (type) {
    case TurnType::L: {
        // Shieh (1993): L = R phi, the fillet tangent to both edges.
        PathBuilder path({-t, 0.0}, 0.0);
        path.arc(R, phi, Gear::Forward, kKind, SpeedClass::Curve);
        pieces = path.take();
        cut = t;
        break;
    }
    case TurnType::Alpha: {
        // Shieh (1993): alpha = t + (2 pi - phi) R + t, a forward loop outwards.
        PathBuilder path({0.0, 0.0}, 0.0);
        path.straight(t, Gear::Forward, kKind, SpeedClass::Working);
        path.arc(R, -(kTwoPi - phi), Gear::Forward, kKind, SpeedClass::Curve);
        path.straight(t, Gear::Forward, kKind, SpeedClass::Working);
        pieces = path.take();
        break;
    }
    case TurnType::Delta: {
        // Shieh (1993): delta = t forward + R phi reverse + t forward, two gear shifts. The
        // reversing arc has the alpha loop's centre (t, -R), so it ends where the loop does.
        PathBuilder path({0.0, 0.0}, 0.0);
        path.straight(t, Gear::Forward, kKind, SpeedClass::Working);
        path.arc(R, phi, Gear::Reverse, kKind, SpeedClass::Reverse);
        path.straight(t, Gear::Forward, kKind, SpeedClass::Working);
        pieces = path.take();
        break;
    }
    case TurnType::OuterCorner: {
        // Shieh (1993), Fig. 1: reverse t, fillet R phi, reverse t + e, forward e.
        const double e = std::max(0.0, (0.5 * m.implementWidth - m.implementOffset) / std::sin(phi));
        PathBuilder path({0.0, 0.0}, 0.0);
        path.straight(t, Gear::Reverse, kKind, SpeedClass::Reverse);
        path.arc(R, phi, Gear::Forward, kKind, SpeedClass::Curve);
        path.straight(t + e, Gear::Reverse, kKind, SpeedClass::Reverse);
        if (e > kLengthTolerance)
            path.straight(e, Gear::Forward, kKind, SpeedClass::Turning);
        pieces = path.take();
        break;
    }
    default:
        break;
    }

    const Vec2 outsideIncoming {0.0, -1.0};
    const Vec2 outsideOutgoing {std::sin(phi), -std::cos(phi)};
    const double outside = std::max({0.0, reach(pieces, outsideIncoming), reach(pieces, outsideOutgoing)});
    const double depth = outside + std::max(0.5 * m.implementWidth, 0.5 * m.tractorWidth);
    if (built == TurnSide::Right)
        pieces = placed(pieces, Placement {{0.0, 0.0}, 0.0, true});
    Turn turn = turnFromPieces(type, built, std::move(pieces), depth, m);
    turn.entryCut = cut;
    turn.exitCut = cut;
    return turn;
}

} // namespace furrow
