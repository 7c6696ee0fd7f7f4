// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A loop corner whose overshoot carries a trailed implement, l_a behind the tractor, out to
// the swath's outer corner (issue 9, part 1).

#include "turns/turn.h"

#include <functional>
#include <optional>

namespace furrow {

/// How far past the corner, and from how far before it on the next edge, the path must work
/// for the implement to reach the outer corner of the swath of width B: (B/2) tan(phi/2) plus
/// the implement's lag (l_a, or the mounted offset) on the way in, and on the way out the lag
/// and `settle` kinematic lengths more for the implement to swing in behind the tractor.
struct CornerReach {
    double beyond {0.0}; // [m]
    double before {0.0}; // [m]
};
CornerReach cornerReach(const Machine &machine, double exteriorAngle, double settle);

/// A forward-only corner turn at `vertex` (the loop's corner, entered along `headingIn`,
/// turning left by `exteriorAngle`), in the field's frame: `beyond` metres on past the
/// corner with the implement lowered, the shortest forward Dubins path with it lifted to the
/// point `before` metres back along the next edge, and that distance, lowered, up to the
/// corner. Outwards the Dubins path is an alpha turn with a longer overshoot (TurnType::Alpha);
/// inwards, over land still to be worked, a keyhole loop (TurnType::Keyhole). A negative
/// `beyond` or `before` leaves the edge before the corner or joins the next one after it
/// (entryCut, exitCut), where the machine cannot stand at the corner. `accept` sees the
/// whole turn; none when no Dubins word passes it.
std::optional<Turn> overshootCornerTurn(const Machine &machine, const Vec2 &vertex, double headingIn,
                                        double exteriorAngle, double beyond, double before,
                                        const std::function<bool(const std::vector<PathPiece> &)> &accept);

} // namespace furrow
