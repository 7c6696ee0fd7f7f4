// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Driving the loops of the continuous method and of the return method's headland.

#include "planning/corner_choice.h"
#include "planning/headland_loops.h"

#include <optional>
#include <vector>

namespace furrow::planning {

/// Where the lines p + lambda u and q + mu v meet; false when they are parallel.
bool intersectLines(const Vec2 &p, const Vec2 &u, const Vec2 &q, const Vec2 &v, double &lambda, double &mu);

/// Drives the corner's turn; a problem when no turn can be driven inside the field there.
std::optional<Problem> driveCorner(Context &ctx, Assembler &path, const Corner &corner);

/// Where the outermost loop's path starts, on its first edge's line behind vertex 0 (backed
/// into the start corner so that the implement works it). On a hard boundary, the nearest
/// such point to that where the machine's outline stands inside the field: heading along
/// the edge, or against it where the loops are driven reversed in time
/// (Context::reversedInTime: the return method's headland, which ends there with the
/// tractor facing the corner).
Vec2 loopStart(const Context &ctx, const ConvexPolygon &outer);

/// A move inside the field (transitionInside): on a hard boundary one that keeps the
/// machine's outline inside where there is one (else the path's, which the plan's check of
/// the outline then finds).
std::optional<std::vector<PathPiece>> moveInside(const Context &ctx, const Vec2 &from, double fromHeading, const Vec2 &to,
                                                 double toHeading);

/// Drives loops outside-in, one after another (see the definition).
std::optional<Problem> driveLoops(Context &ctx, Assembler &path, const std::vector<LoopPolygon> &loops,
                                  double outermostOffset);

} // namespace furrow::planning
