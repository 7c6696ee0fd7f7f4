// SPDX-License-Identifier: GPL-3.0-or-later
// Random fields that are not convex (L, U, T and comb shapes) with up to three random
// obstacles, for the decomposition's and the cell planner's property tests (fixed seeds).
#pragma once

#include "model/field.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace furrow::testing {

enum class ParcelShape { L, U, T, Comb };

inline const char *shapeName(ParcelShape shape)
{
    switch (shape) {
    case ParcelShape::L: return "L";
    case ParcelShape::U: return "U";
    case ParcelShape::T: return "T";
    case ParcelShape::Comb: return "comb";
    }
    return "?";
}

/// Whether validate() finds no error but that the boundary is not convex (the planner plans
/// such fields on convex cells).
inline bool wellFormed(const Field &field)
{
    for (const Problem &p : validate(field))
        if (p.isError() && p.code != ProblemCode::FieldNotConvex)
            return false;
    return true;
}

/// The shape's outline, counter-clockwise, about `size` metres across, its narrowest arm at
/// least `leastArm` metres wide.
inline std::vector<Vec2> parcelOutline(ParcelShape shape, std::mt19937 &random, double size, double leastArm)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double width = size * (0.7 + 0.3 * unit(random));
    const double height = size * (0.6 + 0.4 * unit(random));
    const auto arm = [&](double most) { return leastArm + unit(random) * std::max(0.0, most - leastArm); };
    switch (shape) {
    case ParcelShape::L: {
        const double a = arm(0.6 * width);  // the upright's width
        const double b = arm(0.6 * height); // the foot's height
        return {{0, 0}, {width, 0}, {width, b}, {a, b}, {a, height}, {0, height}};
    }
    case ParcelShape::U: {
        const double a = arm(0.35 * width);
        const double c = arm(0.35 * width);
        const double b = arm(0.6 * height);
        return {{0, 0}, {width, 0}, {width, height}, {width - c, height}, {width - c, b}, {a, b}, {a, height}, {0, height}};
    }
    case ParcelShape::T: {
        const double stem = arm(0.5 * width);
        const double bar = arm(0.5 * height);
        const double left = (width - stem) * (0.2 + 0.6 * unit(random));
        return {{left, 0}, {left + stem, 0}, {left + stem, height - bar}, {width, height - bar}, {width, height},
                {0, height}, {0, height - bar}, {left, height - bar}};
    }
    case ParcelShape::Comb: {
        const int teeth = 2 + int(unit(random) * 3.0);
        const double base = arm(0.4 * height);
        const double tooth = std::max(leastArm, width / (2.0 * teeth) * (0.6 + 0.4 * unit(random)));
        const double gap = std::max(leastArm, (width - teeth * tooth) / std::max(1, teeth - 1));
        std::vector<Vec2> ring {{0, 0}};
        double x = teeth * tooth + (teeth - 1) * gap;
        ring.emplace_back(x, 0);
        // Right to left along the top: each tooth up and down, a slanted top now and then.
        for (int k = teeth - 1; k >= 0; --k) {
            const double right = k * (tooth + gap) + tooth;
            const double left = k * (tooth + gap);
            const double top = height * (0.7 + 0.3 * unit(random));
            const double slant = unit(random) < 0.3 ? 0.2 * tooth * unit(random) : 0.0;
            if (k < teeth - 1)
                ring.emplace_back(right, base);
            ring.emplace_back(right, top);
            ring.emplace_back(left, top + slant);
            if (k > 0)
                ring.emplace_back(left, base);
        }
        return ring;
    }
    }
    return {};
}

/// A random parcel of the shape with 0 to `mostObstacles` obstacles, each a convex polygon of
/// 3 to 7 corners with a margin of up to 3 m, clear of the boundary and of each other by a
/// few implement widths; placed anywhere on the plane, in either orientation. Valid.
inline Field randomParcel(ParcelShape shape, std::mt19937 &random, double size, double leastArm, int mostObstacles)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (;;) {
        std::vector<Vec2> ring = parcelOutline(shape, random, size, leastArm);
        const double angle = unit(random) * kTwoPi;
        const Vec2 shift(2000.0 * (unit(random) - 0.5), 2000.0 * (unit(random) - 0.5));
        const auto place = [&](const Vec2 &p) -> Vec2 {
            return Vec2(std::cos(angle) * p.x() - std::sin(angle) * p.y(), std::sin(angle) * p.x() + std::cos(angle) * p.y())
                + shift;
        };
        for (Vec2 &p : ring)
            p = place(p);
        if (unit(random) < 0.5)
            std::reverse(ring.begin(), ring.end());
        std::rotate(ring.begin(), ring.begin() + std::ptrdiff_t(unit(random) * double(ring.size())) % std::ptrdiff_t(ring.size()),
                    ring.end());
        Field field;
        field.name = std::string("random ") + shapeName(shape);
        field.boundary = ring;
        if (!wellFormed(field))
            continue;

        Vec2 low = ring.front(), high = ring.front();
        for (const Vec2 &p : ring) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
        const int wanted = int(unit(random) * double(mostObstacles + 1));
        for (int attempt = 0; int(field.obstacles.size()) < wanted && attempt < 200; ++attempt) {
            const Vec2 centre(low.x() + unit(random) * (high.x() - low.x()), low.y() + unit(random) * (high.y() - low.y()));
            const double radius = 2.0 + unit(random) * 0.08 * size;
            const int corners = 3 + int(unit(random) * 5.0);
            const double turn = unit(random) * kTwoPi;
            Obstacle obstacle;
            obstacle.name = "obstacle " + std::to_string(field.obstacles.size() + 1);
            for (int k = 0; k < corners; ++k) {
                const double t = turn + kTwoPi * k / corners;
                obstacle.ring.push_back(centre + radius * Vec2(std::cos(t), std::sin(t)));
            }
            obstacle.margin = unit(random) * 3.0;
            // Clear of the boundary and the other obstacles by a few widths: a ring of the
            // same shape that much larger must be valid as well.
            Field probe = field;
            Obstacle wider = obstacle;
            const double clearance = 1.5 * leastArm * 0.25;
            for (Vec2 &p : wider.ring)
                p = centre + (p - centre) * (radius + clearance + obstacle.margin) / radius;
            wider.margin = 0.0;
            probe.obstacles.push_back(wider);
            if (!wellFormed(probe))
                continue;
            field.obstacles.push_back(obstacle);
        }
        if (wellFormed(field))
            return field;
    }
}

} // namespace furrow::testing
