// SPDX-License-Identifier: GPL-3.0-or-later
// The decomposition into convex cells (core/geometry/decomposition.h, issue 11): the cells are
// convex, do not overlap, together make the field less its grown obstacles, and their sides
// across the passes lie on the field's or an obstacle's boundary, where the passes end.
#include "geometry/decomposition.h"

#include "core/random_parcels.h"
#include "test_scale.h"

#include <QTest>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>

#include <cmath>
#include <random>

using namespace furrow;
namespace bg = boost::geometry;

namespace {

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>;
using MultiPolygon = bg::model::multi_polygon<Polygon>;

constexpr double kAreaTolerance = 1e-6; // relative
constexpr double kDistanceTolerance = 1e-6; // [m]

Polygon polygonOf(const std::vector<Vec2> &ring)
{
    Polygon polygon;
    for (const Vec2 &p : ring)
        bg::append(polygon.outer(), Point(p.x(), p.y()));
    bg::append(polygon.outer(), Point(ring.front().x(), ring.front().y()));
    bg::correct(polygon);
    return polygon;
}

// Convex and counter-clockwise, checked here rather than by the code under test.
bool convexCounterClockwise(const std::vector<Vec2> &ring)
{
    if (ring.size() < 3)
        return false;
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % ring.size()];
        const Vec2 &c = ring[(i + 2) % ring.size()];
        twice += cross(a, b);
        const Vec2 u = b - a, v = c - b;
        if (cross(u, v) < -1e-9 * u.norm() * v.norm())
            return false;
    }
    return twice > 0.0;
}

// Strictly inside a convex counter-clockwise ring, by more than the tolerance.
bool strictlyInside(const std::vector<Vec2> &ring, const Vec2 &p)
{
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 edge = ring[(i + 1) % ring.size()] - ring[i];
        if (cross(edge.normalized(), p - ring[i]) <= kDistanceTolerance)
            return false;
    }
    return true;
}

// Whether two convex rings' interiors are apart: an edge of one whose line has the other
// wholly on its outer side (the separating axis theorem), to the tolerance.
bool separated(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
{
    const auto apartBy = [](const std::vector<Vec2> &edges, const std::vector<Vec2> &other) {
        for (std::size_t i = 0; i < edges.size(); ++i) {
            const Vec2 edge = (edges[(i + 1) % edges.size()] - edges[i]).normalized();
            double deepest = -std::numeric_limits<double>::infinity();
            for (const Vec2 &p : other)
                deepest = std::max(deepest, cross(edge, p - edges[i]));
            if (deepest <= kDistanceTolerance)
                return true;
        }
        return false;
    };
    return apartBy(a, b) || apartBy(b, a);
}

double distanceToRing(const Vec2 &p, const std::vector<Vec2> &ring)
{
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % ring.size()];
        const Vec2 ab = b - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        least = std::min(least, (p - (a + t * ab)).norm());
    }
    return least;
}

