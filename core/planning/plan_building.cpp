// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/plan_building.h"

#include "planning/planner.h"
#include "turns/corner_turns.h"
#include "turns/pass_end_turns.h"
#include "turns/trailed_turns.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::planning {

const Expected<Turn, Problem> &TurnCache::passEnd(TurnType type, TurnSide side, double spacing, double offset)
{
    return find(passEnd_, {int(type), int(side), spacing, offset},
                [&](const Machine &m) { return passEndTurn(type, m, side, offset); });
}

const Expected<Turn, Problem> &TurnCache::corner(TurnType type, double exteriorAngle)
{
    return find(corner_, {int(type), 0, machine_.passSpacing, exteriorAngle},
                [&](const Machine &m) { return cornerTurn(type, m, exteriorAngle, TurnSide::Left); });
}

const Expected<Turn, Problem> &TurnCache::trailed(TurnType type, TurnSide side, double spacing, double alpha)
{
    return find(trailed_, {int(type), int(side), spacing, alpha},
                [&](const Machine &m) { return trailedTurn(type, m, alpha, side); });
}

bool isTrailedType(TurnType type)
{
    return type == TurnType::OblongPear || type == TurnType::ShortenedPear || type == TurnType::Eight;
}

// The same path driven backwards in time: every piece from its end to its start with the
// tractor facing the other way (so forward stays forward and reverse stays reverse, and
// yaw stays continuous across cusps); turns keep their pieces and go the other way round.
Assembler reversedInTime(const Assembler &path)
{
    Assembler out;
    const int count = int(path.pieces.size());
    for (int i = count - 1; i >= 0; --i) {
        PathPiece piece = path.pieces[std::size_t(i)];
        const Vec2 end = piece.end();
        piece.heading = piece.endHeading() + kPi;
        piece.start = end;
        piece.curvature = -piece.curvature;
        out.pieces.push_back(piece);
    }
    for (auto it = path.turns.rbegin(); it != path.turns.rend(); ++it) {
        PlanTurn turn = *it;
        turn.firstPiece = count - (it->firstPiece + it->pieceCount);
        turn.side = turn.side == TurnSide::Left ? TurnSide::Right : turn.side == TurnSide::Right ? TurnSide::Left : turn.side;
        out.turns.push_back(std::move(turn));
    }
    // Pieces point at their turn by index: renumber them for the new order.
    for (std::size_t t = 0; t < out.turns.size(); ++t)
        for (int i = 0; i < out.turns[t].pieceCount; ++i)
            out.pieces[std::size_t(out.turns[t].firstPiece + i)].group = int(t);
    if (!out.pieces.empty()) {
        out.position = out.pieces.back().end();
        out.heading = out.pieces.back().endHeading();
    }
    return out;
}

namespace {

// The path as the machine drives it: reversed in time, the same places are driven the other
// way round.
std::vector<PathPiece> drivenPath(const Context &ctx, const std::vector<PathPiece> &path)
{
    if (!ctx.reversedInTime)
        return path;
    Assembler backwards;
    backwards.pieces = path;
    return reversedInTime(backwards).pieces;
}

// The corners of a trailed implement's outline along its track, as points (none mounted).
std::vector<PathPiece> trailedOutlinePoints(const Context &ctx, const std::vector<PathPiece> &driven)
{
    std::vector<PathPiece> points;
    for (const ImplementPose &pose : trailedImplementTrack(ctx.machine, driven)) {
        for (const Vec2 &corner :
             machineOutline(ctx.shape, pose.hitch, pose.tractorHeading, pose.centre, pose.heading).implement) {
            PathPiece point;
            point.start = corner;
            points.push_back(point);
        }
    }
    return points;
}

// Whether every corner of a trailed implement's outline along its track stays `least` inside
// the field: trailedOutlinePoints' corners taken as they come, without a piece each (the
// corner search asks this of every candidate corner turn).
bool trailedOutlineInside(const Context &ctx, const std::vector<PathPiece> &driven, double least)
{
    struct Line {
        Vec2 a, normal;
    };
    std::vector<Line> lines;
    lines.reserve(ctx.field.size());
    for (std::size_t i = 0; i < ctx.field.size(); ++i)
        lines.push_back({ctx.field.vertex(i), leftNormal((ctx.field.vertex(i + 1) - ctx.field.vertex(i)).normalized())});
    for (const ImplementPose &pose : trailedImplementTrack(ctx.machine, driven))
        for (const Vec2 &corner :
             machineOutline(ctx.shape, pose.hitch, pose.tractorHeading, pose.centre, pose.heading).implement)
            for (const Line &line : lines)
                if (line.normal.dot(corner - line.a) < least)
                    return false;
    return true;
}

} // namespace

