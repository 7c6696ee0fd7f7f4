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

/// Drives loops outside-in, one after another (see the definition).
std::optional<Problem> driveLoops(Context &ctx, Assembler &path, const std::vector<LoopPolygon> &loops,
                                  double outermostOffset);

} // namespace furrow::planning
