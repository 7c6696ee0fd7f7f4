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

/// The polygon with every edge shorter than `shortest` merged into one corner with its
/// neighbours (their edges extended until they meet), where that corner sticks out no more
/// than `largestBulge` beyond the dropped edge. A machine cannot turn twice on a few
/// centimetres; one corner turn there is what a driver does.
ConvexPolygon withoutShortEdges(const ConvexPolygon &polygon, double shortest, double largestBulge);

/// The program polygons of the loops at the given offsets from the boundary, outermost
/// first; stops at the first offset where nothing is left. Edges shorter than
/// `shortestEdge` are merged (withoutShortEdges) where the merged corner bulges no more than
/// `largestBulge`: within the overlap of neighbouring swaths it leaves no gap.
std::vector<LoopPolygon> loopPolygons(const ConvexPolygon &field, const std::vector<double> &offsets,
                                      double shortestEdge, double largestBulge);

/// Loop offsets for a band (or headland) of `width` worked by loops: w/2, w/2 + s, ... until
/// the loops' swaths cover the band (Shieh 1993, rules 1 and 2). At least one loop. `inset`
/// moves every loop that much further in (a boundary margin, a tractor wider than the
/// implement on a hard boundary).
std::vector<double> bandOffsets(double width, double implementWidth, double spacing, double inset = 0.0);

/// Loops inward until Shieh's rule 6 ends continuous plowing: the next loop has fewer than 3
/// edges, or 3 edges with the third vertex closer than half the implement width to the
/// longest edge. `limit` bounds the count; short edges are merged as in loopPolygons.
std::vector<LoopPolygon> spiralLoops(const ConvexPolygon &field, double implementWidth, double spacing, int limit,
                                     double shortestEdge, double largestBulge, double inset = 0.0);

/// The polygon's vertices rotated so that vertex 0 starts the edge with the smallest source.
ConvexPolygon rotatedToStartEdge(const ConvexPolygon &polygon);

/// The polygon's vertices rotated so that vertex 0 starts the edge that follows field edge
/// `source`, or the first edge after it (of `edgeCount` field edges) where that one vanished.
ConvexPolygon rotatedToSource(const ConvexPolygon &polygon, int source, int edgeCount);

} // namespace furrow
