// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/pass_lines.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow::planning {

namespace {

constexpr double kRemainderTolerance = 1e-3; // [m] a strip narrower than this is not worth a pass

// Where the line y crosses edge i from a to b, if it does, widening [lo, hi] and keeping the
// edges of its ends. Counter-clockwise: edges going down are on the left (low x), going up on
// the right.
void takeCrossing(const Vec2 &a, const Vec2 &b, std::size_t i, double y, double &lo, double &hi, int &edgeLo,
                  int &edgeHi)
{
    if (a.y() == b.y() || (a.y() - y) * (b.y() - y) > 0.0)
        return;
    const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
    if (b.y() < a.y() && x < lo) {
        lo = x;
        edgeLo = int(i);
    }
    if (b.y() > a.y() && x > hi) {
        hi = x;
        edgeHi = int(i);
    }
}

} // namespace

// Where the line y crosses the polygon, with the edges it crosses.
bool crossing(const ConvexPolygon &polygon, double y, double &lo, double &hi, int &edgeLo, int &edgeHi)
{
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (std::size_t i = 0; i < polygon.size(); ++i)
        takeCrossing(polygon.vertex(i), polygon.vertex(i + 1), i, y, lo, hi, edgeLo, edgeHi);
    return lo <= hi && edgeLo >= 0 && edgeHi >= 0;
}

namespace {

// A polygon read along lines y given in increasing order: the vertices within a strip and the
// edges whose y-range holds a line, each found from where the last line left off, so that the
// lines of a region cost O(lines + vertices) instead of O(lines x vertices) (a 180 ha field's
// automatic headland and direction searches spent three quarters of their time in the scans).
// What is read is exactly what ConvexPolygon::extentBetween and crossing() read, in the same
// order where it matters, so the lines are the same to the bit.
class PolygonSweep {
public:
    explicit PolygonSweep(const ConvexPolygon &polygon)
    {
        const std::size_t n = polygon.size();
        points_.assign(polygon.vertices.begin(), polygon.vertices.end());
        if (n > 0)
            points_.push_back(polygon.vertices.front()); // edge i runs from point i to i + 1
        low_.resize(n);
        high_.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            low_[i] = std::min(points_[i].y(), points_[i + 1].y());
            high_[i] = std::max(points_[i].y(), points_[i + 1].y());
        }
        byY_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            byY_[i] = i;
        std::sort(byY_.begin(), byY_.end(), [&](std::size_t a, std::size_t b) { return points_[a].y() < points_[b].y(); });
        byLow_ = byY_;
        std::sort(byLow_.begin(), byLow_.end(), [&](std::size_t a, std::size_t b) { return low_[a] < low_[b]; });
    }

    // extentBetween(y0, y1), y0 and y1 no lower than at the call before.
    std::optional<std::pair<double, double>> extentBetween(double y0, double y1)
    {
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        while (firstInStrip_ < byY_.size() && points_[byY_[firstInStrip_]].y() < y0)
            ++firstInStrip_;
        for (std::size_t k = firstInStrip_; k < byY_.size() && points_[byY_[k]].y() <= y1; ++k) {
            lo = std::min(lo, points_[byY_[k]].x());
            hi = std::max(hi, points_[byY_[k]].x());
        }
        crossingsAt(y0, lower_, lo, hi);
        crossingsAt(y1, upper_, lo, hi);
        if (!(lo <= hi))
            return std::nullopt;
        return std::make_pair(lo, hi);
    }

    // crossing(polygon, y, ...), y no lower than at the call before.
    bool crossing(double y, double &lo, double &hi, int &edgeLo, int &edgeHi)
    {
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (std::size_t i : edgesAt(y, centre_))
            takeCrossing(points_[i], points_[i + 1], i, y, lo, hi, edgeLo, edgeHi);
        return lo <= hi && edgeLo >= 0 && edgeHi >= 0;
    }

private:
    // The edges whose y-range [low, high] holds y, in index order (the order the scans keep
    // their first of equal values in), for y no lower than at the last call on it.
    struct Active {
        std::size_t next {0};
        std::vector<std::size_t> edges;
    };

    // extentBetween's edges crossed strictly at y.
    void crossingsAt(double y, Active &active, double &lo, double &hi)
    {
        for (std::size_t i : edgesAt(y, active)) {
            const Vec2 &a = points_[i];
            const Vec2 &b = points_[i + 1];
            if ((a.y() - y) * (b.y() - y) < 0.0) {
                const double x = a.x() + (y - a.y()) / (b.y() - a.y()) * (b.x() - a.x());
                lo = std::min(lo, x);
                hi = std::max(hi, x);
            }
        }
    }

    const std::vector<std::size_t> &edgesAt(double y, Active &active)
    {
        bool added = false;
        while (active.next < byLow_.size() && low_[byLow_[active.next]] <= y) {
            active.edges.push_back(byLow_[active.next++]);
            added = true;
        }
        std::size_t kept = 0;
        for (std::size_t edge : active.edges)
            if (high_[edge] >= y)
                active.edges[kept++] = edge;
        active.edges.resize(kept);
        if (added)
            std::sort(active.edges.begin(), active.edges.end());
        return active.edges;
    }

    std::vector<Vec2> points_;       ///< the vertices, the first again at the end
    std::vector<double> low_, high_; ///< per edge: its lower and higher end's y
    std::vector<std::size_t> byY_;   ///< vertices by increasing y
    std::vector<std::size_t> byLow_; ///< edges by their lower end's y
    std::size_t firstInStrip_ {0};
    Active lower_, upper_, centre_;
};

} // namespace

std::vector<PassLine> passLinesAt(const std::vector<double> &ys, double width, const ConvexPolygon &central,
                                  const ConvexPolygon &innermostLoop)
{
    std::vector<PassLine> lines;
    lines.reserve(ys.size());
    if (!std::is_sorted(ys.begin(), ys.end()))
        return lines;
    PolygonSweep region(central), loop(innermostLoop);
    for (double y : ys) {
        PassLine line;
        line.y = y;
        const auto cover = region.extentBetween(y - 0.5 * width, y + 0.5 * width);
        // The loop's sweep reads every line, a pass or not, so that it only moves on.
        const auto loopSpan = loop.extentBetween(y, y);
        double crossLo = 0.0, crossHi = 0.0;
        int edgeLo = -1, edgeHi = -1;
        const bool crosses = region.crossing(y, crossLo, crossHi, edgeLo, edgeHi);
        if (!cover)
            continue;
        line.coverLo = cover->first;
        line.coverHi = cover->second;
        line.workLo = line.coverLo;
        line.workHi = line.coverHi;
        // Rule 5: the ends are computed on the innermost headland loop.
        if (loopSpan) {
            line.workLo = std::min(line.workLo, loopSpan->first);
            line.workHi = std::max(line.workHi, loopSpan->second);
        }
        line.crosses = crosses;
        line.crossLo = crossLo;
        line.crossHi = crossHi;
        line.edgeLo = edgeLo;
        line.edgeHi = edgeHi;
        lines.push_back(line);
    }
    return lines;
}

std::vector<PassLine> passLines(const Context &ctx, const ConvexPolygon &central, const ConvexPolygon &innermostLoop)
{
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
    return passLinesAt(ys, ctx.w, central, innermostLoop);
}

} // namespace furrow::planning
