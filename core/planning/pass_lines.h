// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The working passes of the return-plowed region (Shieh 1993, rules 5 and 7).

#include "planning/plan_building.h"

#include <vector>

namespace furrow::planning {

// Passes of the return-plowed region.

struct PassLine {
    double y {0};
    double workLo {0}, workHi {0};  // [m] implement extent for Shieh's turns (rule 5 ends)
    double coverLo {0}, coverHi {0};// [m] where the swath leaves the central region
    bool crosses {false};           ///< the centre line crosses the central region
    double crossLo {0}, crossHi {0};
    int edgeLo {-1}, edgeHi {-1};   ///< edges of the central region crossed at each end
};

/// Where the line y crosses the polygon, and which edges it crosses at each end.
bool crossing(const ConvexPolygon &polygon, double y, double &lo, double &hi, int &edgeLo, int &edgeHi);

/// The pass lines at `ys` (increasing; none otherwise) of swaths `width` wide: where each
/// swath leaves `central` (ConvexPolygon::extentBetween), its ends widened to the innermost
/// loop's span (rule 5), where the line crosses `central` (crossing()). A line whose swath
/// misses the region is left out. O(lines + vertices).
std::vector<PassLine> passLinesAt(const std::vector<double> &ys, double width, const ConvexPolygon &central,
                                  const ConvexPolygon &innermostLoop);

/// The passes of the central region, from the guiding edge's side, with their ends on the
/// innermost headland loop (rule 5) and where their swaths leave the region.
std::vector<PassLine> passLines(const Context &ctx, const ConvexPolygon &central, const ConvexPolygon &innermostLoop);

} // namespace furrow::planning
