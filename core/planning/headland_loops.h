// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/convex_polygon.h"

#include <vector>

namespace furrow {

/// A loop's program polygon, rotated so that vertex 0 starts the edge that follows the
/// start node's edge (Shieh 1993, rule 8), and how far inside the field it runs.
struct LoopPolygon {
    ConvexPolygon polygon;
    double offset {0.0}; // [m] from the field boundary
};

/// The program polygons of the loops at the given offsets from the boundary, outermost
/// first; stops at the first offset where nothing is left.
std::vector<LoopPolygon> loopPolygons(const ConvexPolygon &field, const std::vector<double> &offsets);

/// Loop offsets for a band (or headland) of `width` worked by loops: w/2, w/2 + s, ... until
/// the loops' swaths cover the band (Shieh 1993, rules 1 and 2). At least one loop.
std::vector<double> bandOffsets(double width, double implementWidth, double spacing);

/// Loops inward until Shieh's rule 6 ends continuous plowing: the next loop has fewer than 3
/// edges, or 3 edges with the third vertex closer than half the implement width to the
/// longest edge. `limit` bounds the count.
std::vector<LoopPolygon> spiralLoops(const ConvexPolygon &field, double implementWidth, double spacing, int limit);

/// The polygon's vertices rotated so that vertex 0 starts the edge with the smallest source.
ConvexPolygon rotatedToStartEdge(const ConvexPolygon &polygon);

} // namespace furrow
