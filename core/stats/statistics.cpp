// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/statistics.h"

#include "geometry/decomposition.h"
#include "stats/coverage.h"
#include "stats/objective.h"
#include "stats/envelope.h"
#include "stats/timeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace furrow {

namespace {

bool contains(const std::vector<Vec2> &convex, const Vec2 &p)
{
    // Either orientation: p is inside when it is on the same side of every edge.
    int sign = 0;
    for (std::size_t i = 0; i < convex.size(); ++i) {
        const double c = cross(convex[(i + 1) % convex.size()] - convex[i], p - convex[i]);
        const int s = c > 1e-9 ? 1 : (c < -1e-9 ? -1 : 0);
        if (s == 0)
            continue;
        if (sign != 0 && s != sign)
            return false;
        sign = s;
    }
    return convex.size() >= 3;
}

// The mean of a gap's corners: where its reason is looked up.
Vec2 centreOf(const std::vector<Vec2> &polygon)
{
    Vec2 centre(0.0, 0.0);
    for (const Vec2 &v : polygon)
        centre += v;
    return centre / double(std::max<std::size_t>(1, polygon.size()));
}

// The reason for a gap: a region the planner said it leaves (rule 7), or the corner turn
// nearest to it when the gap lies within that corner's reach.
UnworkedArea::Reason reasonFor(const Plan &plan, const std::vector<UnworkedArea> &expected, const Gap &gap)
{
    const Vec2 centre = centreOf(gap.polygon);
    for (const UnworkedArea &area : expected)
        if (contains(area.polygon, centre))
            return area.reason;
    const double w = plan.machine.implementWidth;
    const double r = plan.machine.turningRadius;
    const PlanTurn *nearest = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const PlanTurn &turn : plan.turns) {
        if (turn.loop < 0)
            continue;
        // The tip of a sharp field corner lies (w/2) / cos(phi/2) beyond the loop's corner;
        // an L turn or a corner cut leaves the edges as far back as the turn is long, and a
        // keyhole (a trailed unit's outermost corner) runs as far on and back.
        const bool reachesFar = turn.type == TurnType::L || turn.type == TurnType::Keyhole;
        const double reach = r + w + 0.5 * w / std::max(std::cos(0.5 * turn.angle), 1e-3)
            + (reachesFar ? turn.length : 0.0);
        const double distance = (turn.at - centre).norm();
        if (distance < reach && distance < best) {
            best = distance;
            nearest = &turn;
        }
    }
    if (!nearest)
        return UnworkedArea::Reason::Unexplained;
    switch (nearest->type) {
    case TurnType::L: return UnworkedArea::Reason::LTurnCorner;
    case TurnType::OuterCorner:
    case TurnType::Keyhole: return UnworkedArea::Reason::CornerTip;
    default: return UnworkedArea::Reason::CornerSliver;
    }
}

// Whether a gap reaches a corner of one of the plan's cells, of the field or of an
// obstacle's margin (holds it, or passes within a few centimetres): the tip the cell's
// loops or the headland's rounded rounds leave there.
bool atCellCorner(const Plan &plan, const Gap &gap)
{
    constexpr double kAtCorner = 0.05; // [m]
    const std::vector<Vec2> &ring = gap.polygon;
    std::vector<const std::vector<Vec2> *> rings {&plan.field.boundary};
    for (const PlanCell &cell : plan.cells)
        rings.push_back(&cell.polygon);
    std::vector<std::vector<Vec2>> margins;
    for (const Obstacle &obstacle : plan.field.obstacles)
        margins.push_back(grownObstacle(obstacle));
    for (const std::vector<Vec2> &margin : margins)
        rings.push_back(&margin);
    for (const std::vector<Vec2> *corners : rings)
        for (const Vec2 &corner : *corners) {
            if (insideRing(ring, corner) || distanceToRing(ring, corner) < kAtCorner)
                return true;
        }
    return false;
}

// Whether a gap lies where a trailed implement worked off the tractor's line: its centroid,
// or most of its corners (a sliver's tail runs on past where the offset drops to 1 cm).
bool besideOffTrack(const Coverage &coverage, const Gap &gap)
{
    if (coverage.offTrack.empty() || gap.polygon.empty())
        return false;
    // Only the outlines whose bounding boxes meet the gap's (a big field has thousands).
    auto boxOf = [](const std::vector<Vec2> &points) {
        Vec2 low = points.front(), high = points.front();
        for (const Vec2 &p : points) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
        return std::pair {low, high};
    };
    const auto [gapLow, gapHigh] = boxOf(gap.polygon);
    std::vector<const std::vector<Vec2> *> near;
    for (const std::vector<Vec2> &outline : coverage.offTrack) {
        if (outline.empty())
            continue;
        const auto [low, high] = boxOf(outline);
        if ((low.array() <= gapHigh.array()).all() && (gapLow.array() <= high.array()).all())
            near.push_back(&outline);
    }
    auto inside = [&](const Vec2 &p) {
        for (const std::vector<Vec2> *outline : near)
            if (contains(*outline, p))
                return true;
        return false;
    };
    if (inside(gap.centroid))
        return true;
    std::size_t corners = 0;
    for (const Vec2 &corner : gap.polygon)
        corners += inside(corner) ? 1 : 0;
    return 2 * corners > gap.polygon.size();
}

} // namespace

