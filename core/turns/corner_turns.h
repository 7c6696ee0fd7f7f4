// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"
#include "turns/turn.h"
#include "util/expected.h"

namespace furrow {

/// Corner turns of continuous plowing (Shieh 1993): L, delta, alpha and the outer-corner
/// sequence of Fig. 1, at an exterior angle phi (radians, 0 < |phi| < pi) of the program
/// polygon, with R = machine.turningRadius and t = R tan(phi/2).
///
/// Local frame: the loop arrives along +x (yaw 0) at the corner vertex of the program
/// polygon, which is the origin, and leaves it along the direction phi. TurnSide::Left (and
/// Any) turns left, as counter-clockwise loops do; Right is the mirror image (y -> -y), for
/// clockwise loops, leaving along -phi. A negative phi leaves along -phi: the mirror image,
/// the turn to the other side (Left with -phi is Right with phi; Turn::side says which way
/// the built turn goes). The field's inside is to the left of the loop (Left).
///
/// Pieces (Left; all PieceKind::Turn):
/// - l: the fillet, arc +phi (SpeedClass::Curve) from (-t, 0) to t (cos phi, sin phi):
///   R phi. entryCut = exitCut = t: the loop's edges are cut back by t at the corner.
/// - alpha: forward t past the corner, a loop arc -(2 pi - phi) outwards, forward t back to
///   the origin along the new edge: 2t + (2 pi - phi) R. The two straights work the corner
///   and Shieh books them as net, so they are SpeedClass::Working.
/// - delta: forward t past the corner (Working), arc +phi in reverse (SpeedClass::Reverse),
///   forward t to the origin along the new edge (Working): 2t + R phi, two gear shifts. The
///   paper does not say how it books the delta's straights; they are the alpha turn's
///   overshoots, so they are booked the same way.
/// - outer_corner (Fig. 1, the outermost loop): reverse t along -x (Reverse), the fillet
///   forward (Curve), reverse t + e along the new edge, forward e back to the origin
///   (SpeedClass::Turning), e = max(0, (implementWidth/2 - implementOffset) / sin phi): the
///   reverse stops when the path is the implement-to-tractor distance from the boundary
///   behind (that boundary is implementWidth/2 outside the outermost loop, rule 2). Four
///   gear shifts with the forward entry and exit (three when e = 0). Shieh preset at 90
///   degrees: 6.799 m, about 32.6 s.
/// alpha, delta and outer_corner start and end at the origin (entryCut = exitCut = 0).
///
/// headlandDepth: how far the traced path reaches outside the program polygon, beyond the
/// incoming line (towards -y) or beyond the outgoing line (to its right), whichever is
/// farther (0 if it stays inside), plus max(implementWidth/2, tractorWidth/2). For the alpha
/// turn that is 2R + max(...), Shieh's room rule 3. For the outer corner it overstates the
/// implement's reach: reversing along the new edge, the implement hangs behind the tractor,
/// not beside it.
Expected<Turn, Problem> cornerTurn(TurnType type, const Machine &machine, double exteriorAngle, TurnSide side);

} // namespace furrow
