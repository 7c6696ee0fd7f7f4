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

void setCoverageFigures(PlanStatistics &stats, const Coverage &c, const Machine &m)
{
    stats.workedArea = c.workedArea;
    stats.doubleWorkedArea = c.doubleWorkedArea;
    stats.coverageRatio = stats.fieldArea > 0.0 ? c.workedArea / stats.fieldArea : 0.0;
    stats.unworkedArea = c.unworkedArea;
    stats.unworkedPlaces = int(c.gaps.size());
    stats.cleanupTime = cleanupTime(stats.unworkedArea, stats.unworkedPlaces, m);
    stats.objective = stats.totalTime + stats.cleanupTime;
}

void weighUnworkedLand(Plan &plan)
{
    // The coverage alone: neither the rest of computeStatistics nor the off-track outlines
    // that only explain the gaps.
    setCoverageFigures(plan.statistics, computeWorkedCoverage(plan.field.boundary, plan.pieces, plan.machine), plan.machine);
}

double cleanupLowerBound(const Plan &plan)
{
    const UnworkedAtCorners corners = unworkedAtCorners(plan.field.boundary, plan.pieces, plan.machine);
    // cleanupTime grows with both.
    return cleanupTime(corners.area, corners.places, plan.machine);
}

bool weighUnworkedLandBelow(Plan &plan, double least, double *cornerCleanup)
{
    PlanStatistics &stats = plan.statistics;
    const Machine &m = plan.machine;
    const auto covered = computeCoverageUnless(plan.field.boundary, plan.pieces, m, [&](const UnworkedAtCorners &corners) {
        const double bound = cleanupTime(corners.area, corners.places, m);
        if (cornerCleanup)
            *cornerCleanup = bound;
        return stats.totalTime + bound >= least;
    });
    if (!covered)
        return false;
    setCoverageFigures(stats, *covered, m);
    return true;
}

} // namespace furrow