std::vector<KeptRing> keptRings(const Field &field)
{
    std::vector<KeptRing> rings {KeptRing {field.boundary, true, 0.0}};
    for (const Obstacle &obstacle : field.obstacles)
        rings.push_back(KeptRing {obstacle.ring, false, obstacle.margin});
    return rings;
}

namespace {

// setBoundaryClearance, with the trailed implement's track of the plan's path when the caller
// has it (`track`; a plan on cells measures against its rings with its own).
void setClearance(Plan &plan, bool trailedTrack, const std::vector<ImplementPose> *track)
{
    const BoundaryClearance nearest = [&] {
        // A field planned on cells need not be convex and has obstacles: against every ring.
        if (!plan.cells.empty())
            return ringsClearance(keptRings(plan.field), plan.machine, plan.pieces, trailedTrack);
        std::vector<Vec2> boundary = plan.field.boundary;
        if (plan.field.orientation() == Orientation::Clockwise)
            std::reverse(boundary.begin(), boundary.end());
        const ConvexPolygon field = makeConvexPolygon(boundary);
        if (!trailedTrack)
            return rigidBoundaryClearance(field, plan.machine, plan.pieces);
        return track ? boundaryClearance(field, plan.machine, plan.pieces, *track)
                     : boundaryClearance(field, plan.machine, plan.pieces);
    }();
    PlanStatistics &stats = plan.statistics;
    stats.boundaryClearance = nearest.piece >= 0 ? nearest.clearance : 0.0;
    stats.boundaryExcursion = nearest.excursion();
    stats.excursionPiece = nearest.piece;
    stats.excursionAt = nearest.point;
    stats.excursionByImplement = nearest.part == BoundaryClearance::Part::Implement;
    stats.excursionTurn = -1;
    if (nearest.piece >= 0) {
        const PathPiece &piece = plan.pieces[std::size_t(nearest.piece)];
        if (piece.kind == PieceKind::Turn && piece.group >= 0)
            stats.excursionTurn = piece.group;
    }
}

} // namespace

void setBoundaryClearance(Plan &plan, bool trailedTrack) { setClearance(plan, trailedTrack, nullptr); }

