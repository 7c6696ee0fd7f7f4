// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/dubins.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace furrow {

namespace {

double mod2pi(double angle)
{
    double a = std::fmod(angle, kTwoPi);
    if (a < 0.0)
        a += kTwoPi;
    return a;
}

enum class Turn { Left, Straight, Right };

struct Word {
    std::array<Turn, 3> turns;
    std::array<double, 3> lengths; // normalised by R (angles for arcs)
};

// The six Dubins words in normalised coordinates: start at the origin heading alpha, goal at
// (d, 0) heading beta (Shkel & Lumelsky 2001 give the same closed forms).
std::vector<Word> words(double alpha, double beta, double d)
{
    std::vector<Word> out;
    const double sa = std::sin(alpha), sb = std::sin(beta), ca = std::cos(alpha), cb = std::cos(beta);
    const double cab = std::cos(alpha - beta);
    {   // LSL
        const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb);
        if (p2 >= 0.0) {
            const double tmp = std::atan2(cb - ca, d + sa - sb);
            out.push_back({{Turn::Left, Turn::Straight, Turn::Left}, {mod2pi(tmp - alpha), std::sqrt(p2), mod2pi(beta - tmp)}});
        }
    }
    {   // RSR
        const double p2 = 2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa);
        if (p2 >= 0.0) {
            const double tmp = std::atan2(ca - cb, d - sa + sb);
            out.push_back({{Turn::Right, Turn::Straight, Turn::Right}, {mod2pi(alpha - tmp), std::sqrt(p2), mod2pi(tmp - beta)}});
        }
    }
    {   // LSR
        const double p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
        if (p2 >= 0.0) {
            const double p = std::sqrt(p2);
            const double tmp = std::atan2(-ca - cb, d + sa + sb) - std::atan2(-2.0, p);
            out.push_back({{Turn::Left, Turn::Straight, Turn::Right}, {mod2pi(tmp - alpha), p, mod2pi(tmp - mod2pi(beta))}});
        }
    }
    {   // RSL
        const double p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
        if (p2 >= 0.0) {
            const double p = std::sqrt(p2);
            const double tmp = std::atan2(ca + cb, d - sa - sb) - std::atan2(2.0, p);
            out.push_back({{Turn::Right, Turn::Straight, Turn::Left}, {mod2pi(alpha - tmp), p, mod2pi(beta - tmp)}});
        }
    }
    {   // RLR
        const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
        if (std::abs(c) <= 1.0) {
            const double p = mod2pi(kTwoPi - std::acos(c));
            const double t = mod2pi(alpha - std::atan2(ca - cb, d - sa + sb) + p / 2.0);
            out.push_back({{Turn::Right, Turn::Left, Turn::Right}, {t, p, mod2pi(alpha - beta - t + p)}});
        }
    }
    {   // LRL
        const double c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
        if (std::abs(c) <= 1.0) {
            const double p = mod2pi(kTwoPi - std::acos(c));
            const double t = mod2pi(-alpha - std::atan2(ca - cb, d + sa - sb) + p / 2.0);
            out.push_back({{Turn::Left, Turn::Right, Turn::Left}, {t, p, mod2pi(mod2pi(beta) - alpha - t + p)}});
        }
    }
    return out;
}

} // namespace

std::vector<std::vector<PathPiece>> dubinsCandidates(const Vec2 &from, double fromHeading, const Vec2 &to,
                                                     double toHeading, double radius, PieceKind kind,
                                                     SpeedClass arcSpeed, SpeedClass straightSpeed)
{
    std::vector<std::vector<PathPiece>> result;
    const Vec2 delta = to - from;
    const double distance = delta.norm();
    const double theta = distance > 0.0 ? std::atan2(delta.y(), delta.x()) : 0.0;
    const double alpha = mod2pi(fromHeading - theta);
    const double beta = mod2pi(toHeading - theta);
    const double d = distance / radius;
    constexpr double kTolerance = 1e-6; // [m], [rad]: a word must really reach the goal
    for (const Word &word : words(alpha, beta, d)) {
        PathBuilder builder(from, fromHeading);
        for (int i = 0; i < 3; ++i) {
            const double l = word.lengths[i];
            if (word.turns[i] == Turn::Straight)
                builder.straight(l * radius, Gear::Forward, kind, straightSpeed);
            else
                builder.arc(radius, word.turns[i] == Turn::Left ? l : -l, Gear::Forward, kind, arcSpeed);
        }
        if ((builder.position() - to).norm() > kTolerance * std::max(1.0, distance)
            || std::abs(wrapAngle(builder.heading() - toHeading)) > kTolerance)
            continue;
        result.push_back(builder.take());
    }
    std::sort(result.begin(), result.end(),
              [](const auto &a, const auto &b) { return totalLength(a) < totalLength(b); });
    return result;
}

std::optional<std::vector<PathPiece>> shortestDubins(const Vec2 &from, double fromHeading, const Vec2 &to,
                                                     double toHeading, double radius, PieceKind kind,
                                                     SpeedClass arcSpeed, SpeedClass straightSpeed,
                                                     const std::function<bool(const std::vector<PathPiece> &)> &accept)
{
    for (auto &candidate : dubinsCandidates(from, fromHeading, to, toHeading, radius, kind, arcSpeed, straightSpeed))
        if (!accept || accept(candidate))
            return candidate;
    return std::nullopt;
}

} // namespace furrow
