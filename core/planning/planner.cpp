// SPDX-License-Identifier: GPL-3.0-or-later
// The planner: Shieh (1993) continuous and return plowing over a convex field, with every
// turn built by the turn library and chosen at each corner and pass end by the paper's rules
// or by time. Geometry is computed in the "pass frame": the field with its start node at the
// origin, counter-clockwise (a clockwise field is mirrored) and rotated so that the working
// passes run along +x. The finished path is placed back on the field's plane.
#include "planning/planner.h"

#include "geometry/convex_polygon.h"
#include "model/names.h"
#include "model/timing.h"
#include "planning/cell_planner.h"
#include "planning/direction_search.h"
#include "planning/loop_driving.h"
#include "planning/pass_end_choice.h"
#include "planning/transitions.h"
#include "planning/zones.h"
#include "stats/coverage.h"
#include "stats/objective.h"
#include "stats/statistics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <tuple>

namespace furrow {

namespace {

using namespace planning;

constexpr int kMaximumLoops = 100000;
constexpr double kShortestLoopEdge = 0.25; // [R] shorter loop edges are merged into one corner
constexpr double kSmallestBulge = 0.05;    // [w] a merged corner may always bulge this much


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
            auto candidate = moveInside(ctx, attempt.position, attempt.heading, start, heading);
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

// The loops outside-in, into their own path: the first starts backed into the start
// corner, so the implement works it (as Fig. 1's reverse does at the other corners).
// With `mayEndEarly`, inner loops too tight for the machine end the spiral with the last
// loop that can be driven, and what lies inside it is reported unworked.
Expected<Assembler, Problem> driveLoopsOutsideIn(Context &ctx, std::vector<LoopPolygon> &loops, Built &built, bool mayEndEarly)
{
    const ConvexPolygon &field = ctx.field;
    const double outermost = loops.front().offset;
    const ConvexPolygon &outer = loops.front().polygon;
    const Vec2 u0 = (outer.vertex(1) - outer.vertex(0)).normalized();
    const Vec2 start = loopStart(ctx, outer);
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
}

// The order the passes are worked in, zone by zone, and the zone of each.
struct PassOrder {
    std::vector<int> order;       ///< indices into the pass lines
    std::vector<int> zoneOfOrder; ///< the zone of order[k]
};

PassOrder passOrder(const Context &ctx, const std::vector<PassLine> &lines, const ConvexPolygon &central)
{
    PassOrder out;
    std::vector<int> &order = out.order;
    std::vector<int> &zoneOfOrder = out.zoneOfOrder;
    const int zoneCount = std::max<int>(1, int(ctx.settings.zones.size()));
    std::vector<double> ys;
    for (const PassLine &line : lines)
        ys.push_back(line.y);
    const std::vector<int> zoneOf = zoneOfPasses(ys, central.minY(), central.maxY(), zoneCount);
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
    return out;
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
        loops = loopPolygons(field, bandOffsets(ctx.headland, ctx.w, ctx.s, ctx.loopInset), kShortestLoopEdge * ctx.R, bulge);
    else
        loops = spiralLoops(field, ctx.w, ctx.s, kMaximumLoops, kShortestLoopEdge * ctx.R, bulge, ctx.loopInset);
    if (loops.empty()) {
        Problem p {ProblemCode::PlanHeadlandTooWide};
        p.subject = returnMethod ? "headland_width_m" : "band_width_m";
        p.values = {ctx.headland};
        return Problems {p};
    }
    built.loops = loops;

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
        const auto move = moveInside(ctx, path.position, path.heading, to, heading);
        if (!move) {
            Problem stuck {ProblemCode::PlanTransitionLeavesField};
            return stuck;
        }
        path.append(*move, -1);
        return std::nullopt;
    };

    auto loopsOutsideIn = [&](bool mayEndEarly) { return driveLoopsOutsideIn(ctx, loops, built, mayEndEarly); };

