// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/loop_driving.h"

#include "planning/transitions.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::planning {

bool intersectLines(const Vec2 &p, const Vec2 &u, const Vec2 &q, const Vec2 &v, double &lambda, double &mu)
{
    const double denominator = cross(u, v);
    if (std::abs(denominator) < 1e-12)
        return false;
    lambda = cross(q - p, v) / denominator;
    mu = cross(q - p, u) / denominator;
    return true;
}

Vec2 loopStart(const Context &ctx, const ConvexPolygon &outer)
{
    const Vec2 u0 = (outer.vertex(1) - outer.vertex(0)).normalized();
    const double firstEdge = (outer.vertex(1) - outer.vertex(0)).norm();
    const double phi0 = outer.exteriorAngle(0);
    const double back = std::max(0.0, (0.5 * ctx.w - ctx.machine.implementOffset)) / std::max(std::sin(phi0), 0.1);
    // Never past the boundary behind (the loop's corner may stand for two of the field's).
    const double room = roomAlong(ctx.field, outer.vertex(0), -u0);
    const double behind = std::min({back, 0.9 * room, 0.5 * firstEdge});
    if (!ctx.hardBoundary)
        return outer.vertex(0) - behind * u0;
    // The machine standing there, its outline tested as a piece of no length (facing the
    // corner where the loops are driven reversed in time).
    const double heading = std::atan2(u0.y(), u0.x());
    auto fits = [&](double along) {
        PathPiece pose;
        pose.start = outer.vertex(0) + along * u0;
        pose.heading = heading;
        return fitsInside(ctx, {pose}, 0.0);
    };
    // Steps along the edge: fine enough that the corner left unworked is small.
    constexpr double kStartStep = 0.1; // [m]
    for (double along = -behind; along <= 0.5 * firstEdge; along += kStartStep)
        if (fits(along))
            return outer.vertex(0) + along * u0;
    return outer.vertex(0) - behind * u0; // nowhere: the plan is refused for the outline
}

std::optional<std::vector<PathPiece>> moveInside(const Context &ctx, const Vec2 &from, double fromHeading, const Vec2 &to,
                                                 double toHeading)
{
    if (!ctx.hardBoundary)
        return transitionInside(ctx.field, from, fromHeading, to, toHeading, ctx.R);
    if (auto move = transitionInside(ctx.field, from, fromHeading, to, toHeading, ctx.R,
                                     [&](const std::vector<PathPiece> &pieces) { return fitsInside(ctx, pieces, 0.0); }))
        return move;
    // None keeps the outline inside: the move that keeps the path inside, and the plan is
    // made again with the loops further in, or refused, for where the outline leaves.
    return transitionInside(ctx.field, from, fromHeading, to, toHeading, ctx.R);
}

// Drives the corner's turn; a problem when no turn can be driven inside the field there.
std::optional<Problem> driveCorner(Context &ctx, Assembler &path, const Corner &corner)
{
    const CornerChoice choice = chooseCorner(ctx, corner);
    if (!choice.turn && !choice.cut) {
        Problem p {ProblemCode::PlanCornerDoesNotFit};
        p.index = corner.loop;
        p.values = {degrees(corner.exteriorAngle), ctx.R};
        return p;
    }
    const Turn &turn = choice.cut ? *choice.cut : *choice.turn;
    // Work up to the corner, or short of it by an L turn's entry cut.
    const Vec2 target = corner.vertex - turn.entryCut * unitVector(corner.headingIn);
    path.work(target, corner.loop);
    const Vec2 start = path.position;
    ctx.drift = std::max(ctx.drift, (start - target).norm());
    const Placement at = placementAt(start + turn.entryCut * unitVector(corner.headingIn), corner.headingIn);
    PlanTurn record;
    record.reason = choice.reason;
    record.angle = corner.exteriorAngle;
    record.loop = corner.loop;
    record.candidates = choice.candidates;
    record.at = corner.vertex;
    path.turn(turn, choice.cut ? turn.pieces : placed(turn.pieces, at), record);
    return std::nullopt;
}

