// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/convex_polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow {

namespace {

constexpr double kSame = 1e-9; // [m] points closer than this are one point

struct HalfPlane {
    Vec2 normal;   // unit, pointing inside
    double offset; // inside: normal . p >= offset
    int source;
};

HalfPlane edgeHalfPlane(const Vec2 &a, const Vec2 &b, int source)
{
    const Vec2 dir = (b - a).normalized();
    const Vec2 normal = leftNormal(dir);
    return {normal, normal.dot(a), source};
}

} // namespace

double ConvexPolygon::area() const
{
    double twice = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        twice += cross(vertex(i), vertex(i + 1));
    return 0.5 * twice;
}

double ConvexPolygon::perimeter() const
{
    double sum = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        sum += (vertex(i + 1) - vertex(i)).norm();
    return sum;
}

double ConvexPolygon::exteriorAngle(std::size_t i) const
{
    const std::size_t n = size();
    const Vec2 e0 = vertex(i) - vertex(i + n - 1);
    const Vec2 e1 = vertex(i + 1) - vertex(i);
    return std::atan2(cross(e0, e1), e0.dot(e1));
}

double ConvexPolygon::edgeDistance(std::size_t i, const Vec2 &p) const
{
    const Vec2 &a = vertex(i);
    const Vec2 dir = (vertex(i + 1) - a).normalized();
    return cross(dir, p - a);
}

double ConvexPolygon::insideMargin(const Vec2 &p) const
{
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < size(); ++i)
        margin = std::min(margin, edgeDistance(i, p));
    return margin;
}

std::optional<std::pair<double, double>> ConvexPolygon::spanAtY(double y) const { return extentBetween(y, y); }

std::optional<std::pair<double, double>> ConvexPolygon::extentBetween(double y0, double y1) const
{
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (std::size_t i = 0; i < size(); ++i) {
        const Vec2 &a = vertex(i);
        const Vec2 &b = vertex(i + 1);
        if (a.y() >= y0 && a.y() <= y1) {
            lo = std::min(lo, a.x());
            hi = std::max(hi, a.x());
        }
        for (double y : {y0, y1}) {
            if ((a.y() - y) * (b.y() - y) < 0.0) {
                const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
    }
    if (!(lo <= hi))
        return std::nullopt;
    return std::make_pair(lo, hi);
}

double ConvexPolygon::minY() const
{
    double y = std::numeric_limits<double>::infinity();
    for (const Vec2 &v : vertices)
        y = std::min(y, v.y());
    return y;
}

double ConvexPolygon::maxY() const
{
    double y = -std::numeric_limits<double>::infinity();
    for (const Vec2 &v : vertices)
        y = std::max(y, v.y());
    return y;
}

ConvexPolygon makeConvexPolygon(const std::vector<Vec2> &points)
{
    ConvexPolygon polygon;
    std::vector<Vec2> kept;
    for (const Vec2 &p : points)
        if (kept.empty() || (p - kept.back()).norm() > kSame)
            kept.push_back(p);
    while (kept.size() > 1 && (kept.back() - kept.front()).norm() <= kSame)
        kept.pop_back();
    // Drop collinear vertices, remembering which input edge each remaining edge starts on.
    const std::size_t n = kept.size();
    std::vector<int> sourceOf;
    std::vector<Vec2> vertices;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &prev = kept[(i + n - 1) % n];
        const Vec2 &cur = kept[i];
        const Vec2 &next = kept[(i + 1) % n];
        const Vec2 e0 = cur - prev;
        const Vec2 e1 = next - cur;
        if (std::abs(cross(e0, e1)) <= 1e-12 * e0.norm() * e1.norm() && e0.dot(e1) > 0.0)
            continue;
        vertices.push_back(cur);
        sourceOf.push_back(int(i));
    }
    polygon.vertices = vertices;
    polygon.edgeSource = sourceOf;
    return polygon;
}

ConvexPolygon offsetInward(const ConvexPolygon &polygon, double distance)
{
    const std::size_t n = polygon.size();
    if (n < 3)
        return {};
    std::vector<HalfPlane> planes;
    planes.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        HalfPlane h = edgeHalfPlane(polygon.vertex(i), polygon.vertex(i + 1), polygon.edgeSource[i]);
        h.offset += distance;
        planes.push_back(h);
    }
    // Clip the original polygon by every moved edge (Sutherland-Hodgman, exact for convex
    // polygons). Each output edge carries the half-plane it lies on.
    std::vector<Vec2> points = polygon.vertices;
    std::vector<int> sources = polygon.edgeSource; // sources[i]: edge from points[i] to points[i+1]
    for (const HalfPlane &h : planes) {
        if (points.size() < 3)
            return {};
        std::vector<Vec2> outPoints;
        std::vector<int> outSources;
        const std::size_t m = points.size();
        for (std::size_t i = 0; i < m; ++i) {
            const Vec2 &a = points[i];
            const Vec2 &b = points[(i + 1) % m];
            const double da = h.normal.dot(a) - h.offset;
            const double db = h.normal.dot(b) - h.offset;
            if (da >= 0.0) {
                outPoints.push_back(a);
                outSources.push_back(sources[i]);
            }
            if ((da >= 0.0) != (db >= 0.0)) {
                const double t = da / (da - db);
                const Vec2 x = a + t * (b - a);
                outPoints.push_back(x);
                // Entering the half-plane: the edge from x continues on the clipped edge;
                // leaving it: the edge from x runs along the clipping line.
                outSources.push_back(da >= 0.0 ? h.source : sources[i]);
            }
        }
        // Merge points that coincide (an edge that shrank to nothing).
        std::vector<Vec2> mergedPoints;
        std::vector<int> mergedSources;
        for (std::size_t i = 0; i < outPoints.size(); ++i) {
            if (!mergedPoints.empty() && (outPoints[i] - mergedPoints.back()).norm() <= kSame) {
                mergedSources.back() = outSources[i];
                continue;
            }
            mergedPoints.push_back(outPoints[i]);
            mergedSources.push_back(outSources[i]);
        }
        while (mergedPoints.size() > 1 && (mergedPoints.back() - mergedPoints.front()).norm() <= kSame) {
            mergedPoints.pop_back();
            mergedSources.pop_back();
        }
        points = std::move(mergedPoints);
        sources = std::move(mergedSources);
    }
    if (points.size() < 3)
        return {};
    ConvexPolygon out;
    out.vertices = points;
    out.edgeSource = sources;
    if (out.area() <= 1e-9)
        return {};
    return out;
}

