// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The objective of the planner's automatic choices (issue 9 part 4): `--direction auto`,
// `--headland auto` pick, among the candidates they plan in full, the plan with the least
//     total time + clean-up time,
//     clean-up time = unworked area / (implement width x working speed)
//                     + set-up time per unworked place x unworked places,
// the time to drive the plan and then to work, pass by pass at the working speed, the land it
// leaves, coming back to each place it leaves once. A plan that works less land pays for it.

#include "model/machine.h"
#include "planning/plan.h"

namespace furrow {

/// [s] The time to work the unworked land after the plan: `unworkedArea` [m2] at the
/// implement's width and the working speed, and the machine's set-up time for each place.
double cleanupTime(double unworkedArea, int unworkedPlaces, const Machine &machine);

struct Coverage;
/// The figures a coverage gives the plan's statistics (worked, double-worked and unworked
/// area, coverage ratio, unworked places), and from them the clean-up time and the objective;
/// `stats.totalTime` and `stats.fieldArea` must be set.
void setCoverageFigures(PlanStatistics &stats, const Coverage &coverage, const Machine &machine);

/// The plan's coverage (computeStatistics) and from it its unworked area and places, clean-up
/// time and objective, without the reasons of Plan::unworked: for the plans a search only
/// compares, built without coverage.
void weighUnworkedLand(Plan &plan);

/// [s] A lower bound of the clean-up time weighUnworkedLand finds (the unworked land at the
/// field's corners alone, stats/coverage.h unworkedAtCorners), at a fraction of its cost: a
/// candidate whose time and this bound reach the best objective found cannot win.
double cleanupLowerBound(const Plan &plan);

/// weighUnworkedLand where the plan's objective may be below `least`: false, and the plan
/// unchanged, where its time and cleanupLowerBound already reach it (then its objective
/// does too); the footprints are computed once for both. `cornerCleanup`, if given, gets the
/// bound's clean-up time [s].
bool weighUnworkedLandBelow(Plan &plan, double least, double *cornerCleanup = nullptr);

} // namespace furrow
