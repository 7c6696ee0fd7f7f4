// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Two small fields that core plans on convex cells (Plan::cells, issue 11), for the tests of
// the views, the report and the files: an L-shaped field and a rectangle with a pond.
#include "model/presets.h"
#include "planning/planner.h"

namespace furrow::test {

/// An L of 200 x 160 m less a 110 x 90 m corner: not convex, cut into cells.
inline Field lShapedField()
{
    Field field;
    field.name = "L field";
    field.boundary = {{0, 0}, {200, 0}, {200, 70}, {90, 70}, {90, 160}, {0, 160}};
    return field;
}

/// A 300 x 200 m rectangle with a 50 x 40 m pond, kept 3 m clear (as test_cell_planner's).
inline Field pondField()
{
    Field field;
    field.name = "pond field";
    field.boundary = {{0, 0}, {300, 0}, {300, 200}, {0, 200}};
    field.obstacles.push_back(Obstacle {"pond", {{120, 80}, {170, 80}, {170, 120}, {120, 120}}, 3.0});
    return field;
}

/// A 6 m machine that turns in 5 m (test_cell_planner's farm machine).
inline Machine cellMachine()
{
    Machine m = shiehPreset().machine;
    m.implementWidth = 6.0;
    m.passSpacing = 6.0;
    m.turningRadius = 5.0;
    m.tractorWidth = 2.5;
    m.tractorLength = 4.5;
    m.forwardSpeed = fromKmh(8.0);
    m.turningSpeed = fromKmh(5.0);
    m.reverseSpeed = fromKmh(4.0);
    return m;
}

/// Return plowing along the x axis.
inline PlanSettings cellSettings()
{
    PlanSettings s;
    s.method = Method::Return;
    s.direction.mode = DrivingDirection::Mode::Angle;
    s.direction.angle = 0.0;
    return s;
}

} // namespace furrow::test
