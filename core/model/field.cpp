// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/field.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace furrow {

namespace {

// Relative tolerance on the sine of a turning angle: below it three vertices are collinear.
constexpr double kCollinearSine = 1e-9;

double signedAreaOf(const std::vector<Vec2> &points)
{
    double twice = 0.0;
    for (std::size_t i = 0, n = points.size(); i < n; ++i)
        twice += cross(points[i], points[(i + 1) % n]);
    return 0.5 * twice;
}

int orientationSign(double value, double scale)
{
    if (value > kCollinearSine * scale)
        return 1;
    if (value < -kCollinearSine * scale)
        return -1;
    return 0;
}

// Whether segments ab and cd share a point.
bool segmentsTouch(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d)
{
    const double scale = std::max({(b - a).squaredNorm(), (d - c).squaredNorm(), 1e-12});
    const int o1 = orientationSign(cross(b - a, c - a), scale);
    const int o2 = orientationSign(cross(b - a, d - a), scale);
    const int o3 = orientationSign(cross(d - c, a - c), scale);
    const int o4 = orientationSign(cross(d - c, b - c), scale);
    if (o1 * o2 < 0 && o3 * o4 < 0)
        return true;
    auto onSegment = [](const Vec2 &p, const Vec2 &q, const Vec2 &r) {
        // r collinear with pq: is it within the segment's box?
        return r.x() <= std::max(p.x(), q.x()) + kVertexTolerance && r.x() >= std::min(p.x(), q.x()) - kVertexTolerance
            && r.y() <= std::max(p.y(), q.y()) + kVertexTolerance && r.y() >= std::min(p.y(), q.y()) - kVertexTolerance;
    };
    return (o1 == 0 && onSegment(a, b, c)) || (o2 == 0 && onSegment(a, b, d))
        || (o3 == 0 && onSegment(c, d, a)) || (o4 == 0 && onSegment(c, d, b));
}

Problem problem(ProblemCode code, int index = -1, int otherIndex = -1, std::vector<double> values = {})
{
    Problem p {code};
    p.subject = "boundary";
    p.index = index;
    p.otherIndex = otherIndex;
    p.values = std::move(values);
    return p;
}

namespace bg = boost::geometry;
using BoostPoint = bg::model::d2::point_xy<double>;
using BoostBox = bg::model::box<BoostPoint>;
using IndexedBox = std::pair<BoostBox, std::size_t>;

// Largest distance between two points: the hull's diameter by rotating calipers, O(n log n)
// (the farthest pair is always two hull corners).
double diameterOf(const std::vector<Vec2> &points)
{
    bg::model::multi_point<BoostPoint> cloud;
    cloud.reserve(points.size());
    for (const Vec2 &p : points)
        cloud.emplace_back(p.x(), p.y());
    bg::model::ring<BoostPoint> hullRing;
    bg::convex_hull(cloud, hullRing);
    std::vector<Vec2> hull;
    hull.reserve(hullRing.size());
    for (const BoostPoint &p : hullRing)
        hull.emplace_back(p.x(), p.y());
    if (hull.size() > 1 && hull.back() == hull.front())
        hull.pop_back(); // the ring is closed
    const std::size_t h = hull.size();
    if (h < 2)
        return 0.0;
    if (h == 2)
        return (hull[1] - hull[0]).norm();
    double best = 0.0;
    std::size_t j = 1;
    for (std::size_t i = 0; i < h; ++i) {
        const Vec2 &a = hull[i];
        const Vec2 &b = hull[(i + 1) % h];
        // Advance the far corner while it gets farther from edge ab.
        for (std::size_t steps = 0; steps < h; ++steps) {
            const std::size_t next = (j + 1) % h;
            if (std::abs(cross(b - a, hull[next] - a)) > std::abs(cross(b - a, hull[j] - a)))
                j = next;
            else
                break;
        }
        best = std::max({best, (hull[j] - a).norm(), (hull[j] - b).norm()});
    }
    return best;
}

// Pairs of non-adjacent edges that share a point, as (first edge, second edge) in edge order:
// an R-tree of the edges' boxes, widened by the vertex tolerance so that every pair
// segmentsTouch() accepts is a candidate, O(n log n) for a boundary whose edges do not pile up.
std::vector<std::pair<std::size_t, std::size_t>> touchingEdges(const std::vector<Vec2> &points)
{
    const std::size_t n = points.size();
    // Twice the tolerance, so rounding in the widening never drops a pair at exactly 1 mm.
    const double margin = 2.0 * kVertexTolerance; // [m]
    std::vector<IndexedBox> boxes;
    boxes.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = points[i];
        const Vec2 &b = points[(i + 1) % n];
        boxes.emplace_back(BoostBox {BoostPoint {std::min(a.x(), b.x()) - margin, std::min(a.y(), b.y()) - margin},
                                     BoostPoint {std::max(a.x(), b.x()) + margin, std::max(a.y(), b.y()) + margin}},
                           i);
    }
    // The range constructor packs the tree (sort-tile-recursive), faster than inserting.
    const bg::index::rtree<IndexedBox, bg::index::rstar<16>> tree(boxes.begin(), boxes.end());
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    std::vector<IndexedBox> near;
    for (std::size_t i = 0; i < n; ++i) {
        near.clear();
        tree.query(bg::index::intersects(boxes[i].first), std::back_inserter(near));
        std::vector<std::size_t> others;
        for (const IndexedBox &candidate : near) {
            const std::size_t j = candidate.second;
            if (j < i + 2 || (i == 0 && j == n - 1))
                continue; // each pair once; neighbours share their corner
            if (segmentsTouch(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n]))
                others.push_back(j);
        }
        std::sort(others.begin(), others.end());
        for (std::size_t j : others)
            pairs.emplace_back(i, j);
    }
    return pairs;
}

} // namespace

