// SPDX-License-Identifier: GPL-3.0-or-later
// The planner: Shieh (1993) continuous and return plowing over a convex field, with every
// turn built by the turn library and chosen at each corner and pass end by the paper's rules
// or by time. Geometry is computed in the "pass frame": the field with its start node at the
// origin, counter-clockwise (a clockwise field is mirrored) and rotated so that the working
// passes run along +x. The finished path is placed back on the field's plane.
#include "planning/planner.h"

#include "geometry/convex_polygon.h"
#include "geometry/dubins.h"
#include "model/names.h"
#include "model/timing.h"
#include "planning/headland_loops.h"
#include "planning/transitions.h"
#include "planning/zones.h"
#include "stats/coverage.h"
#include "stats/statistics.h"
#include "turns/corner_turns.h"
#include "turns/pass_end_turns.h"
#include "turns/trailed_turns.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

namespace furrow {

namespace {

constexpr double kFitTolerance = 1e-6;           // [m]
constexpr double kShallowCorner = 3.0 * kPi / 180.0; // [rad] below it a corner is filleted
constexpr double kJoinTolerance = 1e-6;          // [m] where a piece must start where the last ended
constexpr int kMaximumLoops = 100000;
constexpr double kShortestLoopEdge = 0.25; // [R] shorter loop edges are merged into one corner
constexpr double kSmallestBulge = 0.05;    // [w] a merged corner may always bulge this much
constexpr double kRemainderTolerance = 1e-3; // [m] a strip narrower than this is not worth a pass

// ---------------------------------------------------------------------------------------
// Turns are the same wherever the same turn is needed: build each once per plan.
class TurnCache {
public:
    explicit TurnCache(const Machine &machine) : machine_(machine) {}

    const Expected<Turn, Problem> &passEnd(TurnType type, TurnSide side, double spacing, double offset)
    {
        return find(passEnd_, {int(type), int(side), spacing, offset},
                    [&](const Machine &m) { return passEndTurn(type, m, side, offset); });
    }

    const Expected<Turn, Problem> &corner(TurnType type, double exteriorAngle)
    {
        return find(corner_, {int(type), 0, machine_.passSpacing, exteriorAngle},
                    [&](const Machine &m) { return cornerTurn(type, m, exteriorAngle, TurnSide::Left); });
    }

    const Expected<Turn, Problem> &trailed(TurnType type, TurnSide side, double spacing, double alpha)
    {
        return find(trailed_, {int(type), int(side), spacing, alpha},
                    [&](const Machine &m) { return trailedTurn(type, m, alpha, side); });
    }

private:
    using Key = std::tuple<int, int, double, double>; // type, side, spacing, angle or offset
    using Map = std::map<Key, Expected<Turn, Problem>>;

    template <typename Build>
    const Expected<Turn, Problem> &find(Map &map, const Key &key, Build build)
    {
        auto it = map.find(key);
        if (it == map.end()) {
            Machine m = machine_;
            m.passSpacing = std::get<2>(key); // the turn's own spacing (casting zones turn wide)
            it = map.emplace(key, build(m)).first;
        }
        return it->second;
    }

    Machine machine_;
    Map passEnd_, corner_, trailed_;
};

bool isTrailedType(TurnType type)
{
    return type == TurnType::OblongPear || type == TurnType::ShortenedPear || type == TurnType::Eight;
}

bool hasReverse(const Turn &turn) { return turn.reverseLength > 0.0; }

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

// A circle holding every point of a turn, in the turn's own frame.
struct Circle {
    Vec2 centre {0.0, 0.0};
    double radius {0.0};
};

// ---------------------------------------------------------------------------------------
struct Context {
    Machine machine;
    PlanSettings settings;
    ConvexPolygon field; ///< pass frame, counter-clockwise
    ConvexPolygon central; ///< the return-plowed region, pass frame
    double w {0}, s {0}, R {0};
    double halfWidth {0}; // [m] half the wider of implement and tractor
    double trail {0};     // [m] how far the path's reference point leads the implement's centre
    bool trailed {false};
    double headland {0};  // [m] return: headland; continuous: band (0: loops only)
    TurnCache cache;
    Problems warnings;
    double drift {0.0}; ///< [m] largest miss of a corner by the path (a planner defect if not ~0)
    bool explain {true}; ///< weigh and keep every candidate turn (off while searching)
    std::map<const Turn *, Circle> circles; ///< enclosing circles of the cached turns

    Context(const Machine &m, const PlanSettings &ps) : machine(m), settings(ps), cache(m) {}
};

// The path as it is put together, piece by piece, always continuous.
class Assembler {
public:
    std::vector<PathPiece> pieces;
    std::vector<PlanTurn> turns;
    Vec2 position {0, 0};
    double heading {0};

