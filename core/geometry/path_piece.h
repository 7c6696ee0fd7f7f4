// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"

#include <vector>

namespace furrow {

/// Direction of travel of the tractor on a piece.
enum class Gear { Forward, Reverse };

/// What the tractor does on a piece, as the path CSV and the view show it.
enum class PieceKind { Work, Turn, Transit };

/// Which of the machine's speeds a piece is driven at. Net working motion is exactly the
/// pieces at the working speed (Shieh 1993 books the alpha turn's overshoot straights as net).
enum class SpeedClass {
    Working,  ///< forward (working) speed; booked as net
    Curve,    ///< headland-turn arcs: curve speed (default: turning speed)
    Straight, ///< headland-turn forward straights: straight speed (default: forward speed)
    Turning,  ///< turning speed, e.g. the Fig. 1 re-entry straight
    Reverse,  ///< reverse speed
};

/// A rigid motion of the plane, optionally mirrored (x, y) -> (x, -y) before rotating.
struct Placement {
    Vec2 origin {0.0, 0.0}; // [m] where the local origin lands
    double rotation {0.0};  // [rad] of the local x axis
    bool mirrored {false};  // mirror the local y axis first (left <-> right)

    Vec2 apply(const Vec2 &local) const;
    double applyHeading(double localHeading) const;
};

/// One drivable piece of a path: a straight or a circular arc of the tractor's reference
/// point, driven forward or in reverse.
///
/// `heading` is the tractor's yaw (where its nose points), so it is continuous across a
/// cusp where the gear changes; the direction of motion is the yaw, or the yaw + pi when
/// reversing. `curvature` is the signed curvature of the traced curve relative to the
/// direction of motion (positive turns left as seen by someone moving along it).
struct PathPiece {
    Vec2 start {0.0, 0.0}; // [m]
    double heading {0.0};  // [rad] tractor yaw at the start
    double length {0.0};   // [m] >= 0, along the curve
    double curvature {0.0};// [1/m] 0 for a straight
    Gear gear {Gear::Forward};
    PieceKind kind {PieceKind::Turn};
    SpeedClass speed {SpeedClass::Curve};
    int group {-1};        ///< set by the planner: the turn (Turn pieces), the pass or loop
                           ///< (Work pieces), -1 for transits

    bool isArc() const { return curvature != 0.0; }
    double motionHeading() const { return gear == Gear::Forward ? heading : heading + kPi; }
    /// Point at distance s (0..length) along the piece.
    Vec2 pointAt(double s) const;
    /// Tractor yaw at distance s along the piece.
    double headingAt(double s) const;
    Vec2 end() const { return pointAt(length); }
    double endHeading() const { return headingAt(length); }
    /// Signed turning angle of the direction of motion over the piece. [rad]
    double sweep() const { return curvature * length; }

    PathPiece placed(const Placement &placement) const;
};

/// Builds pieces one after another so that each starts where the previous ended.
class PathBuilder {
public:
    PathBuilder(Vec2 start, double heading) : position_(start), heading_(heading) {}

    /// Straight of `length` metres in the given gear.
    PathBuilder &straight(double length, Gear gear, PieceKind kind, SpeedClass speed);
    /// Arc of `radius` turning by `angle` radians (positive: left of the direction of motion).
    PathBuilder &arc(double radius, double angle, Gear gear, PieceKind kind, SpeedClass speed);

    Vec2 position() const { return position_; }
    double heading() const { return heading_; }
    const std::vector<PathPiece> &pieces() const { return pieces_; }
    std::vector<PathPiece> take() { return std::move(pieces_); }

private:
    void push(PathPiece piece);

    Vec2 position_;
    double heading_;
    std::vector<PathPiece> pieces_;
};

/// Placement of every piece of a sequence.
std::vector<PathPiece> placed(const std::vector<PathPiece> &pieces, const Placement &placement);

/// Total length of a sequence. [m]
double totalLength(const std::vector<PathPiece> &pieces);

/// Number of changes of gear between consecutive pieces (a cusp each).
int gearChanges(const std::vector<PathPiece> &pieces);

/// Largest gap in position and in heading between the end of a piece and the start of the
/// next one; the invariants that tests and the planner check.
struct Continuity {
    double maxPositionGap {0.0}; // [m]
    double maxHeadingGap {0.0};  // [rad]
};
Continuity continuity(const std::vector<PathPiece> &pieces);

} // namespace furrow