double Field::signedArea() const { return signedAreaOf(boundary); }

double Field::area() const { return std::abs(signedArea()); }

Orientation Field::orientation() const
{
    const double a = signedArea();
    if (a > 0.0)
        return Orientation::CounterClockwise;
    if (a < 0.0)
        return Orientation::Clockwise;
    return Orientation::Degenerate;
}

double Field::netArea() const
{
    double holes = 0.0;
    for (const Obstacle &obstacle : obstacles)
        holes += std::abs(signedAreaOf(obstacle.ring));
    return area() - holes;
}

double Field::extent() const
{
    return diameterOf(boundary);
}

namespace {

// The boundary's problems; `distinct`, if given, gets its distinct corners when it is simple
// and has an area (convex or not), else stays empty.
Problems validateBoundary(const Field &field, std::vector<Vec2> *distinct)
{
    Problems problems;
    const std::vector<Vec2> &input = field.boundary;

    bool finite = true;
    for (std::size_t i = 0; i < input.size(); ++i) {
        if (!std::isfinite(input[i].x()) || !std::isfinite(input[i].y())) {
            problems.push_back(problem(ProblemCode::FieldCoordinateNotFinite, int(i)));
            finite = false;
        }
    }
    if (!finite)
        return problems;

    // Distinct vertices, remembering where each came from in the input.
    std::vector<Vec2> points;
    std::vector<int> origin;
    for (std::size_t i = 0; i < input.size(); ++i) {
        if (!points.empty() && (input[i] - points.back()).norm() < kVertexTolerance) {
            problems.push_back(problem(ProblemCode::FieldRepeatedVertex, int(i), origin.back()));
            continue;
        }
        points.push_back(input[i]);
        origin.push_back(int(i));
    }
    if (points.size() > 1 && (points.back() - points.front()).norm() < kVertexTolerance) {
        problems.push_back(problem(ProblemCode::FieldRepeatedVertex, origin.back(), origin.front()));
        points.pop_back();
        origin.pop_back();
    }
    if (points.size() < 3) {
        problems.push_back(problem(ProblemCode::FieldTooFewVertices, -1, -1, {double(points.size())}));
        return problems;
    }

    const double extent = diameterOf(points); // Field::extent() of these corners
    if (extent > kMaximumFieldExtent)
        problems.push_back(problem(ProblemCode::FieldTooLarge, -1, -1, {extent, kMaximumFieldExtent}));

    const std::size_t n = points.size();
    bool simple = true;
    const std::vector<std::pair<std::size_t, std::size_t>> touching = touchingEdges(points);
    auto nextPair = touching.begin();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = points[i];
        const Vec2 &b = points[(i + 1) % n];
        // An edge that folds straight back over the one before it.
        const Vec2 &before = points[(i + n - 1) % n];
        const Vec2 e0 = a - before;
        const Vec2 e1 = b - a;
        if (orientationSign(cross(e0, e1), e0.norm() * e1.norm()) == 0 && e0.dot(e1) < 0.0) {
            problems.push_back(problem(ProblemCode::FieldSelfIntersection, origin[(i + n - 1) % n], origin[i]));
            simple = false;
        }
        // Then the edges edge i touches, in edge order: the order the problems have always had.
        for (; nextPair != touching.end() && nextPair->first == i; ++nextPair) {
            problems.push_back(problem(ProblemCode::FieldSelfIntersection, origin[i], origin[nextPair->second]));
            simple = false;
        }
    }
    if (!simple)
        return problems;

