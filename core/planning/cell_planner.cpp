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
#include "planning/direction_search.h"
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
// `auto` weighs the directions of this many of the boundary's longest edges (besides its sweep).
constexpr std::size_t kDirectionsWeighed = 6;
// Directions closer than this are one. [rad]
constexpr double kSameDirection = kPi / 180.0;
// The field direction's search (searchFieldDirection): the sweep's step [rad], how many times
// it then refines around the best, and how near a direction weighed already is that one [rad].
constexpr double kSweepStep = 15.0 * kPi / 180.0;
constexpr int kRefinements = 3; // steps of 7.5, 3.75 and 1.875 degrees
constexpr double kSameCandidate = 1e-6;
// The share of a lower bound given up for the rounding of sums added in another order. [-]
constexpr double kBoundRounding = 1e-12;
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

// The settings planAtDirection gives every cell at the field's direction: the user's, the
// direction fixed, the guiding edge the cell's first.
PlanSettings cellSettingsAt(const PlanSettings &settings, double direction)
{
    PlanSettings cellSettings = settings;
    cellSettings.direction.mode = DrivingDirection::Mode::Angle;
    cellSettings.direction.angle = direction;
    cellSettings.startNode = 1;
    return cellSettings;
}

// A cell's polygon as the convex planner gets it: corners closer than validate() tells apart
// are one (slivers of the cuts).
Field cellFieldOf(const std::vector<Vec2> &polygon, const std::string &name)
{
    Field cellField;
    cellField.name = name;
    for (const Vec2 &p : polygon)
        if (cellField.boundary.empty() || (p - cellField.boundary.back()).norm() >= 2.0 * kVertexTolerance)
            cellField.boundary.push_back(p);
    while (cellField.boundary.size() > 1 && (cellField.boundary.back() - cellField.boundary.front()).norm() < 2.0 * kVertexTolerance)
        cellField.boundary.pop_back();
    return cellField;
}

// Whether a cell is planned at all: well formed, convex to validate()'s tolerance (never
// planned on cells again) and no smaller than kSmallestCellInWidths.
bool plannableCell(const Field &cellField, const Machine &machine)
{
    const double smallest = kSmallestCellInWidths * machine.implementWidth * machine.implementWidth; // [m2]
    const Problems shape = validate(cellField);
    const bool convex = std::none_of(shape.begin(), shape.end(), [](const Problem &p) { return p.code == ProblemCode::FieldNotConvex; });
    return !hasErrors(shape) && convex && cellField.area() >= smallest;
}

// The directions a cell is weighed in: the field's, and with one direction per cell also the
// directions of the cell's longest edges.
std::vector<double> cellDirectionsOf(const Field &cellField, const PlanSettings &settings, double direction)
{
    std::vector<double> directions {direction};
    if (settings.cellDirections == CellDirections::PerCell)
        for (double d : longestEdgeDirections(cellField.boundary))
            if (!sameDirection(d, direction))
                directions.push_back(d);
    return directions;
}

// The settings a cell is planned with at a direction, in the order tried, the first that
// plans taken: beside an obstacle with a hard edge (an obstacle is no passable edge, so the
// margin holds), then as the user chose; a fixed headland or band too wide for the cell its
// automatic one (PlanCell::headlandWidth); a return-plowed strip too narrow for its pass-end
// turns the continuous method's loops all the way in (rule 6), which need no room for
// pass-end turns (PlanCell::method). When none plans, the refusal of the last of the first
// `reported` is the cell's.
struct CellAttempts {
    std::vector<PlanSettings> tries;
    std::size_t reported {1};
};

CellAttempts cellAttempts(const PlanSettings &cellSettings, const PlanSettings &settings, bool nearObstacle, double at)
{
    CellAttempts out;
    PlanSettings base = cellSettings;
    base.direction.angle = at;
    PlanSettings own = base;
    if (nearObstacle)
        own.boundary = BoundaryKind::Hard;
    out.tries.push_back(own);
    if (own.boundary != settings.boundary) {
        out.tries.push_back(base);
        out.reported = 2;
    }
    const bool fixedWidth = settings.method == Method::Return ? settings.headlandWidth.has_value()
                                                               : settings.bandWidth.has_value();
    if (fixedWidth) {
        PlanSettings automatic = base;
        automatic.headlandWidth.reset();
        automatic.bandWidth.reset();
        out.tries.push_back(automatic);
    }
    if (settings.method == Method::Return) {
        PlanSettings loops = base;
        loops.method = Method::Continuous;
        loops.bandWidth.reset();
        loops.headlandWidth.reset();
        out.tries.push_back(loops);
    }
    return out;
}

