// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The search for the pass direction of `--direction auto`: every degree over half a turn,
// then refined around the best to 0.1 and to 0.01 degree. Branch and bound: each stage's
// directions are planned in full in the order of a cheap lower bound of their time, and the
// stage ends when the bound exceeds the best time found, so it finds the plan the
// exhaustive search finds (same objective, same ties) while building few plans.

#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace furrow::planning {

/// What a direction search did.
struct DirectionSearchStats {
    int fullPlans {0};  ///< plans built (and timed) in full, the final one included
    int bounds {0};     ///< directions whose lower bound was computed
    int quickBounds {0}; ///< directions whose cheaper bound was computed
    int directions {0}; ///< directions the search weighed (the exhaustive search plans them all)
    int weighed {0};    ///< candidates whose unworked land planField weighed (a coverage each)
    /// [s] the least total time of a plan the search found (at any headland tried)
    double quickestTime {std::numeric_limits<double>::infinity()};
    /// The directions planned in full [rad, on the field's plane], the candidates planField's
    /// objective picks among (the final plan's own rebuild not counted).
    std::vector<double> planned;
};

/// The search's two views of a direction [rad]: a lower bound of its plan's cost (+infinity
/// when the plan surely cannot be built), and the plan's cost itself (none when it cannot be
/// built). planField's cost is the objective of stats/objective.h, its bound the total time's.
struct DirectionCosts {
    std::function<double(double direction)> bound;
    /// Optional: a cheaper bound no greater than `bound`, to order and prune by before it.
    std::function<double(double direction)> quickBound;
    std::function<std::optional<double>(double direction)> plan;
    /// After the first direction's plan: whether no direction can do (the search stops).
    std::function<bool()> hopeless;
};

struct DirectionSearchResult {
    std::optional<double> direction; ///< none when no direction gives a plan
    double time {0.0};               // [s] its plan's total time
};

/// The best direction: the least time over the stages' directions, ties to the one tried
/// first (`start` first, then start + 1, 2, ... 179 degrees). With `exhaustive`, every
/// direction is planned and the bound is not used.
DirectionSearchResult searchDirection(double start, const DirectionCosts &costs, bool exhaustive,
                                      DirectionSearchStats &stats);

/// The first direction that gives a plan, whatever its time: `start`, then the first
/// stage's directions in the order of their bound, those the bound shows cannot be planned
/// left out. It finds a plan exactly when searchDirection does (whose refinements only follow
/// a plan), so it answers whether any direction plans, which is all the least headland needs.
DirectionSearchResult searchAnyDirection(double start, const DirectionCosts &costs, DirectionSearchStats &stats);

} // namespace furrow::planning