    void begin(const Vec2 &p, double h)
    {
        position = p;
        heading = h;
    }

    // Forward work along the current heading up to the point abreast of `to`.
    void work(const Vec2 &to, int group)
    {
        const double length = (to - position).dot(unitVector(heading));
        if (length <= 1e-9)
            return;
        PathPiece piece;
        piece.start = position;
        piece.heading = heading;
        piece.length = length;
        piece.gear = Gear::Forward;
        piece.kind = PieceKind::Work;
        piece.speed = SpeedClass::Working;
        piece.group = group;
        push(piece);
    }

    void append(const std::vector<PathPiece> &placedPieces, int group)
    {
        for (PathPiece piece : placedPieces) {
            piece.group = group;
            push(piece);
        }
    }

    void turn(const Turn &turn, const std::vector<PathPiece> &placedPieces, PlanTurn record)
    {
        record.type = turn.type;
        record.side = turn.side;
        record.firstPiece = int(pieces.size());
        record.pieceCount = int(placedPieces.size());
        record.length = turn.length;
        record.time = turn.time;
        record.headlandDepth = turn.headlandDepth;
        append(placedPieces, int(turns.size()));
        turns.push_back(std::move(record));
    }

    // Appends another path (which must start where this one is), with its turns.
    void extend(const Assembler &other)
    {
        const int offset = int(pieces.size());
        for (PlanTurn turn : other.turns) {
            turn.firstPiece += offset;
            turns.push_back(std::move(turn));
        }
        for (const PathPiece &piece : other.pieces)
            push(piece);
    }

private:
    void push(const PathPiece &piece)
    {
        pieces.push_back(piece);
        position = piece.end();
        heading = piece.endHeading();
    }
};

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

Placement placementAt(const Vec2 &origin, double heading) { return {origin, heading, false}; }

bool fitsInside(const Context &ctx, const std::vector<PathPiece> &pieces, double margin)
{
    return insideMargin(ctx.field, pieces) >= margin - kFitTolerance;
}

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

// Whether a turn placed there stays `margin` inside the field: at once when its enclosing
// circle does, exactly (piece by piece) otherwise.
bool turnFits(Context &ctx, const Turn &turn, const Placement &at, double margin)
{
    auto it = ctx.circles.find(&turn);
    if (it == ctx.circles.end())
        it = ctx.circles.emplace(&turn, enclosingCircle(turn)).first;
    const Circle &circle = it->second;
    if (ctx.field.insideMargin(at.apply(circle.centre)) >= circle.radius + margin)
        return true;
    return fitsInside(ctx, placed(turn.pieces, at), margin);
}

// ---------------------------------------------------------------------------------------
// Corners of loops (continuous method; the headland of the return method).

struct Corner {
    Vec2 vertex;
    double headingIn {0};
    double exteriorAngle {0};
    double offsetBefore {0}; // [m] distance of the path before the corner from the boundary
    double offsetAfter {0};
    bool outermost {false};
    double roomIn {0};       // [m] length of the edge before the corner (for the L turn's cut)
    double roomOut {0};
    int loop {0};
};

struct CornerChoice {
    const Turn *turn {nullptr};
    std::optional<Turn> cut; ///< a corner cut made for this corner, pieces already placed
    TurnReason reason {TurnReason::RoomForAlpha};
    std::vector<TurnCandidate> candidates;
};

CornerChoice chooseCorner(Context &ctx, const Corner &corner)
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
        for (double share : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 5.0, 1e9}) {
            const double a = std::min(roomIn, share * std::max(fillet, ctx.R));
            const double b = std::min(roomOut, share * std::max(fillet, ctx.R));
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
            if (a >= roomIn && b >= roomOut)
                break;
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

bool intersectLines(const Vec2 &p, const Vec2 &u, const Vec2 &q, const Vec2 &v, double &lambda, double &mu)
{
    const double denominator = cross(u, v);
    if (std::abs(denominator) < 1e-12)
        return false;
    lambda = cross(q - p, v) / denominator;
    mu = cross(q - p, u) / denominator;
    return true;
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
    if ((start - target).norm() > 1e-6 && std::getenv("FURROW_DEBUG")) std::fprintf(stderr, "drift %.3f loop %d roomIn %.3f roomOut %.3f cut %.3f type %s phi %.1f\n", (start - target).norm(), corner.loop, corner.roomIn, corner.roomOut, turn.entryCut, name(turn.type), degrees(corner.exteriorAngle));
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
            const auto move = transitionInside(ctx.field, path.position, path.heading, next.vertex(0),
                                               std::atan2(nextDir.y(), nextDir.x()), ctx.R);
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

// ---------------------------------------------------------------------------------------
// Passes of the return-plowed region.

struct PassLine {
    double y {0};
    double workLo {0}, workHi {0};  // [m] implement extent for Shieh's turns (rule 5 ends)
    double coverLo {0}, coverHi {0};// [m] where the swath leaves the central region
    bool crosses {false};           ///< the centre line crosses the central region
    double crossLo {0}, crossHi {0};
    int edgeLo {-1}, edgeHi {-1};   ///< edges of the central region crossed at each end
};

// Where the line y crosses the polygon, with the edges it crosses.
bool crossing(const ConvexPolygon &polygon, double y, double &lo, double &hi, int &edgeLo, int &edgeHi)
{
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 &a = polygon.vertex(i);
        const Vec2 &b = polygon.vertex(i + 1);
        if (a.y() == b.y() || (a.y() - y) * (b.y() - y) > 0.0)
            continue;
        const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
        // Counter-clockwise: edges going down are on the left (low x), going up on the right.
        if (b.y() < a.y() && x < lo) {
            lo = x;
            edgeLo = int(i);
        }
        if (b.y() > a.y() && x > hi) {
            hi = x;
            edgeHi = int(i);
        }
    }
    return lo <= hi && edgeLo >= 0 && edgeHi >= 0;
}

std::vector<PassLine> passLines(const Context &ctx, const ConvexPolygon &central, const ConvexPolygon &innermostLoop)
{
    std::vector<PassLine> lines;
    const double minY = central.minY();
    const double maxY = central.maxY();
    std::vector<double> ys;
    const double first = minY + 0.5 * ctx.w;
    if (first > maxY) {
        ys.push_back(0.5 * (minY + maxY));
    } else {
        // Shieh (1993), rule 7: sequencing ends when the node farthest from the first edge is
        // less than half a spacing away. Read as Table 1 counts it (30/25/21 passes for
        // bands of 15/21/27 m): a pass is laid only while it is at least half a spacing from
        // that node, so its swath stays inside the region; what is left is reported.
        for (double y = first; maxY - y >= 0.5 * ctx.s - 1e-9 || ys.empty(); y += ctx.s) {
            ys.push_back(y);
            if (ys.size() > 1000000)
                break;
        }
        // What rule 7 leaves, worked by one more pass against the far side.
        if (ctx.settings.coverRemainder && maxY - (ys.back() + 0.5 * ctx.w) > kRemainderTolerance)
            ys.push_back(maxY - 0.5 * ctx.w);
    }
    for (double y : ys) {
        PassLine line;
        line.y = y;
        const auto cover = central.extentBetween(y - 0.5 * ctx.w, y + 0.5 * ctx.w);
        if (!cover)
            continue;
        line.coverLo = cover->first;
        line.coverHi = cover->second;
        line.workLo = line.coverLo;
        line.workHi = line.coverHi;
        // Rule 5: the ends are computed on the innermost headland loop.
        if (const auto loopSpan = innermostLoop.spanAtY(y)) {
            line.workLo = std::min(line.workLo, loopSpan->first);
            line.workHi = std::max(line.workHi, loopSpan->second);
        }
        line.crosses = crossing(central, y, line.crossLo, line.crossHi, line.edgeLo, line.edgeHi);
        lines.push_back(line);
    }
    return lines;
}

struct PassEndOption {
    const Turn *turn {nullptr};
    Placement placement; ///< where the turn's pieces go
    double endA {0};   // x where the path leaves pass A
    double startB {0}; // x where the path joins pass B
    double cost {0};   // [s] turn time plus the work it adds beyond the central region
    bool fits {false};
};

struct PassEndChoice {
    std::optional<PassEndOption> option;
    TurnReason reason {TurnReason::RuleU};
    std::vector<TurnCandidate> candidates;
    double alpha {kPi / 2};
};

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

// ---------------------------------------------------------------------------------------

struct Frame {
    Vec2 origin;     ///< the start node on the field's plane
    bool mirrored {false};
    double rotation {0}; ///< pass direction in the normalised (mirrored) frame
    ConvexPolygon normalised; ///< start node first, counter-clockwise, not rotated
};

// From the pass frame back to the field's plane.
Placement toField(const Frame &frame)
{
    // field = origin + mirror(R(rotation) p) = origin + R(-rotation) mirror(p) when mirrored.
    return {frame.origin, frame.mirrored ? -frame.rotation : frame.rotation, frame.mirrored};
}



// The part of a convex polygon above y (the strip rule 7 leaves), slightly enlarged so the
// gap it explains lies inside it.
std::vector<Vec2> remainderBeyond(const ConvexPolygon &polygon, double y)
{
    constexpr double kMargin = 1e-3; // [m]
    if (polygon.maxY() <= y + kSmallestGap)
        return {};
    std::vector<Vec2> out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 &a = polygon.vertex(i);
        const Vec2 &b = polygon.vertex(i + 1);
        if (a.y() >= y)
            out.push_back(a + Vec2(0.0, kMargin));
        if ((a.y() - y) * (b.y() - y) < 0.0)
            out.push_back(a + (y - a.y()) / (b.y() - a.y()) * (b - a) - Vec2(0.0, kMargin));
    }
    // Grow sideways a little too.
    Vec2 centre(0, 0);
    for (const Vec2 &v : out)
        centre += v;
    if (!out.empty())
        centre /= double(out.size());
    for (Vec2 &v : out)
        v += kMargin * (v - centre).normalized();
    return out;
}

ConvexPolygon rotated(const ConvexPolygon &polygon, double angle)
{
    ConvexPolygon out = polygon;
    const double c = std::cos(angle), s = std::sin(angle);
    for (Vec2 &v : out.vertices)
        v = Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
    return out;
}

struct Built {
    Assembler path;
    std::vector<PlanPass> passes;
    std::vector<LoopPolygon> loops;
    std::vector<Vec2> remainder; ///< what rule 7 leaves beyond the last pass's swath
    std::vector<Vec2> tooTight;  ///< inside the last loop the machine could drive
};

// Rule 6 ends the spiral when the next loop would be empty or a sliver; the loops' swaths
// do not always reach the middle. What is left, the core, is worked with straight passes
// along its longest edge, joined by moves inside the field; if the machine cannot reach
// them, the core is reported unworked.
void driveCore(Context &ctx, Assembler &path, Built &built)
{
    const double reached = built.loops.back().offset + 0.5 * ctx.w;
    const ConvexPolygon core = offsetInward(ctx.field, reached - 1e-6);
    if (core.empty() || core.area() <= kSmallestGap)
        return;
    std::size_t longest = 0;
    for (std::size_t i = 1; i < core.size(); ++i)
        if ((core.vertex(i + 1) - core.vertex(i)).norm() > (core.vertex(longest + 1) - core.vertex(longest)).norm())
            longest = i;
    const Vec2 along = (core.vertex(longest + 1) - core.vertex(longest)).normalized();
    const double angle = std::atan2(along.y(), along.x());
    const ConvexPolygon local = rotated(core, -angle);
    const double y0 = local.minY();
    const double y1 = local.maxY();
    std::vector<double> ys;
    if (y1 - y0 <= ctx.w) {
        ys.push_back(0.5 * (y0 + y1));
    } else {
        for (double y = y0 + 0.5 * ctx.w; y - 0.5 * ctx.w < y1 && ys.size() < 1000; y += ctx.s)
            ys.push_back(std::min(y, y1 - 0.5 * ctx.w));
    }
    const Placement back {Vec2(0, 0), angle, false};
    Assembler attempt = path;
    std::vector<PlanPass> passes;
    double dir = 0.0;
    for (double y : ys) {
        const auto extent = local.extentBetween(y - 0.5 * ctx.w, y + 0.5 * ctx.w);
        if (!extent)
            continue;
        const Vec2 lo = back.apply({extent->first, y});
        const Vec2 hi = back.apply({extent->second, y});
        // The first pass goes whichever way the move to it is shorter; the rest alternate.
        std::optional<std::vector<PathPiece>> move;
        Vec2 from = lo, to = hi;
        for (double d : dir == 0.0 ? std::vector<double> {1.0, -1.0} : std::vector<double> {-dir}) {
            const Vec2 a = d > 0 ? lo : hi;
            const Vec2 b = d > 0 ? hi : lo;
            const double heading = std::atan2((b - a).y(), (b - a).x());
            const Vec2 start = a + ctx.trail * (b - a).normalized();
            auto candidate = transitionInside(ctx.field, attempt.position, attempt.heading, start, heading, ctx.R);
            if (candidate && (!move || totalLength(*candidate) < totalLength(*move))) {
                move = candidate;
                from = a;
                to = b;
                dir = d;
            }
        }
        if (!move) {
            built.tooTight = core.vertices;
            return;
        }
        attempt.append(*move, -1);
        const Vec2 u = (to - from).normalized();
        attempt.work(to + ctx.trail * u, int(built.passes.size() + passes.size()));
        PlanPass pass;
        pass.start = from;
        pass.end = to;
        pass.index = int(passes.size());
        passes.push_back(pass);
    }
    path = std::move(attempt);
    for (const PlanPass &pass : passes)
        built.passes.push_back(pass);
}

Expected<Built, Problems> buildInFrame(Context &ctx, const Frame &frame)
{
    Built built;
    ctx.field = rotated(frame.normalised, -frame.rotation);
    const ConvexPolygon &field = ctx.field;
    const bool returnMethod = ctx.settings.method == Method::Return;

    // Loops: the headland (return) or the band (continuous).
    std::vector<LoopPolygon> loops;
    // Short loop edges are merged where the bulge stays within the swaths' overlap.
    const double bulge = std::max(ctx.w - ctx.s, kSmallestBulge * ctx.w);
    if (returnMethod || ctx.headland > 0.0)
        loops = loopPolygons(field, bandOffsets(ctx.headland, ctx.w, ctx.s), kShortestLoopEdge * ctx.R, bulge);
    else
        loops = spiralLoops(field, ctx.w, ctx.s, kMaximumLoops, kShortestLoopEdge * ctx.R, bulge);
    if (loops.empty()) {
        Problem p {ProblemCode::PlanHeadlandTooWide};
        p.subject = returnMethod ? "headland_width_m" : "band_width_m";
        p.values = {ctx.headland};
        return Problems {p};
    }
    built.loops = loops;
    const double outermost = loops.front().offset;

    // The central region and its passes.
    ConvexPolygon central;
    std::vector<PassLine> lines;
    if (returnMethod || ctx.headland > 0.0) {
        central = offsetInward(field, ctx.headland);
        if (central.empty() && returnMethod) {
            Problem p {ProblemCode::PlanHeadlandTooWide};
            p.subject = "headland_width_m";
            p.values = {ctx.headland};
            return Problems {p};
        }
        ctx.central = central;
        if (!central.empty())
            lines = passLines(ctx, central, loops.back().polygon);
        if (!lines.empty())
            built.remainder = remainderBeyond(central, lines.back().y + 0.5 * ctx.w);
    }

    Assembler &path = built.path;
    auto transit = [&](const Vec2 &to, double heading) -> std::optional<Problem> {
        const auto move = transitionInside(ctx.field, path.position, path.heading, to, heading, ctx.R);
        if (!move) {
            Problem stuck {ProblemCode::PlanTransitionLeavesField};
            return stuck;
        }
        path.append(*move, -1);
        return std::nullopt;
    };

    // The loops outside-in, into their own path: the first starts backed into the start
    // corner, so the implement works it (as Fig. 1's reverse does at the other corners).
    // With `mayEndEarly`, inner loops too tight for the machine end the spiral with the last
    // loop that can be driven, and what lies inside it is reported unworked.
    auto loopsOutsideIn = [&](bool mayEndEarly) -> Expected<Assembler, Problem> {
        const ConvexPolygon &outer = loops.front().polygon;
        const Vec2 u0 = (outer.vertex(1) - outer.vertex(0)).normalized();
        const double phi0 = outer.exteriorAngle(0);
        const double back = std::max(0.0, (0.5 * ctx.w - ctx.machine.implementOffset)) / std::max(std::sin(phi0), 0.1);
        // Never past the boundary behind (the loop's corner may stand for two of the field's).
        const double room = roomAlong(field, outer.vertex(0), -u0);
        const Vec2 start = outer.vertex(0)
            - std::min({back, 0.9 * room, 0.5 * (outer.vertex(1) - outer.vertex(0)).norm()}) * u0;
        for (;;) {
            Assembler attempt;
            attempt.begin(start, std::atan2(u0.y(), u0.x()));
            const Problems warningsBefore = ctx.warnings;
            auto problem = driveLoops(ctx, attempt, loops, outermost);
            if (!problem)
                return attempt;
            ctx.warnings = warningsBefore;
            if (!mayEndEarly || problem->index < 1 || problem->index >= int(loops.size()))
                return *problem;
            loops.resize(std::size_t(problem->index));
            built.loops = loops;
            const double inner = loops.back().offset + 0.5 * ctx.w;
            built.tooTight = offsetInward(field, inner - 1e-3).vertices;
        }
    };

    // The passes, zone by zone.
    auto drivePasses = [&](bool begin) -> std::optional<Problem> {
        const int zoneCount = std::max<int>(1, int(ctx.settings.zones.size()));
        std::vector<double> ys;
        for (const PassLine &line : lines)
            ys.push_back(line.y);
        const std::vector<int> zoneOf = zoneOfPasses(ys, central.minY(), central.maxY(), zoneCount);
        std::vector<int> order;
        std::vector<int> zoneOfOrder;
        for (int z = 0; z < zoneCount; ++z) {
            std::vector<int> members;
            for (std::size_t i = 0; i < lines.size(); ++i)
                if (zoneOf[i] == z)
                    members.push_back(int(i));
            const ZoneMethod method = ctx.settings.zones.empty() ? ZoneMethod::Sequencing
                                                                 : ctx.settings.zones[std::size_t(z)];
            for (int k : zonePassOrder(method, int(members.size()))) {
                order.push_back(members[std::size_t(k)]);
                zoneOfOrder.push_back(z);
            }
        }
        // The first pass starts at whichever end is nearer (the continuous method comes to the
        // passes from the loops); then the directions alternate.
        double dir = 1.0;
        if (!begin && !order.empty()) {
            const PassLine &first = lines[std::size_t(order.front())];
            const double fromLo = (Vec2(first.workLo, first.y) - path.position).norm();
            const double fromHi = (Vec2(first.workHi, first.y) - path.position).norm();
            dir = fromLo <= fromHi ? 1.0 : -1.0;
        }
        for (std::size_t k = 0; k < order.size(); ++k) {
            const PassLine &a = lines[std::size_t(order[k])];
            const double startX = (dir > 0 ? a.workLo : a.workHi) + dir * ctx.trail;
            if (k == 0 && begin)
                path.begin({startX, a.y}, dir > 0 ? 0.0 : kPi);
            else if (k == 0 || zoneOfOrder[k] != zoneOfOrder[k - 1])
                if (auto problem = transit({startX, a.y}, dir > 0 ? 0.0 : kPi))
                    return problem;
            PlanPass pass;
            pass.start = path.position - dir * ctx.trail * Vec2(1, 0);
            pass.zone = zoneOfOrder[k];
            pass.index = order[k];
            const bool turnNext = k + 1 < order.size() && zoneOfOrder[k + 1] == zoneOfOrder[k];
            if (!turnNext) {
                path.work({(dir > 0 ? a.workHi : a.workLo) + dir * ctx.trail, a.y}, int(built.passes.size()));
                pass.end = path.position - dir * ctx.trail * Vec2(1, 0);
                built.passes.push_back(pass);
                dir = -dir;
                continue;
            }
            const PassLine &b = lines[std::size_t(order[k + 1])];
            const PassEndChoice choice = choosePassEnd(ctx, a, b, dir, path.position.x());
            if (!choice.option) {
                Problem p {ProblemCode::PlanTurnDoesNotFit};
                p.index = int(built.passes.size());
                p.values = {ctx.headland};
                std::string tried;
                for (const TurnCandidate &c : choice.candidates) {
                    if (!tried.empty())
                        tried += ", ";
                    tried += name(c.type);
                }
                p.detail = tried;
                return p;
            }
            const PassEndOption &option = *choice.option;
            path.work({option.endA, a.y}, int(built.passes.size()));
            pass.end = path.position - dir * ctx.trail * Vec2(1, 0);
            built.passes.push_back(pass);
            PlanTurn record;
            record.reason = choice.reason;
            record.angle = choice.alpha;
            record.pass = int(built.passes.size()) - 1;
            record.candidates = choice.candidates;
            record.at = path.position;
            record.spacing = std::abs(b.y - a.y);
            path.turn(*option.turn, placed(option.turn->pieces, option.placement), record);
            dir = -dir;
        }
        return std::nullopt;
    };

    if (returnMethod) {
        if (auto problem = drivePasses(true))
            return Problems {*problem};
        // The headland inside-out: computed outside-in and driven reversed in time, as the
        // paper does with its stack. It starts where the innermost loop's spiral ends: at the
        // corner of the innermost loop nearest to where the passes ended.
        if (!lines.empty()) {
            const ConvexPolygon &innermost = loops.back().polygon;
            std::size_t nearest = 0;
            for (std::size_t i = 1; i < innermost.size(); ++i)
                if ((innermost.vertex(i) - path.position).norm() < (innermost.vertex(nearest) - path.position).norm())
                    nearest = i;
            const int source = innermost.edgeSource[nearest];
            for (LoopPolygon &loop : loops)
                loop.polygon = rotatedToSource(loop.polygon, source, int(frame.normalised.size()));
            built.loops = loops;
        }
        auto headland = loopsOutsideIn(false);
        if (!headland.ok())
            return Problems {headland.error()};
        Assembler reversed = reversedInTime(headland.value());
        const PathPiece &first = reversed.pieces.front();
        if (lines.empty())
            path.begin(first.start, first.heading);
        else if (auto problem = transit(first.start, first.heading))
            return Problems {*problem};
        path.extend(reversed);
    } else {
        auto spiral = loopsOutsideIn(ctx.headland <= 0.0);
        if (!spiral.ok())
            return Problems {spiral.error()};
        path = std::move(spiral).value();
        if (ctx.headland <= 0.0 && built.tooTight.empty())
            driveCore(ctx, path, built);
        if (!lines.empty())
            if (auto problem = drivePasses(false))
                return Problems {*problem};
    }
    return built;
}

struct Prepared {
    Frame frame;
    double guidingDirection {0}; ///< in the normalised frame
};

Prepared prepare(const Field &field, const PlanSettings &settings)
{
    Prepared prepared;
    const std::size_t n = field.boundary.size();
    const std::size_t start = std::size_t(std::clamp(settings.startNode, 1, int(n)) - 1);
    prepared.frame.mirrored = field.orientation() == Orientation::Clockwise;
    prepared.frame.origin = field.boundary[start];
    std::vector<Vec2> points;
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 p = field.boundary[(start + i) % n] - prepared.frame.origin;
        if (prepared.frame.mirrored)
            p.y() = -p.y();
        points.push_back(p);
    }
    prepared.frame.normalised = makeConvexPolygon(points);
    const ConvexPolygon &poly = prepared.frame.normalised;
    const ConvexPolygon start0 = rotatedToStartEdge(poly);
    const Vec2 guide = start0.vertex(1) - start0.vertex(0);
    prepared.guidingDirection = std::atan2(guide.y(), guide.x());
    return prepared;
}

