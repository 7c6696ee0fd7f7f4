// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/decomposition.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow {

namespace bg = boost::geometry;

namespace {

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>; // clockwise, closed
using MultiPolygon = bg::model::multi_polygon<Polygon>;

// Cuts closer than this across the passes are one cut (rounding in Boost's results). [m]
constexpr double kCutTolerance = 1e-6;
// Trapezoids' sides meet where their ends lie this close. [m]
constexpr double kJoinTolerance = 1e-6;
// Slab pieces smaller than this are rounding, not land. [m2]
constexpr double kSmallestPiece = 1e-9;
// Relative tolerance on the sine of a corner's turn: below it the corner is straight.
constexpr double kStraightSine = 1e-9;
// A mitre longer than this many margins is cut square (Boost's join_miter limit): a sharp
// obstacle corner still gets at least its margin, without a spike across the field.
constexpr double kMitreLimit = 4.0;

Polygon polygonOf(const std::vector<Vec2> &outer, const std::vector<std::vector<Vec2>> &holes = {})
{
    Polygon polygon;
    for (const Vec2 &p : outer)
        bg::append(polygon.outer(), Point(p.x(), p.y()));
    if (!outer.empty())
        bg::append(polygon.outer(), Point(outer.front().x(), outer.front().y()));
    for (const std::vector<Vec2> &hole : holes) {
        polygon.inners().emplace_back();
        for (const Vec2 &p : hole)
            bg::append(polygon.inners().back(), Point(p.x(), p.y()));
        if (!hole.empty())
            bg::append(polygon.inners().back(), Point(hole.front().x(), hole.front().y()));
    }
    bg::correct(polygon);
    return polygon;
}

// A Boost ring as points, not closed, counter-clockwise when `counterClockwise`.
std::vector<Vec2> pointsOf(const bg::model::ring<Point> &ring, bool counterClockwise)
{
    std::vector<Vec2> points;
    for (const Point &p : ring)
        points.emplace_back(p.x(), p.y());
    if (points.size() > 1 && points.back() == points.front())
        points.pop_back();
    double twice = 0.0;
    for (std::size_t i = 0; i < points.size(); ++i)
        twice += cross(points[i], points[(i + 1) % points.size()]);
    if ((twice > 0.0) != counterClockwise)
        std::reverse(points.begin(), points.end());
    return points;
}

Vec2 turned(const Vec2 &p, double angle)
{
    const double c = std::cos(angle), s = std::sin(angle);
    return {c * p.x() - s * p.y(), s * p.x() + c * p.y()};
}

std::vector<Vec2> turned(std::vector<Vec2> points, double angle)
{
    for (Vec2 &p : points)
        p = turned(p, angle);
    return points;
}

// A ring without repeated corners or straight ones (Boost's buffer leaves points along the
// mitred sides).
std::vector<Vec2> withoutStraightCorners(std::vector<Vec2> ring)
{
    bool changed = true;
    while (changed && ring.size() > 3) {
        changed = false;
        for (std::size_t i = 0; i < ring.size() && ring.size() > 3; ++i) {
            const Vec2 &before = ring[(i + ring.size() - 1) % ring.size()];
            const Vec2 &after = ring[(i + 1) % ring.size()];
            const Vec2 u = ring[i] - before;
            const Vec2 v = after - ring[i];
            const bool repeated = u.norm() <= kJoinTolerance;
            const bool straight = std::abs(cross(u, v)) <= kStraightSine * std::max(u.norm() * v.norm(), 1e-300) && u.dot(v) > 0.0;
            if (repeated || straight) {
                ring.erase(ring.begin() + std::ptrdiff_t(i));
                changed = true;
                --i;
            }
        }
    }
    return ring;
}

// A piece of the region between two neighbouring cuts, in the pass frame (passes along +x):
// its bottom side from (bottomLeft, y0) to (bottomRight, y0), its top from (topLeft, y1) to
// (topRight, y1); either may be a point.
struct Trapezoid {
    double y0 {0.0}, y1 {0.0};
    double bottomLeft {0.0}, bottomRight {0.0};
    double topLeft {0.0}, topRight {0.0};
};

// Whether the chain a -> b -> c turns no more to the left (`left` false: to the right) than
// a straight line does.
bool turnsAtMost(const Vec2 &a, const Vec2 &b, const Vec2 &c, bool towardsLeft)
{
    const Vec2 u = b - a;
    const Vec2 v = c - b;
    const double sine = cross(u, v) / std::max(u.norm() * v.norm(), 1e-300);
    return towardsLeft ? sine <= kStraightSine : sine >= -kStraightSine;
}

// A run of trapezoids one above the other, each top the next's bottom: a convex cell.
struct Cell {
    std::vector<Trapezoid> pieces;

