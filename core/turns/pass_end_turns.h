// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"
#include "turns/turn.h"
#include "util/expected.h"

namespace furrow {

/// Pass-end turns of return plowing with a mounted implement (Shieh 1993): U, reverse (the
/// inverted-triangle turn with reversing), figure-8 and omega, for any spacing s =
/// machine.passSpacing and turning radius R = machine.turningRadius.
///
/// Local frame: the worked pass ends at the origin with the tractor heading +x (yaw 0). The
/// next pass lies at y = +s (TurnSide::Left; Any builds Left) or y = -s (Right, the mirror
/// image) and is driven towards -x. The turn starts at the origin with yaw 0 and ends at
/// (offset, +-s) with yaw pi. Headland beyond the pass ends is +x.
///
/// offset != 0 is a slanted headland: the next pass ends `offset` metres farther along +x
/// than the worked one. Following rule 5 (turning centres aligned on the farther pass end),
/// the leg on the shorter side is extended by a forward straight of |offset|: first, along
/// the worked pass, when offset > 0; last, along the next pass, when offset < 0. That
/// straight is SpeedClass::Straight here; Shieh books it as net work (his passes run to the
/// aligned centres), so a planner that wants his booking extends the pass instead.
///
/// Pieces (Left; R radius, angles in radians, all PieceKind::Turn, arcs SpeedClass::Curve):
/// - u: arc +pi/2, forward straight s - 2R (SpeedClass::Straight), arc +pi/2; needs s >= 2R.
/// - reverse: for s < 2R, arc +pi/2, straight 2R - s in reverse (SpeedClass::Reverse), arc
///   +pi/2: pi R + (2R - s) with two gear shifts. For s >= 2R it is the U turn's pieces.
/// - figure8: side circles of radius R centred inside the strip at (0, R) and (0, s - R),
///   a head circle tangent to both at (h, s/2), h = sqrt(4R^2 - (R - s/2)^2): arc +a, arc
///   -(pi + 2a), arc +a with a = atan2(2h, 2R - s); R (pi + 4a); needs s <= 6R.
/// - omega: side circles outside the strip at (0, -R) and (0, s + R), head circle at
///   (x, s/2) with x = sqrt(4R^2 - (R + s/2)^2): arc -b, arc +(pi + 2b), arc -b with
///   b = atan2(x, R + s/2); R (pi + 4b); needs s <= 2R.
/// An infeasible turn is a Problem (TurnNeedsWiderSpacing, TurnNeedsNarrowerSpacing) with
/// the spacing and its limit, never NaN.
///
/// headlandDepth: how far the swept area reaches beyond the farther pass end, max(0, offset),
/// along +x: the path's exact largest x minus max(0, offset), plus max(implementWidth/2,
/// tractorWidth/2) for the half width of the machine where it runs across the headland.
/// The mounted implement's overhang behind the tractor is not added.
Expected<Turn, Problem> passEndTurn(TurnType type, const Machine &machine, TurnSide side, double offset = 0.0);

} // namespace furrow
