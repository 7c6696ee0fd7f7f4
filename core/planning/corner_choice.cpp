// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/corner_choice.h"

#include "geometry/dubins.h"
#include "planning/transitions.h"
#include "turns/overshoot_corner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace furrow::planning {

namespace {

constexpr double kShallowCorner = 3.0 * kPi / 180.0; // [rad] below it a corner is filleted
// Kinematic lengths a trailed implement runs on the next edge, lowered, before the swath's
// corner: it swings in behind the tractor meanwhile (after 1.5 l_a a 60 degree hitch angle
// is down to about 13 degrees, trailed-kinematics.md).
constexpr double kSettleLengths = 1.5;
// Shares of the wanted overshoot tried where the whole of it does not fit, largest first.
constexpr std::array kReachShares {1.0, 0.85, 0.7, 0.55, 0.4, 0.25, 0.1, 0.0};
// Cuts tried, in turning radii, where the machine cannot stand at the corner.
constexpr std::array kCutShares {0.25, 0.5, 1.0, 1.5, 2.0, 3.0};
// The path's reference point keeps this far from the boundary on an overshoot. [m]
constexpr double kReachClearance = 0.05;

std::optional<TurnType> restrictedCornerType(ContinuousTurns restriction)
{
    switch (restriction) {
    case ContinuousTurns::Any: return std::nullopt;
    case ContinuousTurns::L: return TurnType::L;
    case ContinuousTurns::Delta: return TurnType::Delta;
    case ContinuousTurns::Alpha: return TurnType::Alpha;
    }
    return std::nullopt;
}

} // namespace

namespace {

CornerChoice chooseCornerWithin(Context &ctx, const Corner &corner);

// A trailed unit's corner that carries the implement out to the swath's outer corner: the
// largest overshoot past the corner and run-in before it (as shares of what the implement
// needs, within the field) for which a forward loop fits. None when Shieh's alpha turn
// already reaches, or nothing fits.
std::optional<Turn> reachingCorner(Context &ctx, const Corner &corner, bool alphaFits)
{
    const double phi = corner.exteriorAngle;
    const CornerReach need = cornerReach(ctx.machine, phi, kSettleLengths);
    const double t = ctx.R * std::tan(0.5 * phi);
    if (alphaFits && t >= need.beyond && t >= need.before)
        return std::nullopt;
    const Vec2 uIn = unitVector(corner.headingIn);
    const Vec2 uOut = unitVector(corner.headingIn + phi);
    const double beyondRoom = std::max(0.0, roomAlong(ctx.field, corner.vertex, uIn) - kReachClearance);
    const double beforeRoom = std::max(0.0, roomAlong(ctx.field, corner.vertex, -uOut) - kReachClearance);
    const double beyond = std::min(need.beyond, beyondRoom);
    const double before = std::min(need.before, beforeRoom);
    const auto fits = [&](const std::vector<PathPiece> &pieces) { return fitsInside(ctx, pieces, 0.0); };
    for (double shareBeyond : kReachShares) {
        // The machine standing where the overshoot ends, the implement aligned behind it as
        // it is after the edge's straight: where it does not fit, no loop from there does.
        PathPiece pose;
        pose.start = corner.vertex + shareBeyond * beyond * uIn;
        pose.heading = corner.headingIn;
        if (!fits({pose}))
            continue;
        for (double shareBefore : kReachShares)
            if (auto turn = overshootCornerTurn(ctx.machine, corner.vertex, corner.headingIn, phi,
                                                shareBeyond * beyond, shareBefore * before, fits))
                return turn;
    }
    // Where the machine cannot stand at the corner (the tractor's front past a hard boundary):
    // the loop leaves the edge before it and joins the next after it, cuts within the edges'
    // room, the shortest first.
    for (double share : kCutShares) {
        const double in = std::min(share * ctx.R, std::max(0.0, corner.roomIn));
        const double out = std::min(share * ctx.R, std::max(0.0, corner.roomOut));
        if (auto turn = overshootCornerTurn(ctx.machine, corner.vertex, corner.headingIn, phi, -in, -out, fits))
            return turn;
    }
    return std::nullopt;
}

} // namespace

