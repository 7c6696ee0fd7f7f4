// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "model/machine.h"
#include "model/problem.h"
#include "util/expected.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furrow {

/// Every turn Furrow builds, with the names used in files and on the command line.
enum class TurnType {
    // Pass-end turns of return plowing (Shieh 1993)
    U,            ///< "u"
    Reverse,      ///< "reverse": the inverted-triangle turn with reversing
    Figure8,      ///< "figure8"
    Omega,        ///< "omega"
    // Corner turns of continuous plowing (Shieh 1993)
    L,            ///< "l"
    Delta,        ///< "delta"
    Alpha,        ///< "alpha"
    OuterCorner,  ///< "outer_corner": the Fig. 1 sequence on the outermost loop
    // Turns of trailed units at a headland angle (Trendafilov 2018)
    OblongPear,   ///< "oblong_pear"
    ShortenedPear,///< "shortened_pear"
    Eight,        ///< "eight"
    // Built by the planner for a trailed unit's loop corner, not from the catalogue (issue 9)
    Keyhole,      ///< "keyhole": forward past the corner, a loop inwards with the implement
                  ///< lifted, back onto the next edge before the corner (turns/overshoot_corner.h)
};

/// Which way a turn goes: where the next pass (or the next edge) lies.
enum class TurnSide { Left, Right, Any };

const char *name(TurnType type);
const char *name(TurnSide side); ///< "left", "right", "any"
std::optional<TurnType> parseTurnType(std::string_view text);
std::optional<TurnSide> parseTurnSide(std::string_view text);
/// The names of every turn type, comma-separated, for messages.
std::string allowedTurnTypes();

/// A turn as drivable geometry, and the figures that come out of it.
struct Turn {
    TurnType type {TurnType::U};
    TurnSide side {TurnSide::Any};
    std::vector<PathPiece> pieces; ///< in the turn's local frame (see the builders)

    double curvedLength {0.0};   // [m] arcs
    double straightLength {0.0}; // [m] straights
    double reverseLength {0.0};  // [m] pieces driven in reverse (arcs or straights)
    double length {0.0};         // [m] all pieces
    int gearShifts {0};
    double headlandDepth {0.0};  // [m] headland depth the turn needs (Trendafilov's E)
    int passes {0};              ///< k: the least whole number with k * B >= headlandDepth
    double headlandWidth {0.0};  // [m] k * B
    double time {0.0};           // [s] pieces at their speeds plus gear shifts
    /// How much of the program path the turn replaces before and after the corner: the L
    /// fillet starts entryCut before the corner vertex and ends exitCut after it. Zero for
    /// turns that start and end at their frame's origin.
    double entryCut {0.0};       // [m]
    double exitCut {0.0};        // [m]
};

/// Least whole number of passes k of width `implementWidth` with k * implementWidth >= depth
/// (Trendafilov 2018, eq. 1), tolerating 1e-9 of rounding.
int passesFor(double depth, double implementWidth);

/// The turn with its figures filled in from its pieces: the one place where they are
/// computed, so that every family books them the same way.
///
/// curvedLength and straightLength sum the arcs and the straights, reverseLength the pieces
/// in Gear::Reverse, length all of them. A turn is entered and left driving forward (passes
/// and loop edges are forward work), so gearShifts counts the gear changes inside the
/// pieces plus one where a turn begins in reverse and one where it ends in reverse; time is
/// travelTime() of the pieces plus the gear-shift time of those boundary shifts.
/// passes and headlandWidth follow from headlandDepth with B = machine.implementWidth.
Turn turnFromPieces(TurnType type, TurnSide side, std::vector<PathPiece> pieces, double headlandDepth,
                    const Machine &machine);

/// The largest projection onto `direction` (a unit vector) of any point of the pieces:
/// how far the traced path reaches that way. Arcs are taken exactly, not sampled. [m]
double reach(const std::vector<PathPiece> &pieces, const Vec2 &direction);

} // namespace furrow
