// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Checks every turn of the library must pass, shared by the turn tests.

#include "geometry/path_piece.h"
#include "model/machine.h"
#include "turns/turn.h"

#include <QString>

#include <cmath>
#include <utility>

namespace furrow::test {

inline constexpr double kGapTolerance = 1e-9;     // [m] and [rad] between consecutive pieces
inline constexpr double kLengthTolerance = 1e-9;  // [m] sums of pieces against the figures
inline constexpr double kPoseTolerance = 1e-8;    // [m] and [rad] where a turn starts and ends

/// Where and how the tractor stands: position and yaw.
struct Pose {
    Vec2 position;
    double yaw;
};

inline bool samePose(const Vec2 &position, double yaw, const Pose &expected)
{
    return (position - expected.position).norm() < kPoseTolerance
        && std::abs(wrapAngle(yaw - expected.yaw)) < kPoseTolerance;
}

inline QString describe(const Vec2 &p, double yaw)
{
    return QStringLiteral("(%1, %2) yaw %3 deg").arg(p.x(), 0, 'f', 9).arg(p.y(), 0, 'f', 9).arg(degrees(yaw), 0, 'f', 6);
}

/// Empty when the turn is drivable geometry whose figures are its pieces' (see turn.h), and
/// it runs from `start` to `end`; otherwise what is wrong.
inline QString invariantFailure(const Turn &turn, const Machine &machine, const Pose &start, const Pose &end)
{
    if (turn.pieces.empty())
        return QStringLiteral("no pieces");
    double sum = 0.0, curved = 0.0, straight = 0.0, reversed = 0.0;
    for (const PathPiece &piece : turn.pieces) {
        if (!std::isfinite(piece.length) || !(piece.length > 0.0))
            return QStringLiteral("a piece of length %1").arg(piece.length);
        if (!std::isfinite(piece.start.x()) || !std::isfinite(piece.start.y()) || !std::isfinite(piece.heading))
            return QStringLiteral("a piece that starts nowhere");
        // Never tighter than the turning radius.
        if (std::abs(piece.curvature) > (1.0 + 1e-12) / machine.turningRadius)
            return QStringLiteral("curvature %1 tighter than 1/R = %2").arg(piece.curvature).arg(1.0 / machine.turningRadius);
        if (piece.kind != PieceKind::Turn)
            return QStringLiteral("a piece that is not PieceKind::Turn");
        if ((piece.gear == Gear::Reverse) != (piece.speed == SpeedClass::Reverse))
            return QStringLiteral("a reverse piece not at the reverse speed, or the other way round");
        sum += piece.length;
        (piece.isArc() ? curved : straight) += piece.length;
        if (piece.gear == Gear::Reverse)
            reversed += piece.length;
    }
    // Continuous in position and in yaw; cusps only where the gear changes, because the yaw
    // is continuous there while the direction of motion turns round.
    const Continuity gaps = continuity(turn.pieces);
    if (gaps.maxPositionGap > kGapTolerance || gaps.maxHeadingGap > kGapTolerance)
        return QStringLiteral("gaps: position %1 m, heading %2 rad").arg(gaps.maxPositionGap).arg(gaps.maxHeadingGap);
    if (std::abs(turn.length - sum) > kLengthTolerance || std::abs(turn.length - totalLength(turn.pieces)) > kLengthTolerance)
        return QStringLiteral("length %1 is not the sum of the pieces %2").arg(turn.length).arg(sum);
    if (std::abs(turn.curvedLength - curved) > kLengthTolerance || std::abs(turn.straightLength - straight) > kLengthTolerance)
        return QStringLiteral("curved %1 / straight %2 are not the pieces' %3 / %4")
            .arg(turn.curvedLength).arg(turn.straightLength).arg(curved).arg(straight);
    if (std::abs(turn.reverseLength - reversed) > kLengthTolerance)
        return QStringLiteral("reverse %1 is not the reverse pieces' %2").arg(turn.reverseLength).arg(reversed);
    const int boundary = (turn.pieces.front().gear == Gear::Reverse ? 1 : 0) + (turn.pieces.back().gear == Gear::Reverse ? 1 : 0);
    if (turn.gearShifts != gearChanges(turn.pieces) + boundary)
        return QStringLiteral("gear shifts %1, the pieces have %2 and %3 at the ends")
            .arg(turn.gearShifts).arg(gearChanges(turn.pieces)).arg(boundary);
    if (!std::isfinite(turn.time) || !(turn.time > 0.0))
        return QStringLiteral("time %1").arg(turn.time);
    const double B = machine.implementWidth;
    if (!std::isfinite(turn.headlandDepth) || !(turn.headlandDepth > 0.0))
        return QStringLiteral("headland depth %1").arg(turn.headlandDepth);
    if (turn.passes * B < turn.headlandDepth - 1e-9 * B || (turn.passes - 1) * B >= turn.headlandDepth)
        return QStringLiteral("passes %1 of %2 m for a depth of %3 m").arg(turn.passes).arg(B).arg(turn.headlandDepth);
    if (std::abs(turn.headlandWidth - turn.passes * B) > kLengthTolerance)
        return QStringLiteral("headland width %1 is not k B").arg(turn.headlandWidth);
    const PathPiece &first = turn.pieces.front();
    const PathPiece &last = turn.pieces.back();
    if (!samePose(first.start, first.heading, start))
        return QStringLiteral("starts at %1, expected %2").arg(describe(first.start, first.heading), describe(start.position, start.yaw));
    if (!samePose(last.end(), last.endHeading(), end))
        return QStringLiteral("ends at %1, expected %2").arg(describe(last.end(), last.endHeading()), describe(end.position, end.yaw));
    return QString();
}

// Where each family's turns start and end, as their headers document it.

/// passEndTurn(): from the origin (yaw 0) to (offset, +-s) (yaw pi); Any is Left.
inline std::pair<Pose, Pose> passEndPoses(const Machine &m, TurnSide side, double offset)
{
    const double y = side == TurnSide::Right ? -m.passSpacing : m.passSpacing;
    return {Pose {Vec2(0.0, 0.0), 0.0}, Pose {Vec2(offset, y), kPi}};
}

/// cornerTurn(): arriving along +x at the corner (the origin), leaving along phi (Left) or
/// -phi (Right); a negative phi is the other side. L runs from t before to t after the corner.
inline std::pair<Pose, Pose> cornerPoses(TurnType type, double phi, TurnSide side, double R)
{
    const double sign = (side == TurnSide::Right ? -1.0 : 1.0) * (phi < 0.0 ? -1.0 : 1.0);
    const double a = std::abs(phi);
    const double t = R * std::tan(a / 2);
    const Vec2 leaving(std::cos(a), sign * std::sin(a));
    if (type == TurnType::L)
        return {Pose {Vec2(-t, 0.0), 0.0}, Pose {t * leaving, sign * a}};
    return {Pose {Vec2(0.0, 0.0), 0.0}, Pose {Vec2(0.0, 0.0), sign * a}};
}

/// trailedTurn(): from the tractor at switch-off on the worked pass to the tractor at
/// switch-on on the next pass, in the boundary frame of trailed_turns.h.
inline std::pair<Pose, Pose> trailedPoses(double alpha, TurnSide side, const Machine &m)
{
    const double a = std::abs(alpha);
    const double sign = alpha > 0 ? 1.0 : -1.0;
    const Vec2 h(-sign * std::cos(a), std::sin(a));
    const double yaw = std::atan2(h.y(), h.x());
    const double offAlong = 0.5 * m.implementWidth * std::cos(a) / std::sin(a);
    const Vec2 next((side == TurnSide::Right ? 1.0 : -1.0) * m.passSpacing / std::sin(a), 0.0);
    return {Pose {(offAlong + m.kinematicLength) * h, yaw}, Pose {next + (offAlong - m.kinematicLength) * h, yaw + kPi}};
}

} // namespace furrow::test
