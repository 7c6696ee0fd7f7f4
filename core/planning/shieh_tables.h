// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Shieh (1993), Tables 1 and 2, as cleaned in docs/shieh-1993.md: each example's plan and the
// figures the paper printed for it. One place for these facts: the planner's tests check
// against them and the ready-made comparisons (planning/scenarios.h) are built from them.

#include "model/field.h"
#include "model/plan_settings.h"

#include <optional>
#include <vector>

namespace furrow {

/// The paper's four figures of one example, in SI units (the paper prints mm and s).
struct ShiehFigures {
    double netTime {0.0};       // [s]
    double turningTime {0.0};   // [s]
    double netLength {0.0};     // [m]
    double turningLength {0.0}; // [m]
};

/// Counts the paper states in its text for some examples.
struct ShiehCounts {
    int loops {0};
    int passes {0};
    int uTurns {0};
};

/// Table 1: the hexagon (shiehHexagonField()), continuous method, the central region
/// sequencing, the machine and the other settings of shiehPreset().
struct ShiehTable1Row {
    int example {0};                  ///< the paper's example number
    int startNode {1};                ///< the "rotation" column: 2 for 2>3>4>5>6>1
    double bandWidth {0.0};           // [m]
    ShiehFigures paper;
    std::optional<ShiehCounts> counts; ///< stated for examples 1, 4 and 5 only
};

/// Table 2: the rectangle (shiehRectangleField()), return method, machine of shiehPreset().
/// Its absolute figures do not fit the printed rectangle (see shieh-1993.md): compare
/// trends, not values.
struct ShiehTable2Row {
    int example {0};
    std::vector<ZoneMethod> zones;    ///< numbered from the guiding edge
    double headlandWidth {0.0};       // [m]
    int startNode {1};                ///< 2 (2>3>4>1): the passes along the short edge
    ShiehFigures paper;
};

/// Examples 1-5.
const std::vector<ShiehTable1Row> &shiehTable1();

/// Examples 6 and 8-13. Example 7's zone plan did not survive the text extraction, so it is
/// left out; example 9's zone plan is printed "3 gathering 2 casting 3 gathering 4 casting",
/// read as 1 gathering 2 casting 3 gathering 4 casting.
const std::vector<ShiehTable2Row> &shiehTable2();

/// The rectangle of Table 2: (25, 25) (205, 25) (205, 145) (25, 145) m.
Field shiehRectangleField();

/// The settings of a Table 2 example: return method, its zones, headland and start node;
/// everything else as PlanSettings' defaults.
PlanSettings shiehTable2Settings(const ShiehTable2Row &row);

} // namespace furrow
