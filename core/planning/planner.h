// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/problem.h"
#include "planning/plan.h"
#include "util/expected.h"

namespace furrow {

namespace planning {
struct DirectionSearchStats;
}

/// `--direction auto` weighs the objective (stats/objective.h) for this many of the quickest
/// directions its search plans in full (coverage costs several plans' time each).
inline constexpr int kWeighedDirections = 5;

struct PlanOptions {
    /// Compute the worked, double-worked and unworked areas (the union of the footprints).
    /// The direction and headland searches leave it off for the plans they only compare.
    bool coverage {true};
    /// Weigh every candidate turn and keep them in the plan (PlanTurn::candidates), so it
    /// can say why each turn was chosen. Off for the plans a search only compares.
    bool explain {true};
    /// `--direction auto`: plan every direction the search weighs instead of only those whose
    /// lower bound could beat the best (the same plan; kept to check the bound against).
    bool exhaustiveDirectionSearch {false};
    /// `--direction auto` only asks whether a direction plans: the search stops at the first
    /// that does, in the order of its bound, not at the quickest (the same headland is
    /// found, not the same plan). What the least headland needs.
    bool anyDirection {false};
    /// The automatic direction and headland minimise the objective of stats/objective.h (the
    /// total time and the time to work the unworked land afterwards); off: the total time
    /// alone (what the direction search's tests check it against the exhaustive search by).
    bool weighUnworkedLand {true};
    /// The soft boundary's clearance and excursion figures (a hard boundary always has them:
    /// it refuses a plan by them). The plans a search only compares leave them out.
    bool clearance {true};
    /// Weighing the unworked land: skip a candidate whose time and a cheap bound of its clean-up
    /// time (stats/objective.h cleanupLowerBound) reach the best objective found over every
    /// headland so far. Off: each candidate of each headland weighed as before the bound (the
    /// same plan, which test_objective checks it against).
    bool pruneWeighing {true};
    /// Without coverage, keep in Plan::unworked the areas the planner expects to leave (rule 7's
    /// strip, the centre too tight for loops), with their reasons: a field planned on cells
    /// (planning/cell_planner.h) explains its gaps by its cells' (stats/statistics.h finishPlan).
    bool keepExpectedUnworked {false};
    /// If set, `--direction auto` adds what it did here (plans built, bounds computed).
    planning::DirectionSearchStats *directionStats {nullptr};
};

/// Plans the tractor's path over a field (Shieh 1993, with the trailed turns of Trendafilov
/// 2018 at every pass end's own headland angle). A convex field without obstacles is planned
/// whole; any other is cut into convex cells, each planned so, joined by transits
/// (planning/cell_planner.h; Plan::cells). Invalid input or a plan that cannot be driven (no
/// turn fits the headland) gives the problems instead.
Expected<Plan, Problems> planField(const Field &field, const Machine &machine, const PlanSettings &settings,
                                   const PlanOptions &options = {});

/// What `--direction auto` orders and prunes its directions by: a lower bound of the total
/// time [s] of planField's plan with the passes at `direction` [rad, on the field's plane],
/// for the settings' headland or band (the least automatic headland if none is given).
/// +infinity when no plan can be had there.
double planTimeLowerBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction);

/// The cheaper and looser lower bound the search orders its directions by first, where it
/// holds: with mounted turns, for passes in order across the field, or for zones whose passes
/// lie far apart the coarse bound (the swaths, the straight line across to each next pass at
/// the highest speed, +infinity at a pass end known to have no turn); NaN with trailed turns.
double planTimeQuickBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction);

} // namespace furrow
