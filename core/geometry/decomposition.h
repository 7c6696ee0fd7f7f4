// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The decomposition of a field that is not convex, or that holds obstacles, into convex
// cells the convex planner can work (issue 11): the boustrophedon (trapezoidal)
// decomposition along the driving direction, its trapezoids merged while they stay convex.

#include "geometry/vec2.h"
#include "model/field.h"

#include <vector>

namespace furrow {

/// A part of the workable region: an outer ring and its holes (obstacles that lie inside it).
struct RegionPart {
    std::vector<Vec2> outer;              // [m] counter-clockwise, implicitly closed
    std::vector<std::vector<Vec2>> holes; // [m] clockwise, implicitly closed
};

/// An obstacle grown by its margin, counter-clockwise. Corners are mitred rather than
/// rounded: the grown ring keeps the obstacle's corner count (a round corner would cut every
/// cell beside it into slivers), and it lies everywhere at least the margin from the obstacle.
std::vector<Vec2> grownObstacle(const Obstacle &obstacle);

/// Whether p lies inside the ring (implicitly closed, either orientation, any simple ring;
/// even-odd, so a point on the ring may count either way).
bool insideRing(const std::vector<Vec2> &ring, const Vec2 &p);

/// The least distance from p to the ring's edges (implicitly closed). [m]
double distanceToRing(const std::vector<Vec2> &ring, const Vec2 &p);

/// The land the machine may work: inside the boundary, outside every grown obstacle
/// (Boost.Geometry's difference). Several parts where obstacles and their margins cut the
/// field in two. For a field that validate() accepts.
std::vector<RegionPart> workableRegion(const Field &field);

/// Area of the region. [m2]
double regionArea(const std::vector<RegionPart> &region);

/// Convex cells whose union is the region, pairwise disjoint but for their shared edges,
/// each counter-clockwise on the field's plane. The region is cut along lines parallel to
/// the passes (`direction` [rad] on the field's plane) through each of its corners, so that
/// every pass in a cell ends on the field's or an obstacle's boundary; the trapezoids between
/// neighbouring cuts are merged, from one side across, with the next while their union stays
/// convex. A convex region with no holes gives one cell.
std::vector<std::vector<Vec2>> convexCells(const std::vector<RegionPart> &region, double direction);

/// convexCells of the field's workableRegion.
std::vector<std::vector<Vec2>> decomposeField(const Field &field, double direction);

/// Whether a polygon (either orientation) is convex: no corner turns against the others.
bool isConvexRing(const std::vector<Vec2> &ring);

} // namespace furrow
