// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/piece_distance.h"

#include <algorithm>
#include <cmath>

namespace furrow {

NearestOnPiece nearestOnPiece(const PathPiece &piece, const Vec2 &p)
{
    const Vec2 direction = unitVector(piece.motionHeading());
    if (!piece.isArc()) {
        const double along = std::clamp((p - piece.start).dot(direction), 0.0, piece.length);
        return {along, (piece.pointAt(along) - p).norm()};
    }
    // The centre lies 1/curvature to the left of the motion; the arc sweeps curvature * s.
    const Vec2 centre = piece.start + leftNormal(direction) / piece.curvature;
    const Vec2 fromCentre = p - centre;
    const Vec2 startRadial = piece.start - centre;
    const double sweep = piece.sweep();
    NearestOnPiece best {0.0, (piece.start - p).norm()};
    const double endDistance = (piece.end() - p).norm();
    if (endDistance < best.distance)
        best = {piece.length, endDistance};
    if (fromCentre.norm() > 0.0) {
        // The angle from the start's radius to p's, measured the way the arc turns.
        double angle = std::atan2(cross(startRadial, fromCentre), startRadial.dot(fromCentre));
        if (sweep < 0.0)
            angle = -angle;
        if (angle < 0.0)
            angle += kTwoPi;
        if (angle <= std::abs(sweep)) {
            const double distance = std::abs(fromCentre.norm() - 1.0 / std::abs(piece.curvature));
            if (distance < best.distance)
                best = {angle / std::abs(piece.curvature), distance};
        }
    }
    return best;
}

} // namespace furrow