// A direction's cells, each planned by the convex planner: the plan at that direction but
// for the transits between them and their order (planAtDirection = joinCells of planCells).
struct CellsAtDirection {
    std::vector<RegionPart> region; ///< the field less the grown obstacles (workableRegion)
    std::vector<CellPlan> cells;
    Problems firstRefusal; ///< the first refusal of a cell no plan fits
};

// The cells cut at a direction [rad, field's plane], each planned.
CellsAtDirection planCells(const Field &field, const Machine &machine, const PlanSettings &settings,
                           const PlanOptions &options, double direction)
{
    CellsAtDirection out;
    out.region = workableRegion(field);
    const std::vector<std::vector<Vec2>> polygons = convexCells(out.region, direction);
    const PlanSettings cellSettings = cellSettingsAt(settings, direction);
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
    std::vector<CellPlan> &cells = out.cells;
    Problems &firstRefusal = out.firstRefusal;
    // A cell planned at a direction by the first of cellAttempts that plans.
    const auto planCell = [&](const Field &cellField, bool nearObstacle, double at, const PlanOptions &with) {
        const CellAttempts attempts = cellAttempts(cellSettings, settings, nearObstacle, at);
        std::optional<Expected<Plan, Problems>> refused;
        for (std::size_t k = 0; k < attempts.tries.size(); ++k) {
            auto planned = planField(cellField, machine, attempts.tries[k], with);
            if (planned.ok())
                return planned;
            if (k < attempts.reported)
                refused = std::move(planned);
        }
        return std::move(*refused);
    };
    for (std::size_t c = 0; c < polygons.size(); ++c) {
        CellPlan cell;
        cell.polygon = polygons[c];
        const Field cellField = cellFieldOf(polygons[c], field.name);
        if (plannableCell(cellField, machine)) {
            // One direction per cell: the directions of the cell's longest edges and the
            // field's, each planned without explanations; the least time and time to work
            // what it expects to leave wins (an `auto` of its own would search each cell as a
            // whole field is searched, and a cell with a hard edge exhaustively).
            const std::vector<double> directions = cellDirectionsOf(cellField, settings, direction);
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
    return out;
}

// [s] A lower bound of cellPlanObjective of the plan joinCells makes of these cells: their own
// plans' times (the plan drives every piece of them, and its timeline only adds gear shifts
// at the joins), the clean-up time of those left unplanned, and the transits' least time: in
// any order every cell but the first is reached from another's end, every cell but the last
// left for another's start, no shorter than the straight line at the machine's top speed.
// (Where a cell's return plan fails it is planned with loops all the way in, whose time the
// convex planner's planTimeLowerBound does not bound, 0 without a band: so the cells are
// planned, the transits not.)
double cellsBound(const CellsAtDirection &at, const Machine &machine)
{
    double time = 0.0; // [s]
    double left = 0.0; // [m2]
    int places = 0;
    std::vector<Vec2> starts, ends;
    for (const CellPlan &cell : at.cells) {
        if (cell.plan) {
            time += cell.plan->statistics.totalTime;
            starts.push_back(cell.plan->pieces.front().start);
            ends.push_back(cell.plan->pieces.back().end());
            continue;
        }
        Field unplanned;
        unplanned.boundary = cell.polygon;
        left += unplanned.area();
        ++places;
    }
    const std::size_t n = starts.size();
    double into = 0.0, out = 0.0;             // [m] the least ways in to each cell, out of each
    double longestInto = 0.0, longestOut = 0.0; // [m] the first cell needs none in, the last none out
    for (std::size_t j = 0; j < n && n > 1; ++j) {
        double in = kInfinity, from = kInfinity;
        for (std::size_t i = 0; i < n; ++i)
            if (i != j) {
                in = std::min(in, (ends[i] - starts[j]).norm());
                from = std::min(from, (ends[j] - starts[i]).norm());
            }
        into += in;
        out += from;
        longestInto = std::max(longestInto, in);
        longestOut = std::max(longestOut, from);
    }
    const double fastest = std::max({speedOf(SpeedClass::Working, machine), speedOf(SpeedClass::Curve, machine),
                                     speedOf(SpeedClass::Straight, machine), speedOf(SpeedClass::Turning, machine),
                                     speedOf(SpeedClass::Reverse, machine)}); // [m/s]
    const double transits = std::max(into - longestInto, out - longestOut) / fastest; // [s]
    const double total = time + transits + cleanupTime(left, places, machine);
    // The plan adds the same times in another order.
    return total - kBoundRounding * total;
}

// The plan of a direction's planned cells [rad, field's plane]: joined by transits in the
// order that drives the least between them.
Expected<Plan, Problems> joinCells(const Field &field, const Machine &machine, const PlanSettings &settings,
                                   const PlanOptions &options, double direction, const CellsAtDirection &at)
{
    const std::vector<RegionPart> &region = at.region;
    const std::vector<CellPlan> &cells = at.cells;
    Problems firstRefusal = at.firstRefusal;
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


// [rad, in [0, pi)] a direction taken modulo pi.
double halfTurn(double direction)
{
    const double d = std::fmod(direction, kPi);
    return d < 0.0 ? d + kPi : d;
}

// One plan of the field's cells at one direction [rad, field's plane].
Expected<Plan, Problems> planAtDirection(const Field &field, const Machine &machine, const PlanSettings &settings,
                                         const PlanOptions &options, double direction)
{
    return joinCells(field, machine, settings, options, direction, planCells(field, machine, settings, options, direction));
}

// `auto` with one direction for the whole field: the least cellPlanObjective over
//  1. the directions of the boundary's longest edges (farmers drive along edges; the pass
//     count is least along some edge of a convex shape) and every kSweepStep over half a turn
//     (a field cut into cells, or with obstacles, may do best along none of the boundary's
//     edges), a sweep direction within kSameDirection of an edge's left out;
//  2. kRefinements stages of the best so far +- a step, the step halved each stage from half
//     the sweep's.
// In each stage every direction's cells are planned (planCells, quickly: no coverage,
// explanations or clearance), which gives its lower bound (cellsBound); then the transits are
// added (joinCells) in the order of the bound until a bound exceeds the best objective found:
// that direction and the rest cannot do better. Ties go to the direction generated first, so
// that it finds what planning every direction finds (PlanOptions::exhaustiveDirectionSearch).
// The winner is planned once more with the caller's options.
Expected<Plan, Problems> searchFieldDirection(const Field &field, const Machine &machine, const PlanSettings &settings,
                                              const PlanOptions &options)
{
    const bool exhaustive = options.exhaustiveDirectionSearch;
    PlanOptions quick;
    quick.coverage = false;
    quick.explain = false;
    quick.clearance = false;
    DirectionSearchStats stats;
    struct Candidate {
        double direction {0.0}; // [rad, in [0, pi)]
        double bound {0.0};     // [s] cellsBound
        int index {0};          ///< in the order generated
        CellsAtDirection cells;
    };
    struct Best {
        double direction {0.0}; // [rad, in [0, pi)]
        double objective {kInfinity}; // [s]
        int index {0};
        Plan plan;
    };
    std::optional<Best> best;
    Problems firstProblems;
    std::vector<double> weighed; // every direction weighed so far [rad, in [0, pi)]
    bool done = false;           // anyDirection: a plan was found
    const auto weigh = [&](const std::vector<double> &stage) {
        std::vector<Candidate> candidates;
        for (double d : stage) {
            Candidate candidate;
            candidate.direction = halfTurn(d);
            const bool seen = std::any_of(weighed.begin(), weighed.end(), [&](double o) {
                const double apart = std::abs(o - candidate.direction);
                return std::min(apart, kPi - apart) < kSameCandidate;
            });
            if (seen)
                continue;
            weighed.push_back(candidate.direction);
            candidate.index = stats.directions++;
            candidate.cells = planCells(field, machine, settings, quick, candidate.direction);
            candidate.bound = cellsBound(candidate.cells, machine);
            ++stats.bounds;
            candidates.push_back(std::move(candidate));
        }
        if (!exhaustive)
            std::stable_sort(candidates.begin(), candidates.end(),
                             [](const Candidate &a, const Candidate &b) { return a.bound < b.bound; });
        for (const Candidate &candidate : candidates) {
            if (done || (!exhaustive && best && candidate.bound > best->objective))
                break;
            auto plan = joinCells(field, machine, settings, quick, candidate.direction, candidate.cells);
            ++stats.fullPlans;
            stats.planned.push_back(candidate.direction);
            if (!plan.ok()) {
                if (firstProblems.empty())
                    firstProblems = plan.error();
                continue;
            }
            stats.quickestTime = std::min(stats.quickestTime, plan.value().statistics.totalTime);
            const double objective = cellPlanObjective(plan.value());
            if (!best || objective < best->objective || (objective == best->objective && candidate.index < best->index))
                best = Best {candidate.direction, objective, candidate.index, std::move(plan).value()};
            done = options.anyDirection;
        }
    };

    std::vector<double> first = longestEdgeDirections(field.boundary);
    const std::size_t edges = first.size();
    const int sweep = int(std::lround(kPi / kSweepStep));
    for (int k = 0; k < sweep; ++k) {
        const double d = k * kSweepStep;
        if (std::none_of(first.begin(), first.begin() + std::ptrdiff_t(edges), [d](double o) { return sameDirection(d, o); }))
            first.push_back(d);
    }
    weigh(first);
    double step = 0.5 * kSweepStep;
    for (int stage = 0; stage < kRefinements && best && !done; ++stage, step *= 0.5) {
        const double centre = best->direction;
        weigh({centre - step, centre + step});
    }

    if (options.directionStats) {
        DirectionSearchStats &out = *options.directionStats;
        out.directions += stats.directions;
        out.bounds += stats.bounds;
        out.quickestTime = std::min(out.quickestTime, stats.quickestTime);
        out.planned.insert(out.planned.end(), stats.planned.begin(), stats.planned.end());
        out.fullPlans += stats.fullPlans;
    }
    if (!best)
        return firstProblems;
    // The plan the search kept is the caller's where it asks for nothing more.
    if (!options.coverage && !options.explain && !options.clearance)
        return std::move(best->plan);
    if (options.directionStats)
        ++options.directionStats->fullPlans;
    return planAtDirection(field, machine, settings, options, best->direction);
}
} // namespace

double cellPlanObjective(const Plan &plan)
{
    double left = 0.0; // [m2]
    int places = 0;
    for (const PlanCell &cell : plan.cells)
        if (cell.order < 0) {
            Field unplanned;
            unplanned.boundary = cell.polygon;
            left += unplanned.area();
            ++places;
        }
    return plan.statistics.totalTime + cleanupTime(left, places, plan.machine);
}

double cellPlanLowerBound(const Field &field, const Machine &machine, const PlanSettings &settings, double direction)
{
    PlanOptions quick;
    quick.coverage = false;
    quick.explain = false;
    quick.clearance = false;
    return cellsBound(planCells(field, machine, settings, quick, direction), machine);
}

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
    if (settings.cellDirections == CellDirections::Field)
        return searchFieldDirection(field, machine, settings, options);
    // One direction per cell: the cells are cut along the direction searched for one direction
    // over the whole field (its quick plans: each cell then weighs its own directions there,
    // which costs several plans' time a direction), and planned there.
    PlanSettings one = settings;
    one.cellDirections = CellDirections::Field;
    PlanOptions quick = options;
    quick.coverage = false;
    quick.explain = false;
    quick.clearance = false;
    const auto cut = searchFieldDirection(field, machine, one, quick);
    const double direction = cut.ok() ? cut.value().direction : longestEdgeDirections(ring).front();
    if (options.directionStats)
        ++options.directionStats->fullPlans;
    return planAtDirection(field, machine, settings, options, direction);
}

} // namespace furrow::planning
