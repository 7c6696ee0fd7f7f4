// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/pass_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::planning {

namespace {

constexpr double kRemainderTolerance = 1e-3; // [m] a strip narrower than this is not worth a pass

} // namespace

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

} // namespace furrow::planning
