// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/plan.h"

#include <string>

namespace furrow {

/// The plan's figures as one JSON object (C locale), with the keys of `furrow-cli plan
/// --summary json`: field_area_m2, passes, loops, net_length_m, turning_length_m,
/// net_time_s, turning_time_s, total_time_s, reverse_length_m, gear_shifts, turns,
/// worked_area_m2, coverage_ratio, double_worked_area_m2, efficiency, direction_deg,
/// headland_m.
std::string planSummaryJson(const Plan &plan);

/// Largest distance between two points of the path CSV along the path. [m]
inline constexpr double kPathCsvStep = 0.25;

/// The path as CSV: x_m,y_m,heading_deg,kind,gear,piece with points at most kPathCsvStep
/// apart along the path and every piece's first and last point. heading_deg is the
/// tractor's yaw (where it faces, also when reversing), in [0, 360), counter-clockwise from +x.
std::string pathCsv(const Plan &plan);

} // namespace furrow