Expected<Plan, Problems> planAt(const Field &field, const Machine &machine, const PlanSettings &settings,
                                const Prepared &prepared, double direction, double headland, const PlanOptions &options)
{
    Context ctx(machine, settings);
    ctx.w = machine.implementWidth;
    ctx.s = machine.passSpacing;
    ctx.R = machine.turningRadius;
    ctx.halfWidth = 0.5 * std::max(machine.implementWidth, machine.tractorWidth);
    ctx.trailed = machine.hitch == Hitch::Trailed;
    ctx.trail = ctx.trailed ? machine.kinematicLength : 0.0;
    ctx.headland = headland;
    ctx.explain = options.explain;
    Frame frame = prepared.frame;
    frame.rotation = direction;
    auto built = buildInFrame(ctx, frame);
    if (!built.ok())
        return built.error();
    Built &b = built.value();

    Plan plan;
    plan.field = field;
    plan.machine = machine;
    plan.settings = settings;
    plan.headlandWidth = headland;
    const Placement back = toField(frame);
    // The pass direction on the field's plane, in [0, pi).
    double worldDirection = back.applyHeading(0.0);
    worldDirection = std::fmod(worldDirection, kPi);
    if (worldDirection < 0)
        worldDirection += kPi;
    plan.direction = worldDirection;
    plan.pieces = placed(b.path.pieces, back);
    plan.turns = std::move(b.path.turns);
    for (std::size_t t = 0; t < plan.turns.size(); ++t)
        for (int i = 0; i < plan.turns[t].pieceCount; ++i)
            plan.pieces[std::size_t(plan.turns[t].firstPiece + i)].group = int(t);
    for (PlanTurn &turn : plan.turns)
        if (frame.mirrored)
            turn.side = turn.side == TurnSide::Left ? TurnSide::Right : turn.side == TurnSide::Right ? TurnSide::Left : turn.side;
    for (PlanPass pass : b.passes) {
        pass.start = back.apply(pass.start);
        pass.end = back.apply(pass.end);
        plan.passes.push_back(pass);
    }
    for (const LoopPolygon &loop : b.loops) {
        PlanLoop out;
        out.offset = loop.offset;
        for (const Vec2 &v : loop.polygon.vertices)
            out.polygon.push_back(back.apply(v));
        plan.loops.push_back(out);
    }
    for (PlanTurn &turn : plan.turns)
        turn.at = back.apply(turn.at);
    auto expect = [&](const std::vector<Vec2> &polygon, UnworkedArea::Reason reason) {
        if (polygon.size() < 3)
            return;
        UnworkedArea expected;
        expected.reason = reason;
        for (const Vec2 &v : polygon)
            expected.polygon.push_back(back.apply(v));
        plan.unworked.push_back(expected);
    };
    expect(b.remainder, UnworkedArea::Reason::SequencingRemainder);
    expect(b.tooTight, UnworkedArea::Reason::TooTightForLoops);
    // Each warning once.
    for (const Problem &w : ctx.warnings) {
        const bool seen = std::any_of(plan.warnings.begin(), plan.warnings.end(), [&](const Problem &o) {
            return o.code == w.code && o.index == w.index && o.detail == w.detail;
        });
        if (!seen)
            plan.warnings.push_back(w);
    }
    if (ctx.drift > kJoinTolerance) {
        Problem p {ProblemCode::PlanInternalError, Severity::Warning};
        p.detail = "corner missed";
        p.values = {ctx.drift};
        plan.warnings.push_back(p);
    }
    finishPlan(plan, options.coverage);
    return plan;
}

} // namespace