    const Trapezoid &top() const { return pieces.back(); }

    // Whether `next`, lying on this cell's top, keeps it convex: the left side bends only
    // rightwards going up, the right side only leftwards.
    bool takes(const Trapezoid &next) const
    {
        const Trapezoid &last = top();
        if (std::abs(last.y1 - next.y0) > kCutTolerance || std::abs(last.topLeft - next.bottomLeft) > kJoinTolerance
            || std::abs(last.topRight - next.bottomRight) > kJoinTolerance)
            return false;
        const Vec2 leftBelow(last.bottomLeft, last.y0), leftAt(next.bottomLeft, next.y0), leftAbove(next.topLeft, next.y1);
        const Vec2 rightBelow(last.bottomRight, last.y0), rightAt(next.bottomRight, next.y0),
            rightAbove(next.topRight, next.y1);
        return turnsAtMost(leftBelow, leftAt, leftAbove, true) && turnsAtMost(rightBelow, rightAt, rightAbove, false);
    }

    // Counter-clockwise in the pass frame, without repeated or straight corners.
    std::vector<Vec2> polygon() const
    {
        std::vector<Vec2> ring;
        const Trapezoid &first = pieces.front();
        ring.emplace_back(first.bottomLeft, first.y0);
        ring.emplace_back(first.bottomRight, first.y0);
        for (const Trapezoid &t : pieces)
            ring.emplace_back(t.topRight, t.y1);
        for (auto it = pieces.rbegin(); it != pieces.rend(); ++it)
            ring.emplace_back(it->topLeft, it->y1);
        return withoutStraightCorners(std::move(ring));
    }
};

// The edges of the region's rings in the pass frame.
struct Edge {
    Vec2 a, b;
};

// The x where the edge's line meets the line at height y.
double xAt(const Edge &edge, double y)
{
    const double t = (y - edge.a.y()) / (edge.b.y() - edge.a.y());
    return edge.a.x() + t * (edge.b.x() - edge.a.x());
}

// The region's pieces between cuts y0 and y1, each a trapezoid: no corner lies between the
// cuts, so the edges that cross the middle line pair off left and right (even-odd), and
// each piece runs between a pair of them. Computed from the edges rather than by Boost's
// intersection with the slab: Boost's overlay rescales the coordinates, which puts the points
// it makes on the cuts up to 1e-5 of the extent off them, and neighbouring trapezoids' sides
// would no longer meet.
std::vector<Trapezoid> slabPieces(const std::vector<Edge> &edges, double y0, double y1)
{
    const double middle = 0.5 * (y0 + y1);
    std::vector<std::pair<double, const Edge *>> crossings;
    for (const Edge &edge : edges)
        if ((edge.a.y() < middle) != (edge.b.y() < middle))
            crossings.emplace_back(xAt(edge, middle), &edge);
    std::sort(crossings.begin(), crossings.end(),
              [](const auto &p, const auto &q) { return p.first < q.first; });
    std::vector<Trapezoid> out;
    for (std::size_t k = 0; k + 1 < crossings.size(); k += 2) {
        Trapezoid t;
        t.y0 = y0;
        t.y1 = y1;
        t.bottomLeft = xAt(*crossings[k].second, y0);
        t.topLeft = xAt(*crossings[k].second, y1);
        t.bottomRight = xAt(*crossings[k + 1].second, y0);
        t.topRight = xAt(*crossings[k + 1].second, y1);
        if ((t.bottomRight - t.bottomLeft) + (t.topRight - t.topLeft) <= 0.0)
            continue;
        out.push_back(t);
    }
    return out;
}

} // namespace

bool isConvexRing(const std::vector<Vec2> &ring)
{
    const std::size_t n = ring.size();
    if (n < 3)
        return false;
    int sense = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 u = ring[i] - ring[(i + n - 1) % n];
        const Vec2 v = ring[(i + 1) % n] - ring[i];
        const double sine = cross(u, v) / std::max(u.norm() * v.norm(), 1e-300);
        const int s = sine > kStraightSine ? 1 : (sine < -kStraightSine ? -1 : 0);
        if (s == 0)
            continue;
        if (sense != 0 && s != sense)
            return false;
        sense = s;
    }
    return sense != 0;
}

double distanceToRing(const std::vector<Vec2> &ring, const Vec2 &p)
{
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i];
        const Vec2 ab = ring[(i + 1) % ring.size()] - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        least = std::min(least, (p - (a + t * ab)).norm());
    }
    return least;
}

bool insideRing(const std::vector<Vec2> &ring, const Vec2 &p)
{
    bool inside = false;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % n];
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
            inside = !inside;
    }
    return inside;
}

