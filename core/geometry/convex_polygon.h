// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "geometry/vec2.h"

#include <optional>
#include <vector>

namespace furrow {

/// A convex polygon, counter-clockwise, with for every edge the index of the input edge it
/// lies on (edge i runs from vertex i to vertex i+1). Inward offsets keep those indices, so
/// a headland loop knows which field edge each of its edges follows.
struct ConvexPolygon {
    std::vector<Vec2> vertices;  // [m] counter-clockwise
    std::vector<int> edgeSource; ///< per edge: the edge of the original polygon it follows

    std::size_t size() const { return vertices.size(); }
    bool empty() const { return vertices.size() < 3; }
    const Vec2 &vertex(std::size_t i) const { return vertices[i % vertices.size()]; }
    double area() const;
    double perimeter() const;
    /// Exterior (turning) angle at vertex i, in [0, pi). [rad]
    double exteriorAngle(std::size_t i) const;
    /// Signed distance of p from the line of edge i, positive inside. [m]
    double edgeDistance(std::size_t i, const Vec2 &p) const;
    /// Smallest edgeDistance over all edges: positive inside, negative outside. [m]
    double insideMargin(const Vec2 &p) const;
    /// The x-range where the line y = const crosses the polygon, if it does.
    std::optional<std::pair<double, double>> spanAtY(double y) const;
    /// The x-range of the part of the polygon between the lines y0 and y1 (y0 <= y1).
    std::optional<std::pair<double, double>> extentBetween(double y0, double y1) const;
    double minY() const;
    double maxY() const;
};

/// A convex polygon from counter-clockwise points; collinear and repeated points dropped.
ConvexPolygon makeConvexPolygon(const std::vector<Vec2> &counterClockwise);

/// The polygon shrunk by `distance` metres: every edge moved inward, edges that vanish
/// dropped. Empty if nothing is left.
ConvexPolygon offsetInward(const ConvexPolygon &polygon, double distance);

/// The least insideMargin over a piece (exact for straights and arcs): how far the piece
/// stays inside the polygon; negative where it leaves it. [m]
double insideMargin(const ConvexPolygon &polygon, const PathPiece &piece);
double insideMargin(const ConvexPolygon &polygon, const std::vector<PathPiece> &pieces);

} // namespace furrow
