// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/coverage.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include <cmath>

namespace furrow {

namespace bg = boost::geometry;

namespace {

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>; // clockwise, closed
using MultiPolygon = bg::model::multi_polygon<Polygon>;

// Arcs are flattened to chords no more than this far from the arc. [m]
constexpr double kChordError = 0.01;
// Footprints are grown by this much on every side. Neighbouring swaths touch exactly (the
// spacing equals the width), and Boost.Geometry 1.74's union loses area where edges of two
// polygons coincide; a tenth of a millimetre of overlap makes them cross cleanly. It adds at
// most the path length times 0.2 mm to the worked area. [m]
constexpr double kOverlap = 1e-4;

Polygon toPolygon(const std::vector<Vec2> &points)
{
    Polygon polygon;
    for (const Vec2 &p : points)
        bg::append(polygon.outer(), Point(p.x(), p.y()));
    if (!points.empty())
        bg::append(polygon.outer(), Point(points.front().x(), points.front().y()));
    bg::correct(polygon);
    return polygon;
}

// Union of many polygons, pairwise in a balanced tree: far cheaper than adding one at a time.
MultiPolygon unionOf(std::vector<MultiPolygon> parts)
{
    if (parts.empty())
        return {};
    while (parts.size() > 1) {
        std::vector<MultiPolygon> next;
        next.reserve(parts.size() / 2 + 1);
        for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
            MultiPolygon merged;
            bg::union_(parts[i], parts[i + 1], merged);
            next.push_back(std::move(merged));
        }
        if (parts.size() % 2 == 1)
            next.push_back(std::move(parts.back()));
        parts = std::move(next);
    }
    return parts.front();
}

} // namespace

std::vector<Vec2> footprint(const PathPiece &piece, double width, double trail)
{
    const double half = 0.5 * width + kOverlap;
    const double direction = piece.motionHeading();
    // The implement is `trail` behind the reference point along the direction of travel.
    const Vec2 shift = -trail * unitVector(direction);
    std::vector<Vec2> left, right;
    int steps = 1;
    if (piece.curvature != 0.0) {
        const double radius = 1.0 / std::abs(piece.curvature);
        const double outer = radius + half;
        const double sweep = std::abs(piece.sweep());
        const double step = 2.0 * std::acos(std::max(0.0, 1.0 - kChordError / outer));
        steps = std::max(1, int(std::ceil(sweep / std::max(step, 1e-3))));
    }
    for (int i = 0; i <= steps; ++i) {
        const double s = piece.length * i / steps;
        const Vec2 p = piece.pointAt(s) + shift;
        const double theta = direction + piece.curvature * s;
        const Vec2 normal = leftNormal(unitVector(theta));
        left.push_back(p + half * normal);
        right.push_back(p - half * normal);
    }
    // Grow the ends too, so that pieces end to end overlap.
    const Vec2 back = -kOverlap * unitVector(direction);
    const Vec2 ahead = kOverlap * unitVector(direction + piece.sweep());
    right.front() += back;
    left.front() += back;
    right.back() += ahead;
    left.back() += ahead;
    std::vector<Vec2> outline = right;
    outline.insert(outline.end(), left.rbegin(), left.rend());
    return outline;
}

Coverage computeCoverage(const std::vector<Vec2> &fieldBoundary, const std::vector<PathPiece> &workPieces, double width,
                         double trail)
{
    Coverage result;
    const Polygon field = toPolygon(fieldBoundary);
    const double fieldArea = std::abs(bg::area(field));
    std::vector<MultiPolygon> parts;
    parts.reserve(workPieces.size());
    for (const PathPiece &piece : workPieces) {
        if (piece.length <= 0.0)
            continue;
        Polygon polygon = toPolygon(footprint(piece, width, trail));
        result.footprintArea += std::abs(bg::area(polygon));
        parts.push_back(MultiPolygon {polygon});
    }
    const MultiPolygon worked = unionOf(std::move(parts));
    const double unionArea = std::abs(bg::area(worked));
    MultiPolygon inside;
    bg::intersection(worked, field, inside);
    result.workedArea = std::abs(bg::area(inside));
    result.doubleWorkedArea = std::max(0.0, result.footprintArea - unionArea);
    result.unworkedArea = std::max(0.0, fieldArea - result.workedArea);
    MultiPolygon gaps;
    bg::difference(field, worked, gaps);
    for (const Polygon &gap : gaps) {
        const double area = std::abs(bg::area(gap));
        if (area < kSmallestGap)
            continue;
        std::vector<Vec2> outline;
        for (const Point &p : gap.outer())
            outline.emplace_back(p.x(), p.y());
        if (outline.size() > 1)
            outline.pop_back(); // Boost's rings are closed
        result.gaps.push_back({std::move(outline), area});
    }
    return result;
}

} // namespace furrow
