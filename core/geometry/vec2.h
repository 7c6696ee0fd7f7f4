// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <numbers>

namespace furrow {

/// A point or vector on the field's local plane. [m]
using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kTwoPi = 2.0 * std::numbers::pi;

inline double cross(const Vec2 &a, const Vec2 &b) { return a.x() * b.y() - a.y() * b.x(); }
inline Vec2 unitVector(double angle) { return {std::cos(angle), std::sin(angle)}; }
inline Vec2 leftNormal(const Vec2 &v) { return {-v.y(), v.x()}; }
inline double degrees(double radians) { return radians * 180.0 / kPi; }
inline double radians(double degrees) { return degrees * kPi / 180.0; }

/// Angle wrapped into (-pi, pi].
inline double wrapAngle(double angle)
{
    angle = std::fmod(angle, kTwoPi);
    if (angle <= -kPi)
        angle += kTwoPi;
    else if (angle > kPi)
        angle -= kTwoPi;
    return angle;
}

} // namespace furrow
