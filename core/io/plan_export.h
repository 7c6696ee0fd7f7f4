// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/convex_polygon.h"
#include "planning/plan.h"

#include <map>
#include <string>
#include <variant>
#include <vector>

namespace furrow {

/// What the summary says of a plan: its figures, the passes' direction and the headland.
/// Apart from the Plan so that a scenario comparison can keep these without the path.
struct PlanFigures {
    PlanStatistics statistics;
    double direction {0.0};     // [rad] of the working passes
    double headlandWidth {0.0}; // [m] headland (return) or band (continuous), 0 if none
    /// The settings the boundary excursion (PlanStatistics::boundaryExcursion) was planned under.
    BoundaryKind boundary {BoundaryKind::Soft};
    double boundaryMargin {0.0}; // [m]
    /// A field planned on convex cells (Plan::cells, issue 11): how many, and how many planned;
    /// 0 for a convex field planned whole.
    int cells {0};
    int cellsPlanned {0};
    /// The setting the cells were planned under (PlanSettings::cellDirections).
    CellDirections cellDirections {CellDirections::Field};
};

PlanFigures planFigures(const Plan &plan);

/// One key of the summary and its value: a count, a number in SI units, the turn counts
/// (turn name -> count) under "turns", or a setting's name (boundary: hard|soft,
/// cell_directions: field|per_cell).
struct SummaryEntry {
    std::string key;
    std::variant<int, double, std::map<std::string, int>, std::string> value;
};

/// The summary's keys and values in the order `--summary json` writes them; the JSON and
/// the summary CSV (io/report_csv.h) are both written from this one list.
std::vector<SummaryEntry> summaryEntries(const PlanFigures &figures);

/// The plan's figures as one JSON object (C locale), with the keys of `furrow-cli plan
/// --summary json`: field_area_m2, passes, loops, net_length_m, turning_length_m,
/// net_time_s, turning_time_s, total_time_s, reverse_length_m, gear_shifts, turns,
/// worked_area_m2, coverage_ratio, double_worked_area_m2, efficiency, direction_deg,
/// headland_m, unworked_area_m2, unworked_explained_m2, unworked_places, cleanup_time_s,
/// objective_s (summaryEntries(); the last two: stats/objective.h), boundary (hard|soft),
/// boundary_margin_m, boundary_excursion_m (stats/envelope.h; 0: the machine stays inside),
/// cells, cells_planned, cell_transit_length_m, cell_transit_time_s (0 for a field planned
/// whole), cell_directions (field|per_cell, PlanSettings::cellDirections).
std::string planSummaryJson(const Plan &plan);

/// Largest distance between two points of the path CSV along the path. [m]
inline constexpr double kPathCsvStep = 0.25;

/// The path as CSV: x_m,y_m,heading_deg,kind,gear,piece with points at most kPathCsvStep
/// apart along the path and every piece's first and last point. heading_deg is the
/// tractor's yaw (where it faces, also when reversing), in [0, 360), counter-clockwise from +x.
std::string pathCsv(const Plan &plan);

/// The headland's (continuous method: the band's) inner edge, the central region the planner
/// works with passes: the field moved inward by Plan::headlandWidth (planning/planner.cpp).
/// Empty when the plan has no headland. For the exports that draw it (GIS, ISOXML PLN 10).
ConvexPolygon headlandInnerEdge(const Plan &plan);

} // namespace furrow