Expected<Plan, Problems> planField(const Field &field, const Machine &machine, const PlanSettings &settings,
                                   const PlanOptions &options)
{
    Problems problems = validate(field);
    for (Problem &p : validate(machine))
        problems.push_back(p);
    for (Problem &p : validate(settings, &field))
        problems.push_back(p);
    if (hasErrors(problems))
        return problems;

    const Prepared prepared = prepare(field, settings);
    const bool returnMethod = settings.method == Method::Return;
    const bool autoHeadland = returnMethod && !settings.headlandWidth;

    // The headlands to try: the given one, or kB for k = 1, 2, ... (the least that fits).
    std::vector<double> headlands;
    if (returnMethod) {
        if (settings.headlandWidth) {
            headlands.push_back(*settings.headlandWidth);
        } else {
            const double limit = 0.5 * field.extent();
            for (int k = 1; k * machine.implementWidth < limit && k <= 200; ++k)
                headlands.push_back(k * machine.implementWidth);
        }
    } else {
        headlands.push_back(settings.bandWidth.value_or(0.0));
    }

    auto directionIn = [&](double worldAngle) {
        return prepared.frame.mirrored ? -worldAngle : worldAngle;
    };
    const bool searchDirection = settings.direction.mode == DrivingDirection::Mode::Auto;
    const double fixedDirection = settings.direction.mode == DrivingDirection::Mode::Angle
        ? directionIn(settings.direction.angle)
        : prepared.guidingDirection;

    Problems lastProblems;
    for (double headland : headlands) {
        std::optional<Plan> best;
        auto consider = [&](double direction, const PlanOptions &opts) {
            auto plan = planAt(field, machine, settings, prepared, direction, headland, opts);
            if (!plan.ok()) {
                // Keep the most telling reason: a wider headland that leaves no room for
                // passes says less than the turn that did not fit in a narrower one.
                const bool tooWide = plan.error().size() == 1 && plan.error().front().code == ProblemCode::PlanHeadlandTooWide;
                if (lastProblems.empty() || !tooWide)
                    lastProblems = plan.error();
                return std::optional<double>();
            }
            const double time = plan.value().statistics.totalTime;
            if (!best || time < best->statistics.totalTime)
                best = std::move(plan).value();
            return std::optional<double>(time);
        };
        const PlanOptions quick {false, false};
        if (searchDirection) {
            // Every degree over half a turn, then refined around the best to 0.01 degree.
            double bestDirection = prepared.guidingDirection;
            double bestTime = std::numeric_limits<double>::infinity();
            auto probe = [&](double direction) {
                if (const auto time = consider(direction, quick); time && *time < bestTime) {
                    bestTime = *time;
                    bestDirection = direction;
                }
            };
            probe(prepared.guidingDirection);
            // The headland loops do not depend on the direction: when they cannot be driven
            // (or leave no room for passes), no direction will do, so do not try them all.
            const bool hopeless = !std::isfinite(bestTime) && !lastProblems.empty()
                && (lastProblems.front().code == ProblemCode::PlanCornerDoesNotFit
                    || lastProblems.front().code == ProblemCode::PlanHeadlandTooWide);
            for (int degree = 1; degree < 180 && !hopeless; ++degree)
                probe(prepared.guidingDirection + degree * kPi / 180.0);
            for (double step : {0.1, 0.01}) {
                if (!std::isfinite(bestTime))
                    break;
                const double centre = bestDirection;
                for (int i = -9; i <= 9; ++i)
                    if (i != 0)
                        probe(centre + i * step * kPi / 180.0);
            }
            best.reset();
            if (std::isfinite(bestTime))
                consider(bestDirection, options);
        } else {
            consider(fixedDirection, options);
        }
        if (best)
            return std::move(*best);
        if (!autoHeadland)
            break;
    }
    if (autoHeadland && !headlands.empty() && !lastProblems.empty()) {
        Problem p {ProblemCode::PlanNoAutoHeadland};
        p.values = {headlands.back()};
        lastProblems.push_back(p);
    }
    return lastProblems;
}

} // namespace furrow
