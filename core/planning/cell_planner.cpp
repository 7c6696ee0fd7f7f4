// SPDX-License-Identifier: GPL-3.0-or-later
// Planning on convex cells (issue 11). Each cell is planned as a convex field of its own,
// with its own headland around it, by planField: Shieh's methods unchanged, and every cell's
// pass ends on the field's or an obstacle's boundary, since the cells are cut along the
// passes. This first design works the land along the cuts twice (both cells' headlands run
// along them); a later step would drop the headland loops on the cut sides and let one
// cell's passes run on into the next's (Fields2Cover's route planner joins swaths across
// cells so), and weigh one direction per cell.
#include "planning/cell_planner.h"

#include "geometry/decomposition.h"
#include "geometry/dubins.h"
#include "model/timing.h"
#include "stats/objective.h"
#include "stats/statistics.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/linestring.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <queue>

namespace furrow::planning {

namespace {

namespace bg = boost::geometry;
using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;
using Line = bg::model::linestring<Point>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// A cell smaller than the implement's width squared this many times is not planned. [B^2]
constexpr double kSmallestCellInWidths = 4.0;
// The transits' corners keep this share of the machine's half width from the field's edge
// and the obstacles' margins; the lines between them at least a quarter of the implement. [-]
constexpr double kSightInset = 0.25; // [implement widths]
// `auto` weighs the directions of this many of the boundary's longest edges.
constexpr std::size_t kDirectionsWeighed = 6;
// Directions closer than this are one. [rad]
constexpr double kSameDirection = kPi / 180.0;
// A transit that keeps the machine's outline clear is searched first; else one that gets it
// at most this much further past (warned). [m]
constexpr double kTransitSlack[] = {0.25, 0.5, 1.0, 2.0};
// 2-opt stops after this many sweeps (each O(n^3)) on many cells.
constexpr int kMostTwoOptSweeps = 50;

MultiPolygon multiPolygonOf(const std::vector<RegionPart> &region)
{
    MultiPolygon out;
    for (const RegionPart &part : region) {
        Polygon polygon;
        for (const Vec2 &p : part.outer)
            bg::append(polygon.outer(), Point(p.x(), p.y()));
        bg::append(polygon.outer(), Point(part.outer.front().x(), part.outer.front().y()));
        for (const std::vector<Vec2> &hole : part.holes) {
            polygon.inners().emplace_back();
            for (const Vec2 &p : hole)
                bg::append(polygon.inners().back(), Point(p.x(), p.y()));
            bg::append(polygon.inners().back(), Point(hole.front().x(), hole.front().y()));
        }
        bg::correct(polygon);
        out.push_back(std::move(polygon));
    }
    return out;
}

MultiPolygon shrunk(const MultiPolygon &region, double distance)
{
    MultiPolygon out;
    bg::buffer(region, out, bg::strategy::buffer::distance_symmetric<double>(-distance),
               bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(),
               bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
    return out;
}

// The shortest ways between points of the field that keep clear of its edge and of the
// obstacles: a visibility graph over the corners where such a way can bend (the region's
// reflex corners, moved in by `inset`: the machine's reach, so that it turns there clear of
// the corner, or where that closes a passage its half width).
class TransitGraph {
public:
    TransitGraph(const std::vector<RegionPart> &region, const Machine &machine, double inset)
        : region_(multiPolygonOf(region))
    {
        sight_ = shrunk(region_, kSightInset * machine.implementWidth);
        const MultiPolygon corners = shrunk(region_, inset);
        // A way bends only at a corner that juts into the free space: reflex seen from inside.
        const auto addReflex = [&](const auto &ring) {
            const std::size_t n = ring.size() > 0 ? ring.size() - 1 : 0; // closed
            for (std::size_t i = 0; i < n; ++i) {
                const Point &a = ring[(i + n - 1) % n];
                const Point &b = ring[i];
                const Point &c = ring[(i + 1) % n];
                const double turn = (b.x() - a.x()) * (c.y() - b.y()) - (b.y() - a.y()) * (c.x() - b.x());
                // Boost's rings: outer clockwise, holes counter-clockwise; on either a corner
                // reflex as seen from inside the region turns left.
                if (turn > 0.0)
                    nodes_.emplace_back(b.x(), b.y());
            }
        };
        for (const Polygon &polygon : corners) {
            addReflex(polygon.outer());
            for (const auto &inner : polygon.inners())
                addReflex(inner);
        }
        const std::size_t n = nodes_.size();
        distance_.assign(n, std::vector<double>(n, kInfinity));
        for (std::size_t i = 0; i < n; ++i) {
            distance_[i][i] = 0.0;
            for (std::size_t j = i + 1; j < n; ++j)
                if (visible(nodes_[i], nodes_[j]))
                    distance_[i][j] = distance_[j][i] = (nodes_[i] - nodes_[j]).norm();
        }
        // Floyd-Warshall, with the next node on each way kept to read the way back.
        next_.assign(n, std::vector<int>(n, -1));
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
                if (std::isfinite(distance_[i][j]))
                    next_[i][j] = int(j);
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t i = 0; i < n; ++i)
                for (std::size_t j = 0; j < n; ++j)
                    if (distance_[i][k] + distance_[k][j] < distance_[i][j]) {
                        distance_[i][j] = distance_[i][k] + distance_[k][j];
                        next_[i][j] = next_[i][k];
                    }
    }

    // Whether the straight line between two points keeps clear; a line that starts or ends
    // nearer the edge than the sight region allows is tried in the whole region.
    bool visible(const Vec2 &a, const Vec2 &b) const
    {
        Line line;
        line.emplace_back(a.x(), a.y());
        line.emplace_back(b.x(), b.y());
        if (bg::covered_by(line, sight_))
            return true;
        const bool endsNearEdge = !bg::covered_by(Point(a.x(), a.y()), sight_) || !bg::covered_by(Point(b.x(), b.y()), sight_);
        return endsNearEdge && bg::covered_by(line, region_);
    }

    // Whether a transit may pass p: in the field and clear of the grown obstacles.
    bool inside(const Vec2 &p) const { return bg::covered_by(Point(p.x(), p.y()), region_); }

    // Whether a piece's path lies in the field and clear of the grown obstacles: a straight
    // whole, an arc by chords within a centimetre of it (a path that grazes the boundary is
    // not missed between samples).
    bool inside(const PathPiece &piece) const
    {
        constexpr double kChordError = 0.01; // [m]
        if (piece.length <= 0.0)
            return inside(piece.start);
        int steps = 1;
        if (piece.isArc()) {
            const double radius = 1.0 / std::abs(piece.curvature);
            const double step = 2.0 * std::acos(std::max(0.0, 1.0 - kChordError / radius));
            steps = std::max(1, int(std::ceil(std::abs(piece.sweep()) / std::max(step, 1e-3))));
        }
        Line line;
        for (int k = 0; k <= steps; ++k) {
            const Vec2 p = piece.pointAt(piece.length * k / steps);
            line.emplace_back(p.x(), p.y());
        }
        return bg::covered_by(line, region_);
    }

    // The corners the nodes each end sees, with their distance.
    std::vector<std::pair<int, double>> seenFrom(const Vec2 &p) const
    {
        std::vector<std::pair<int, double>> seen;
        for (std::size_t i = 0; i < nodes_.size(); ++i)
            if (visible(p, nodes_[i]))
                seen.emplace_back(int(i), (p - nodes_[i]).norm());
        return seen;
    }

    // The shortest way from a to b (both ends included), or nothing if none keeps clear.
    std::optional<std::vector<Vec2>> way(const Vec2 &a, const Vec2 &b) const
    {
        if (visible(a, b))
            return std::vector<Vec2> {a, b};
        const auto fromA = seenFrom(a);
        const auto toB = seenFrom(b);
        double best = kInfinity;
        int first = -1, last = -1;
        for (const auto &[i, da] : fromA)
            for (const auto &[j, db] : toB)
                if (da + distance_[std::size_t(i)][std::size_t(j)] + db < best) {
                    best = da + distance_[std::size_t(i)][std::size_t(j)] + db;
                    first = i;
                    last = j;
                }
        if (first < 0)
            return std::nullopt;
        std::vector<Vec2> points {a};
        for (int k = first; k != last; k = next_[std::size_t(k)][std::size_t(last)])
            points.push_back(nodes_[std::size_t(k)]);
        points.push_back(nodes_[std::size_t(last)]);
        points.push_back(b);
        return points;
    }

    // The length of way(a, b), with the sight lists of a and b given. [m]
    double length(const Vec2 &a, const std::vector<std::pair<int, double>> &fromA, const Vec2 &b,
                  const std::vector<std::pair<int, double>> &toB) const
    {
        if (visible(a, b))
            return (a - b).norm();
        double best = kInfinity;
        for (const auto &[i, da] : fromA)
            for (const auto &[j, db] : toB)
                best = std::min(best, da + distance_[std::size_t(i)][std::size_t(j)] + db);
        return best;
    }

private:
    MultiPolygon region_; ///< the field less the grown obstacles
    MultiPolygon sight_;  ///< the region shrunk a little: where transit lines run
    std::vector<Vec2> nodes_;
    std::vector<std::vector<double>> distance_;
    std::vector<std::vector<int>> next_;
};

// The least clearance [m] of the machine at rest at a pose from the rings.
double poseClearance(const RingsClearance &rings, const Vec2 &at, double heading)
{
    PathPiece rest;
    rest.start = at;
    rest.heading = heading;
    rest.kind = PieceKind::Transit;
    const BoundaryClearance c = rings({rest}, true);
    return c.piece >= 0 ? c.clearance : kInfinity;
}

// What a transit must keep: its reference point in the field and clear of the grown obstacles
// (the graph's region), and the machine's whole outline inside the field and outside every
// obstacle's margin, each at least as well as the poses it joins already keep it (a cell's
// path on a soft boundary may end with the tractor's nose over the edge). With `fieldSoft`
// the outline may cross the field's boundary, never an obstacle's margin.
struct TransitRule {
    const TransitGraph &graph;
    const RingsClearance &fieldRing; ///< the field's boundary
    const RingsClearance &obstacles; ///< the obstacles' rings with their margins (none: empty)
    const Machine &machine;
    double fieldAtEnds {0.0};     // [m] the least of 0 and the poses' clearance from the field's edge
    double obstaclesAtEnds {0.0}; // [m] the same from the obstacles' margins
    bool fieldSoft {false};
    double slack {0.0}; // [m] how far the outline may get past what it must keep (a last resort, warned)
};

// A transit along the way's corners: the shortest forward Dubins path from each corner to the
// next that keeps to the rule, the heading at a corner the incoming line's (the turn then
// swings out past the corner, away from what the way bends round), else the bisector's or the
// outgoing line's. A cell's path may end driven into a corner and the next start backed into
// one (Shieh's loops start so): the transit may first back out straight and may arrive ahead
// of the start and back onto it, by up to two turning radii. Nothing when no such transit is
// found.
std::optional<std::vector<PathPiece>> driveWay(const TransitRule &rule, const std::vector<Vec2> &way, double fromHeading,
                                               double toHeading)
{
    const TransitGraph &graph = rule.graph;
    const double radius = rule.machine.turningRadius;
    constexpr double kClearanceTolerance = 1e-3; // [m]
    const double leastFromField = rule.fieldAtEnds - kClearanceTolerance - rule.slack;
    const double leastFromObstacles = rule.obstaclesAtEnds - kClearanceTolerance - rule.slack;
    // The reference points first (cheap), then the outline over the pieces so far: a step is
    // weighed with the pieces before it, where a trailed implement still swings in.
    std::vector<PathPiece> before;
    const auto keepsInside = [&](const std::vector<PathPiece> &pieces) {
        for (const PathPiece &piece : pieces)
            if (!graph.inside(piece))
                return false;
        std::vector<PathPiece> all = before;
        all.insert(all.end(), pieces.begin(), pieces.end());
        const BoundaryClearance nearObstacle = rule.obstacles(all, true);
        if (nearObstacle.piece >= 0 && nearObstacle.clearance < leastFromObstacles)
            return false;
        if (rule.fieldSoft)
            return true;
        const BoundaryClearance nearEdge = rule.fieldRing(all, true);
        return nearEdge.piece < 0 || nearEdge.clearance >= leastFromField;
    };
    const auto reverseStraight = [](const Vec2 &from, double heading, double length) {
        PathPiece piece;
        piece.start = from;
        piece.heading = heading;
        piece.length = length;
        piece.gear = Gear::Reverse;
        piece.kind = PieceKind::Transit;
        piece.speed = SpeedClass::Reverse;
        return piece;
    };
    for (double back : {0.0, radius, 2.0 * radius, 3.0 * radius, 4.0 * radius}) {
        for (double ahead : {0.0, radius, 2.0 * radius, 3.0 * radius, 4.0 * radius}) {
            std::vector<PathPiece> out;
            before.clear();
            Vec2 at = way.front();
            double heading = fromHeading;
            if (back > 0.0) {
                out.push_back(reverseStraight(at, heading, back));
                if (!keepsInside(out))
                    break; // backing further leaves the field too
                at = out.back().end();
                before = out;
            }
            // The last corner: the start itself, or the point ahead of it to back from.
            std::vector<Vec2> corners(way.begin() + 1, way.end());
            const Vec2 start = corners.back();
            corners.back() = start + ahead * unitVector(toHeading);
            bool driven = true;
            for (std::size_t k = 0; k < corners.size() && driven; ++k) {
                std::vector<double> headings;
                if (k + 1 == corners.size()) {
                    headings.push_back(toHeading);
                } else {
                    const Vec2 in = corners[k] - (k == 0 ? at : corners[k - 1]);
                    const Vec2 outgoing = corners[k + 1] - corners[k];
                    const double a = std::atan2(in.y(), in.x());
                    const double b = std::atan2(outgoing.y(), outgoing.x());
                    headings = {a, a + 0.5 * wrapAngle(b - a), b};
                }
                std::optional<std::vector<PathPiece>> step;
                for (double h : headings) {
                    step = shortestDubins(at, heading, corners[k], h, radius, PieceKind::Transit, SpeedClass::Curve,
                                          SpeedClass::Straight, keepsInside);
                    if (step) {
                        heading = h;
                        break;
                    }
                }
                if (!step) {
                    driven = false;
                    break;
                }
                out.insert(out.end(), step->begin(), step->end());
                before = out;
                at = corners[k];
            }
            if (!driven)
                continue;
            if (ahead > 0.0) {
                const std::vector<PathPiece> onto {reverseStraight(at, toHeading, ahead)};
                if (!keepsInside(onto))
                    continue;
                out.push_back(onto.front());
            }
            return out;
        }
    }
    return std::nullopt;
}

// The same without the region's test: the shortest Dubins path from pose to pose, for a way
// that keeps no clear path (reported).
std::vector<PathPiece> directMove(const Vec2 &from, double fromHeading, const Vec2 &to, double toHeading, double radius)
{
    auto move = shortestDubins(from, fromHeading, to, toHeading, radius, PieceKind::Transit, SpeedClass::Curve,
                               SpeedClass::Straight, [](const std::vector<PathPiece> &) { return true; });
    return move ? *move : std::vector<PathPiece> {};
}

struct CellPlan {
    std::vector<Vec2> polygon;
    std::optional<Plan> plan;
    Problems problems; ///< why it was not planned
};

// The direction [rad, in [0, pi)] of the edge from vertex i.
double edgeDirection(const std::vector<Vec2> &ring, std::size_t i)
{
    const Vec2 d = ring[(i + 1) % ring.size()] - ring[i];
    double angle = std::fmod(std::atan2(d.y(), d.x()), kPi);
    return angle < 0.0 ? angle + kPi : angle;
}

// Whether two directions [rad] are one, taken modulo pi.
bool sameDirection(double a, double b)
{
    const double apart = std::abs(std::fmod(a - b, kPi));
    return std::min(apart, kPi - apart) < kSameDirection;
}

// The directions of a ring's longest edges, kDirectionsWeighed at most, none twice.
std::vector<double> longestEdgeDirections(const std::vector<Vec2> &ring)
{
    std::vector<std::size_t> edges(ring.size());
    std::iota(edges.begin(), edges.end(), std::size_t(0));
    std::sort(edges.begin(), edges.end(), [&](std::size_t a, std::size_t b) {
        return (ring[(a + 1) % ring.size()] - ring[a]).norm() > (ring[(b + 1) % ring.size()] - ring[b]).norm();
    });
    std::vector<double> directions;
    for (std::size_t edge : edges) {
        const double d = edgeDirection(ring, edge);
        if (std::none_of(directions.begin(), directions.end(), [d](double o) { return sameDirection(d, o); }))
            directions.push_back(d);
        if (directions.size() == kDirectionsWeighed)
            break;
    }
    return directions;
}

// Whether a work piece of a cell's plan is one of its passes (else a loop's edge): the pass of
// its group runs along it.
bool onPass(const PathPiece &piece, const Plan &plan)
{
    if (piece.isArc() || piece.group < 0 || std::size_t(piece.group) >= plan.passes.size())
        return false;
    const PlanPass &pass = plan.passes[std::size_t(piece.group)];
    const Vec2 along = pass.end - pass.start;
    if (along.norm() < 1e-9)
        return false;
    const Vec2 u = along.normalized();
    constexpr double kOnLine = 1e-6; // [m]
    return std::abs(cross(u, piece.start - pass.start)) < kOnLine && std::abs(cross(u, piece.end() - pass.start)) < kOnLine;
}

// Whether a cell has a corner on a grown obstacle's ring (its sides there run along it).
bool besideObstacle(const std::vector<Vec2> &cell, const std::vector<std::vector<Vec2>> &grown)
{
    constexpr double kOnRing = 1e-3; // [m] Boost's difference puts the region's corners this near
    for (const std::vector<Vec2> &ring : grown)
        for (const Vec2 &corner : cell)
            if (distanceToRing(ring, corner) < kOnRing)
                return true;
    return false;
}

// One plan of the field's cells at one direction [rad, field's plane].
Expected<Plan, Problems> planAtDirection(const Field &field, const Machine &machine, const PlanSettings &settings,
                                         const PlanOptions &options, double direction)
{
    const std::vector<RegionPart> region = workableRegion(field);
    const std::vector<std::vector<Vec2>> polygons = convexCells(region, direction);
    PlanSettings cellSettings = settings;
    cellSettings.direction.mode = DrivingDirection::Mode::Angle;
    cellSettings.direction.angle = direction;
    cellSettings.startNode = 1;
    PlanOptions cellOptions;
    cellOptions.coverage = false;
    cellOptions.clearance = false;
    cellOptions.explain = options.explain;
    cellOptions.keepExpectedUnworked = true;
    // A cell's own direction is weighed as `auto` weighs it on a convex field: with the land
    // it leaves.
    cellOptions.weighUnworkedLand = false;

    std::vector<std::vector<Vec2>> grown;
    for (const Obstacle &obstacle : field.obstacles)
        grown.push_back(grownObstacle(obstacle));
    std::vector<CellPlan> cells;
    Problems firstRefusal;
    const double smallest = kSmallestCellInWidths * machine.implementWidth * machine.implementWidth; // [m2]
    // A cell planned at a direction: beside an obstacle with a hard edge (an obstacle is no
    // passable edge, so the margin holds) where it plans so, else as the user chose; a fixed
    // headland or band too wide for the cell its automatic one (PlanCell::headlandWidth); a
    // return-plowed strip too narrow for its pass-end turns the continuous method's loops all
    // the way in (rule 6), which need no room for pass-end turns (PlanCell::method).
    const auto planCell = [&](const Field &cellField, bool nearObstacle, double at, const PlanOptions &with) {
        PlanSettings base = cellSettings;
        base.direction.angle = at;
        PlanSettings ownSettings = base;
        if (nearObstacle)
            ownSettings.boundary = BoundaryKind::Hard;
        auto planned = planField(cellField, machine, ownSettings, with);
        if (!planned.ok() && ownSettings.boundary != settings.boundary)
            planned = planField(cellField, machine, base, with);
        const bool fixedWidth = settings.method == Method::Return ? settings.headlandWidth.has_value()
                                                                   : settings.bandWidth.has_value();
        if (!planned.ok() && fixedWidth) {
            PlanSettings automatic = base;
            automatic.headlandWidth.reset();
            automatic.bandWidth.reset();
            auto retried = planField(cellField, machine, automatic, with);
            if (retried.ok())
                planned = std::move(retried);
        }
        if (!planned.ok() && settings.method == Method::Return) {
            PlanSettings loops = base;
            loops.method = Method::Continuous;
            loops.bandWidth.reset();
            loops.headlandWidth.reset();
            auto retried = planField(cellField, machine, loops, with);
            if (retried.ok())
                planned = std::move(retried);
        }
        return planned;
    };
    for (std::size_t c = 0; c < polygons.size(); ++c) {
        CellPlan cell;
        cell.polygon = polygons[c];
        Field cellField;
        cellField.name = field.name;
        // Corners closer than validate() tells apart are one (slivers of the cuts).
        for (const Vec2 &p : polygons[c])
            if (cellField.boundary.empty() || (p - cellField.boundary.back()).norm() >= 2.0 * kVertexTolerance)
                cellField.boundary.push_back(p);
        while (cellField.boundary.size() > 1 && (cellField.boundary.back() - cellField.boundary.front()).norm() < 2.0 * kVertexTolerance)
            cellField.boundary.pop_back();
        // A cell the convex planner takes: well formed and convex to validate()'s tolerance
        // (never planned on cells again).
        const Problems shape = validate(cellField);
        const bool convex = std::none_of(shape.begin(), shape.end(), [](const Problem &p) { return p.code == ProblemCode::FieldNotConvex; });
        if (!hasErrors(shape) && convex && cellField.area() >= smallest) {
            // One direction per cell: the directions of the cell's longest edges and the
            // field's, each planned without explanations; the least time and time to work
            // what it expects to leave wins (an `auto` of its own would search each cell as a
            // whole field is searched, and a cell with a hard edge exhaustively).
            std::vector<double> directions {direction};
            if (settings.cellDirections == CellDirections::PerCell)
                for (double d : longestEdgeDirections(cellField.boundary))
                    if (!sameDirection(d, direction))
                        directions.push_back(d);
            const bool nearObstacle = besideObstacle(cellField.boundary, grown);
            PlanOptions quick = cellOptions;
            quick.explain = false;
            std::optional<Expected<Plan, Problems>> best;
            double bestObjective = kInfinity;
            for (double d : directions) {
                auto tried = planCell(cellField, nearObstacle, d, directions.size() > 1 ? quick : cellOptions);
                if (!tried.ok()) {
                    if (!best)
                        best = std::move(tried);
                    continue;
                }
                double left = 0.0;
                for (const UnworkedArea &area : tried.value().unworked)
                    left += area.area;
                const double objective = tried.value().statistics.totalTime + cleanupTime(left, int(tried.value().unworked.size()), machine);
                if (objective < bestObjective) {
                    bestObjective = objective;
                    best = std::move(tried);
                }
            }
            Expected<Plan, Problems> planned = std::move(*best);
            if (directions.size() > 1 && planned.ok() && cellOptions.explain)
                planned = planCell(cellField, nearObstacle, planned.value().direction, cellOptions);
            if (planned.ok() && !planned.value().pieces.empty())
                cell.plan = std::move(planned).value();
            else if (!planned.ok())
                cell.problems = planned.error();
        }
        if (!cell.plan && firstRefusal.empty() && !cell.problems.empty())
            firstRefusal = cell.problems;
        cells.push_back(std::move(cell));
    }
    std::vector<int> planned;
    for (std::size_t c = 0; c < cells.size(); ++c)
        if (cells[c].plan)
            planned.push_back(int(c));
    if (planned.empty()) {
        if (firstRefusal.empty()) {
            Problem p {ProblemCode::PlanHeadlandTooWide};
            p.subject = settings.method == Method::Return ? "headland_width_m" : "band_width_m";
            p.values = {settings.method == Method::Return ? settings.headlandWidth.value_or(machine.implementWidth)
                                                          : settings.bandWidth.value_or(0.0)};
            firstRefusal.push_back(p);
        }
        return firstRefusal;
    }

    // The cells' order: the least transit between one cell's end and the next's start.
    const TransitGraph graph(region, machine, machineShape(machine).reach());
    const TransitGraph narrowGraph(region, machine, 0.5 * std::max(machine.implementWidth, machine.tractorWidth));
    std::vector<KeptRing> kept = keptRings(field);
    const RingsClearance fieldRing({kept.front()}, machine);
    kept.erase(kept.begin());
    const RingsClearance obstacleRings(std::move(kept), machine);
    const std::size_t n = planned.size();
    std::vector<Vec2> starts(n), ends(n);
    std::vector<std::vector<std::pair<int, double>>> startSight(n), endSight(n);
    for (std::size_t k = 0; k < n; ++k) {
        const Plan &plan = *cells[std::size_t(planned[k])].plan;
        starts[k] = plan.pieces.front().start;
        ends[k] = plan.pieces.back().end();
        startSight[k] = graph.seenFrom(starts[k]);
        endSight[k] = graph.seenFrom(ends[k]);
    }
    std::vector<std::vector<double>> cost(n, std::vector<double>(n, 0.0));
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            if (i != j) {
                const double length = graph.length(ends[i], endSight[i], starts[j], startSight[j]);
                // A way that does not keep clear is the straight line, reported when driven.
                cost[i][j] = std::isfinite(length) ? length : 10.0 * (ends[i] - starts[j]).norm();
            }
    const std::vector<int> order = cellOrder(cost);

    Plan out;
    out.field = field;
    out.machine = machine;
    out.settings = settings;
    out.direction = std::fmod(direction, kPi) < 0.0 ? std::fmod(direction, kPi) + kPi : std::fmod(direction, kPi);
    for (const CellPlan &cell : cells) {
        PlanCell record;
        record.polygon = cell.polygon;
        out.cells.push_back(record);
    }
    for (std::size_t k = 0; k < order.size(); ++k) {
        const int c = planned[std::size_t(order[k])];
        const Plan &plan = *cells[std::size_t(c)].plan;
        PlanCell &record = out.cells[std::size_t(c)];
        record.order = int(k);
        record.headlandWidth = plan.headlandWidth;
        record.direction = plan.direction;
        record.method = plan.settings.method;
        out.headlandWidth = std::max(out.headlandWidth, plan.headlandWidth);
        if (k > 0) {
            const PathPiece &last = out.pieces.back();
            const Vec2 from = last.end();
            const double fromHeading = last.endHeading();
            const PathPiece &first = plan.pieces.front();
            // Along the way that bends at the corners kept the machine's reach clear, else
            // along the one that bends nearer (through a narrow passage); the whole machine
            // kept clear, else over a soft boundary (a passable edge); last, the transit that
            // gets the outline least far past what it must keep, its reference point still
            // inside (warned; the plan's clearance says how far).
            const bool soft = settings.boundary == BoundaryKind::Soft;
            // What the poses it joins already keep, measured once for every way tried.
            const double fieldAtEnds = std::min({0.0, poseClearance(fieldRing, from, fromHeading),
                                                 poseClearance(fieldRing, first.start, first.heading)});
            const double obstaclesAtEnds = std::min({0.0, poseClearance(obstacleRings, from, fromHeading),
                                                     poseClearance(obstacleRings, first.start, first.heading)});
            const auto drive = [&](bool fieldSoft, double slack) -> std::optional<std::vector<PathPiece>> {
                for (const TransitGraph *g : {&graph, &narrowGraph})
                    if (const auto way = g->way(from, first.start))
                        if (auto found = driveWay(TransitRule {*g, fieldRing, obstacleRings, machine, fieldAtEnds,
                                                               obstaclesAtEnds, fieldSoft, slack},
                                                  *way, fromHeading, first.heading))
                            return found;
                return std::nullopt;
            };
            std::optional<std::vector<PathPiece>> move = drive(false, 0.0);
            if (!move && soft)
                move = drive(true, 0.0);
            const bool keptClear = move.has_value();
            for (double slack : kTransitSlack) {
                if (move)
                    break;
                move = drive(soft, slack);
            }
            if (!move || !keptClear) {
                Problem p {ProblemCode::PlanTransitionLeavesField, Severity::Warning};
                p.index = int(k);
                p.subject = "cells";
                out.warnings.push_back(p);
            }
            if (!move)
                move = directMove(from, fromHeading, first.start, first.heading, machine.turningRadius);
            record.transitFirstPiece = int(out.pieces.size());
            record.transitPieceCount = int(move->size());
            for (PathPiece piece : *move) {
                piece.group = -1;
                out.pieces.push_back(piece);
            }
        }
        const int pieceOffset = int(out.pieces.size());
        const int passOffset = int(out.passes.size());
        const int turnOffset = int(out.turns.size());
        const int loopOffset = int(out.loops.size());
        record.firstPiece = pieceOffset;
        record.pieceCount = int(plan.pieces.size());
        record.firstPass = passOffset;
        record.passCount = int(plan.passes.size());
        record.firstTurn = turnOffset;
        record.turnCount = int(plan.turns.size());
        record.firstLoop = loopOffset;
        record.loopCount = int(plan.loops.size());
        for (PathPiece piece : plan.pieces) {
            if (piece.kind == PieceKind::Turn && piece.group >= 0)
                piece.group += turnOffset;
            else if (piece.kind == PieceKind::Work && piece.group >= 0)
                piece.group += onPass(piece, plan) ? passOffset : loopOffset;
            out.pieces.push_back(piece);
        }
        for (PlanTurn turn : plan.turns) {
            turn.firstPiece += pieceOffset;
            if (turn.pass >= 0)
                turn.pass += passOffset;
            if (turn.loop >= 0)
                turn.loop += loopOffset;
            out.turns.push_back(std::move(turn));
        }
        out.passes.insert(out.passes.end(), plan.passes.begin(), plan.passes.end());
        out.loops.insert(out.loops.end(), plan.loops.begin(), plan.loops.end());
        out.unworked.insert(out.unworked.end(), plan.unworked.begin(), plan.unworked.end());
        for (const Problem &w : plan.warnings) {
            const bool seen = std::any_of(out.warnings.begin(), out.warnings.end(), [&](const Problem &o) {
                return o.code == w.code && o.detail == w.detail;
            });
            if (!seen)
                out.warnings.push_back(w);
        }
    }
    // The cells no plan fits: unworked, with why.
    for (std::size_t c = 0; c < cells.size(); ++c) {
        if (cells[c].plan)
            continue;
        UnworkedArea area;
        area.reason = UnworkedArea::Reason::CellNotPlanned;
        area.polygon = cells[c].polygon;
        out.unworked.push_back(area);
        Problem p {ProblemCode::PlanCellNotPlanned, Severity::Warning};
        p.subject = "cells";
        p.index = int(c);
        Field cellField;
        cellField.boundary = cells[c].polygon;
        p.values = {cellField.area()};
        out.warnings.push_back(p);
    }
    finishPlan(out, options.coverage, options.clearance);
    return out;
}

} // namespace

double orderCost(const std::vector<int> &order, const std::vector<std::vector<double>> &cost)
{
    double total = 0.0;
    for (std::size_t k = 1; k < order.size(); ++k)
        total += cost[std::size_t(order[k - 1])][std::size_t(order[k])];
    return total;
}

std::vector<int> cellOrder(const std::vector<std::vector<double>> &cost)
{
    const int n = int(cost.size());
    if (n <= 1)
        return n == 1 ? std::vector<int> {0} : std::vector<int> {};
    if (n <= kExactOrderCells) {
        // Held-Karp for an open path: best[mask][j], the least cost of visiting the cells of
        // mask, ending at j.
        const std::size_t full = std::size_t(1) << n;
        std::vector<std::vector<double>> best(full, std::vector<double>(std::size_t(n), kInfinity));
        std::vector<std::vector<int>> before(full, std::vector<int>(std::size_t(n), -1));
        for (int j = 0; j < n; ++j)
            best[std::size_t(1) << j][std::size_t(j)] = 0.0;
        for (std::size_t mask = 1; mask < full; ++mask)
            for (int j = 0; j < n; ++j) {
                const double here = best[mask][std::size_t(j)];
                if (!(mask >> j & 1U) || !std::isfinite(here))
                    continue;
                for (int k = 0; k < n; ++k) {
                    if (mask >> k & 1U)
                        continue;
                    const std::size_t next = mask | (std::size_t(1) << k);
                    const double through = here + cost[std::size_t(j)][std::size_t(k)];
                    if (through < best[next][std::size_t(k)]) {
                        best[next][std::size_t(k)] = through;
                        before[next][std::size_t(k)] = j;
                    }
                }
            }
        int last = 0;
        for (int j = 1; j < n; ++j)
            if (best[full - 1][std::size_t(j)] < best[full - 1][std::size_t(last)])
                last = j;
        std::vector<int> order;
        for (std::size_t mask = full - 1; last >= 0;) {
            order.push_back(last);
            const int previous = before[mask][std::size_t(last)];
            mask &= ~(std::size_t(1) << last);
            last = previous;
        }
        std::reverse(order.begin(), order.end());
        return order;
    }
    // Nearest neighbour from every start, the best kept; then 2-opt (segment reversals,
    // weighed on the whole order as the costs need not be symmetric).
    std::vector<int> bestOrder;
    double bestCost = kInfinity;
    for (int start = 0; start < n; ++start) {
        std::vector<int> order {start};
        std::vector<bool> used(std::size_t(n), false);
        used[std::size_t(start)] = true;
        for (int step = 1; step < n; ++step) {
            int nearest = -1;
            for (int k = 0; k < n; ++k)
                if (!used[std::size_t(k)]
                    && (nearest < 0 || cost[std::size_t(order.back())][std::size_t(k)] < cost[std::size_t(order.back())][std::size_t(nearest)]))
                    nearest = k;
            used[std::size_t(nearest)] = true;
            order.push_back(nearest);
        }
        const double total = orderCost(order, cost);
        if (total < bestCost) {
            bestCost = total;
            bestOrder = order;
        }
    }
    for (int sweep = 0; sweep < kMostTwoOptSweeps; ++sweep) {
        bool improved = false;
        for (int i = 0; i + 1 < n; ++i)
            for (int j = i + 1; j < n; ++j) {
                std::vector<int> candidate = bestOrder;
                std::reverse(candidate.begin() + i, candidate.begin() + j + 1);
                const double total = orderCost(candidate, cost);
                if (total < bestCost - 1e-9) {
                    bestCost = total;
                    bestOrder = std::move(candidate);
                    improved = true;
                }
            }
        if (!improved)
            break;
    }
    return bestOrder;
}

Expected<Plan, Problems> planOnCells(const Field &field, const Machine &machine, const PlanSettings &settings,
                                     const PlanOptions &options)
{
    const std::vector<Vec2> &ring = field.boundary;
    switch (settings.direction.mode) {
    case DrivingDirection::Mode::Angle:
        return planAtDirection(field, machine, settings, options, settings.direction.angle);
    case DrivingDirection::Mode::GuidingEdge: {
        const std::size_t start = std::size_t(std::clamp(settings.startNode, 1, int(ring.size())) - 1);
        return planAtDirection(field, machine, settings, options, edgeDirection(ring, start));
    }
    case DrivingDirection::Mode::Auto:
        break;
    }
    // `auto`: the directions of the longest edges, each planned without coverage; the least
    // total time and time to work the cells left unplanned afterwards wins.
    const std::vector<double> directions = longestEdgeDirections(ring);
    PlanOptions quick;
    quick.coverage = false;
    quick.explain = false;
    quick.clearance = false;
    std::optional<double> bestDirection;
    double bestObjective = kInfinity;
    Problems lastProblems;
    for (double d : directions) {
        auto plan = planAtDirection(field, machine, settings, quick, d);
        if (!plan.ok()) {
            lastProblems = plan.error();
            continue;
        }
        double left = 0.0;
        int places = 0;
        for (const UnworkedArea &area : plan.value().unworked)
            if (area.reason == UnworkedArea::Reason::CellNotPlanned) {
                Field cell;
                cell.boundary = area.polygon;
                left += cell.area();
                ++places;
            }
        const double objective = plan.value().statistics.totalTime + cleanupTime(left, places, machine);
        if (objective < bestObjective) {
            bestObjective = objective;
            bestDirection = d;
        }
    }
    if (!bestDirection)
        return lastProblems;
    return planAtDirection(field, machine, settings, options, *bestDirection);
}

} // namespace furrow::planning
