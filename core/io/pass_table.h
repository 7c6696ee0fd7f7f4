// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The per-pass table of a plan's report: each working pass with the turn at each of its
// ends. Computed once here so the CSV, the PDF report and the window show the same rows.

#include "planning/plan.h"

#include <optional>
#include <vector>

namespace furrow {

/// The turn the plan made at one end of a pass.
struct PassEndTurn {
    int turnIndex {-1};                    ///< into Plan::turns
    TurnType type {TurnType::U};
    TurnSide side {TurnSide::Any};
    TurnReason reason {TurnReason::RuleU};
    double alpha {0.0};                    // [rad] headland angle alpha of the turn made at this
                                           // end (PlanTurn::angle: weighed from the pass that
                                           // enters the turn, signed as Trendafilov's Fig. 1)
    double length {0.0};                   // [m]
    double time {0.0};                     // [s] including gear shifts
};

/// A working pass in driving order. A turn between two passes is the end turn of the one and
/// the start turn of the next; an end without a turn (the first pass's start, the last pass
/// of a zone, a plain connecting move) has none, since the planner weighs alpha only where it
/// turns.
struct PassRow {
    int number {1};   ///< 1-based, in driving order (Plan::passes)
    int zone {1};     ///< 1-based
    int position {0}; ///< across the field, from the guiding edge (PlanPass::index)
    double length {0.0}; // [m] from where the implement is lowered to where it is lifted
    std::optional<PassEndTurn> start;
    std::optional<PassEndTurn> end;
};

/// One row per pass of `plan`, in driving order.
std::vector<PassRow> passTable(const Plan &plan);

/// The reason's key as the files write it: "rule_u", "fallback_fits".
const char *reasonKey(TurnReason reason);

} // namespace furrow
