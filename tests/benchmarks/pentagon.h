// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The benchmarks' field and machine (the planner issue's): the 99.3 ha pentagon (0,0)
// (1000,0) (1140,590) (500,1090) (-140,590), Shieh's tractor with a 3 m implement and
// spacing and R 5 m, return method with a 12 m headland.
#include "model/presets.h"

#include <vector>

namespace furrow::bench {

inline Field pentagon(double scale = 1.0)
{
    Field field;
    field.name = "pentagon";
    for (const Vec2 &p : std::vector<Vec2> {{0, 0}, {1000, 0}, {1140, 590}, {500, 1090}, {-140, 590}})
        field.boundary.push_back(p * scale);
    return field;
}

inline Machine pentagonMachine()
{
    Machine m = shiehPreset().machine;
    m.implementWidth = 3.0;
    m.passSpacing = 3.0;
    m.turningRadius = 5.0;
    return m;
}

inline PlanSettings pentagonSettings(DrivingDirection::Mode mode = DrivingDirection::Mode::GuidingEdge)
{
    PlanSettings s;
    s.method = Method::Return;
    s.headlandWidth = 12.0;
    s.direction.mode = mode;
    return s;
}

} // namespace furrow::bench
