// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "model/machine.h"
#include "model/problem.h"
#include "util/expected.h"

#include <optional>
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
};

/// Which way a turn goes: where the next pass (or the next edge) lies.
enum class TurnSide { Left, Right, Any };

const char *name(TurnType type);
const char *name(TurnSide side);
std::optional<TurnType> parseTurnType(std::string_view text);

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
};

} // namespace furrow