std::vector<PathPiece> outlineTracks(const Context &ctx, const std::vector<PathPiece> &path)
{
    const std::vector<PathPiece> driven = drivenPath(ctx, path);
    std::vector<PathPiece> tracks = rigidOutlineTracks(ctx.shape, driven);
    const std::vector<PathPiece> points = trailedOutlinePoints(ctx, driven);
    tracks.insert(tracks.end(), points.begin(), points.end());
    return tracks;
}

bool fitsInside(const Context &ctx, const std::vector<PathPiece> &pieces, double margin)
{
    if (ctx.hardBoundary) {
        // The outline holds a segment centred on the path's reference point (the mounted
        // implement's width, the tractor's rear at a trailed unit's hitch), so it comes no
        // nearer than the path does, and reaches no farther from it than the shape's reach:
        // the path's own margin settles most moves without the outline's tracks.
        const double path = insideMargin(ctx.field, pieces);
        if (path < ctx.boundaryMargin - kFitTolerance)
            return false;
        if (path >= ctx.shape.reach() + ctx.boundaryMargin)
            return true;
        // The rigid parts first: where they leave the field, the trailed implement's track (its
        // integration, most of the cost of a trailed unit's corner search) is not needed.
        const std::vector<PathPiece> driven = drivenPath(ctx, pieces);
        const double least = ctx.boundaryMargin - kFitTolerance;
        return insideMargin(ctx.field, rigidOutlineTracks(ctx.shape, driven)) >= least
            && (!ctx.trailed || trailedOutlineInside(ctx, driven, least));
    }
    return insideMargin(ctx.field, pieces) >= margin + ctx.boundaryMargin - kFitTolerance;
}

namespace {

Circle enclosingCircle(const Turn &turn)
{
    Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Vec2 hi = -lo;
    for (const PathPiece &piece : turn.pieces)
        for (const Vec2 &p : {piece.start, piece.end()}) {
            lo = lo.cwiseMin(p);
            hi = hi.cwiseMax(p);
        }
    Circle circle;
    circle.centre = 0.5 * (lo + hi);
    for (const PathPiece &piece : turn.pieces) {
        double far = std::max((piece.start - circle.centre).norm(), (piece.end() - circle.centre).norm());
        if (piece.curvature != 0.0) {
            // The arc's point farthest from the circle's centre, if the arc passes it.
            const double r = 1.0 / std::abs(piece.curvature);
            const double sign = piece.curvature > 0 ? 1.0 : -1.0;
            const Vec2 arcCentre = piece.start + sign * r * leftNormal(unitVector(piece.motionHeading()));
            const Vec2 away = arcCentre - circle.centre;
            if (away.norm() > 1e-12) {
                const Vec2 r0 = piece.start - arcCentre;
                const Vec2 target = away.normalized();
                double swept = std::atan2(cross(r0, target), r0.dot(target)) * sign;
                if (swept < 0.0)
                    swept += kTwoPi;
                if (swept <= std::abs(piece.sweep()))
                    far = std::max(far, away.norm() + r);
            } else {
                far = std::max(far, r);
            }
        }
        circle.radius = std::max(circle.radius, far);
    }
    return circle;
}

} // namespace

