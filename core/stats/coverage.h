// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "geometry/vec2.h"

#include <vector>

namespace furrow {

/// The implement's footprint on one working piece: the strip of `width` centred on the
/// piece, shifted back by `trail` (how far the path's reference point leads the implement).
std::vector<Vec2> footprint(const PathPiece &piece, double width, double trail);

/// Gaps smaller than this are rounding, not unworked land. [m2]
inline constexpr double kSmallestGap = 1e-3;

struct Gap {
    std::vector<Vec2> polygon; // [m]
    double area {0.0};         // [m2]
};

struct Coverage {
    double workedArea {0.0};       // [m2] union of the footprints, inside the field
    double footprintArea {0.0};    // [m2] sum of the footprints' areas
    double doubleWorkedArea {0.0}; // [m2] footprintArea - union: worked more than once
    double unworkedArea {0.0};     // [m2] field area - workedArea
    std::vector<Gap> gaps;         ///< the unworked parts of the field, largest first not implied
};

/// Coverage of a field by the footprints of the given working pieces (Boost.Geometry).
Coverage computeCoverage(const std::vector<Vec2> &field, const std::vector<PathPiece> &workPieces, double width,
                         double trail);

} // namespace furrow