    const double area = std::abs(signedAreaOf(points));
    // Near zero: below an absolute floor, or a sliver whose area is negligible for its size.
    if (area < kMinimumFieldArea || area < 1e-6 * extent * extent) {
        problems.push_back(problem(ProblemCode::FieldZeroArea, -1, -1, {area}));
        return problems;
    }

    if (distinct)
        *distinct = points;
    const int sense = signedAreaOf(points) > 0.0 ? 1 : -1;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e0 = points[i] - points[(i + n - 1) % n];
        const Vec2 e1 = points[(i + 1) % n] - points[i];
        if (orientationSign(cross(e0, e1), e0.norm() * e1.norm()) * sense < 0) {
            // Planned on convex cells (planning/cell_planner.h): worth knowing, no error.
            Problem p = problem(ProblemCode::FieldNotConvex, origin[i]);
            p.severity = Severity::Warning;
            problems.push_back(std::move(p));
        }
    }
    return problems;
}

Problem obstacleProblem(ProblemCode code, std::size_t obstacle, int otherIndex = -1, std::vector<double> values = {})
{
    Problem p {code};
    p.subject = "obstacles";
    p.index = int(obstacle);
    p.otherIndex = otherIndex;
    p.values = std::move(values);
    return p;
}

using BoostPolygon = bg::model::polygon<BoostPoint>;
using EdgeTree = bg::index::rtree<IndexedBox, bg::index::rstar<16>>;

// Closed, and oriented as Boost.Geometry's default polygon wants (clockwise).
BoostPolygon polygonOf(const std::vector<Vec2> &points)
{
    BoostPolygon polygon;
    for (const Vec2 &p : points)
        polygon.outer().emplace_back(p.x(), p.y());
    polygon.outer().emplace_back(points.front().x(), points.front().y());
    bg::correct(polygon);
    return polygon;
}

double distanceToSegment(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double length2 = ab.squaredNorm();
    const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
    return (p - (a + t * ab)).norm();
}

BoostBox boxOf(const Vec2 &a, const Vec2 &b, double widen)
{
    return BoostBox {BoostPoint {std::min(a.x(), b.x()) - widen, std::min(a.y(), b.y()) - widen},
                     BoostPoint {std::max(a.x(), b.x()) + widen, std::max(a.y(), b.y()) + widen}};
}

// The boundary's edges in an R-tree, built once for all obstacles: whether a ring comes
// within the vertex tolerance of it, and whether a point lies inside it, each in about
// O(log n) for a boundary of n edges (a GPS trace has hundreds of thousands).
class BoundaryIndex {
public:
    explicit BoundaryIndex(const std::vector<Vec2> &points) : points_(points)
    {
        std::vector<IndexedBox> boxes;
        boxes.reserve(points.size());
        for (std::size_t i = 0; i < points.size(); ++i) {
            const BoostBox box = boxOf(points[i], points[(i + 1) % points.size()], 0.0);
            boxes.emplace_back(box, i);
            maximumX_ = std::max(maximumX_, box.max_corner().x());
        }
        tree_ = EdgeTree(boxes.begin(), boxes.end());
    }

    bool touches(const std::vector<Vec2> &ring) const
    {
        std::vector<IndexedBox> near;
        for (std::size_t k = 0; k < ring.size(); ++k) {
            const Vec2 &c = ring[k];
            const Vec2 &d = ring[(k + 1) % ring.size()];
            near.clear();
            tree_.query(bg::index::intersects(boxOf(c, d, 2.0 * kVertexTolerance)), std::back_inserter(near));
            for (const IndexedBox &candidate : near) {
                const Vec2 &a = points_[candidate.second];
                const Vec2 &b = points_[(candidate.second + 1) % points_.size()];
                if (segmentsTouch(a, b, c, d)
                    || std::min({distanceToSegment(c, a, b), distanceToSegment(d, a, b), distanceToSegment(a, c, d),
                                 distanceToSegment(b, c, d)})
                           < kVertexTolerance)
                    return true;
            }
        }
        return false;
    }