CornerChoice chooseCorner(Context &ctx, const Corner &corner)
{
    CornerChoice choice = chooseCornerWithin(ctx, corner);
    if (choice.turn || choice.cut || !ctx.hardBoundary)
        return choice;
    // No manoeuvre keeps the whole machine inside here: the turn that keeps the path inside,
    // as on a soft boundary; the plan then warns where the machine leaves the field.
    ctx.hardBoundary = false;
    choice = chooseCornerWithin(ctx, corner);
    ctx.hardBoundary = true;
    return choice;
}

namespace {

CornerChoice chooseCornerWithin(Context &ctx, const Corner &corner)
{
    const double phi = corner.exteriorAngle;
    const Placement at = placementAt(corner.vertex, corner.headingIn);
    std::vector<TurnType> allowed {TurnType::Alpha, TurnType::Delta, TurnType::OuterCorner, TurnType::L};
    CornerChoice choice;
    struct Option {
        TurnType type;
        const Turn *turn;
        bool fits;
    };
    std::vector<Option> options;
    for (TurnType type : allowed) {
        const auto &built = ctx.cache.corner(type, phi);
        TurnCandidate candidate {type, TurnSide::Left, built.ok(), false, 0.0, 0.0};
        if (built.ok()) {
            const Turn &turn = built.value();
            const bool drivable = !(ctx.trailed && hasReverse(turn));
            const bool cutsFit = turn.entryCut <= corner.roomIn + kFitTolerance && turn.exitCut <= corner.roomOut + kFitTolerance;
            candidate.fits = drivable && cutsFit && turnFits(ctx, turn, at, 0.0);
            candidate.time = turn.time;
            candidate.length = turn.length;
            options.push_back({type, &turn, candidate.fits});
        }
        choice.candidates.push_back(candidate);
    }
    auto find = [&](TurnType type) -> const Option * {
        for (const Option &o : options)
            if (o.type == type)
                return &o;
        return nullptr;
    };
    auto quickest = [&](bool allowL) -> const Option * {
        const Option *best = nullptr;
        for (const Option &o : options)
            if (o.fits && (allowL || o.type != TurnType::L) && (!best || o.turn->time < best->turn->time))
                best = &o;
        return best;
    };

    std::optional<TurnType> wanted;
    TurnReason reason = TurnReason::RoomForAlpha;
    const auto restricted = restrictedCornerType(ctx.settings.continuousTurns);
    // Shieh's overshoot R tan(phi/2) leaves a trailed implement, l_a behind, short of the
    // swath's corner; at the outermost loop it has no forward turn but the L fillet.
    if (ctx.trailed && !restricted && phi >= kShallowCorner) {
        const Option *alpha = find(TurnType::Alpha);
        if (auto turn = reachingCorner(ctx, corner, alpha && alpha->fits)) {
            choice.cut = std::move(*turn);
            choice.reason = TurnReason::ImplementReach;
            return choice;
        }
    }
    if (restricted) {
        wanted = restricted;
        reason = TurnReason::Restricted;
    } else if (phi < kShallowCorner) {
        wanted = TurnType::L;
        reason = TurnReason::ShallowCorner;
    } else if (ctx.settings.policy == TurnPolicy::Fastest) {
        if (const Option *best = quickest(false)) {
            choice.turn = best->turn;
            choice.reason = TurnReason::Fastest;
            return choice;
        }
    } else if (corner.outermost && !ctx.trailed) {
        wanted = TurnType::OuterCorner;
        reason = TurnReason::OutermostLoop;
    } else if (std::min(corner.offsetBefore, corner.offsetAfter) >= 2.0 * ctx.R + ctx.halfWidth - kFitTolerance) {
        // Shieh (1993), rule 3: room for the alpha turn's loop on both sides.
        wanted = TurnType::Alpha;
        reason = TurnReason::RoomForAlpha;
    } else {
        wanted = ctx.trailed ? TurnType::Alpha : TurnType::Delta;
        reason = TurnReason::NoRoomDelta;
    }
    if (wanted) {
        if (const Option *o = find(*wanted); o && o->fits) {
            choice.turn = o->turn;
            choice.reason = reason;
            return choice;
        }
    }
    // The rule's turn cannot be driven here: the quickest that can, an L fillet if nothing else.
    const Option *fallback = quickest(false);
    if (!fallback)
        fallback = quickest(true);
    if (!fallback) {
        // No turn of the papers fits: cut the corner as an L turn would, but with the longest
        // cuts the edges allow, joined by the shortest forward path that stays inside.
        // The shortest cuts that work leave the least unworked.
        const Vec2 uIn = unitVector(corner.headingIn);
        const Vec2 uOut = unitVector(corner.headingIn + phi);
        const double roomIn = std::max(0.0, corner.roomIn);
        const double roomOut = std::max(0.0, corner.roomOut);
        const double fillet = ctx.R * std::tan(0.5 * std::min(phi, kPi - 1e-3));
        constexpr std::array kShares {0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 1e9};
        std::vector<std::pair<double, double>> cuts;
        if (!ctx.hardBoundary) {
            // Equal cuts, in the order of their length.
            for (double share : kShares)
                cuts.emplace_back(share, share);
        } else {
            // A hard boundary: the tractor's front swings out in a turn, so it turns early
            // and joins the next edge at a shallow angle; unequal cuts on a finer grid, the
            // least cut (in + out, what is left unworked along the edges) first.
            constexpr std::array kHardShares {0.0, 0.1, 0.2, 0.35, 0.5, 0.75, 1.0, 1.25, 1.5, 2.0,
                                              2.5, 3.0, 4.0, 5.0, 6.5, 8.0, 10.0, 1e9};
            for (double in : kHardShares)
                for (double out : kHardShares)
                    cuts.emplace_back(in, out);
            const double unit = std::max(fillet, ctx.R);
            std::stable_sort(cuts.begin(), cuts.end(), [&](const auto &x, const auto &y) {
                return std::min(roomIn, x.first * unit) + std::min(roomOut, x.second * unit)
                    < std::min(roomIn, y.first * unit) + std::min(roomOut, y.second * unit);
            });
        }
        std::set<std::pair<double, double>> tried; // shares the room clamps to the same cuts
        // On a hard boundary the machine must stand inside where the cut leaves the edge and
        // where it joins the next: poses tested once each, not once per pair of cuts.
        std::map<double, bool> leaves, joins;
        auto standsInside = [&](std::map<double, bool> &memo, double cut, const Vec2 &at, double heading) {
            const auto [it, added] = memo.emplace(cut, false);
            if (added) {
                PathPiece pose;
                pose.start = at;
                pose.heading = heading;
                it->second = fitsInside(ctx, {pose}, 0.0);
            }
            return it->second;
        };
        for (const auto &[shareIn, shareOut] : cuts) {
            const double a = std::min(roomIn, shareIn * std::max(fillet, ctx.R));
            const double b = std::min(roomOut, shareOut * std::max(fillet, ctx.R));
            if (!tried.emplace(a, b).second)
                continue;
            if (ctx.hardBoundary
                && (!standsInside(leaves, a, corner.vertex - a * uIn, corner.headingIn)
                    || !standsInside(joins, b, corner.vertex + b * uOut, corner.headingIn + phi)))
                continue;
            const auto move = shortestDubins(corner.vertex - a * uIn, corner.headingIn, corner.vertex + b * uOut,
                                             corner.headingIn + phi, ctx.R, PieceKind::Turn, SpeedClass::Curve,
                                             SpeedClass::Straight,
                                             [&](const auto &pieces) { return fitsInside(ctx, pieces, 0.0); });
            if (move) {
                Turn cut = turnFromPieces(TurnType::L, TurnSide::Left, *move, 0.0, ctx.machine);
                cut.entryCut = a;
                cut.exitCut = b;
                choice.cut = std::move(cut);
                choice.reason = TurnReason::FallbackFits;
                return choice;
            }
        }
    }
    if (!fallback)
        return choice; // nothing can be driven inside the field here
    if (restricted && fallback->type != *restricted) {
        Problem warning {ProblemCode::PlanRestrictedTurnReplaced, Severity::Warning};
        warning.index = int(corner.loop);
        warning.detail = std::string(name(*restricted)) + "," + name(fallback->type);
        ctx.warnings.push_back(warning);
    }
    choice.turn = fallback->turn;
    choice.reason = TurnReason::FallbackFits;
    return choice;
}

} // namespace

} // namespace furrow::planning