namespace {

// Least signed distance from a line (point a, inside normal) over one piece, whose start,
// end and (for arcs) centre, radius and start angle are known.
struct PieceShape {
    Vec2 start, end, centre;
    double radius {0.0};
    double startAngle {0.0}; // of start - centre
    double sweep {0.0};      // signed, of the radius vector (same sign as the curvature)
};

PieceShape shapeOf(const PathPiece &piece)
{
    PieceShape shape;
    shape.start = piece.start;
    shape.end = piece.end();
    if (piece.curvature != 0.0) {
        shape.radius = 1.0 / std::abs(piece.curvature);
        const double sign = piece.curvature > 0.0 ? 1.0 : -1.0;
        shape.centre = piece.start + sign * shape.radius * leftNormal(unitVector(piece.motionHeading()));
        const Vec2 r0 = piece.start - shape.centre;
        shape.startAngle = std::atan2(r0.y(), r0.x());
        shape.sweep = piece.sweep();
    }
    return shape;
}

double marginToLine(const PieceShape &shape, const Vec2 &a, const Vec2 &normal, double normalAngle)
{
    double best = std::min(normal.dot(shape.start - a), normal.dot(shape.end - a));
    if (shape.radius == 0.0)
        return best;
    // On an arc the distance to a line is least at the circle's point farthest along
    // -normal, if the arc passes it: its angle is normalAngle + pi.
    double offset = wrapAngle(normalAngle + kPi - shape.startAngle);
    if (shape.sweep < 0.0)
        offset = -offset;
    if (offset < 0.0)
        offset += kTwoPi;
    if (offset <= std::abs(shape.sweep))
        best = std::min(best, normal.dot(shape.centre - a) - shape.radius);
    return best;
}

} // namespace

double insideMargin(const ConvexPolygon &polygon, const PathPiece &piece)
{
    const PieceShape shape = shapeOf(piece);
    double margin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 &a = polygon.vertex(i);
        const Vec2 normal = leftNormal((polygon.vertex(i + 1) - a).normalized());
        margin = std::min(margin, marginToLine(shape, a, normal, std::atan2(normal.y(), normal.x())));
    }
    return margin;
}

double insideMargin(const ConvexPolygon &polygon, const std::vector<PathPiece> &pieces)
{
    // The edges' lines once for all pieces.
    struct Line {
        Vec2 a, normal;
        double angle;
    };
    std::vector<Line> lines;
    lines.reserve(polygon.size());
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const Vec2 normal = leftNormal((polygon.vertex(i + 1) - polygon.vertex(i)).normalized());
        lines.push_back({polygon.vertex(i), normal, std::atan2(normal.y(), normal.x())});
    }
    double margin = std::numeric_limits<double>::infinity();
    for (const PathPiece &piece : pieces) {
        const PieceShape shape = shapeOf(piece);
        for (const Line &line : lines)
            margin = std::min(margin, marginToLine(shape, line.a, line.normal, line.angle));
    }
    return margin;
}

} // namespace furrow
