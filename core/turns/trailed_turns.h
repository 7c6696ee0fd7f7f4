// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"
#include "turns/turn.h"
#include "util/expected.h"

namespace furrow {

/// Turns of a trailed symmetrical unit at a headland angle alpha (Trendafilov 2018): oblong
/// pear-shaped, shortened pear-shaped and eight-shaped, left and right, built as a chain of
/// forward straights (SpeedClass::Straight) and arcs of radius R = machine.turningRadius
/// (SpeedClass::Curve), all PieceKind::Turn. B = machine.implementWidth, l_a =
/// machine.kinematicLength (the tractor leads the implement's centre by l_a), s =
/// machine.passSpacing. Table 1 of the paper is the case s = B; the paper writes B for both
/// the implement's width and the distance between passes, the geometry keeps them apart.
///
/// alpha is in radians, 0 < |alpha| <= pi/2: the angle between the headland boundary and the
/// pass just worked, positive when that corner of the field is on the unit's right as it
/// enters the headland. A negative alpha is the mirror image (x -> -x) of the turn at |alpha|
/// to the other side: the left turn at -alpha is the mirrored right turn at +alpha.
///
/// Local frame (a = |alpha|):
/// - x runs along the headland boundary, y is the depth into the headland; the field is y < 0.
/// - The origin is where the centre line of the worked pass crosses the boundary.
/// - The worked pass arrives heading h = (-cos a, sin a) (yaw pi - a) when alpha > 0, and
///   (cos a, sin a) (yaw a) when alpha < 0.
/// - The next pass is s / sin a along the boundary: its centre line crosses it at
///   (-s / sin a, 0) for a left turn and (+s / sin a, 0) for a right turn, whatever the sign
///   of alpha. It is driven with heading -h.
/// - Switch-off: the implement's trailing corner leaves the field, its centre P0 is on the
///   pass at depth (B/2) cos a, i.e. O + (B/2) cot a * h. Switch-on on the next pass likewise.
/// - The turn starts at the tractor T0 = P0 + l_a h (heading h) and ends at T1 = P1 - l_a h
///   (heading -h), P1 the next pass's switch-on point: l_a inside the field, as the paper
///   measures the turn from switching off to switching on at the boundary.
///
/// headlandDepth is Trendafilov's minimum headland width E: the deepest y of the tractor's
/// path (taken exactly) plus B/2. Note that Table 1's E bounds the headland side only: the
/// loops swing back into the worked field (y < 0), and the implement is l_a behind the
/// tractor's deepest point, so E is conservative there; check the real path, not E alone,
/// against a boundary.
///
/// Pieces for alpha > 0 (L/R: arc turning left/right; delta = asin(l_a sin a / R);
/// d = s / sin a), from Trendafilov's Table 1 read as geometry:
/// - oblong_pear left:  L a; S d + 2R sin(a - delta)/sin a; L (3pi/2 - delta); R (pi/2 + a - delta)
/// - oblong_pear right: R (pi - a); S d + 2R sin(a + delta)/sin a; R (3pi/2 - delta); L (3pi/2 - a - delta)
/// - shortened_pear left:  S 2(R - l_a); L a; S d; L (3pi/2 - a); R pi/2
/// - shortened_pear right: S 2(R - l_a); R (pi - a); S d; R (pi/2 + a); L pi/2
/// - eight left,  d < 2R: L (a + pi/2); R 3pi/2; S 2R - d; R a; S 2 l_a
/// - eight right, d < 2R: R (3pi/2 - a); L 3pi/2; S 2R - d; L (pi - a); S 2 l_a
/// - eight left,  d >= 2R: L a; S d - 2R; L pi/2; R (3pi/2 + a); S 2 l_a
/// - eight right, d >= 2R: R (pi - a); S d - 2R; R pi/2; L (pi/2 - a); S 2 l_a
/// The eight changes form at d = 2R, i.e. alpha = asin(s / 2R): its first and exit circles
/// turn opposite ways d apart and can be joined directly only when d >= 2R. The left forms
/// have the same length there; the right ones differ by one whole circle, 2 pi R, a real
/// change of manoeuvre (Table 1's jump is not a misprint).
///
/// Limits: the shortened pear needs R >= l_a (TurnRadiusBelowKinematicLength); the oblong
/// pear needs l_a sin a <= R, and the left one also a straight of length >= 0, i.e.
/// l_a <= R sin(min(pi/2, a + asin(min(1, s/2R)))) / sin a (TurnKinematicLengthTooLong with
/// that limit). Where a limit is passed Table 1's formula still yields a number, but no turn
/// of that form exists: the formula is what is wrong there, not the geometry.
///
/// Geometry against the paper (tests/core/turns/test_trailed_turns.cpp): within the limits
/// the pieces' curved and straight totals and deepest point equal Table 1's l_c, l_s and E
/// to rounding. Where the paper disagrees with itself, its prose is wrong and the formulas
/// (and so the geometry) right: eq. (5)'s text has 3 passes at small alpha and 4 at large,
/// but E of the right shortened pear falls with alpha, so it is 4 below that angle and 3
/// above; and "the shortened pear-shaped turn is the shortest at every alpha" fails below
/// asin(s/2R) against the right eight (29.1 degrees for the paper's machine) and below
/// 2 alpha R = 4 (R - l_a) against the left eight (21.7 degrees), by the paper's own Table 1.
///
/// TurnSide::Any builds the left turn.
Expected<Turn, Problem> trailedTurn(TurnType type, const Machine &machine, double alpha, TurnSide side);

} // namespace furrow
