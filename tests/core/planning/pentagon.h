// SPDX-License-Identifier: GPL-3.0-or-later
// The pentagon (99.3 ha) and its machine, as bench_planner plans them: the field of the
// direction searches' budgets in test_direction_search and test_cell_direction_search.
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/presets.h"

namespace furrow::testing {

/// The pentagon, its corners scaled by `scale` from the origin.
inline Field pentagon(double scale = 1.0)
{
    Field field;
    field.name = "pentagon";
    for (const Vec2 &p : std::vector<Vec2> {{0, 0}, {1000, 0}, {1140, 590}, {500, 1090}, {-140, 590}})
        field.boundary.push_back(p * scale);
    return field;
}

/// Shieh's machine with a 3 m implement and spacing and R 5 m.
inline Machine pentagonMachine()
{
    Machine m = shiehPreset().machine;
    m.implementWidth = 3.0;
    m.passSpacing = 3.0;
    m.turningRadius = 5.0;
    return m;
}

} // namespace furrow::testing
