// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/transitions.h"

#include "geometry/dubins.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow {

namespace {

constexpr double kInside = -1e-6; // [m] tolerance of the inside test

bool inside(const ConvexPolygon &field, const std::vector<PathPiece> &pieces)
{
    return insideMargin(field, pieces) >= kInside;
}

} // namespace

double roomAlong(const ConvexPolygon &field, const Vec2 &from, const Vec2 &direction)
{
    double room = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < field.size(); ++i) {
        const Vec2 &a = field.vertex(i);
        const Vec2 normal = leftNormal((field.vertex(i + 1) - a).normalized());
        const double approach = normal.dot(direction);
        if (approach < 0.0)
            room = std::min(room, std::max(0.0, normal.dot(from - a)) / -approach);
    }
    return room;
}

std::optional<std::vector<PathPiece>> transitionInside(const ConvexPolygon &field, const Vec2 &from, double fromHeading,
                                                       const Vec2 &to, double toHeading, double radius,
                                                       const MoveTest &accept)
{
    const MoveTest pathInside = [&](const std::vector<PathPiece> &pieces) { return inside(field, pieces); };
    const MoveTest &fits = accept ? accept : pathInside;
    if (auto direct = shortestDubins(from, fromHeading, to, toHeading, radius, PieceKind::Transit, SpeedClass::Curve,
                                     SpeedClass::Straight, fits))
        return direct;
    const Vec2 ahead = unitVector(fromHeading);
    const Vec2 arrival = unitVector(toHeading);
    const double roomAhead = roomAlong(field, from, ahead);
    const double roomBehind = roomAlong(field, to, -arrival);
    // The lead-in and lead-out straights, tested with the middle where the test is the
    // machine's outline (the path's alone stays inside on them by construction).
    auto withLeads = [&](const std::vector<PathPiece> &middle, double mu, double lambda, const Vec2 &start) {
        PathBuilder builder(from, fromHeading);
        builder.straight(mu, Gear::Forward, PieceKind::Transit, SpeedClass::Straight);
        std::vector<PathPiece> pieces = builder.take();
        pieces.insert(pieces.end(), middle.begin(), middle.end());
        if (lambda > 0.0) {
            PathBuilder tail(middle.empty() ? start : middle.back().end(), toHeading);
            tail.straight(lambda, Gear::Forward, PieceKind::Transit, SpeedClass::Straight);
            for (const PathPiece &piece : tail.pieces())
                pieces.push_back(piece);
        }
        return pieces;
    };
    // Lead-in and lead-out lengths to try, in turning radii.
    static constexpr double kSteps[] = {0.0, 0.5, 1.0, 2.0, 3.0, 5.0, 8.0};
    std::optional<std::vector<PathPiece>> best;
    double bestLength = std::numeric_limits<double>::infinity();
    for (double stepOut : kSteps) {
        const double mu = std::min(stepOut * radius, roomAhead);
        for (double stepIn : kSteps) {
            const double lambda = std::min(stepIn * radius, roomBehind);
            if (mu == 0.0 && lambda == 0.0)
                continue;
            const Vec2 start = from + mu * ahead;
            const Vec2 goal = to - lambda * arrival;
            auto middle = shortestDubins(start, fromHeading, goal, toHeading, radius, PieceKind::Transit, SpeedClass::Curve,
                                         SpeedClass::Straight, accept ? MoveTest([&](const std::vector<PathPiece> &pieces) {
                                             return accept(withLeads(pieces, mu, lambda, start));
                                         }) : pathInside);
            if (!middle)
                continue;
            const double length = mu + lambda + totalLength(*middle);
            if (length >= bestLength)
                continue;
            best = withLeads(*middle, mu, lambda, start);
            bestLength = length;
        }
        if (best)
            break; // the shortest lead-in that works is enough
    }
    return best;
}

} // namespace furrow