// Whether a turn placed there stays `margin` inside the field: at once when its enclosing
// circle does, exactly (piece by piece) otherwise.
bool turnFits(Context &ctx, const Turn &turn, const Placement &at, double margin)
{
    auto it = ctx.circles.find(&turn);
    if (it == ctx.circles.end())
        it = ctx.circles.emplace(&turn, enclosingCircle(turn)).first;
    const Circle &circle = it->second;
    // The outline reaches no farther from the path than the shape's reach.
    const double clearance = ctx.hardBoundary ? ctx.shape.reach() + ctx.boundaryMargin : margin + ctx.boundaryMargin;
    if (ctx.field.insideMargin(at.apply(circle.centre)) >= circle.radius + clearance)
        return true;
    if (!ctx.hardBoundary)
        return fitsInside(ctx, placed(turn.pieces, at), margin);
    // Exactly: the field is convex, so the outline's margin is the least over the edges of
    // the placement's origin's distance and how near the outline comes from it, which
    // depends on the turn and its rotation only (the same at every pass end of the plan).
    const auto key = std::tuple {&turn, at.rotation, at.mirrored, ctx.reversedInTime};
    auto reach = ctx.outlineReach.find(key);
    if (reach == ctx.outlineReach.end()) {
        const std::vector<PathPiece> tracks = placed(outlineTracks(ctx, turn.pieces), {Vec2(0.0, 0.0), at.rotation, at.mirrored});
        std::vector<double> nearest;
        for (std::size_t i = 0; i < ctx.field.size(); ++i)
            nearest.push_back(leastAlong(tracks, leftNormal((ctx.field.vertex(i + 1) - ctx.field.vertex(i)).normalized())));
        reach = ctx.outlineReach.emplace(key, std::move(nearest)).first;
    }
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ctx.field.size(); ++i)
        least = std::min(least, ctx.field.edgeDistance(i, at.origin) + reach->second[i]);
    return least >= ctx.boundaryMargin - kFitTolerance;
}

void addLeastHeadland(Problems &problems, const Field &field, const Machine &machine, const PlanSettings &settings)
{
    if (settings.method != Method::Return || !settings.headlandWidth)
        return;
    const auto refusal = std::find_if(problems.begin(), problems.end(), [](const Problem &p) {
        return p.code == ProblemCode::PlanTurnDoesNotFit || p.code == ProblemCode::PlanHeadlandTooWide;
    });
    if (refusal == problems.end())
        return;
    // The planner's own answer, not a guess from the turns' depths: the automatic headland
    // grows k·B until every pass end and corner has its turn.
    PlanSettings automatic = settings;
    automatic.headlandWidth.reset();
    PlanOptions quick;
    quick.coverage = false;
    quick.explain = false;
    quick.anyDirection = true; // whether a headland plans, not its quickest direction
    const auto plan = planField(field, machine, automatic, quick);
    if (!plan.ok())
        return;
    refusal->values.resize(kLeastHeadlandValue, *settings.headlandWidth);
    refusal->values.push_back(plan.value().headlandWidth);
}

void addLeastWidthInside(Problems &problems, const Field &field, const Machine &machine, const PlanSettings &settings)
{
    const bool headland = settings.method == Method::Return && settings.headlandWidth;
    const bool band = settings.method == Method::Continuous && settings.bandWidth && *settings.bandWidth > 0.0;
    if (settings.boundary != BoundaryKind::Hard || (!headland && !band))
        return;
    const auto refusal = std::find_if(problems.begin(), problems.end(),
                                      [](const Problem &p) { return p.code == ProblemCode::PlanMachineLeavesField; });
    if (refusal == problems.end())
        return;
    // The planner's own answer: the next widths k·B, planned as the user's settings are
    // otherwise (its search only asks whether a plan holds, and looks for no width itself).
    const double fixed = headland ? *settings.headlandWidth : *settings.bandWidth;
    const double step = machine.implementWidth;
    const double limit = 0.5 * field.extent();
    constexpr int kMostWidths = 6; // a bound on the plans this costs (each a direction search with --direction auto)
    PlanOptions quick;
    quick.coverage = false;
    quick.explain = false;
    quick.anyDirection = true;
    int tried = 0;
    for (double width = (std::floor(fixed / step + 1e-9) + 1.0) * step; width < limit && tried < kMostWidths;
         width += step, ++tried) {
        PlanSettings wider = settings;
        if (headland)
            wider.headlandWidth = width;
        else
            wider.bandWidth = width;
        if (!planField(field, machine, wider, quick).ok())
            continue;
        refusal->subject = headland ? "headland_width_m" : "band_width_m";
        refusal->values.resize(kLeastWidthInsideValue, 0.0);
        refusal->values.push_back(width);
        return;
    }
}

} // namespace furrow::planning
