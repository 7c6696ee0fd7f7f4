// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/convex_polygon.h"
#include "geometry/path_piece.h"

#include <functional>
#include <optional>
#include <vector>

namespace furrow {

/// A forward move from one pose to another that stays inside a convex field (Shieh 1993,
/// Fig. 5: the moves between loops, between zones, and from the centre to the headland).
/// The shortest Dubins path if one stays inside; otherwise one that first drives straight
/// on along the start heading and/or arrives along the goal heading from further back, so
/// that its turns happen where there is room. Nothing when no such move is found.
/// `accept`, where given, replaces the test of the whole move (the path inside the field):
/// on a hard boundary, the machine's outline inside (planning::fitsInside).
using MoveTest = std::function<bool(const std::vector<PathPiece> &)>;
std::optional<std::vector<PathPiece>> transitionInside(const ConvexPolygon &field, const Vec2 &from, double fromHeading,
                                                       const Vec2 &to, double toHeading, double radius,
                                                       const MoveTest &accept = {});

/// How far one can go from `from` along `direction` (a unit vector) and stay inside. [m]
double roomAlong(const ConvexPolygon &field, const Vec2 &from, const Vec2 &direction);

} // namespace furrow
