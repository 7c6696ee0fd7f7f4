// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The per-cell table of a plan planned on convex cells (Plan::cells, issue 11): each cell
// with its own figures and the transit that reaches it, summed from the plan's own ranges of
// pieces, passes and turns (nothing re-planned). Computed once here so the CSV, the PDF
// report and the window show the same rows.

#include "planning/plan.h"

#include <vector>

namespace furrow {

/// One cell of a plan.
struct CellRow {
    int cell {0};              ///< into Plan::cells (the decomposition's order)
    int order {-1};            ///< 0-based position in the driving order, -1 if not planned
    Method method {Method::Return};
    double headlandWidth {0.0}; // [m] the cell's headland (return) or band (continuous)
    double direction {0.0};    // [rad, in [0, pi)] of the cell's passes (PlanCell::direction)
    double area {0.0};         // [m2] of the cell's polygon
    int passes {0};
    int turns {0};
    int loops {0};
    double length {0.0};       // [m] the cell's own pieces (its transit excluded)
    double time {0.0};         // [s] driving them, with their gear shifts
    double transitLength {0.0}; // [m] the transit from the previous cell (0 for the first)
    double transitTime {0.0};  // [s] with its gear shifts
};

/// The cells of `plan`: the planned ones in driving order, then those not planned in the
/// decomposition's order. Empty for a plan without cells. The transit figures add up to
/// PlanStatistics::cellTransitLength and cellTransitTime (booked the same way, by core's
/// Timeline).
std::vector<CellRow> cellTable(const Plan &plan);

/// For each pass (turn) of `plan`, the cell (into Plan::cells) whose range of passes
/// (turns) holds it, or -1 (every one for a plan without cells).
std::vector<int> cellOfPass(const Plan &plan);
std::vector<int> cellOfTurn(const Plan &plan);

} // namespace furrow
