// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/headland_loops.h"

#include <algorithm>
#include <cmath>

namespace furrow {

ConvexPolygon rotatedToStartEdge(const ConvexPolygon &polygon)
{
    if (polygon.empty())
        return polygon;
    const auto first = std::min_element(polygon.edgeSource.begin(), polygon.edgeSource.end());
    const std::size_t shift = std::size_t(first - polygon.edgeSource.begin());
    ConvexPolygon out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        out.vertices.push_back(polygon.vertex(i + shift));
        out.edgeSource.push_back(polygon.edgeSource[(i + shift) % polygon.size()]);
    }
    return out;
}

ConvexPolygon withoutShortEdges(const ConvexPolygon &polygon, double shortest, double largestBulge)
{
    ConvexPolygon out = polygon;
    for (bool merged = true; merged && out.size() > 3;) {
        merged = false;
        const std::size_t n = out.size();
        for (std::size_t i = 0; i < n && out.size() > 3; ++i) {
            const Vec2 a = out.vertex(i);
            const Vec2 b = out.vertex(i + 1);
            if ((b - a).norm() >= shortest)
                continue;
            // Extend the edges before and after until they meet, replacing a and b.
            const Vec2 before = out.vertex(i + n - 1);
            const Vec2 after = out.vertex(i + 2);
            const Vec2 u = (a - before).normalized();
            const Vec2 v = (after - b).normalized();
            const double denominator = cross(u, v);
            if (denominator <= 1e-12)
                continue; // the two edges do not meet ahead (the corners turn more than 180 degrees)
            const double lambda = cross(b - a, v) / denominator;
            const Vec2 meet = a + lambda * u;
            // How far the new corner sticks out beyond the dropped edge's line.
            const Vec2 normal = leftNormal((b - a).normalized());
            const double bulge = -normal.dot(meet - a);
            if (lambda < 0.0 || bulge > largestBulge)
                continue;
            std::vector<Vec2> vertices;
            std::vector<int> sources;
            for (std::size_t k = 0; k < n; ++k) {
                if (k == i) {
                    vertices.push_back(meet);
                    sources.push_back(out.edgeSource[(i + 1) % n]);
                } else if (k != (i + 1) % n) {
                    vertices.push_back(out.vertices[k]);
                    sources.push_back(out.edgeSource[k]);
                }
            }
            out.vertices = std::move(vertices);
            out.edgeSource = std::move(sources);
            merged = true;
            break;
        }
    }
    return out;
}

ConvexPolygon rotatedToSource(const ConvexPolygon &polygon, int source, int edgeCount)
{
    if (polygon.empty() || edgeCount <= 0)
        return polygon;
    std::size_t shift = 0;
    int best = edgeCount;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const int after = ((polygon.edgeSource[i] - source) % edgeCount + edgeCount) % edgeCount;
        if (after < best) {
            best = after;
            shift = i;
        }
    }
    ConvexPolygon out;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        out.vertices.push_back(polygon.vertex(i + shift));
        out.edgeSource.push_back(polygon.edgeSource[(i + shift) % polygon.size()]);
    }
    return out;
}

std::vector<LoopPolygon> loopPolygons(const ConvexPolygon &field, const std::vector<double> &offsets,
                                      double shortestEdge, double largestBulge)
{
    std::vector<LoopPolygon> loops;
    for (double offset : offsets) {
        ConvexPolygon polygon = offsetInward(field, offset);
        if (polygon.empty())
            break;
        polygon = withoutShortEdges(polygon, shortestEdge, largestBulge);
        loops.push_back({rotatedToStartEdge(polygon), offset});
    }
    return loops;
}

std::vector<double> bandOffsets(double width, double implementWidth, double spacing, double inset)
{
    // Loop j runs at inset + w/2 + j s and works out to inset + w + j s from the boundary.
    constexpr double kRounding = 1e-9;
    const int count = std::max(1, int(std::ceil((width - inset - implementWidth) / spacing - kRounding)) + 1);
    std::vector<double> offsets;
    for (int j = 0; j < count; ++j)
        offsets.push_back(inset + 0.5 * implementWidth + j * spacing);
    return offsets;
}

namespace {

// Rule 6's sliver test: three edges, the vertex opposite the longest edge closer to it
// than half the implement width.
bool isSliver(const ConvexPolygon &polygon, double implementWidth)
{
    if (polygon.size() > 3)
        return false;
    std::size_t longest = 0;
    double best = -1.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const double length = (polygon.vertex(i + 1) - polygon.vertex(i)).norm();
        if (length > best) {
            best = length;
            longest = i;
        }
    }
    return polygon.edgeDistance(longest, polygon.vertex(longest + 2)) < 0.5 * implementWidth;
}

} // namespace

std::vector<LoopPolygon> spiralLoops(const ConvexPolygon &field, double implementWidth, double spacing, int limit,
                                     double shortestEdge, double largestBulge, double inset)
{
    std::vector<LoopPolygon> loops;
    for (int j = 0; j < limit; ++j) {
        const double offset = inset + 0.5 * implementWidth + j * spacing;
        ConvexPolygon polygon = offsetInward(field, offset);
        if (polygon.empty() || (j > 0 && isSliver(polygon, implementWidth)))
            break;
        polygon = withoutShortEdges(polygon, shortestEdge, largestBulge);
        loops.push_back({rotatedToStartEdge(polygon), offset});
    }
    return loops;
}

} // namespace furrow
