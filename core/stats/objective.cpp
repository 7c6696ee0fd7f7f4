// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/objective.h"

#include "stats/coverage.h"
#include "stats/statistics.h"

#include <algorithm>

namespace furrow {

double cleanupTime(double unworkedArea, int unworkedPlaces, const Machine &machine)
{
    const double rate = machine.implementWidth * machine.forwardSpeed; // [m2/s] validated positive
    const double working = rate > 0.0 ? std::max(0.0, unworkedArea) / rate : 0.0;
    return working + std::max(0, unworkedPlaces) * machine.unworkedSetUpTime;
}

void weighUnworkedLand(Plan &plan)
{
    // computeStatistics holds the one computation of coverage and of these figures.
    const PlanStatistics covered = computeStatistics(plan, true);
    PlanStatistics &stats = plan.statistics;
    stats.workedArea = covered.workedArea;
    stats.doubleWorkedArea = covered.doubleWorkedArea;
    stats.coverageRatio = covered.coverageRatio;
    stats.unworkedArea = covered.unworkedArea;
    stats.unworkedPlaces = covered.unworkedPlaces;
    stats.cleanupTime = covered.cleanupTime;
    stats.objective = stats.totalTime + stats.cleanupTime;
}

double cleanupLowerBound(const Plan &plan)
{
    const UnworkedAtCorners corners = unworkedAtCorners(plan.field.boundary, plan.pieces, plan.machine);
    // cleanupTime grows with both.
    return cleanupTime(corners.area, corners.places, plan.machine);
}

bool weighUnworkedLandBelow(Plan &plan, double least)
{
    PlanStatistics &stats = plan.statistics;
    const Machine &m = plan.machine;
    const auto covered = computeCoverageUnless(plan.field.boundary, plan.pieces, m, [&](const UnworkedAtCorners &corners) {
        return stats.totalTime + cleanupTime(corners.area, corners.places, m) >= least;
    });
    if (!covered)
        return false;
    // As computeStatistics has them.
    const Coverage &c = *covered;
    stats.workedArea = c.workedArea;
    stats.doubleWorkedArea = c.doubleWorkedArea;
    stats.coverageRatio = stats.fieldArea > 0.0 ? c.workedArea / stats.fieldArea : 0.0;
    stats.unworkedArea = c.unworkedArea;
    stats.unworkedPlaces = int(c.gaps.size());
    stats.cleanupTime = cleanupTime(stats.unworkedArea, stats.unworkedPlaces, m);
    stats.objective = stats.totalTime + stats.cleanupTime;
    return true;
}

} // namespace furrow