// Drives loops outside-in, one after another (Shieh 1993, Fig. 5: each loop's last edge runs
// on to the next loop's first edge, where it turns onto it). The path must already be on the
// first loop's first edge, heading along it. Loops worked inside-out are these, reversed in
// time (reversedInTime), as the paper computes them.
std::optional<Problem> driveLoops(Context &ctx, Assembler &path, const std::vector<LoopPolygon> &loops,
                                  double outermostOffset)
{
    // A loop entered by a transition, not by the spiral's step, has its start corner
    // unworked until it closes with a corner turn there.
    bool enteredByTransition = false;
    for (std::size_t k = 0; k < loops.size(); ++k) {
        const ConvexPolygon &poly = loops[k].polygon;
        const double offset = loops[k].offset;
        const std::size_t m = poly.size();
        const bool outermost = std::abs(offset - outermostOffset) < 1e-9;
        const int loopIndex = int(k);
        auto edgeLength = [&](std::size_t i) { return (poly.vertex(i + 1) - poly.vertex(i)).norm(); };
        const Vec2 &last = poly.vertex(m - 1);
        const Vec2 lastDir = (poly.vertex(0) - last).normalized();
        // The last edge up to the start vertex, and there a corner turn onto the first edge
        // when the start corner has not been worked (the loop began there after a transition).
        auto closeLoop = [&](bool withCorner) -> std::optional<Problem> {
            if (!withCorner) {
                path.work(poly.vertex(0), loopIndex);
                return std::nullopt;
            }
            Corner corner;
            corner.vertex = poly.vertex(0);
            corner.headingIn = std::atan2(lastDir.y(), lastDir.x());
            corner.exteriorAngle = poly.exteriorAngle(0);
            corner.offsetBefore = corner.offsetAfter = offset;
            corner.outermost = outermost;
            corner.roomIn = (poly.vertex(0) - path.position).dot(lastDir);
            corner.roomOut = edgeLength(0) * 0.5;
            corner.loop = loopIndex;
            return driveCorner(ctx, path, corner);
        };
        // Where the last edge meets the next loop's first edge (the spiral's step inward or
        // outward): ahead on this edge, before the middle of the next loop's first edge, and
        // no closer to the boundary than the outer of the two loops.
        std::optional<Vec2> crossing;
        Vec2 nextDir(1.0, 0.0);
        double lambda = 0.0, mu = 0.0, nextFirstEdge = 0.0;
        if (k + 1 < loops.size()) {
            const ConvexPolygon &next = loops[k + 1].polygon;
            nextDir = (next.vertex(1) - next.vertex(0)).normalized();
            nextFirstEdge = (next.vertex(1) - next.vertex(0)).norm();
            const bool crosses = intersectLines(last, lastDir, next.vertex(0), nextDir, lambda, mu);
            const Vec2 x = last + lambda * lastDir;
            const double innerOffset = std::min(offset, loops[k + 1].offset);
            const double turnAngle = std::atan2(cross(lastDir, nextDir), lastDir.dot(nextDir));
            if (crosses && lambda > 0.0 && mu < nextFirstEdge * 0.5 && turnAngle > 1e-9
                && ctx.field.insideMargin(x) >= innerOffset - kFitTolerance)
                crossing = x;
        }
        // Corners at vertices 1..m-1 of this loop.
        for (std::size_t i = 1; i < m; ++i) {
            const Vec2 &v = poly.vertex(i);
            const Vec2 in = (v - poly.vertex(i - 1)).normalized();
            Corner corner;
            corner.vertex = v;
            corner.headingIn = std::atan2(in.y(), in.x());
            corner.exteriorAngle = poly.exteriorAngle(i);
            corner.offsetBefore = corner.offsetAfter = offset;
            corner.outermost = outermost;
            // An L turn's cuts: up to where the path is now, and half of the next edge (of
            // the last edge, up to the spiral's step).
            corner.roomIn = (v - path.position).dot(in);
            corner.roomOut = (i + 1 == m && crossing && !enteredByTransition ? lambda : edgeLength(i)) * 0.5;
            corner.loop = loopIndex;
            // A trailed unit's corner followed within a turning radius by the next (a field
            // corner cut off by a short edge): one corner turn for both, at the meeting of the
            // longer edges, as its forward loop cannot be driven on the short edge between.
            double mergedIn = 0.0, mergedOut = 0.0;
            if (ctx.trailed && i + 1 < m && edgeLength(i) < ctx.R
                && poly.exteriorAngle(i) + poly.exteriorAngle(i + 1) < kPi - 1e-3) {
                const Vec2 next = poly.vertex(i + 1);
                const Vec2 out = (poly.vertex((i + 2) % m) - next).normalized();
                if (intersectLines(v, in, next, out, mergedIn, mergedOut) && mergedIn >= 0.0 && mergedOut <= 0.0) {
                    corner.vertex = v + mergedIn * in;
                    corner.exteriorAngle = poly.exteriorAngle(i) + poly.exteriorAngle(i + 1);
                    corner.roomIn = (corner.vertex - path.position).dot(in);
                    corner.roomOut = (i + 2 == m && crossing && !enteredByTransition ? lambda : edgeLength(i + 1)) * 0.5;
                    if (auto problem = driveCorner(ctx, path, corner))
                        return problem;
                    ++i;
                    continue;
                }
            }
            if (auto problem = driveCorner(ctx, path, corner))
                return problem;
        }
        if (k + 1 < loops.size()) {
            const ConvexPolygon &next = loops[k + 1].polygon;
            if (crossing && !enteredByTransition) {
                Corner corner;
                corner.vertex = *crossing;
                corner.headingIn = std::atan2(lastDir.y(), lastDir.x());
                corner.exteriorAngle = std::atan2(cross(lastDir, nextDir), lastDir.dot(nextDir));
                corner.offsetBefore = offset;
                corner.offsetAfter = loops[k + 1].offset;
                corner.outermost = outermost || std::abs(loops[k + 1].offset - outermostOffset) < 1e-9;
                corner.roomIn = (*crossing - path.position).dot(lastDir);
                corner.roomOut = std::max(0.0, nextFirstEdge - mu) * 0.5;
                corner.loop = loopIndex;
                if (auto problem = driveCorner(ctx, path, corner))
                    return problem;
                continue;
            }
            // No usable crossing: close this loop and move over with a transition.
            if (auto problem = closeLoop(enteredByTransition))
                return problem;
            enteredByTransition = true;
            const auto move = moveInside(ctx, path.position, path.heading, next.vertex(0), std::atan2(nextDir.y(), nextDir.x()));
            if (move) {
                path.append(*move, -1);
                continue;
            }
            // No move stays inside: going inwards the caller ends the loops here; going
            // outwards the plan cannot be made with this headland.
            Problem stuck {ProblemCode::PlanTransitionLeavesField};
            stuck.index = loopIndex + 1;
            return stuck;
        }
        if (auto problem = closeLoop(enteredByTransition))
            return problem;
    }
    return std::nullopt;
}

} // namespace furrow::planning