    // Even-odd rule along a ray towards +x; for points off the boundary (touches() said so,
    // or the point is outside its box).
    bool contains(const Vec2 &p) const
    {
        if (p.x() > maximumX_)
            return false;
        std::vector<IndexedBox> crossed;
        tree_.query(bg::index::intersects(BoostBox {BoostPoint {p.x(), p.y()}, BoostPoint {maximumX_, p.y()}}),
                    std::back_inserter(crossed));
        bool inside = false;
        for (const IndexedBox &candidate : crossed) {
            const Vec2 &a = points_[candidate.second];
            const Vec2 &b = points_[(candidate.second + 1) % points_.size()];
            if ((a.y() > p.y()) != (b.y() > p.y())
                && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
                inside = !inside;
        }
        return inside;
    }

private:
    const std::vector<Vec2> &points_;
    EdgeTree tree_;
    double maximumX_ {-std::numeric_limits<double>::infinity()};
};

// An obstacle's own shape, checked as the boundary is: its problems, and `distinct` its
// distinct corners with `origin` where each came from, when it is simple and has an area.
void validateObstacleShape(const Obstacle &obstacle, std::size_t index, Problems &problems, std::vector<Vec2> &distinct,
                           std::vector<int> &origin)
{
    const std::vector<Vec2> &input = obstacle.ring;
    bool finite = true;
    for (std::size_t k = 0; k < input.size(); ++k) {
        if (!std::isfinite(input[k].x()) || !std::isfinite(input[k].y())) {
            problems.push_back(obstacleProblem(ProblemCode::ObstacleCoordinateNotFinite, index, int(k)));
            finite = false;
        }
    }
    if (!finite)
        return;
    std::vector<Vec2> points;
    std::vector<int> from;
    for (std::size_t k = 0; k < input.size(); ++k) {
        if (!points.empty() && (input[k] - points.back()).norm() < kVertexTolerance) {
            problems.push_back(obstacleProblem(ProblemCode::ObstacleRepeatedVertex, index, int(k)));
            continue;
        }
        points.push_back(input[k]);
        from.push_back(int(k));
    }
    if (points.size() > 1 && (points.back() - points.front()).norm() < kVertexTolerance) {
        problems.push_back(obstacleProblem(ProblemCode::ObstacleRepeatedVertex, index, from.back()));
        points.pop_back();
        from.pop_back();
    }
    if (points.size() < 3) {
        problems.push_back(obstacleProblem(ProblemCode::ObstacleTooFewVertices, index, -1, {double(points.size())}));
        return;
    }
    const std::size_t n = points.size();
    bool simple = true;
    const std::vector<std::pair<std::size_t, std::size_t>> touching = touchingEdges(points);
    auto nextPair = touching.begin();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 e0 = points[i] - points[(i + n - 1) % n];
        const Vec2 e1 = points[(i + 1) % n] - points[i];
        if (orientationSign(cross(e0, e1), e0.norm() * e1.norm()) == 0 && e0.dot(e1) < 0.0) {
            problems.push_back(obstacleProblem(ProblemCode::ObstacleSelfIntersection, index, from[(i + n - 1) % n],
                                               {double(from[i])}));
            simple = false;
        }
        for (; nextPair != touching.end() && nextPair->first == i; ++nextPair) {
            problems.push_back(obstacleProblem(ProblemCode::ObstacleSelfIntersection, index, from[i],
                                               {double(from[nextPair->second])}));
            simple = false;
        }
    }
    if (!simple)
        return;
    const double area = std::abs(signedAreaOf(points));
    const double extent = diameterOf(points);
    if (area < kMinimumObstacleArea || area < 1e-6 * extent * extent) {
        problems.push_back(obstacleProblem(ProblemCode::ObstacleZeroArea, index, -1, {area}));
        return;
    }
    distinct = std::move(points);
    origin = std::move(from);
}

bool marginInRange(double margin) { return std::isfinite(margin) && margin >= 0.0 && margin <= kMaximumObstacleMargin; }

} // namespace

