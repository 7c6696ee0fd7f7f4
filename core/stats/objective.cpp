// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/objective.h"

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

} // namespace furrow
