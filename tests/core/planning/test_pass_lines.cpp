// SPDX-License-Identifier: GPL-3.0-or-later
// The pass lines of a region (planning/pass_lines), read by sweeping the polygons once, are
// the lines that reading each line's extent, span and crossing over every edge gives, to the
// bit: over random convex polygons at random angles, and over polygons whose vertices and
// horizontal edges lie exactly on the lines and on their swaths' edges (where two edges meet a
// line at one point and the first of them in index order is the one the scan keeps).
#include "geometry/convex_polygon.h"
#include "planning/pass_lines.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace furrow;
using namespace furrow::planning;

namespace {

// What passLines read before the sweep: each line over every edge.
std::vector<PassLine> scannedLines(const std::vector<double> &ys, double width, const ConvexPolygon &central,
                                   const ConvexPolygon &innermost)
{
    std::vector<PassLine> lines;
    for (double y : ys) {
        PassLine line;
        line.y = y;
        const auto cover = central.extentBetween(y - 0.5 * width, y + 0.5 * width);
        if (!cover)
            continue;
        line.coverLo = line.workLo = cover->first;
        line.coverHi = line.workHi = cover->second;
        if (const auto span = innermost.spanAtY(y)) {
            line.workLo = std::min(line.workLo, span->first);
            line.workHi = std::max(line.workHi, span->second);
        }
        line.crosses = crossing(central, y, line.crossLo, line.crossHi, line.edgeLo, line.edgeHi);
        lines.push_back(line);
    }
    return lines;
}

bool same(const PassLine &a, const PassLine &b)
{
    return a.y == b.y && a.workLo == b.workLo && a.workHi == b.workHi && a.coverLo == b.coverLo
        && a.coverHi == b.coverHi && a.crosses == b.crosses && a.edgeLo == b.edgeLo && a.edgeHi == b.edgeHi
        && (!a.crosses || (a.crossLo == b.crossLo && a.crossHi == b.crossHi));
}

ConvexPolygon randomPolygon(std::mt19937 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int count = 3 + int(unit(random) * 20);
    std::vector<double> angles;
    for (int i = 0; i < count; ++i)
        angles.push_back(2.0 * kPi * unit(random));
    std::sort(angles.begin(), angles.end());
    const double a = 20.0 + 300.0 * unit(random), b = a * (0.1 + 0.9 * unit(random));
    const double turn = 2.0 * kPi * unit(random);
    std::vector<Vec2> points;
    for (double t : angles) {
        const Vec2 p(a * std::cos(t), b * std::sin(t));
        points.push_back({std::cos(turn) * p.x() - std::sin(turn) * p.y(), std::sin(turn) * p.x() + std::cos(turn) * p.y()});
    }
    return makeConvexPolygon(points);
}

std::vector<double> linesOver(const ConvexPolygon &polygon, double first, double spacing)
{
    std::vector<double> ys;
    for (double y = polygon.minY() + first; y <= polygon.maxY(); y += spacing)
        ys.push_back(y);
    return ys;
}

} // namespace

class TestPassLines : public QObject {
    Q_OBJECT

private slots:
    void sweepReadsWhatTheScanReads();
    void verticesOnTheLines();
    void unsortedLinesGiveNone();
};

void TestPassLines::sweepReadsWhatTheScanReads()
{
    std::mt19937 random(4242);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int lines = 0, crossingBoth = 0;
    for (int i = 0; i < 300; ++i) {
        const ConvexPolygon loop = randomPolygon(random);
        if (loop.empty())
            continue;
        const double width = 1.0 + 11.0 * unit(random);
        const ConvexPolygon central = offsetInward(loop, 0.5 * width);
        if (central.empty())
            continue;
        // From below the region to above it: lines whose swath misses it are left out.
        const std::vector<double> ys = linesOver(loop, -width + 0.37 * unit(random), width * (0.5 + 0.5 * unit(random)));
        const auto swept = passLinesAt(ys, width, central, loop);
        const auto scanned = scannedLines(ys, width, central, loop);
        QCOMPARE(swept.size(), scanned.size());
        for (std::size_t k = 0; k < swept.size(); ++k) {
            QVERIFY2(same(swept[k], scanned[k]), qPrintable(QString("polygon %1 line %2 at y %3").arg(i).arg(k).arg(swept[k].y)));
            crossingBoth += swept[k].crosses ? 1 : 0;
        }
        lines += int(swept.size());
    }
    QVERIFY(lines > 10000);
    QVERIFY(crossingBoth > lines / 2);
}

void TestPassLines::verticesOnTheLines()
{
    // A hexagon and an octagon with horizontal top and bottom edges, their vertices' y on the
    // lines (spacing 2.5, width 5: also on the swaths' edges), and the same turned by a right
    // angle and by 45 degrees (vertices met by the lines two at a time).
    const std::vector<std::vector<Vec2>> shapes {
        {{0, 0}, {10, 0}, {15, 5}, {15, 10}, {10, 15}, {0, 15}, {-5, 10}, {-5, 5}},
        {{0, 0}, {20, 0}, {25, 12.5}, {20, 25}, {0, 25}, {-5, 12.5}},
        {{0, 0}, {10, 10}, {0, 20}, {-10, 10}},
        {{0, 0}, {30, 0}, {30, 7.5}, {0, 7.5}},
    };
    int lines = 0, onVertex = 0;
    for (const auto &shape : shapes) {
        const ConvexPolygon loop = makeConvexPolygon(shape);
        for (double width : {5.0, 2.5}) {
            const std::vector<double> ys = linesOver(loop, 0.0, 2.5);
            for (const ConvexPolygon &central : {loop, offsetInward(loop, 0.5 * width)}) {
                if (central.empty())
                    continue;
                const auto swept = passLinesAt(ys, width, central, loop);
                const auto scanned = scannedLines(ys, width, central, loop);
                QCOMPARE(swept.size(), scanned.size());
                for (std::size_t k = 0; k < swept.size(); ++k) {
                    QVERIFY2(same(swept[k], scanned[k]), qPrintable(QString("line %1 at y %2").arg(k).arg(swept[k].y)));
                    for (const Vec2 &v : central.vertices)
                        onVertex += v.y() == swept[k].y ? 1 : 0;
                }
                lines += int(swept.size());
            }
        }
    }
    QVERIFY(lines > 50);
    QVERIFY(onVertex > 20); // not vacuous: the ties were met
}

void TestPassLines::unsortedLinesGiveNone()
{
    const ConvexPolygon square = makeConvexPolygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
    QVERIFY(passLinesAt({5.0, 2.0}, 1.0, square, square).empty());
    QCOMPARE(passLinesAt({2.0, 5.0}, 1.0, square, square).size(), std::size_t(2));
}

QTEST_APPLESS_MAIN(TestPassLines)
#include "test_pass_lines.moc"