Problems validate(const Field &field)
{
    if (field.obstacles.empty())
        return validateBoundary(field, nullptr);
    std::vector<Vec2> outer;
    Problems problems = validateBoundary(field, &outer);
    if (field.obstacles.size() > kMaximumObstacles) {
        Problem p {ProblemCode::TooManyObstacles};
        p.subject = "obstacles";
        p.values = {double(field.obstacles.size()), double(kMaximumObstacles)};
        problems.push_back(std::move(p));
        return problems;
    }

    // Each obstacle on its own, then where it lies: inside the boundary, clear of the others.
    std::optional<BoundaryIndex> boundary;
    if (!outer.empty())
        boundary.emplace(outer);
    struct Shape {
        std::size_t index;
        BoostPolygon polygon;
        BoostBox box;
        double margin; // [m] 0 where the obstacle's own margin is refused
    };
    std::vector<Shape> shapes;
    for (std::size_t i = 0; i < field.obstacles.size(); ++i) {
        const Obstacle &obstacle = field.obstacles[i];
        if (!marginInRange(obstacle.margin))
            problems.push_back(obstacleProblem(ProblemCode::ObstacleMarginOutOfRange, i, -1,
                                               {obstacle.margin, kMaximumObstacleMargin}));
        std::vector<Vec2> points;
        std::vector<int> origin;
        validateObstacleShape(obstacle, i, problems, points, origin);
        if (points.empty())
            continue;
        if (boundary) {
            // A ring clear of the boundary lies wholly inside or wholly outside it: one corner
            // tells which. Only a ring that is out looks for its first corner out (a corner
            // within the tolerance of the boundary counts as out).
            const auto inside = [&](const Vec2 &p) {
                return !boundary->touches({p}) && boundary->contains(p);
            };
            if (boundary->touches(points) || !inside(points.front())) {
                const auto outside = std::find_if_not(points.begin(), points.end(), inside);
                problems.push_back(obstacleProblem(ProblemCode::ObstacleOutsideField, i,
                                                   outside == points.end() ? -1 : origin[std::size_t(outside - points.begin())]));
            }
        }
        BoostBox box {BoostPoint {points.front().x(), points.front().y()}, BoostPoint {points.front().x(), points.front().y()}};
        for (const Vec2 &p : points) {
            box.min_corner().x(std::min(box.min_corner().x(), p.x()));
            box.min_corner().y(std::min(box.min_corner().y(), p.y()));
            box.max_corner().x(std::max(box.max_corner().x(), p.x()));
            box.max_corner().y(std::max(box.max_corner().y(), p.y()));
        }
        shapes.push_back(Shape {i, polygonOf(points), box, marginInRange(obstacle.margin) ? obstacle.margin : 0.0});
    }

    // Every pair whose boxes, widened by the margins, meet: O(k^2) boxes for k <= kMaximumObstacles.
    for (std::size_t a = 0; a < shapes.size(); ++a) {
        for (std::size_t b = a + 1; b < shapes.size(); ++b) {
            const double need = shapes[a].margin + shapes[b].margin; // [m]
            const double reach = std::max(need, kVertexTolerance);
            const BoostBox &p = shapes[a].box;
            const BoostBox &q = shapes[b].box;
            if (p.min_corner().x() - reach > q.max_corner().x() || q.min_corner().x() - reach > p.max_corner().x()
                || p.min_corner().y() - reach > q.max_corner().y() || q.min_corner().y() - reach > p.max_corner().y())
                continue;
            const double distance = bg::distance(shapes[a].polygon, shapes[b].polygon);
            if (distance < reach)
                problems.push_back(obstacleProblem(ProblemCode::ObstaclesOverlap, shapes[a].index,
                                                   int(shapes[b].index), {distance, need}));
        }
    }
    return problems;
}

Field shiehHexagonField()
{
    Field field;
    field.name = "Shieh 1993, Table 1 hexagon";
    // Shieh (1993), Table 1, in mm: (175000,75000) (90000,130000) (25000,75000)
    // (25000,25000) (95000,10000) (175000,25000).
    field.boundary = {{175.0, 75.0}, {90.0, 130.0}, {25.0, 75.0}, {25.0, 25.0}, {95.0, 10.0}, {175.0, 25.0}};
    return field;
}

} // namespace furrow