    // The passes, zone by zone.
    auto drivePasses = [&](bool begin) -> std::optional<Problem> {
        const auto [order, zoneOfOrder] = passOrder(ctx, lines, central);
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
            if (!choice.option && ctx.connectors) {
                // No turn of the papers fits this headland here (wide casting turns along a
                // slanted boundary): a forward move inside the field joins the passes instead.
                const double endA = (dir > 0 ? a.workHi : a.workLo) + dir * ctx.trail;
                const double startB = (dir > 0 ? b.workHi : b.workLo) - dir * ctx.trail;
                if ((endA - path.position.x()) * dir >= 0.0) {
                    const Vec2 from(endA, a.y);
                    const double headingA = dir > 0 ? 0.0 : kPi;
                    if (auto move = moveInside(ctx, from, headingA, {startB, b.y}, headingA + kPi)) {
                        path.work(from, int(built.passes.size()));
                        pass.end = path.position - dir * ctx.trail * Vec2(1, 0);
                        built.passes.push_back(pass);
                        path.append(*move, -1);
                        Problem warning {ProblemCode::PlanConnectorUsed, Severity::Warning};
                        warning.values = {ctx.headland};
                        ctx.warnings.push_back(warning);
                        dir = -dir;
                        continue;
                    }
                }
            }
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
        ctx.reversedInTime = true;
        auto headland = loopsOutsideIn(false);
        ctx.reversedInTime = false;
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

void configure(Context &ctx, double headland, const PlanOptions &options)
{
    const Machine &machine = ctx.machine;
    ctx.w = machine.implementWidth;
    ctx.s = machine.passSpacing;
    ctx.R = machine.turningRadius;
    ctx.halfWidth = 0.5 * std::max(machine.implementWidth, machine.tractorWidth);
    ctx.trailed = machine.hitch == Hitch::Trailed;
    ctx.trail = ctx.trailed ? machine.kinematicLength : 0.0;
    ctx.headland = headland;
    ctx.explain = options.explain;
    // A headland the user chose is kept even where no turn fits it; an automatic one grows.
    ctx.connectors = ctx.settings.method == Method::Continuous || ctx.settings.headlandWidth.has_value();
}

// One plan, its loops `extraInset` further in than configure puts them.
Expected<Plan, Problems> planOnce(const Field &field, const Machine &machine, const PlanSettings &settings,
                                  const Prepared &prepared, double direction, double headland, const PlanOptions &options,
                                  double extraInset)
{
    Context ctx(machine, settings);
    configure(ctx, headland, options);
    ctx.loopInset += extraInset;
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
    finishPlan(plan, options.coverage, options.clearance, options.keepExpectedUnworked);
    return plan;
}

// Issue 9, part 3: a hard boundary holds. Where the machine's outline leaves the field (or
// its margin) on the loops or the moves between them, the loops run further in (by what it
// lacked, at least kInsetStep) and the plan is made again; where it still does, or at a
// pass end (a wider headland is the remedy there), the plan is refused, saying how far and
// where it would leave the field. An automatic headland then tries the next width.
Expected<Plan, Problems> planAt(const Field &field, const Machine &machine, const PlanSettings &settings,
                                const Prepared &prepared, double direction, double headland, const PlanOptions &options)
{
    constexpr int kInsetAttempts = 6;
    constexpr double kInsetStep = 0.1; // [m]
    double extraInset = 0.0;
    for (int attempt = 0;; ++attempt) {
        auto planned = planOnce(field, machine, settings, prepared, direction, headland, options, extraInset);
        if (!planned.ok() || settings.boundary != BoundaryKind::Hard)
            return planned;
        const Plan &plan = planned.value();
        const PlanStatistics &clear = plan.statistics;
        if (clear.excursionPiece < 0 || clear.boundaryClearance >= settings.boundaryMargin - kBoundaryTolerance)
            return planned;
        const double lacking = settings.boundaryMargin - clear.boundaryClearance;
        const bool atPassEnd = clear.excursionTurn >= 0 && plan.turns[std::size_t(clear.excursionTurn)].pass >= 0;
        if (!atPassEnd && attempt + 1 < kInsetAttempts) {
            extraInset += std::max(lacking, kInsetStep);
            continue;
        }
        Problem p {ProblemCode::PlanMachineLeavesField, Severity::Error};
        p.index = clear.excursionTurn;
        p.values = {lacking, clear.excursionAt.x(), clear.excursionAt.y(), settings.boundaryMargin};
        p.detail = clear.excursionByImplement ? "implement" : "tractor";
        return Problems {p};
    }
}

// What the bounds of one direction search learn at one headland and use at the next wider
// one (the automatic headland re-runs the search for each): the loops of each direction,
// which are the narrower headland's plus one more, and the pass ends where no turn fitted.
struct DirectionMemo {
    struct DirectionLoops {
        std::vector<LoopPolygon> loops; ///< at the offsets computed so far, outermost first
        bool ended {false};            ///< the next offset left nothing: loopPolygons stops here
    };
    std::map<double, DirectionLoops> loops; ///< by direction [rad], pass frame
    /// Pass ends where no turn fitted: the order index from the first pass, from the last.
    std::vector<std::pair<std::size_t, std::size_t>> stuck;
};

// A lower bound of a quick plan's total time at a direction, and so of what the direction
// search minimises, the objective (stats/objective.h: the time and the clean-up time, never
// negative), without building the path: the passes' work and the turn at each pass end as
// the plan chooses them (choosePassEnd, which weighs the turns' fit), the loops' own time
// (the same in every direction, but for the corner the return headland starts from), and
// every move between them at no less than the straight line at the highest speed.
class TimeBound {
public:
    TimeBound(const Machine &machine, const PlanSettings &settings, const Prepared &prepared, double headland,
              DirectionMemo *memo = nullptr)
        : ctx_(machine, settings), prepared_(prepared), memo_(memo)
    {
        configure(ctx_, headland, PlanOptions {false, false});
        fastest_ = std::max({machine.forwardSpeed, machine.effectiveCurveSpeed(), machine.effectiveStraightSpeed(),
                             machine.turningSpeed, machine.reverseSpeed});
    }

    // Whether at() times the moves the plan would make (tighter, at the cost of a transition
    // each) rather than the straight line: worth it only where the bound prunes by time.
    void setExactMoves(bool on) { exactMoves_ = on; }

    // [s] +infinity when the plan surely fails.
    double at(double direction)
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        Context &ctx = ctx_;
        const bool returnMethod = ctx.settings.method == Method::Return;
        if (!returnMethod && ctx.headland <= 0.0)
            return 0.0; // no passes; the search does not need a bound there
        // Each direction meets its own turns (the headland's angles, casting's spacings): one
        // cache over every direction grows large and slow, so each starts afresh, as a plan does.
        ctx.cache = TurnCache(ctx.machine);
        ctx.circles.clear();
        ctx.field = rotated(prepared_.frame.normalised, -direction);
        const std::span<const LoopPolygon> loops = loopsAt(direction);
        if (loops.empty())
            return kInfinity;
        const ConvexPolygon central = offsetInward(ctx.field, ctx.headland);
        if (central.empty() && returnMethod)
            return kInfinity;
        ctx.central = central;
        std::vector<PassLine> lines;
        if (!central.empty())
            lines = passLines(ctx, central, loops.back().polygon);
        auto toFrame = [&](const Vec2 &p) { return turned(p, -direction); };

        double total = 0.0;
        if (returnMethod) {
            if (surelyStuck(lines, central))
                return kInfinity;
            Vec2 end(0, 0);
            const double passes = lines.empty() ? 0.0 : passTime(lines, central, 1.0, end);
            int source = -1; // no passes: the headland as computed
            if (!lines.empty()) {
                const ConvexPolygon &innermost = loops.back().polygon;
                std::size_t nearest = 0;
                for (std::size_t i = 1; i < innermost.size(); ++i)
                    if ((innermost.vertex(i) - end).norm() < (innermost.vertex(nearest) - end).norm())
                        nearest = i;
                source = innermost.edgeSource[nearest];
            }
            const std::optional<Loops> &headland = loopsFrom(source, direction, loops);
            if (!headland || !std::isfinite(passes))
                return kInfinity;
            total = passes + headland->time;
            if (!lines.empty()) {
                // On a soft boundary, where the walk is the plan's, the plan's own transit
                // (moveInside is transitionInside there); else the straight line at the top speed.
                const Vec2 start = toFrame(headland->start);
                std::optional<std::vector<PathPiece>> move;
                if (exactMoves_ && walkIsPlans_ && !ctx.hardBoundary)
                    move = transitionInside(ctx.field, end, endHeading_, start, headland->startHeading - direction, ctx.R);
                total += move ? travelTime(*move, ctx.machine) : (start - end).norm() / fastest_;
            }
        } else {
            const std::optional<Loops> &band = loopsFrom(-1, direction, loops);
            if (!band)
                return kInfinity;
            total = band->time;
            if (!lines.empty()) {
                // The first pass starts at its end nearer to where the loops end.
                const Vec2 from = toFrame(band->end);
                const PassLine &first = lines[std::size_t(passOrder(ctx, lines, central).order.front())];
                const double fromLo = (Vec2(first.workLo, first.y) - from).norm();
                const double fromHi = (Vec2(first.workHi, first.y) - from).norm();
                Vec2 end(0, 0);
                double passes = kInfinity;
                for (double dir : {1.0, -1.0})
                    if (std::abs(fromLo - fromHi) < kNearTie || (dir > 0) == (fromLo <= fromHi))
                        passes = std::min(passes, passTime(lines, central, dir, end));
                total += passes + std::max(0.0, std::min(fromLo, fromHi) - ctx.trail) / fastest_;
            }
        }
        // The plan adds the same times in another order.
        return total - kRounding * total;
    }

    // A cheaper and looser bound, where it holds (mounted turns, the passes in order): the
    // passes' work between the innermost loop's sides, each pass end's run to the farther
    // of its passes' ends (rule 5) with the quickest turn there or a plain move, and the
    // quickest headland, without weighing a single turn. NaN where it does not hold.
    double quick(double direction)
    {
        if (!quickSetUp_)
            setUpQuick();
        if (!quickHolds_)
            return coarseHolds_ ? coarse(direction) : std::numeric_limits<double>::quiet_NaN();
        if (!std::isfinite(quickLoops_))
            return std::numeric_limits<double>::infinity();
        Context &ctx = ctx_;
        const ConvexPolygon field = rotated(prepared_.frame.normalised, -direction);
        ctx.central = rotated(central0_, -direction);
        const std::vector<PassLine> lines = quickLines(ctx.central, rotated(innermost0_, -direction));
        const double v = ctx.machine.forwardSpeed;
        const double connector = kPi * ctx.R / ctx.machine.effectiveCurveSpeed();
        // Whether a turn surely fits at the pass end: one of them inside by its circle.
        auto surelyFits = [&](const Placement &at, int side) {
            for (const Circle &circle : quickCircles_[std::size_t(side)])
                if (field.insideMargin(at.apply(circle.centre)) >= circle.radius + ctx.halfWidth + kFitSafety)
                    return true;
            return false;
        };
        double best = std::numeric_limits<double>::infinity();
        for (double firstDir : {1.0, -1.0}) {
            if (ctx.settings.method == Method::Return && firstDir < 0)
                continue;
            double work = 0.0, turns = 0.0, x = 0.0, dir = firstDir;
            // After a pass end where a plain move may join the passes, where the path is
            // on the next pass is known only to be no further than the move's end.
            bool lost = false;
            for (std::size_t k = 0; k < lines.size(); ++k, dir = -dir) {
                const PassLine &a = lines[k];
                if (k == 0)
                    x = dir > 0 ? a.workLo : a.workHi;
                const double endA = dir > 0 ? a.workHi : a.workLo;
                if (k + 1 == lines.size()) {
                    work += std::max(0.0, (endA - x) * dir);
                    break;
                }
                const PassLine &b = lines[k + 1];
                const double startB = dir > 0 ? b.workHi : b.workLo;
                // Rule 5: both passes run to the farther of their ends.
                const double aligned = dir > 0 ? std::max({a.workHi, b.workHi, x}) : std::min({a.workLo, b.workLo, x});
                const double turn = quickestTurn_[dir > 0 ? 0 : 1];
                if (!ctx.connectors || (!lost && surelyFits({Vec2(aligned, a.y), dir > 0 ? 0.0 : kPi, false}, dir > 0 ? 0 : 1))) {
                    work += std::max(0.0, (aligned - x) * dir);
                    turns += turn;
                    x = aligned;
                    continue;
                }
                lost = true;
                work += std::max(0.0, (endA - x) * dir);
                turns += std::min(turn + std::abs(2.0 * aligned - endA - startB) / v, connector);
                x = startB;
            }
            best = std::min(best, work / v + turns);
        }
        const double total = best + quickLoops_;
        return total - kRounding * total;
    }

    // A y-monotone side of a convex polygon, read at increasing y.
    struct Side {
        std::vector<Vec2> points; ///< from the lowest vertex to the highest
        std::size_t at {0};

        double x(double y)
        {
            while (at + 2 < points.size() && points[at + 1].y() < y)
                ++at;
            const Vec2 &a = points[at];
            const Vec2 &b = points[std::min(at + 1, points.size() - 1)];
            if (b.y() <= a.y())
                return a.x();
            return a.x() + std::clamp((y - a.y()) / (b.y() - a.y()), 0.0, 1.0) * (b.x() - a.x());
        }
        // The y of its vertex farthest out (the side is concave outwards).
        double peak(double sign) const
        {
            std::size_t best = 0;
            for (std::size_t i = 1; i < points.size(); ++i)
                if (sign * points[i].x() > sign * points[best].x())
                    best = i;
            return points[best].y();
        }
    };

    // Counter-clockwise: up the right side from the lowest vertex, up the left backwards.
    static std::array<Side, 2> sides(const ConvexPolygon &polygon)
    {
        const std::size_t n = polygon.size();
        std::size_t bottom = 0, top = 0;
        for (std::size_t i = 1; i < n; ++i) {
            if (polygon.vertices[i].y() < polygon.vertices[bottom].y())
                bottom = i;
            if (polygon.vertices[i].y() > polygon.vertices[top].y())
                top = i;
        }
        std::array<Side, 2> out;
        for (std::size_t i = bottom;; i = (i + 1) % n) {
            out[0].points.push_back(polygon.vertices[i]);
            if (i == top)
                break;
        }
        for (std::size_t i = bottom;; i = (i + n - 1) % n) {
            out[1].points.push_back(polygon.vertices[i]);
            if (i == top)
                break;
        }
        return out;
    }

    // The pass lines' ends as passLines gives them (the swath's extent in the central region,
    // widened to the innermost loop), walking the polygons' sides once; the passes rule 7
    // lays but the one that covers the remainder, one fewer where rounding could tell.
    std::vector<PassLine> quickLines(const ConvexPolygon &central, const ConvexPolygon &innermost) const
    {
        const Context &ctx = ctx_;
        const double minY = central.minY(), maxY = central.maxY();
        const double first = minY + 0.5 * ctx.w;
        if (first > maxY || central.size() < 3 || innermost.size() < 3)
            return passLines(ctx, central, innermost);
        constexpr double kCountMargin = 1e-7; // [m]
        auto [right, left] = sides(central);
        auto [loopRight, loopLeft] = sides(innermost);
        const double peakRight = right.peak(1.0), peakLeft = left.peak(-1.0);
        std::vector<PassLine> lines;
        for (double y = first; maxY - y >= 0.5 * ctx.s - 1e-9 + kCountMargin; y += ctx.s) {
            PassLine line;
            line.y = y;
            const double y0 = y - 0.5 * ctx.w, y1 = y + 0.5 * ctx.w;
            line.coverHi = right.x(std::clamp(peakRight, y0, y1));
            line.coverLo = left.x(std::clamp(peakLeft, y0, y1));
            line.workHi = std::max(line.coverHi, loopRight.x(y));
            line.workLo = std::min(line.coverLo, loopLeft.x(y));
            lines.push_back(line);
            if (lines.size() > 1000000)
                break;
        }
        return lines;
    }

    // Whether quick() gives a bound (its own or the coarse one).
    bool quickHolds()
    {
        if (!quickSetUp_)
            setUpQuick();
        return quickHolds_ || coarseHolds_;
    }

    // Where the quick bound does not hold (zones, whose passes lie far apart) but the turns are
    // mounted: each pass worked over its swath's extent at least (it starts before and ends
    // beyond it, rule 5), and each pass end's turn or move no quicker than the straight line
    // across to the next pass at the highest speed. The loops and moves count nothing.
    double coarse(double direction)
    {
        constexpr double kCoarseRounding = 1e-6; // relative: below the bound, whose sums differ
        Context &ctx = ctx_;
        ctx.field = rotated(prepared_.frame.normalised, -direction);
        const std::span<const LoopPolygon> loops = loopsAt(direction);
        const ConvexPolygon central = offsetInward(ctx.field, ctx.headland);
        if (loops.empty() || central.empty())
            return 0.0;
        ctx.central = central;
        const std::vector<PassLine> lines = passLines(ctx, central, loops.back().polygon);
        if (ctx.settings.method == Method::Return && surelyStuck(lines, central))
            return std::numeric_limits<double>::infinity(); // as the bound: the plan fails
        const auto [order, zoneOfOrder] = passOrder(ctx, lines, central);
        double work = 0.0, across = 0.0;
        for (std::size_t k = 0; k < order.size(); ++k) {
            const PassLine &a = lines[std::size_t(order[k])];
            work += std::max(0.0, a.coverHi - a.coverLo);
            if (k + 1 < order.size() && zoneOfOrder[k + 1] == zoneOfOrder[k])
                across += std::abs(lines[std::size_t(order[k + 1])].y - a.y);
        }
        const double total = work / ctx.machine.forwardSpeed + across / fastest_;
        return total - kCoarseRounding * total;
    }

private:
    static constexpr double kNearTie = 1e-6; // [m]
    static constexpr double kRounding = 1e-9; // relative
    static constexpr double kFitSafety = 1e-6; // [m] the quick bound's rotated polygons round otherwise

    struct Loops {
        double time {0.0}; // [s] with the gear shifts inside
        Vec2 start;        ///< where the path over them starts, normalised frame
        double startHeading {0.0}; ///< [rad] its heading there, normalised frame
        Vec2 end;          ///< where it ends, normalised frame
    };

    static Vec2 turned(const Vec2 &p, double angle)
    {
        const double c = std::cos(angle), s = std::sin(angle);
        return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
    }

    // The work and the turns of the passes as drivePasses drives them; the moves between
    // zones count nothing. `end`: where the last pass ends.
    double passTime(const std::vector<PassLine> &lines, const ConvexPolygon &central, double dir, Vec2 &end)
    {
        Context &ctx = ctx_;
        const auto [order, zoneOfOrder] = passOrder(ctx, lines, central);
        double work = 0.0, turns = 0.0, x = 0.0, moves = 0.0;
        auto workTo = [&](double to) {
            work += std::max(0.0, (to - x) * dir);
            x = to;
        };
        bool trailedBefore = false; // a trailed turn was chosen on the way here
        // A move that reverses the heading turns half a turn on arcs of radius R at least.
        const double connector = kPi * ctx.R / ctx.machine.effectiveCurveSpeed();
        for (std::size_t k = 0; k < order.size(); ++k) {
            const PassLine &a = lines[std::size_t(order[k])];
            if (k == 0 || zoneOfOrder[k] != zoneOfOrder[k - 1]) {
                x = (dir > 0 ? a.workLo : a.workHi) + dir * ctx.trail;
                // The move from the last zone's end: on a soft boundary, where the walk so far
                // is the plan's, the plan's own move (moveInside is transitionInside there);
                // else no shorter than the straight line.
                if (k > 0) {
                    std::optional<std::vector<PathPiece>> move;
                    if (exactMoves_ && !trailedBefore && !ctx.hardBoundary)
                        move = transitionInside(ctx.field, end, dir > 0 ? kPi : 0.0, {x, a.y}, dir > 0 ? 0.0 : kPi, ctx.R);
                    moves += move ? travelTime(*move, ctx.machine) : (Vec2(x, a.y) - end).norm() / fastest_;
                }
            }
            const bool turnNext = k + 1 < order.size() && zoneOfOrder[k + 1] == zoneOfOrder[k];
            if (!turnNext) {
                workTo((dir > 0 ? a.workHi : a.workLo) + dir * ctx.trail);
                end = Vec2(x, a.y);
                dir = -dir;
                continue;
            }
            const PassLine &b = lines[std::size_t(order[k + 1])];
            const PassEndChoice choice = choosePassEnd(ctx, a, b, dir, x);
            if (!choice.option && ctx.connectors) {
                const double endA = (dir > 0 ? a.workHi : a.workLo) + dir * ctx.trail;
                const double startB = (dir > 0 ? b.workHi : b.workLo) - dir * ctx.trail;
                // The plan's own move, which depends on the pass lines alone: where it leaves
                // the field the plan fails here, if the walk so far is the plan's (no trailed
                // turn, which places the path by its own geometry, came before).
                const double headingA = dir > 0 ? 0.0 : kPi;
                std::optional<std::vector<PathPiece>> move;
                bool moves = (endA - x) * dir >= 0.0;
                if (moves && !trailedBefore) {
                    move = transitionInside(ctx.field, {endA, a.y}, headingA, {startB, b.y}, headingA + kPi, ctx.R);
                    moves = move.has_value();
                }
                if (moves) {
                    workTo(endA);
                    // On a soft boundary the plan's move is this very one (moveInside is
                    // transitionInside there): its time, whose straights may be slow. Else no
                    // shorter than the straight line (casting's passes lie far apart).
                    if (move && !ctx.hardBoundary)
                        turns += travelTime(*move, ctx.machine);
                    else
                        turns += std::max(connector, (Vec2(startB, b.y) - Vec2(endA, a.y)).norm() / fastest_);
                    x = startB;
                    dir = -dir;
                    continue;
                }
            }
            if (!choice.option) {
                noteStuck(k, order.size());
                return std::numeric_limits<double>::infinity();
            }
            workTo(choice.option->endA);
            trailedBefore = trailedBefore || isTrailedType(choice.option->turn->type);
            turns += choice.option->turn->time;
            x = choice.option->startB;
            dir = -dir;
        }
        walkIsPlans_ = !trailedBefore;
        endHeading_ = dir > 0 ? kPi : 0.0; // the last pass's, before dir turned after it
        return work / ctx.machine.forwardSpeed + turns + moves;
    }

    // Whether a pass end where no turn fitted at another direction or a narrower headland has
    // none here either: then the plan surely fails, and the passes before it need no turn.
    // Only where the walk's position on each pass does not depend on the turns chosen (no
    // trailed turns, no plain moves instead of turns), so the check is the walk's own.
    bool surelyStuck(const std::vector<PassLine> &lines, const ConvexPolygon &central)
    {
        Context &ctx = ctx_;
        if (!memo_ || memo_->stuck.empty() || ctx.connectors || trailedTurns() || lines.size() < 2)
            return false;
        const auto [order, zoneOfOrder] = passOrder(ctx, lines, central);
        const std::size_t n = order.size();
        std::vector<char> wanted(n, 0);
        for (const auto &[fromFirst, fromLast] : memo_->stuck) {
            if (fromFirst < n)
                wanted[fromFirst] = 1;
            if (fromLast < n)
                wanted[n - 1 - fromLast] = 1;
        }
        // The walk of passTime, each turn leaving the path where rule 5 aligns the passes.
        double dir = 1.0, x = 0.0;
        for (std::size_t k = 0; k < n; ++k, dir = -dir) {
            const PassLine &a = lines[std::size_t(order[k])];
            if (k == 0 || zoneOfOrder[k] != zoneOfOrder[k - 1])
                x = (dir > 0 ? a.workLo : a.workHi) + dir * ctx.trail;
            if (k + 1 == n || zoneOfOrder[k + 1] != zoneOfOrder[k])
                continue;
            const PassLine &b = lines[std::size_t(order[k + 1])];
            if (wanted[k] && !choosePassEnd(ctx, a, b, dir, x).option)
                return true;
            const double aligned = dir > 0 ? std::max({a.workHi, b.workHi, x - ctx.trail})
                                           : std::min({a.workLo, b.workLo, x + ctx.trail});
            x = aligned - dir * ctx.trail;
        }
        return false;
    }

    // The loops' time: the return headland from that source corner (-1: as computed), or
    // the continuous method's band. Computed once, in the first direction that needs it.
    const std::optional<Loops> &loopsFrom(int source, double direction, std::span<const LoopPolygon> computed)
    {
        if (auto it = loops_.find(source); it != loops_.end())
            return it->second;
        std::vector<LoopPolygon> loops(computed.begin(), computed.end());
        std::optional<Loops> out;
        Context &ctx = ctx_;
        const bool returnMethod = ctx.settings.method == Method::Return;
        if (source >= 0)
            for (LoopPolygon &loop : loops)
                loop.polygon = rotatedToSource(loop.polygon, source, int(prepared_.frame.normalised.size()));
        Built scratch;
        const Problems warnings = ctx.warnings;
        ctx.reversedInTime = returnMethod; // the return headland is driven reversed in time, as buildInFrame does
        auto path = driveLoopsOutsideIn(ctx, loops, scratch, !returnMethod && ctx.headland <= 0.0);
        ctx.reversedInTime = false;
        ctx.warnings = warnings;
        if (path.ok() && !path.value().pieces.empty()) {
            const Assembler driven = returnMethod ? reversedInTime(path.value()) : path.value();
            Loops found;
            found.time = travelTime(driven.pieces, ctx.machine);
            found.start = turned(driven.pieces.front().start, direction);
            found.startHeading = driven.pieces.front().heading + direction;
            found.end = turned(driven.position, direction);
            out = found;
        }
        return loops_.emplace(source, out).first->second;
    }

    // The loops of the direction, as loopPolygons gives them: from the memo where a narrower
    // headland computed them (the offsets are the same numbers, one more per step).
    std::span<const LoopPolygon> loopsAt(double direction)
    {
        Context &ctx = ctx_;
        const double bulge = std::max(ctx.w - ctx.s, kSmallestBulge * ctx.w);
        const std::vector<double> offsets = bandOffsets(ctx.headland, ctx.w, ctx.s, ctx.loopInset);
        if (!memo_) {
            scratchLoops_ = loopPolygons(ctx.field, offsets, kShortestLoopEdge * ctx.R, bulge);
            return scratchLoops_;
        }
        DirectionMemo::DirectionLoops &known = memo_->loops[direction];
        while (!known.ended && known.loops.size() < offsets.size()) {
            const std::vector<LoopPolygon> next = loopPolygons(
                ctx.field, {offsets[known.loops.size()]}, kShortestLoopEdge * ctx.R, bulge);
            if (next.empty())
                known.ended = true;
            else
                known.loops.push_back(next.front());
        }
        return std::span<const LoopPolygon>(known.loops).first(std::min(known.loops.size(), offsets.size()));
    }

    void noteStuck(std::size_t k, std::size_t count)
    {
        constexpr std::size_t kKeptStuck = 8; // the most recent; each costs one turn choice per bound
        if (!memo_)
            return;
        const std::pair<std::size_t, std::size_t> at {k, count - 1 - k};
        auto &stuck = memo_->stuck;
        if (std::find(stuck.begin(), stuck.end(), at) != stuck.end())
            return;
        stuck.insert(stuck.begin(), at);
        if (stuck.size() > kKeptStuck)
            stuck.pop_back();
    }

    // Whether the pass ends may take a trailed turn (built at the headland's angle, not where
    // rule 5 aligns the passes).
    bool trailedTurns() const
    {
        const ReturnTurns restriction = ctx_.settings.returnTurns;
        return ctx_.trailed || restriction == ReturnTurns::OblongPear || restriction == ReturnTurns::ShortenedPear
            || restriction == ReturnTurns::Eight;
    }

    void setUpQuick()
    {
        quickSetUp_ = true;
        Context &ctx = ctx_;
        const std::vector<ZoneMethod> &zones = ctx.settings.zones;
        const bool inOrder = zones.empty() || (zones.size() == 1 && zones.front() == ZoneMethod::Sequencing);
        const bool returnMethod = ctx.settings.method == Method::Return;
        quickHolds_ = !trailedTurns() && inOrder && (returnMethod || ctx.headland > 0.0);
        coarseHolds_ = !trailedTurns() && !inOrder && (returnMethod || ctx.headland > 0.0);
        if (!quickHolds_)
            return;
        ctx.field = prepared_.frame.normalised;
        const double bulge = std::max(ctx.w - ctx.s, kSmallestBulge * ctx.w);
        const std::vector<LoopPolygon> loops
            = loopPolygons(ctx.field, bandOffsets(ctx.headland, ctx.w, ctx.s, ctx.loopInset), kShortestLoopEdge * ctx.R, bulge);
        central0_ = offsetInward(ctx.field, ctx.headland);
        if (loops.empty() || (central0_.empty() && returnMethod))
            return; // no plan in any direction: quickLoops_ stays infinite
        if (central0_.empty()) {
            quickHolds_ = false;
            coarseHolds_ = true;
            return;
        }
        innermost0_ = loops.back().polygon;
        int index = 0;
        for (TurnSide side : {TurnSide::Left, TurnSide::Right}) {
            for (TurnType type : {TurnType::U, TurnType::Reverse, TurnType::Figure8, TurnType::Omega})
                if (const auto &turn = ctx.cache.passEnd(type, side, ctx.s, -2.0 * ctx.trail); turn.ok()) {
                    quickestTurn_[index] = std::min(quickestTurn_[index], turn.value().time);
                    // turnFits keeps the turn's enclosing circle in the context.
                    turnFits(ctx, turn.value(), Placement {}, ctx.halfWidth);
                    quickCircles_[std::size_t(index)].push_back(ctx.circles.at(&turn.value()));
                }
            ++index;
        }
        std::vector<int> sources {-1};
        if (returnMethod)
            sources.insert(sources.end(), innermost0_.edgeSource.begin(), innermost0_.edgeSource.end());
        for (int source : sources)
            if (const std::optional<Loops> &found = loopsFrom(source, 0.0, loops))
                quickLoops_ = std::min(quickLoops_, found->time);
    }

    Context ctx_;
    const Prepared &prepared_;
    DirectionMemo *memo_ {nullptr};
    std::vector<LoopPolygon> scratchLoops_; ///< the loops of the last direction, without a memo
    double fastest_ {1.0}; // [m/s]
    bool exactMoves_ {true};   ///< the plan's own moves where they are known (else the straight line)
    bool walkIsPlans_ {false}; ///< the last passTime walked where the plan drives (no trailed turn)
    double endHeading_ {0.0};  ///< [rad] where the last passTime ended, pass frame
    std::map<int, std::optional<Loops>> loops_;
    // The quick bound's: the direction's only effect on the loops is their rotation.
    bool quickSetUp_ {false};
    bool quickHolds_ {false};
    bool coarseHolds_ {false}; ///< quick() gives the coarse bound instead
    ConvexPolygon central0_;   ///< the central region, normalised frame
    ConvexPolygon innermost0_; ///< the innermost loop, normalised frame
    std::array<double, 2> quickestTurn_ {std::numeric_limits<double>::infinity(),
                                         std::numeric_limits<double>::infinity()}; ///< [s] left, right
    double quickLoops_ {std::numeric_limits<double>::infinity()}; ///< [s] the quickest headland or band
    std::array<std::vector<Circle>, 2> quickCircles_; ///< the pass-end turns' circles, left, right
};

// Whether validate() found the boundary convex (no corner turning the wrong way).
bool convexField(const Problems &problems)
{
    return std::none_of(problems.begin(), problems.end(), [](const Problem &p) { return p.code == ProblemCode::FieldNotConvex; });
}

// The headlands planField tries, the least first.
std::vector<double> headlandsToTry(const Field &field, const Machine &machine, const PlanSettings &settings)
{
    std::vector<double> headlands;
    if (settings.method == Method::Return) {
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
    return headlands;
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
    // A field that is not convex or holds obstacles: on convex cells (issue 11). A convex
    // field without obstacles takes the paper's planner below, unchanged.
    if (!field.obstacles.empty() || !convexField(problems))
        return planning::planOnCells(field, machine, settings, options);

    const Prepared prepared = prepare(field, settings);
    const bool returnMethod = settings.method == Method::Return;
    const bool autoHeadland = returnMethod && !settings.headlandWidth;

    // The headlands to try: the given one, or kB for k = 1, 2, ... (the least that fits).
    const std::vector<double> headlands = headlandsToTry(field, machine, settings);

    auto directionIn = [&](double worldAngle) {
        return prepared.frame.mirrored ? -worldAngle : worldAngle;
    };
    const bool searchDirection = settings.direction.mode == DrivingDirection::Mode::Auto;
    const double fixedDirection = settings.direction.mode == DrivingDirection::Mode::Angle
        ? directionIn(settings.direction.angle)
        : prepared.guidingDirection;

    Problems lastProblems;
    DirectionMemo memo;
    // The automatic choices minimise the objective (stats/objective.h: the total time and the
    // time to work the unworked land afterwards); the least headland asks only whether a plan
    // exists. The direction search stays a search of the total time (its bounds bound the time, so the
    // directions it plans in full are the exhaustive search's best by time and those whose bound
    // could beat it); the objective picks among those. Coverage costs several plans' time
    // (BM_PentagonPlanWithCoverage), so a plan gets it only where its time alone does not
    // already lose to the best objective found.
    const bool weighUnworked = options.weighUnworkedLand && !options.anyDirection && (searchDirection || autoHeadland);
    // The plans the search compares: no coverage, explanations or soft boundary's clearance
    // (the plan returned is made again with the caller's options).
    const PlanOptions quick = [] {
        PlanOptions o {false, false};
        o.clearance = false;
        return o;
    }();
    const PlanOptions &chosenOptions = options;
    // The automatic headland's candidates: the least k·B that plans and the next two.
    constexpr int kFurtherHeadlands = 2;
    std::optional<Plan> chosen;
    // The automatic headland with the direction search: the best candidate over every headland
    // so far, planned in full once at the end (a headland whose candidates cannot beat it
    // builds no plan of its own), and its objective, which each next headland's must beat.
    struct Weighed {
        double headland {0.0};
        double direction {0.0}; ///< pass frame
        PlanStatistics statistics; ///< with the unworked land weighed
    };
    std::optional<Weighed> winner;
    double leastObjective = std::numeric_limits<double>::infinity();
    double lastCleanup = 0.0; // [s] of the last candidate weighed
    double lastCornerCleanup = std::numeric_limits<double>::infinity(); // [s] the last corners' bound (none yet)
    int further = 0;
    for (double headland : headlands) {
        if ((chosen || winner) && further++ >= kFurtherHeadlands)
            break;
        std::optional<Plan> best;
        // The quickest plans the direction search built in full, weighed after it (its time first).
        std::vector<std::pair<Plan, double>> quickest; // plan, direction (pass frame)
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
            Plan &candidate = plan.value();
            const double time = candidate.statistics.totalTime;
            const bool compared = &opts == &quick; // one of the search's, not the plan returned
            if (compared && options.directionStats)
                options.directionStats->planned.push_back(prepared.frame.mirrored ? -direction : direction);
            if (compared && weighUnworked) {
                const auto slowest = std::max_element(quickest.begin(), quickest.end(), [](const auto &a, const auto &b) {
                    return a.first.statistics.totalTime < b.first.statistics.totalTime;
                });
                if (int(quickest.size()) < kWeighedDirections)
                    quickest.emplace_back(std::move(candidate), direction);
                else if (time < slowest->first.statistics.totalTime)
                    *slowest = {std::move(candidate), direction};
                return std::optional<double>(time);
            }
            // The plan returned without coverage weighs it only to be compared across headlands.
            if (weighUnworked && !opts.coverage && autoHeadland)
                weighUnworkedLand(candidate);
            if (!best || candidate.statistics.objective < best->statistics.objective)
                best = std::move(candidate);
            return std::optional<double>(time);
        };
        if (searchDirection) {
            // The continuous method without a band has no passes: its loops and core are the
            // same in every direction.
            const bool noPasses = !returnMethod && headland <= 0.0;
            TimeBound bound(machine, settings, prepared, headland, &memo);
            // The first direction that plans is all the least headland asks for: no time to prune by.
            bound.setExactMoves(!options.anyDirection || options.exhaustiveDirectionSearch);
            DirectionCosts costs;
            costs.bound = [&](double direction) { return bound.at(direction); };
            if (bound.quickHolds())
                costs.quickBound = [&](double direction) { return bound.quick(direction); };
            costs.plan = [&](double direction) { return consider(direction, quick); };
            // The headland loops do not depend on the direction: when they cannot be driven
            // (or leave no room for passes), no direction will do, so do not try them all.
            costs.hopeless = [&] {
                return !lastProblems.empty()
                    && (lastProblems.front().code == ProblemCode::PlanCornerDoesNotFit
                        || lastProblems.front().code == ProblemCode::PlanHeadlandTooWide);
            };
            DirectionSearchStats stats;
            DirectionSearchResult found;
            if (noPasses && !options.exhaustiveDirectionSearch) {
                ++stats.directions;
                ++stats.fullPlans;
                if (const auto time = costs.plan(prepared.guidingDirection))
                    found = {prepared.guidingDirection, *time};
            } else if (options.anyDirection && !options.exhaustiveDirectionSearch) {
                found = planning::searchAnyDirection(prepared.guidingDirection, costs, stats);
            } else {
                // On a hard boundary the loops move in and corners fall back to other cuts where
                // the machine does not fit, which TimeBound does not model: it is no lower bound
                // there (7 of 21 random fields picked a slower direction), so every direction is
                // planned, exact at about 180 plans' cost.
                const bool exhaustive = options.exhaustiveDirectionSearch || settings.boundary == BoundaryKind::Hard;
                found = planning::searchDirection(prepared.guidingDirection, costs, exhaustive, stats);
            }
            // The least objective among the quickest directions planned in full, in the order of
            // their time: one whose time alone is no less than the best objective (of any headland
            // so far) cannot win, nor one whose time and clean-up bound reach it.
            std::optional<double> direction = found.direction;
            if (weighUnworked) {
                std::sort(quickest.begin(), quickest.end(), [](const auto &a, const auto &b) {
                    return a.first.statistics.totalTime < b.first.statistics.totalTime;
                });
                // Unpruned, each headland's candidates are weighed against its own best alone.
                double least = options.pruneWeighing ? leastObjective : std::numeric_limits<double>::infinity();
                const Plan *headlandBest = nullptr;
                for (auto &[plan, at] : quickest) {
                    if (plan.statistics.totalTime >= least)
                        break;
                    // The corners' bound costs a third of a coverage: tried only where the clean-up
                    // of the last candidate weighed (a plan much like this one) would reach the
                    // best, and the last corners' bound too (near-equal candidates, whose
                    // objectives differ by less than what the corners miss, it never prunes).
                    if (!std::isfinite(least) || !options.pruneWeighing
                        || plan.statistics.totalTime + lastCleanup < least
                        || plan.statistics.totalTime + lastCornerCleanup < least)
                        weighUnworkedLand(plan);
                    else if (!weighUnworkedLandBelow(plan, least, &lastCornerCleanup))
                        continue;
                    lastCleanup = plan.statistics.cleanupTime;
                    if (options.directionStats)
                        ++options.directionStats->weighed;
                    if (plan.statistics.objective < least) {
                        least = plan.statistics.objective;
                        direction = at;
                        headlandBest = &plan;
                    }
                }
                if (headlandBest && headlandBest->statistics.objective < leastObjective) {
                    leastObjective = headlandBest->statistics.objective;
                    if (autoHeadland)
                        winner = Weighed {headland, *direction, headlandBest->statistics};
                }
            }
            best.reset();
            if (weighUnworked && autoHeadland) {
                // Planned in full after the last headland, if it is still the best.
            } else if (found.direction && direction) {
                ++stats.fullPlans;
                consider(*direction, chosenOptions);
            }
            if (options.directionStats && found.direction)
                options.directionStats->quickestTime = std::min(options.directionStats->quickestTime, found.time);
            if (options.directionStats) {
                options.directionStats->fullPlans += stats.fullPlans;
                options.directionStats->bounds += stats.bounds;
                options.directionStats->quickBounds += stats.quickBounds;
                options.directionStats->directions += stats.directions;
            }
        } else {
            consider(fixedDirection, chosenOptions);
        }
        if (best && (!autoHeadland || !weighUnworked))
            return std::move(*best);
        if (best && (!chosen || best->statistics.objective < chosen->statistics.objective))
            chosen = std::move(best);
        if (!autoHeadland)
            break;
    }
    if (winner) {
        // The same plan as the candidate weighed, now with what the caller asked for.
        if (options.directionStats)
            ++options.directionStats->fullPlans;
        auto plan = planAt(field, machine, settings, prepared, winner->direction, winner->headland, chosenOptions);
        if (plan.ok()) {
            if (!chosenOptions.coverage) {
                PlanStatistics &stats = plan.value().statistics;
                const PlanStatistics &weighed = winner->statistics;
                stats.workedArea = weighed.workedArea;
                stats.doubleWorkedArea = weighed.doubleWorkedArea;
                stats.coverageRatio = weighed.coverageRatio;
                stats.unworkedArea = weighed.unworkedArea;
                stats.unworkedPlaces = weighed.unworkedPlaces;
                stats.cleanupTime = weighed.cleanupTime;
                stats.objective = stats.totalTime + stats.cleanupTime;
            }
            return plan;
        }
        lastProblems = plan.error();
    }
    if (chosen)
        return std::move(*chosen);
    // No headland tried lets a turn of the papers join every pair of passes (a trailed unit's
    // pear and eight turns at a pass beside a slanted boundary): the least that plans, joining
    // the passes where no turn fits by a forward move inside the field (PlanConnectorUsed), as
    // a headland the user fixed does, rather than no plan (issue 9). In the fixed or guiding
    // direction: the search found no plan to compare with.
    const auto turnDoesNotFit = [](const Problem &p) { return p.code == ProblemCode::PlanTurnDoesNotFit; };
    if (autoHeadland && std::any_of(lastProblems.begin(), lastProblems.end(), turnDoesNotFit)) {
        PlanSettings fixed = settings;
        for (double headland : headlands) {
            fixed.headlandWidth = headland; // joins by connectors where no turn fits (configure)
            auto plan = planAt(field, machine, fixed, prepared, fixedDirection, headland, chosenOptions);
            if (plan.ok()) {
                plan.value().settings = settings;
                return plan;
            }
        }
    }
    if (autoHeadland && headlands.empty()) {
        // Even one implement width of headland is half the field or more: say so, rather
        // than fail without a reason (found by fuzz_planner).
        Problem p {ProblemCode::PlanHeadlandTooWide};
        p.subject = "headland_width_m";
        p.values = {machine.implementWidth};
        lastProblems.push_back(p);
    }
    if (autoHeadland && !headlands.empty() && !lastProblems.empty()) {
        Problem p {ProblemCode::PlanNoAutoHeadland};
        p.values = {headlands.back()};
        lastProblems.push_back(p);
    }
    // A headland the user fixed and that is refused: which one would do.
    addLeastHeadland(lastProblems, field, machine, settings);
    // And one that keeps the machine inside a hard boundary (not again for the widths that search tries).
    if (!options.anyDirection)
        addLeastWidthInside(lastProblems, field, machine, settings);
    return lastProblems;
}

} // namespace furrow

namespace furrow {

double planTimeLowerBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction)
{
    if (!field.obstacles.empty() || hasErrors(validate(field)) || !convexField(validate(field))
        || hasErrors(validate(machine)) || hasErrors(validate(settings, &field)))
        return std::numeric_limits<double>::infinity();
    const std::vector<double> headlands = headlandsToTry(field, machine, settings);
    if (headlands.empty())
        return std::numeric_limits<double>::infinity();
    const Prepared prepared = prepare(field, settings);
    TimeBound bound(machine, settings, prepared, headlands.front());
    return bound.at(prepared.frame.mirrored ? -direction : direction);
}

double planTimeQuickBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction)
{
    if (!field.obstacles.empty() || hasErrors(validate(field)) || !convexField(validate(field))
        || hasErrors(validate(machine)) || hasErrors(validate(settings, &field)))
        return std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> headlands = headlandsToTry(field, machine, settings);
    if (headlands.empty())
        return std::numeric_limits<double>::quiet_NaN();
    const Prepared prepared = prepare(field, settings);
    TimeBound bound(machine, settings, prepared, headlands.front());
    return bound.quick(prepared.frame.mirrored ? -direction : direction);
}

} // namespace furrow