// What every decomposition must be; returns the number of cells.
std::size_t checkCells(const Field &field, double direction, const QString &label)
{
    const std::vector<RegionPart> region = workableRegion(field);
    const std::vector<std::vector<Vec2>> cells = convexCells(region, direction);
    [&] {
        QVERIFY2(!cells.empty(), qPrintable(label));
        // The region: the field less every obstacle, the obstacles with their margins.
        const double area = regionArea(region);
        QVERIFY2(area <= field.netArea() * (1.0 + kAreaTolerance), qPrintable(label));
        double grown = 0.0;
        for (const Obstacle &obstacle : field.obstacles) {
            MultiPolygon inside;
            bg::intersection(polygonOf(grownObstacle(obstacle)), polygonOf(field.boundary), inside);
            grown += bg::area(inside);
        }
        QVERIFY2(std::abs(area - (field.area() - grown)) <= kAreaTolerance * field.area(),
                 qPrintable(label + QStringLiteral(": region %1 m2, field less grown obstacles %2 m2")
                                        .arg(area).arg(field.area() - grown)));

        MultiPolygon whole;
        for (const RegionPart &part : region) {
            Polygon polygon = polygonOf(part.outer);
            for (const std::vector<Vec2> &hole : part.holes) {
                polygon.inners().emplace_back();
                for (const Vec2 &p : hole)
                    bg::append(polygon.inners().back(), Point(p.x(), p.y()));
                bg::append(polygon.inners().back(), Point(hole.front().x(), hole.front().y()));
            }
            bg::correct(polygon);
            whole.push_back(polygon);
        }
        double sum = 0.0;
        for (std::size_t i = 0; i < cells.size(); ++i) {
            QVERIFY2(convexCounterClockwise(cells[i]), qPrintable(label + QStringLiteral(": cell %1 not convex").arg(i)));
            const Polygon cell = polygonOf(cells[i]);
            sum += bg::area(cell);
            // Inside the region: with the areas' sum equal to the region's and no overlaps, the
            // cells make the region. Every corner on or in it, and no obstacle's corner inside.
            // (Boost's overlays lose area where edges coincide, as cells' do: not used here.)
            for (const Vec2 &corner : cells[i])
                QVERIFY2(bg::distance(Point(corner.x(), corner.y()), whole) <= kDistanceTolerance * std::max(1.0, field.extent()),
                         qPrintable(label + QStringLiteral(": cell %1 leaves the region").arg(i)));
            for (const Obstacle &obstacle : field.obstacles)
                for (const Vec2 &corner : grownObstacle(obstacle))
                    QVERIFY2(!strictlyInside(cells[i], corner),
                             qPrintable(label + QStringLiteral(": cell %1 holds a corner of %2").arg(i).arg(obstacle.name.c_str())));
            for (std::size_t j = 0; j < i; ++j)
                QVERIFY2(separated(cells[i], cells[j]), qPrintable(label + QStringLiteral(": cells %1 and %2 overlap").arg(j).arg(i)));
            // Clear of every obstacle by its margin.
            for (const Obstacle &obstacle : field.obstacles)
                for (const Vec2 &corner : cells[i])
                    QVERIFY2(distanceToRing(corner, obstacle.ring) >= obstacle.margin - 1e-6,
                             qPrintable(label + QStringLiteral(": cell %1 within the margin of %2").arg(i).arg(obstacle.name.c_str())));
            // Its sides across the passes lie on the field's or a grown obstacle's boundary.
            const Vec2 along = unitVector(direction);
            for (std::size_t k = 0; k < cells[i].size(); ++k) {
                const Vec2 &a = cells[i][k];
                const Vec2 &b = cells[i][(k + 1) % cells[i].size()];
                if (std::abs(cross(along, (b - a).normalized())) < 1e-9)
                    continue; // a cut along the passes
                const Vec2 middle = 0.5 * (a + b);
                double nearest = distanceToRing(middle, field.boundary);
                for (const Obstacle &obstacle : field.obstacles)
                    nearest = std::min(nearest, distanceToRing(middle, grownObstacle(obstacle)));
                QVERIFY2(nearest < 1e-6 * std::max(1.0, field.extent()) + kDistanceTolerance,
                         qPrintable(label + QStringLiteral(": cell %1's side %2 is %3 m off every boundary").arg(i).arg(k).arg(nearest)));
            }
        }
        QVERIFY2(std::abs(sum - area) <= kAreaTolerance * field.area(),
                 qPrintable(label + QStringLiteral(": cells %1 m2, region %2 m2").arg(sum).arg(area)));
    }();
    return cells.size();
}

Field fieldOf(std::vector<Vec2> boundary, std::vector<Obstacle> obstacles = {})
{
    Field field;
    field.name = "test";
    field.boundary = std::move(boundary);
    field.obstacles = std::move(obstacles);
    return field;
}

Obstacle square(double x0, double y0, double x1, double y1, double margin)
{
    return Obstacle {"square", {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, margin};
}

} // namespace

Q_DECLARE_METATYPE(Field)

class TestDecomposition : public QObject {
    Q_OBJECT

private slots:
    void convexFieldIsOneCell();
    void shapes_data();
    void shapes();
    void grownObstacleKeepsItsMargin();
    void randomParcels();
};

void TestDecomposition::convexFieldIsOneCell()
{
    const Field hexagon = shiehHexagonField();
    for (double direction : {0.0, 0.3, 1.2, 2.5}) {
        QCOMPARE(checkCells(hexagon, direction, QStringLiteral("hexagon")), std::size_t(1));
        const std::vector<std::vector<Vec2>> cells = decomposeField(hexagon, direction);
        QCOMPARE(cells.front().size(), hexagon.boundary.size());
        QVERIFY(std::abs(bg::area(polygonOf(cells.front())) - hexagon.area()) < 1e-6);
    }
    // Clockwise, too.
    Field clockwise = hexagon;
    std::reverse(clockwise.boundary.begin(), clockwise.boundary.end());
    QCOMPARE(checkCells(clockwise, 0.7, QStringLiteral("clockwise hexagon")), std::size_t(1));
}

