// SPDX-License-Identifier: GPL-3.0-or-later
// Where the implement really runs behind the tractor (../shared/docs/trailed-kinematics.md):
// the footprint in coverage, the swept envelope and the pass-end alignment all read it.
#pragma once

#include "geometry/path_piece.h"
#include "geometry/vec2.h"
#include "model/machine.h"

#include <vector>

namespace furrow {

/// A trailed implement's drawbar stops it at this hitch angle: a path whose arcs are tighter
/// than the kinematic length (R < l_a) would jack-knife it past 90 degrees. [rad]
inline constexpr double kMaximumHitchAngle = kPi / 2.0;

/// One sample of the machine along the path.
///
/// Conventions (the same as the view's machine outline, ui/widgets/path_overlay.cpp):
/// - mounted: the path's reference point is the implement's middle (Q = P, the implement
///   rigid at the tractor's yaw) and the tractor's rear is `implementOffset` ahead of it;
/// - trailed: the path's reference point is the hitch, the tractor's rear; the implement's
///   middle Q is `kinematicLength` behind it along the implement's own heading.
struct ImplementPose {
    Vec2 hitch {0.0, 0.0};       // [m] the path's reference point P
    double tractorHeading {0.0}; // [rad] the tractor's yaw at P
    Vec2 tractorRear {0.0, 0.0}; // [m] middle of the tractor's rear axle line
    Vec2 centre {0.0, 0.0};      // [m] the implement's middle Q (of its working width)
    double heading {0.0};        // [rad] the implement's heading; its working width is across it
    double s {0.0};              // [m] arc length of P from the start of the path
    int piece {0};               ///< index of the path piece this sample lies on
    bool working {false};        ///< the piece is driven at the working speed: the implement
                                 ///< is lowered (as the statistics book net motion)
    bool jackKnifed {false};     ///< the hitch angle reached kMaximumHitchAngle and was held
                                 ///< there (a forward arc tighter than l_a)

    /// The hitch angle phi = tractor yaw - implement heading, in (-pi, pi]. [rad]
    double hitchAngle() const { return wrapAngle(tractorHeading - heading); }
};

/// The implement's track along the path, starting aligned behind the tractor.
///
/// Every piece gives its start and its end and samples in between (so a sample at a piece
/// boundary appears twice, once for each piece), no further apart than `maxStep` metres of
/// the path, nor than a tenth of the kinematic length of a trailed unit (but 0.1 m at least),
/// nor than an arc's angle whose chord leaves the outer edge of the working width 1 cm off
/// the arc. Without a step limit (`maxStep` <= 0 or infinite), the rest of a straight is not
/// sampled once a trailed implement's centre is within 0.1 mm of the tractor's line (coverage
/// needs no more; the envelope passes its own limit and gets uniform samples).
///
/// Trailed units follow the no-slip law dtheta_i/ds = sin(theta - theta_i) / l_a moving
/// forward, solved exactly whatever the step: on straights phi(s) = 2 atan(tan(phi0/2)
/// e^(-s/l_a)), on arcs the closed forms of dphi/ds = kappa - sin(phi) / l_a (a Riccati
/// equation in tan(phi/2)). On an arc of radius R > l_a the implement settles on the radius
/// sqrt(R^2 - l_a^2); at R = l_a on the arc's centre; a tighter arc drives the hitch angle to
/// the drawbar's stop, where it is held and the samples are flagged `jackKnifed` (never NaN).
/// Reversing is not modelled by that law: on reverse pieces the implement is held straight
/// behind (phi = 0).
std::vector<ImplementPose> implementTrack(const std::vector<PathPiece> &pieces, const Machine &machine,
                                          double maxStep);

/// The two ends of the implement's working width at a pose: left then right of its heading,
/// each `halfWidth` from the centre. [m]
struct WidthSegment {
    Vec2 left {0.0, 0.0};
    Vec2 right {0.0, 0.0};
};
WidthSegment widthSegment(const ImplementPose &pose, double halfWidth);

} // namespace furrow
