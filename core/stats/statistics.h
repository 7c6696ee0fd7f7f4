// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/plan.h"
#include "stats/envelope.h"

namespace furrow {

/// The plan's figures, booked as Shieh (1993) books them: net is every piece driven at the
/// working speed (the passes, the loops' edges and the alpha turn's overshoots); turning is
/// every other piece with the gear-shift time of every change between forward and reverse.
/// With `coverage`, also the worked area (the union of the implement's footprint while
/// working), the coverage ratio and the double-worked area.
PlanStatistics computeStatistics(const Plan &plan, bool coverage);

/// Sets the statistics' boundary clearance and excursion: the whole machine's outline along
/// the plan's path against the field's boundary (stats/envelope.h); a trailed implement
/// from its track with `trailedTrack`, else the tractor alone.
void setBoundaryClearance(Plan &plan, bool trailedTrack = true);

/// The field's rings for ringsClearance: the boundary kept inside, each obstacle outside by
/// its margin.
std::vector<KeptRing> keptRings(const Field &field);

/// Sets the plan's statistics and, with `coverage`, its unworked areas: every gap in the
/// union of the footprints with the reason for it. Without `clearance` a soft boundary's
/// clearance is not computed (a hard boundary's always is: the plan is refused by it).
/// Without coverage and with `keepExpected`, Plan::unworked keeps the areas the planner
/// expects to leave (with their reasons, no area), for a plan of cells to explain its gaps by.
void finishPlan(Plan &plan, bool coverage, bool clearance = true, bool keepExpected = false);

} // namespace furrow