std::vector<Vec2> grownObstacle(const Obstacle &obstacle)
{
    const Polygon ring = polygonOf(obstacle.ring);
    if (!(obstacle.margin > 0.0))
        return withoutStraightCorners(pointsOf(ring.outer(), true));
    MultiPolygon grown;
    bg::buffer(ring, grown, bg::strategy::buffer::distance_symmetric<double>(obstacle.margin),
               bg::strategy::buffer::side_straight(), bg::strategy::buffer::join_miter(kMitreLimit),
               bg::strategy::buffer::end_flat(), bg::strategy::buffer::point_square());
    if (grown.empty())
        return withoutStraightCorners(pointsOf(ring.outer(), true));
    // A simple ring grows into one polygon; of anything else, the largest part.
    const auto largest = std::max_element(grown.begin(), grown.end(), [](const Polygon &a, const Polygon &b) {
        return std::abs(bg::area(a)) < std::abs(bg::area(b));
    });
    return withoutStraightCorners(pointsOf(largest->outer(), true));
}

std::vector<RegionPart> workableRegion(const Field &field)
{
    MultiPolygon region {polygonOf(field.boundary)};
    for (const Obstacle &obstacle : field.obstacles) {
        MultiPolygon less;
        bg::difference(region, polygonOf(grownObstacle(obstacle)), less);
        region = std::move(less);
    }
    std::vector<RegionPart> parts;
    for (const Polygon &polygon : region) {
        if (std::abs(bg::area(polygon)) < kSmallestPiece)
            continue;
        RegionPart part;
        part.outer = withoutStraightCorners(pointsOf(polygon.outer(), true));
        for (const auto &inner : polygon.inners())
            part.holes.push_back(withoutStraightCorners(pointsOf(inner, false)));
        parts.push_back(std::move(part));
    }
    return parts;
}

double regionArea(const std::vector<RegionPart> &region)
{
    double area = 0.0;
    for (const RegionPart &part : region)
        area += std::abs(bg::area(polygonOf(part.outer, part.holes)));
    return area;
}

std::vector<std::vector<Vec2>> convexCells(const std::vector<RegionPart> &region, double direction)
{
    // In the pass frame, the passes along +x and the cuts horizontal.
    std::vector<Edge> edges;
    std::vector<double> cuts;
    const auto addRing = [&](const std::vector<Vec2> &ring) {
        const std::vector<Vec2> points = turned(ring, -direction);
        for (std::size_t i = 0; i < points.size(); ++i) {
            cuts.push_back(points[i].y());
            edges.push_back(Edge {points[i], points[(i + 1) % points.size()]});
        }
    };
    for (const RegionPart &part : region) {
        addRing(part.outer);
        for (const std::vector<Vec2> &hole : part.holes)
            addRing(hole);
    }
    if (edges.empty())
        return {};
    std::sort(cuts.begin(), cuts.end());
    std::vector<double> distinct;
    for (double y : cuts)
        if (distinct.empty() || y - distinct.back() > kCutTolerance)
            distinct.push_back(y);

    // Bottom up: each trapezoid joins the cell it lies on if it keeps that cell convex, else
    // starts a cell of its own. A trapezoid lies on at most one: equal sides meet only once.
    std::vector<Cell> finished;
    std::vector<Cell> open;
    for (std::size_t k = 0; k + 1 < distinct.size(); ++k) {
        std::vector<Cell> next;
        std::vector<bool> continued(open.size(), false);
        for (const Trapezoid &t : slabPieces(edges, distinct[k], distinct[k + 1])) {
            bool joined = false;
            for (std::size_t c = 0; c < open.size() && !joined; ++c) {
                if (continued[c] || !open[c].takes(t))
                    continue;
                continued[c] = true;
                next.push_back(std::move(open[c]));
                next.back().pieces.push_back(t);
                joined = true;
            }
            if (!joined)
                next.push_back(Cell {{t}});
        }
        for (std::size_t c = 0; c < open.size(); ++c)
            if (!continued[c])
                finished.push_back(std::move(open[c]));
        open = std::move(next);
    }
    for (Cell &cell : open)
        finished.push_back(std::move(cell));

    std::vector<std::vector<Vec2>> cells;
    for (const Cell &cell : finished) {
        std::vector<Vec2> polygon = cell.polygon();
        if (polygon.size() >= 3)
            cells.push_back(turned(std::move(polygon), direction));
    }
    return cells;
}

std::vector<std::vector<Vec2>> decomposeField(const Field &field, double direction)
{
    return convexCells(workableRegion(field), direction);
}

} // namespace furrow