void TestDecomposition::shapes_data()
{
    QTest::addColumn<Field>("field");
    QTest::addColumn<double>("direction");
    QTest::addColumn<int>("cells");
    const std::vector<Vec2> l {{0, 0}, {200, 0}, {200, 60}, {60, 60}, {60, 150}, {0, 150}};
    QTest::newRow("L across") << fieldOf(l) << 0.0 << 2;
    QTest::newRow("L along") << fieldOf(l) << kPi / 2 << 2;
    const std::vector<Vec2> u {{0, 0}, {300, 0}, {300, 200}, {220, 200}, {220, 60}, {80, 60}, {80, 200}, {0, 200}};
    QTest::newRow("U across the arms") << fieldOf(u) << 0.0 << 3;
    QTest::newRow("U along the arms") << fieldOf(u) << kPi / 2 << 3;
    const std::vector<Vec2> t {{100, 0}, {160, 0}, {160, 120}, {260, 120}, {260, 180}, {0, 180}, {0, 120}, {100, 120}};
    QTest::newRow("T") << fieldOf(t) << 0.0 << 2;
    QTest::newRow("T along the stem") << fieldOf(t) << kPi / 2 << 3;
    const std::vector<Vec2> comb {{0, 0}, {250, 0}, {250, 200}, {190, 200}, {190, 50}, {155, 50},
                                  {155, 200}, {95, 200}, {95, 50}, {60, 50}, {60, 200}, {0, 200}};
    QTest::newRow("comb across the teeth") << fieldOf(comb) << 0.0 << 4;
    QTest::newRow("comb along the teeth") << fieldOf(comb) << kPi / 2 << 5;
    const std::vector<Vec2> rectangle {{0, 0}, {300, 0}, {300, 200}, {0, 200}};
    QTest::newRow("pond") << fieldOf(rectangle, {square(100, 80, 140, 120, 0.0)}) << 0.0 << 4;
    QTest::newRow("pond with a margin") << fieldOf(rectangle, {square(100, 80, 140, 120, 5.0)}) << 0.0 << 4;
    QTest::newRow("two ponds side by side")
        << fieldOf(rectangle, {square(50, 80, 90, 120, 0.0), square(200, 80, 240, 120, 0.0)}) << 0.0 << 5;
    QTest::newRow("a slanted pond") << fieldOf(rectangle, {Obstacle {"", {{150, 50}, {200, 100}, {150, 150}, {100, 100}}, 1.0}})
                                    << 0.0 << 6;
    QTest::newRow("three ponds at an angle")
        << fieldOf(rectangle, {square(30, 30, 60, 60, 2.0), square(150, 90, 170, 110, 1.0), square(220, 140, 260, 170, 0.5)})
        << 0.4 << -1;
}

void TestDecomposition::shapes()
{
    QFETCH(Field, field);
    QFETCH(double, direction);
    QFETCH(int, cells);
    QVERIFY(testing::wellFormed(field));
    const std::size_t found = checkCells(field, direction, QString::fromLatin1(QTest::currentDataTag()));
    if (QTest::currentTestFailed())
        return;
    if (cells >= 0)
        QCOMPARE(int(found), cells);
    // Shifted and turned with the direction, the same cells.
    Field moved = field;
    const double turn = 0.9;
    const auto place = [turn](const Vec2 &p) {
        return Vec2(std::cos(turn) * p.x() - std::sin(turn) * p.y() + 512.25, std::sin(turn) * p.x() + std::cos(turn) * p.y() - 77.5);
    };
    for (Vec2 &p : moved.boundary)
        p = place(p);
    for (Obstacle &obstacle : moved.obstacles)
        for (Vec2 &p : obstacle.ring)
            p = place(p);
    QCOMPARE(checkCells(moved, direction + turn, QStringLiteral("moved")), found);
}

void TestDecomposition::grownObstacleKeepsItsMargin()
{
    const Obstacle pond = square(0, 0, 10, 10, 2.0);
    const std::vector<Vec2> grown = grownObstacle(pond);
    QCOMPARE(grown.size(), std::size_t(4)); // mitred, not rounded
    QVERIFY(std::abs(bg::area(polygonOf(grown)) - 14.0 * 14.0) < 1e-6);
    // A triangle's sharp corners: every point of the grown ring at least the margin away.
    const Obstacle spike {"spike", {{0, 0}, {40, 0}, {20, 3}}, 1.5};
    const std::vector<Vec2> around = grownObstacle(spike);
    for (std::size_t i = 0; i < around.size(); ++i)
        for (double t : {0.0, 0.25, 0.5, 0.75})
            QVERIFY(distanceToRing(around[i] + t * (around[(i + 1) % around.size()] - around[i]), spike.ring) >= 1.5 - 1e-9);
    QCOMPARE(grownObstacle(square(0, 0, 1, 1, 0.0)).size(), std::size_t(4));
}

void TestDecomposition::randomParcels()
{
    // A fixed seed: the same few hundred parcels every run.
    std::mt19937 random(20261217);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int count = testing::scaledCount(400, 40);
    std::size_t most = 0;
    std::size_t obstacles = 0;
    for (int k = 0; k < count; ++k) {
        const auto shape = testing::ParcelShape(k % 4);
        const Field field = testing::randomParcel(shape, random, 100.0 + 400.0 * unit(random), 20.0, 3);
        const double direction = unit(random) * kPi;
        const QString label = QStringLiteral("parcel %1 (%2, %3 obstacles, direction %4 rad)")
                                  .arg(k).arg(testing::shapeName(shape)).arg(field.obstacles.size()).arg(direction);
        most = std::max(most, checkCells(field, direction, label));
        obstacles += field.obstacles.size();
        if (QTest::currentTestFailed())
            return;
    }
    qInfo("%d parcels with %zu obstacles in all, at most %zu cells", count, obstacles, most);
    QVERIFY(obstacles >= std::size_t(count)); // about 1.5 a parcel: the obstacles are tried
}

QTEST_APPLESS_MAIN(TestDecomposition)
#include "test_decomposition.moc"
