// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/path_piece.h"

#include <algorithm>
#include <cmath>

namespace furrow {

Vec2 Placement::apply(const Vec2 &local) const
{
    const Vec2 p = mirrored ? Vec2(local.x(), -local.y()) : local;
    const double c = std::cos(rotation);
    const double s = std::sin(rotation);
    return origin + Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
}

double Placement::applyHeading(double localHeading) const
{
    return (mirrored ? -localHeading : localHeading) + rotation;
}

Vec2 PathPiece::pointAt(double s) const
{
    const double theta = motionHeading();
    if (curvature == 0.0)
        return start + s * unitVector(theta);
    // Exact chord of the arc, stable for small curvature * s.
    const double phi = curvature * s;
    const double half = 0.5 * phi;
    const double chord = std::abs(half) < 1e-9 ? s : 2.0 * std::sin(half) / curvature;
    return start + chord * unitVector(theta + half);
}

double PathPiece::headingAt(double s) const
{
    return heading + curvature * s;
}

PathPiece PathPiece::placed(const Placement &placement) const
{
    PathPiece out = *this;
    out.start = placement.apply(start);
    out.heading = placement.applyHeading(heading);
    if (placement.mirrored)
        out.curvature = -curvature;
    return out;
}

void PathBuilder::push(PathPiece piece)
{
    position_ = piece.end();
    heading_ = piece.endHeading();
    pieces_.push_back(piece);
}

PathBuilder &PathBuilder::straight(double length, Gear gear, PieceKind kind, SpeedClass speed)
{
    if (length <= 0.0)
        return *this;
    PathPiece piece;
    piece.start = position_;
    piece.heading = heading_;
    piece.length = length;
    piece.curvature = 0.0;
    piece.gear = gear;
    piece.kind = kind;
    piece.speed = speed;
    push(piece);
    return *this;
}

PathBuilder &PathBuilder::arc(double radius, double angle, Gear gear, PieceKind kind, SpeedClass speed)
{
    if (angle == 0.0 || radius <= 0.0)
        return *this;
    PathPiece piece;
    piece.start = position_;
    piece.heading = heading_;
    piece.length = radius * std::abs(angle);
    piece.curvature = (angle > 0.0 ? 1.0 : -1.0) / radius;
    piece.gear = gear;
    piece.kind = kind;
    piece.speed = speed;
    push(piece);
    return *this;
}

std::vector<PathPiece> placed(const std::vector<PathPiece> &pieces, const Placement &placement)
{
    // One rotation for all pieces (placing turns is the planner's inner loop).
    const double c = std::cos(placement.rotation);
    const double s = std::sin(placement.rotation);
    std::vector<PathPiece> out;
    out.reserve(pieces.size());
    for (PathPiece piece : pieces) {
        const Vec2 p = placement.mirrored ? Vec2(piece.start.x(), -piece.start.y()) : piece.start;
        piece.start = placement.origin + Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y());
        piece.heading = placement.applyHeading(piece.heading);
        if (placement.mirrored)
            piece.curvature = -piece.curvature;
        out.push_back(piece);
    }
    return out;
}

double totalLength(const std::vector<PathPiece> &pieces)
{
    double sum = 0.0;
    for (const PathPiece &piece : pieces)
        sum += piece.length;
    return sum;
}

int gearChanges(const std::vector<PathPiece> &pieces)
{
    int changes = 0;
    for (std::size_t i = 1; i < pieces.size(); ++i)
        if (pieces[i].gear != pieces[i - 1].gear)
            ++changes;
    return changes;
}

Continuity continuity(const std::vector<PathPiece> &pieces)
{
    Continuity result;
    for (std::size_t i = 1; i < pieces.size(); ++i) {
        const PathPiece &a = pieces[i - 1];
        const PathPiece &b = pieces[i];
        result.maxPositionGap = std::max(result.maxPositionGap, (a.end() - b.start).norm());
        result.maxHeadingGap = std::max(result.maxHeadingGap, std::abs(wrapAngle(a.endHeading() - b.heading)));
    }
    return result;
}

} // namespace furrow
