// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/pass_end_choice.h"

#include "model/names.h"

#include <algorithm>
#include <cmath>

namespace furrow::planning {

namespace {

std::optional<TurnType> restrictedPassEndType(ReturnTurns restriction)
{
    switch (restriction) {
    case ReturnTurns::Any: return std::nullopt;
    case ReturnTurns::U: return TurnType::U;
    case ReturnTurns::Reverse: return TurnType::Reverse;
    case ReturnTurns::Figure8: return TurnType::Figure8;
    case ReturnTurns::Omega: return TurnType::Omega;
    case ReturnTurns::OblongPear: return TurnType::OblongPear;
    case ReturnTurns::ShortenedPear: return TurnType::ShortenedPear;
    case ReturnTurns::Eight: return TurnType::Eight;
    }
    return std::nullopt;
}

} // namespace

// The turn from pass A (heading +x if dir > 0) to pass B at its end of A.
PassEndChoice choosePassEnd(Context &ctx, const PassLine &a, const PassLine &b, double dir, double currentX)
{
    PassEndChoice choice;
    const double spacing = std::abs(b.y - a.y);
    const bool left = (b.y - a.y) * dir > 0.0;
    const TurnSide side = left ? TurnSide::Left : TurnSide::Right;
    const double rotation = dir > 0.0 ? 0.0 : kPi;
    const Vec2 headingA(dir, 0.0);

    std::vector<TurnType> allowed {TurnType::U, TurnType::Reverse, TurnType::Figure8, TurnType::Omega};
    const auto restricted = restrictedPassEndType(ctx.settings.returnTurns);
    if (ctx.trailed || (restricted && isTrailedType(*restricted))) {
        allowed.push_back(TurnType::OblongPear);
        allowed.push_back(TurnType::ShortenedPear);
        allowed.push_back(TurnType::Eight);
    }

    // The headland angle where A's centre line meets the central region's boundary, and the
    // frame of Trendafilov's turns there: x along the boundary, y into the headland.
    const bool atHi = dir > 0.0;
    const int edge = atHi ? a.edgeHi : a.edgeLo;
    bool haveFrame = false;
    Placement trailedFrame;
    double alpha = kPi / 2;
    if (a.crosses && edge >= 0 && ctx.central.size() >= 3) {
        const Vec2 along = (ctx.central.vertex(std::size_t(edge) + 1) - ctx.central.vertex(std::size_t(edge))).normalized();
        const Vec2 yT = -leftNormal(along); // outward: the central region is counter-clockwise
        const Vec2 xT(yT.y(), -yT.x());
        const double hx = headingA.dot(xT);
        const double hy = headingA.dot(yT);
        if (hy > 1e-9) {
            const double size = std::atan2(hy, std::abs(hx));
            alpha = hx < 0.0 ? size : -size; // Trendafilov (2018), Fig. 1: positive with the corner on the right
            trailedFrame = {Vec2(atHi ? a.crossHi : a.crossLo, a.y), std::atan2(xT.y(), xT.x()), false};
            haveFrame = true;
        }
    }
    choice.alpha = alpha;

    std::vector<std::pair<TurnType, PassEndOption>> options;
    // Rule 5: both passes run to the farther of their ends; the turn starts there.
    const double aligned = atHi ? std::max({a.workHi, b.workHi, currentX - ctx.trail})
                                : std::min({a.workLo, b.workLo, currentX + ctx.trail});
    const double coverA = atHi ? a.coverHi : a.coverLo;
    const double coverB = atHi ? b.coverHi : b.coverLo;
    // Builds one candidate and, if it can be built, its option.
    auto evaluate = [&](TurnType type) {
        TurnCandidate candidate {type, side, false, false, 0.0, 0.0};
        PassEndOption option;
        if (!isTrailedType(type)) {
            const auto &built = ctx.cache.passEnd(type, side, spacing, -2.0 * ctx.trail);
            if (built.ok()) {
                const Turn &turn = built.value();
                candidate.feasible = true;
                option.turn = &turn;
                option.endA = aligned + dir * ctx.trail;
                option.startB = aligned - dir * ctx.trail;
                option.placement = {Vec2(option.endA, a.y), rotation, false};
                const double extra = std::abs(aligned - coverA) + std::abs(aligned - coverB);
                option.cost = turn.time + extra / ctx.machine.forwardSpeed;
            }
        } else if (haveFrame) {
            const Vec2 lateral(0.0, b.y - a.y);
            const Vec2 xT = unitVector(trailedFrame.rotation);
            const TurnSide trailedSide = lateral.dot(xT) > 0.0 ? TurnSide::Right : TurnSide::Left;
            const auto &built = ctx.cache.trailed(type, trailedSide, spacing, alpha);
            candidate.side = trailedSide;
            if (built.ok()) {
                candidate.feasible = true;
                const Vec2 from = trailedFrame.apply(built.value().pieces.front().start);
                const Vec2 to = trailedFrame.apply(built.value().pieces.back().end());
                // The turn must leave A ahead of where the path is and join B on its line.
                if (std::abs(from.y() - a.y) < kJoinTolerance && std::abs(to.y() - b.y) < kJoinTolerance
                    && (from.x() - currentX) * dir >= -kJoinTolerance) {
                    option.turn = &built.value();
                    option.endA = from.x();
                    option.startB = to.x();
                    option.placement = trailedFrame;
                    const double extra = std::abs(option.endA - dir * ctx.trail - coverA)
                        + std::abs(option.startB + dir * ctx.trail - coverB);
                    option.cost = built.value().time + extra / ctx.machine.forwardSpeed;
                }
            }
        }
        if (option.turn) {
            const bool drivable = !(ctx.trailed && hasReverse(*option.turn));
            option.fits = drivable && turnFits(ctx, *option.turn, option.placement, ctx.halfWidth);
            candidate.fits = option.fits;
            candidate.time = option.turn->time;
            candidate.length = option.turn->length;
            options.emplace_back(type, std::move(option));
        }
        choice.candidates.push_back(candidate);
    };
    auto find = [&](TurnType type) -> PassEndOption * {
        for (auto &[t, o] : options)
            if (t == type)
                return &o;
        return nullptr;
    };
    auto quickest = [&]() -> PassEndOption * {
        PassEndOption *best = nullptr;
        for (auto &[t, o] : options)
            if (o.fits && (!best || o.cost < best->cost))
                best = &o;
        return best;
    };
    std::optional<TurnType> wanted;
    TurnReason reason = TurnReason::RuleU;
    if (restricted) {
        wanted = restricted;
        reason = TurnReason::Restricted;
    } else if (ctx.settings.policy == TurnPolicy::Fastest) {
        // all candidates below
    } else if (ctx.R <= 0.5 * spacing + 1e-12) {
        // Shieh (1993), rule 4.
        wanted = TurnType::U;
        reason = TurnReason::RuleU;
    } else if (ctx.headland >= 3.0 * ctx.R + ctx.halfWidth - 1e-9 || ctx.trailed) {
        wanted = TurnType::Omega;
        reason = TurnReason::RuleOmega;
    } else {
        wanted = TurnType::Reverse;
        reason = TurnReason::RuleReverse;
    }
    // The rule's turn alone first: when it fits and nobody asks why, that is the answer.
    if (wanted && !ctx.explain) {
        evaluate(*wanted);
        if (!options.empty() && options.back().first == *wanted && options.back().second.fits) {
            choice.option = std::move(options.back().second);
            choice.reason = reason;
            return choice;
        }
        options.clear();
        choice.candidates.clear();
    }
    for (TurnType type : allowed)
        evaluate(type);
    if (!wanted) {
        if (PassEndOption *best = quickest()) {
            choice.option = *best;
            choice.reason = TurnReason::Fastest;
        }
        return choice;
    }
    if (wanted) {
        if (PassEndOption *o = find(*wanted); o && o->fits) {
            choice.option = *o;
            choice.reason = reason;
            return choice;
        }
    }
    if (PassEndOption *best = quickest()) {
        choice.option = *best;
        choice.reason = TurnReason::FallbackFits;
        if (restricted && best->turn->type != *restricted) {
            Problem warning {ProblemCode::PlanRestrictedTurnReplaced, Severity::Warning};
            warning.index = -1;
            warning.detail = std::string(name(*restricted)) + "," + name(best->turn->type);
            ctx.warnings.push_back(warning);
        }
    }
    return choice;
}


} // namespace furrow::planning
