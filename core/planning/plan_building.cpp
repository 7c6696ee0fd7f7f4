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

std::vector<PathPiece> outlineTracks(const Context &ctx, const std::vector<PathPiece> &pieces)
{
    std::vector<PathPiece> tracks = rigidOutlineTracks(ctx.shape, pieces);
    for (const ImplementPose &pose : trailedImplementTrack(ctx.machine, pieces)) {
        for (const Vec2 &corner :
             machineOutline(ctx.shape, pose.hitch, pose.tractorHeading, pose.centre, pose.heading).implement) {
            PathPiece point;
            point.start = corner;
            tracks.push_back(point);
        }
    }
    return tracks;
}

bool fitsInside(const Context &ctx, const std::vector<PathPiece> &pieces, double margin)
{
    if (ctx.hardBoundary)
        return insideMargin(ctx.field, outlineTracks(ctx, pieces)) >= ctx.boundaryMargin - kFitTolerance;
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
    auto tracks = ctx.outlines.find(&turn);
    if (tracks == ctx.outlines.end())
        tracks = ctx.outlines.emplace(&turn, outlineTracks(ctx, turn.pieces)).first;
    return insideMargin(ctx.field, placed(tracks->second, at)) >= ctx.boundaryMargin - kFitTolerance;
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

} // namespace furrow::planning
