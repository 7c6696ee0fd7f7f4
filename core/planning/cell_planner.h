// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Fields that are not convex or that hold obstacles (issue 11): cut into convex cells along
// the driving direction (geometry/decomposition.h), each cell planned by the convex planner,
// the cells joined by transits inside the field and clear of every obstacle, in the order
// that drives the least between them.

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/problem.h"
#include "planning/plan.h"
#include "planning/planner.h"
#include "util/expected.h"

#include <vector>

namespace furrow::planning {

/// Up to this many cells their order is found exactly (dynamic programming over subsets,
/// O(2^n n^2)); beyond, nearest neighbour and 2-opt.
inline constexpr int kExactOrderCells = 10;

/// The order to visit n cells in, starting anywhere and ending anywhere, that least sums
/// `cost[i][j]` (from cell i's end to cell j's start; need not be symmetric) over its steps.
std::vector<int> cellOrder(const std::vector<std::vector<double>> &cost);

/// The sum of the steps' costs of an order.
double orderCost(const std::vector<int> &order, const std::vector<std::vector<double>> &cost);

/// [s] What `auto` weighs a plan on cells by: its total time and the clean-up time
/// (stats/objective.h cleanupTime) of the cells it leaves unplanned (PlanCell::order -1).
double cellPlanObjective(const Plan &plan);

/// [s] A lower bound of cellPlanObjective of planOnCells's plan at `direction` [rad, field's
/// plane] with these settings (the direction's mode aside): over the cells cut at that
/// direction, the least of each cell's clean-up time and the convex planner's
/// planTimeLowerBound for every direction and settings the cell may be planned with; the
/// transits counted as nothing.
double cellPlanLowerBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction);

/// Plans a valid field on convex cells: what planField does for a field that is not convex or
/// has obstacles. One driving direction for the whole field: the settings' angle, the guiding
/// edge's (from the start node), or with `auto` the one of least cellPlanObjective among the
/// boundary's longest edges' and a sweep over half a turn, refined around the best; the
/// directions planned in the order of cellPlanLowerBound until it exceeds the best found
/// (all of them with PlanOptions::exhaustiveDirectionSearch; PlanOptions::directionStats
/// counts them). With CellDirections::PerCell and `auto` the cells are cut along the
/// direction that search finds and each cell weighs its own directions there.
Expected<Plan, Problems> planOnCells(const Field &field, const Machine &machine, const PlanSettings &settings,
                                     const PlanOptions &options);

} // namespace furrow::planning