void finishPlan(Plan &plan, bool coverage, bool clearance, bool keepExpected)
{
    plan.statistics = computeStatistics(plan, false);
    // A trailed implement's track, where both the clearance and the coverage of a convex
    // field's plan read it: computed once (it is most of a large trailed plan's time).
    const bool trailed = plan.machine.hitch == Hitch::Trailed && plan.machine.kinematicLength > 0.0;
    const bool measureClearance = clearance || plan.settings.boundary == BoundaryKind::Hard;
    std::optional<std::vector<ImplementPose>> track;
    if (trailed && coverage && measureClearance && plan.cells.empty())
        track = trailedImplementTrack(plan.machine, plan.pieces);
    // The trailed implement's track only where it is wanted: the plan shown, or a hard
    // boundary (the plans a search compares skip it, also where it weighs their coverage).
    if (measureClearance)
        setClearance(plan, coverage || plan.settings.boundary == BoundaryKind::Hard, track ? &*track : nullptr);
    const std::vector<UnworkedArea> expected = std::move(plan.unworked);
    plan.unworked.clear();
    if (!coverage) {
        if (keepExpected)
            plan.unworked = expected;
        return;
    }
    const Machine &m = plan.machine;
    std::vector<std::vector<Vec2>> holes;
    std::vector<std::vector<Vec2>> margins; // each obstacle grown by its margin
    for (const Obstacle &obstacle : plan.field.obstacles) {
        holes.push_back(obstacle.ring);
        margins.push_back(grownObstacle(obstacle));
    }
    const Coverage c = [&] {
        if (track)
            return computeTrailedCoverage(plan.field.boundary, holes, *track, m);
        return holes.empty() ? computeCoverage(plan.field.boundary, plan.pieces, m)
                             : computeCoverage(plan.field.boundary, holes, plan.pieces, m);
    }();
    PlanStatistics &stats = plan.statistics;
    stats.workedArea = c.workedArea;
    stats.doubleWorkedArea = c.doubleWorkedArea;
    stats.coverageRatio = stats.fieldArea > 0.0 ? c.workedArea / stats.fieldArea : 0.0;
    stats.unworkedArea = c.unworkedArea;
    // The reason of a gap by where it lies: in an expected part, an obstacle's margin, by
    // the turns near it, or beside a trailed implement working off the tractor's line.
    const auto reasonOf = [&](const Gap &gap) {
        UnworkedArea::Reason reason = reasonFor(plan, expected, gap);
        // Land within an obstacle's margin is kept clear of the machine (issue 11).
        if (reason == UnworkedArea::Reason::Unexplained
            && std::any_of(margins.begin(), margins.end(), [&](const std::vector<Vec2> &ring) { return insideRing(ring, gap.centroid); }))
            reason = UnworkedArea::Reason::ObstacleMargin;
        if (reason == UnworkedArea::Reason::Unexplained && besideOffTrack(c, gap))
            reason = UnworkedArea::Reason::ImplementOffTrack;
        return reason;
    };
    const auto book = [&](const Gap &gap, UnworkedArea::Reason reason) {
        UnworkedArea area;
        area.reason = reason;
        area.polygon = gap.polygon;
        area.area = gap.area;
        if (area.reason != UnworkedArea::Reason::Unexplained)
            stats.unworkedExplained += area.area;
        plan.unworked.push_back(std::move(area));
    };
    // A plan on cells: a gap may join several parts (a cell left unplanned, an obstacle's
    // margin, a cell's strip past its last pass); each share is booked with its part's
    // reason, the rest by where it lies. It stays one place to come back to.
    std::vector<std::vector<Vec2>> parts;
    std::vector<UnworkedArea::Reason> partReasons;
    if (!plan.cells.empty()) {
        for (const UnworkedArea &part : expected) {
            parts.push_back(part.polygon);
            partReasons.push_back(part.reason);
        }
        for (const std::vector<Vec2> &ring : margins) {
            parts.push_back(ring);
            partReasons.push_back(UnworkedArea::Reason::ObstacleMargin);
        }
    }
    for (const Gap &gap : c.gaps) {
        const UnworkedArea::Reason whole = reasonOf(gap);
        if (parts.empty() || whole != UnworkedArea::Reason::Unexplained) {
            book(gap, whole);
            continue;
        }
        const std::vector<GapPart> shares = splitGap(gap, parts);
        if (shares.empty()) {
            book(gap, whole);
            continue;
        }
        for (const GapPart &share : shares) {
            UnworkedArea::Reason reason = share.label >= 0 ? partReasons[std::size_t(share.label)] : reasonOf(share.gap);
            // At a cell's corner: its tip, which the cell's loops do not reach (a cut meets
            // the field's edge at any angle, so a cell's corners may be sharp).
            if (reason == UnworkedArea::Reason::Unexplained && atCellCorner(plan, share.gap))
                reason = UnworkedArea::Reason::CornerTip;
            book(share.gap, reason);
        }
    }
    stats.unworkedPlaces = int(c.gaps.size());
    stats.cleanupTime = cleanupTime(stats.unworkedArea, stats.unworkedPlaces, m);
    stats.objective = stats.totalTime + stats.cleanupTime;
}

PlanStatistics computeStatistics(const Plan &plan, bool coverage)
{
    PlanStatistics stats;
    const Machine &m = plan.machine;
    stats.fieldArea = plan.field.netArea(); // the obstacles are no land to work (area() without them)
    stats.passes = int(plan.passes.size());
    stats.loops = int(plan.loops.size());
    // The playback's timeline: one booking of every piece's time and of the gear shifts.
    const Timeline timeline(plan.pieces, m);
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const PathPiece &piece = plan.pieces[i];
        const double time = timeline.entries()[i].duration;
        if (piece.speed == SpeedClass::Working) {
            stats.netLength += piece.length;
            stats.netTime += time;
        } else {
            stats.turningLength += piece.length;
            stats.turningTime += time;
        }
        if (piece.gear == Gear::Reverse)
            stats.reverseLength += piece.length;
    }
    stats.gearShifts = timeline.gearShifts();
    for (const Timeline::Entry &entry : timeline.entries())
        stats.turningTime += entry.shift;
    stats.totalTime = stats.netTime + stats.turningTime;
    stats.efficiency = stats.totalTime > 0.0 ? stats.netTime / stats.totalTime : 0.0;
    stats.objective = stats.totalTime; // without coverage the clean-up is not known
    for (const PlanTurn &turn : plan.turns)
        ++stats.turns[name(turn.type)];
    for (const PlanCell &cell : plan.cells)
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i) {
            stats.cellTransitLength += plan.pieces[std::size_t(i)].length;
            stats.cellTransitTime += timeline.entries()[std::size_t(i)].duration + timeline.entries()[std::size_t(i)].shift;
        }
    if (coverage) {
        std::vector<std::vector<Vec2>> holes;
        for (const Obstacle &obstacle : plan.field.obstacles)
            holes.push_back(obstacle.ring);
        setCoverageFigures(stats, holes.empty() ? computeCoverage(plan.field.boundary, plan.pieces, m)
                                                : computeCoverage(plan.field.boundary, holes, plan.pieces, m), m);
    }
    return stats;
}

} // namespace furrow
