// SPDX-License-Identifier: GPL-3.0-or-later
// Random convex fields and machines for the planner's property tests (fixed seeds).
#pragma once

#include "model/field.h"
#include "model/machine.h"

#include <algorithm>
#include <random>
#include <vector>

namespace furrow::testing {

/// A random convex field: the convex hull of points scattered in an ellipse, in a random
/// orientation, listed clockwise or counter-clockwise.
inline Field randomConvexField(std::mt19937 &random, double minimumSize, double maximumSize)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (;;) {
        const int count = 3 + int(unit(random) * 12);
        const double a = minimumSize + unit(random) * (maximumSize - minimumSize);
        const double b = a * (0.35 + 0.65 * unit(random));
        std::vector<Vec2> points;
        for (int i = 0; i < count; ++i) {
            const double t = unit(random) * kTwoPi;
            const double r = 0.5 + 0.5 * unit(random);
            points.emplace_back(a * r * std::cos(t) + 1000.0, b * r * std::sin(t) - 500.0);
        }
        std::sort(points.begin(), points.end(), [](const Vec2 &p, const Vec2 &q) {
            return p.x() < q.x() || (p.x() == q.x() && p.y() < q.y());
        });
        // Andrew's monotone chain: the convex hull, counter-clockwise.
        std::vector<Vec2> hull;
        for (int pass = 0; pass < 2; ++pass) {
            const std::size_t base = hull.size();
            for (const Vec2 &p : points) {
                while (hull.size() >= base + 2 && cross(hull.back() - hull[hull.size() - 2], p - hull.back()) <= 0.0)
                    hull.pop_back();
                hull.push_back(p);
            }
            hull.pop_back();
            std::reverse(points.begin(), points.end());
        }
        if (hull.size() < 3)
            continue;
        const double angle = unit(random) * kTwoPi;
        for (Vec2 &p : hull)
            p = Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y());
        if (unit(random) < 0.5)
            std::reverse(hull.begin(), hull.end());
        std::rotate(hull.begin(), hull.begin() + int(unit(random) * double(hull.size())) % int(hull.size()), hull.end());
        Field field;
        field.name = "random";
        field.boundary = hull;
        // A field, not a needle: its area at least a tenth of its extent squared.
        if (validate(field).empty() && field.area() >= 0.1 * field.extent() * field.extent())
            return field;
    }
}

/// A random valid machine, mounted or trailed.
inline Machine randomMachine(std::mt19937 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Machine m;
    m.implementWidth = 1.5 + unit(random) * 6.5;
    m.passSpacing = m.implementWidth * (0.85 + 0.15 * unit(random));
    m.turningRadius = 1.0 + unit(random) * 7.0;
    m.tractorWidth = 1.0 + unit(random) * 2.0;
    m.tractorLength = 2.5 + unit(random) * 3.0;
    m.forwardSpeed = fromKmh(4.0 + unit(random) * 8.0);
    m.turningSpeed = fromKmh(2.0 + unit(random) * 4.0);
    m.reverseSpeed = fromKmh(2.0 + unit(random) * 3.0);
    m.implementOffset = unit(random) * 1.5;
    m.gearShiftTime = unit(random) * 8.0;
    if (unit(random) < 0.4) {
        m.hitch = Hitch::Trailed;
        m.kinematicLength = 0.5 + unit(random) * m.turningRadius;
    }
    return m;
}

} // namespace furrow::testing
