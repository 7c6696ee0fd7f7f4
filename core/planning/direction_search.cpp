// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/direction_search.h"

#include "geometry/vec2.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace furrow::planning {

namespace {

constexpr int kCoarseSteps = 180;       // one per degree over half a turn
constexpr int kRefineSteps = 9;         // each side of the best, per refinement
constexpr double kDegree = kPi / 180.0; // [rad]

struct Best {
    double direction {0.0};
    double time {std::numeric_limits<double>::infinity()};
};

// One stage: the best of `directions` (in the exhaustive search's order) that beats
// `best`, which the stage keeps on a tie as the exhaustive search does (it tried it first).
void searchStage(const std::vector<double> &directions, const DirectionCosts &costs, bool exhaustive,
                 DirectionSearchStats &stats, Best &best)
{
    stats.directions += int(directions.size());
    auto plan = [&](double direction) {
        ++stats.fullPlans;
        return costs.plan(direction);
    };
    if (exhaustive) {
        for (double direction : directions)
            if (const auto time = plan(direction); time && *time < best.time)
                best = {direction, *time};
        return;
    }
    struct Candidate {
        double bound;
        std::size_t order;
    };
    std::vector<Candidate> candidates;
    candidates.reserve(directions.size());
    // Ordered by the cheaper bound where there is one, then each checked against the other
    // before its plan is built.
    const bool twoBounds = bool(costs.quickBound);
    auto bound = [&](double direction) {
        ++stats.bounds;
        return costs.bound(direction);
    };
    for (std::size_t i = 0; i < directions.size(); ++i) {
        double first = 0.0;
        if (twoBounds) {
            ++stats.quickBounds;
            first = costs.quickBound(directions[i]);
        } else {
            first = bound(directions[i]);
        }
        if (first <= best.time)
            candidates.push_back({first, i});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate &a, const Candidate &b) {
        return a.bound < b.bound || (a.bound == b.bound && a.order < b.order);
    });
    // Among equal times the exhaustive search keeps the first in its order; `best` as it
    // came in was tried before all of these.
    long bestOrder = -1;
    for (const Candidate &c : candidates) {
        if (c.bound > best.time)
            break; // every direction left is worse than the best
        if (c.bound == best.time && long(c.order) > bestOrder)
            continue;
        if (twoBounds) {
            const double second = bound(directions[c.order]);
            if (second > best.time || (second == best.time && long(c.order) > bestOrder))
                continue;
        }
        const auto time = plan(directions[c.order]);
        if (time && (*time < best.time || (*time == best.time && long(c.order) < bestOrder))) {
            best = {directions[c.order], *time};
            bestOrder = long(c.order);
        }
    }
}

} // namespace

namespace {

// The first stage's directions after `start`, in the exhaustive search's order.
std::vector<double> coarseDirections(double start)
{
    std::vector<double> coarse;
    for (int degree = 1; degree < kCoarseSteps; ++degree)
        coarse.push_back(start + degree * kDegree);
    return coarse;
}

} // namespace

DirectionSearchResult searchDirection(double start, const DirectionCosts &costs, bool exhaustive,
                                      DirectionSearchStats &stats)
{
    Best best;
    // The start direction alone first: if it cannot be planned for a reason no direction
    // changes, stop there.
    ++stats.directions;
    ++stats.fullPlans;
    if (const auto time = costs.plan(start))
        best = {start, *time};
    else if (costs.hopeless && costs.hopeless())
        return {};
    searchStage(coarseDirections(start), costs, exhaustive, stats, best);
    for (double step : {0.1, 0.01}) {
        if (!std::isfinite(best.time))
            break;
        const double centre = best.direction;
        std::vector<double> around;
        for (int i = -kRefineSteps; i <= kRefineSteps; ++i)
            if (i != 0)
                around.push_back(centre + i * step * kDegree);
        searchStage(around, costs, exhaustive, stats, best);
    }
    if (!std::isfinite(best.time))
        return {};
    return {best.direction, best.time};
}

DirectionSearchResult searchAnyDirection(double start, const DirectionCosts &costs, DirectionSearchStats &stats)
{
    ++stats.directions;
    ++stats.fullPlans;
    if (const auto time = costs.plan(start))
        return {start, *time};
    if (costs.hopeless && costs.hopeless())
        return {};
    const std::vector<double> coarse = coarseDirections(start);
    stats.directions += int(coarse.size());
    // As searchStage does with no plan yet: a direction whose bound (either) is infinite is
    // never planned; the rest in the order of the bound, the likeliest to plan first.
    struct Candidate {
        double bound;
        std::size_t order;
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < coarse.size(); ++i) {
        double first = 0.0;
        if (costs.quickBound) {
            ++stats.quickBounds;
            first = costs.quickBound(coarse[i]);
        } else {
            ++stats.bounds;
            first = costs.bound(coarse[i]);
        }
        if (first < std::numeric_limits<double>::infinity())
            candidates.push_back({first, i});
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate &a, const Candidate &b) { return a.bound < b.bound; });
    for (const Candidate &c : candidates) {
        if (costs.quickBound) {
            ++stats.bounds;
            if (!(costs.bound(coarse[c.order]) < std::numeric_limits<double>::infinity()))
                continue;
        }
        ++stats.fullPlans;
        if (const auto time = costs.plan(coarse[c.order]))
            return {coarse[c.order], *time};
    }
    return {};
}

} // namespace furrow::planning
