// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/projection.h"

#include <QTest>

#include <geodesic.h>

#include <cstdlib>
#include <thread>

using namespace furrow;

namespace {

// WGS 84 (NIMA TR8350.2): the ellipsoid of GeoJSON coordinates.
constexpr double kWgs84SemiMajorAxis = 6378137.0;          // [m]
constexpr double kWgs84Flattening = 1.0 / 298.257223563;

// A square of side `side` metres on the ellipsoid, built with geodesics (Karney 2013,
// PROJ's geodesic.h), independently of the projection under test: from the south-west
// corner east, then north at a right angle, and north from the start.
std::vector<Vec2> geodesicSquare(double longitude, double latitude, double side)
{
    geod_geodesic g {};
    geod_init(&g, kWgs84SemiMajorAxis, kWgs84Flattening);
    double eastLat = 0, eastLon = 0, azimuthAtEast = 0;
    geod_direct(&g, latitude, longitude, 90.0, side, &eastLat, &eastLon, &azimuthAtEast);
    double neLat = 0, neLon = 0, northLat = 0, northLon = 0;
    geod_direct(&g, eastLat, eastLon, azimuthAtEast - 90.0, side, &neLat, &neLon, nullptr);
    geod_direct(&g, latitude, longitude, 0.0, side, &northLat, &northLon, nullptr);
    return {{longitude, latitude}, {eastLon, eastLat}, {neLon, neLat}, {northLon, northLat}};
}

double geodesicArea(const std::vector<Vec2> &lonLat)
{
    geod_geodesic g {};
    geod_init(&g, kWgs84SemiMajorAxis, kWgs84Flattening);
    std::vector<double> lats, lons;
    for (const Vec2 &p : lonLat) {
        lons.push_back(p.x());
        lats.push_back(p.y());
    }
    double area = 0, perimeter = 0;
    geod_polygonarea(&g, lats.data(), lons.data(), int(lonLat.size()), &area, &perimeter);
    return std::abs(area);
}

double angleAt(const std::vector<Vec2> &p, std::size_t i)
{
    const std::size_t n = p.size();
    const Vec2 a = p[(i + n - 1) % n] - p[i], b = p[(i + 1) % n] - p[i];
    return std::atan2(std::abs(cross(a, b)), a.dot(b));
}

} // namespace

class TestProjection : public QObject {
    Q_OBJECT

private slots:
    void squareKeepsItsSize_data();
    void squareKeepsItsSize();
    void backToWgs84();
    void referenceIsCentredOnTheField();
    void outOfRangeCoordinatesAreRefused_data();
    void outOfRangeCoordinatesAreRefused();
    void badProjectionIsReported();
    void missingProjDatabaseIsReported();
    void sameResultsFromManyThreads();
};

void TestProjection::squareKeepsItsSize_data()
{
    QTest::addColumn<double>("longitude");
    QTest::addColumn<double>("latitude");
    QTest::addColumn<double>("side");      // [m]
    QTest::addColumn<double>("tolerance"); // [m]
    QTest::newRow("100 m near 42.5 N 26.5 E") << 26.5 << 42.5 << 100.0 << 0.05;
    QTest::newRow("100 m near 42.5 N 26.5 E, off the grid") << 26.4871 << 42.5133 << 100.0 << 0.05;
    QTest::newRow("10 km near 42.5 N 26.5 E") << 26.5 << 42.5 << 10'000.0 << 0.05;
    QTest::newRow("1 km near the equator") << -60.0 << 0.0 << 1000.0 << 0.05;
    QTest::newRow("1 km at 69 N") << 18.9 << 69.6 << 1000.0 << 0.05;
    QTest::newRow("1 km at 45 S") << 170.5 << -45.0 << 1000.0 << 0.05;
}

void TestProjection::squareKeepsItsSize()
{
    QFETCH(double, longitude);
    QFETCH(double, latitude);
    QFETCH(double, side);
    QFETCH(double, tolerance);
    const std::vector<Vec2> lonLat = geodesicSquare(longitude, latitude, side);
    const Loaded<Projected> projected = projectToLocal(lonLat);
    QVERIFY(projected.ok());
    QVERIFY(projected.problems.empty());
    const std::vector<Vec2> &p = projected.value->points;
    QCOMPARE(p.size(), std::size_t(4));
    for (std::size_t i = 0; i < 4; ++i) {
        const double length = (p[(i + 1) % 4] - p[i]).norm();
        QVERIFY2(std::abs(length - side) < tolerance,
                 qPrintable(QStringLiteral("side %1 is %2 m").arg(i).arg(length, 0, 'f', 4)));
        QVERIFY2(std::abs(angleAt(p, i) - kPi / 2) < tolerance / side,
                 qPrintable(QStringLiteral("corner %1 is %2°").arg(i).arg(degrees(angleAt(p, i)), 0, 'f', 5)));
    }
    for (std::size_t i = 0; i < 2; ++i)
        QVERIFY(std::abs((p[i + 2] - p[i]).norm() - side * std::sqrt(2.0)) < tolerance);
    // North is up and east is right: the side along the meridian points along +y and the
    // one leaving east along +x, up to the meridian convergence at the corner and the
    // curvature of a geodesic against its parallel (both below 0.001 rad here).
    constexpr double kDirectionTolerance = 2e-3; // [rad]
    QVERIFY(std::abs(std::atan2(p[3].x() - p[0].x(), p[3].y() - p[0].y())) < kDirectionTolerance);
    QVERIFY(std::abs(std::atan2(p[1].y() - p[0].y(), p[1].x() - p[0].x())) < kDirectionTolerance);
    const double area = std::abs(0.5 * (cross(p[0], p[1]) + cross(p[1], p[2]) + cross(p[2], p[3]) + cross(p[3], p[0])));
    QVERIFY(std::abs(area - geodesicArea(lonLat)) < 4.0 * side * tolerance);
}

void TestProjection::backToWgs84()
{
    const std::vector<Vec2> lonLat = geodesicSquare(26.5, 42.5, 100.0);
    const Loaded<Projected> projected = projectToLocal(lonLat);
    QVERIFY(projected.ok());
    const Loaded<std::vector<Vec2>> back = projectToWgs84(projected.value->points, projected.value->reference);
    QVERIFY(back.ok());
    QVERIFY(back.problems.empty());
    for (std::size_t i = 0; i < lonLat.size(); ++i) {
        QVERIFY(std::abs((*back.value)[i].x() - lonLat[i].x()) < 1e-9); // 1e-9° is 0.1 mm
        QVERIFY(std::abs((*back.value)[i].y() - lonLat[i].y()) < 1e-9);
    }
    // A point 50 m east and 50 m north of the origin, found again with a geodesic.
    geod_geodesic g {};
    geod_init(&g, kWgs84SemiMajorAxis, kWgs84Flattening);
    const GeoReference reference {26.5, 42.5, localPlaneDefinition(26.5, 42.5)};
    const Loaded<std::vector<Vec2>> corner = projectToWgs84({Vec2(50.0, 50.0)}, reference);
    QVERIFY(corner.ok());
    double distance = 0, azimuth = 0;
    geod_inverse(&g, 42.5, 26.5, (*corner.value)[0].y(), (*corner.value)[0].x(), &distance, &azimuth, nullptr);
    QVERIFY(std::abs(distance - 50.0 * std::sqrt(2.0)) < 0.01);
    QVERIFY(std::abs(azimuth - 45.0) < 0.01); // the meridian convergence at the origin is zero
    // A reference without a PROJ text (written by hand) uses the standard plane at its origin.
    const Loaded<std::vector<Vec2>> bare = projectToWgs84({Vec2(50.0, 50.0)}, GeoReference {26.5, 42.5, ""});
    QVERIFY(bare.ok());
    QCOMPARE((*bare.value)[0], (*corner.value)[0]);
}

void TestProjection::referenceIsCentredOnTheField()
{
    const std::vector<Vec2> lonLat {{26.50, 42.50}, {26.52, 42.50}, {26.52, 42.51}, {26.50, 42.51}};
    const Loaded<Projected> projected = projectToLocal(lonLat);
    QVERIFY(projected.ok());
    const GeoReference &r = projected.value->reference;
    QVERIFY(std::abs(r.originLongitude - 26.51) < 1e-12);
    QVERIFY(std::abs(r.originLatitude - 42.505) < 1e-12);
    QCOMPARE(r.projection, localPlaneDefinition(r.originLongitude, r.originLatitude));
    QVERIFY(QString::fromStdString(r.projection).startsWith("+proj=tmerc +lat_0=42.50"));
    Vec2 sum(0, 0);
    for (const Vec2 &p : projected.value->points)
        sum += p;
    QVERIFY(std::abs(sum.x()) < 1e-6); // symmetric about the central meridian
    QVERIFY(checkGeoReference(r).empty());
}

void TestProjection::outOfRangeCoordinatesAreRefused_data()
{
    QTest::addColumn<double>("longitude");
    QTest::addColumn<double>("latitude");
    QTest::newRow("latitude 91") << 26.5 << 91.0;
    QTest::newRow("longitude -180.5") << -180.5 << 42.5;
    QTest::newRow("projected metres") << 360175.0 << 4706075.0;
    QTest::newRow("not a number") << std::nan("") << 42.5;
    QTest::newRow("infinite") << 26.5 << -std::numeric_limits<double>::infinity();
}

void TestProjection::outOfRangeCoordinatesAreRefused()
{
    QFETCH(double, longitude);
    QFETCH(double, latitude);
    const Loaded<Projected> projected = projectToLocal({{26.5, 42.5}, {longitude, latitude}, {26.6, 42.6}});
    QVERIFY(!projected.ok());
    QCOMPARE(projected.problems.size(), std::size_t(1));
    QCOMPARE(projected.problems[0].code, ProblemCode::GeoJsonCoordinateOutOfRange);
    QCOMPARE(projected.problems[0].index, 1);
    const GeoReference bad {longitude, latitude, ""};
    QCOMPARE(checkGeoReference(bad).at(0).code, ProblemCode::GeoJsonCoordinateOutOfRange);
}

void TestProjection::badProjectionIsReported()
{
    const GeoReference nonsense {26.5, 42.5, "+proj=nonexistent +type=crs"};
    const Loaded<std::vector<Vec2>> back = projectToWgs84({Vec2(0, 0)}, nonsense);
    QVERIFY(!back.ok());
    QCOMPARE(back.problems.size(), std::size_t(1));
    QCOMPARE(back.problems[0].code, ProblemCode::ProjectionFailed);
    QVERIFY2(!back.problems[0].detail.empty(), "PROJ's reason is kept");
    QCOMPARE(checkGeoReference(nonsense).at(0).code, ProblemCode::ProjectionFailed);
}

void TestProjection::missingProjDatabaseIsReported()
{
    // As on a machine without proj-data: PROJ cannot find proj.db, and says so.
    QTemporaryDir empty;
    const QByteArray saved = qgetenv("PROJ_DATA");
    const bool had = qEnvironmentVariableIsSet("PROJ_DATA");
    qputenv("PROJ_DATA", empty.path().toUtf8());
    const Loaded<Projected> projected = projectToLocal(geodesicSquare(26.5, 42.5, 100.0));
    if (had)
        qputenv("PROJ_DATA", saved);
    else
        qunsetenv("PROJ_DATA");
    QVERIFY(!projected.ok());
    QCOMPARE(projected.problems.at(0).code, ProblemCode::ProjectionFailed);
    QVERIFY2(QString::fromStdString(projected.problems[0].detail).contains("proj.db"), projected.problems[0].detail.c_str());
    // And with the database back, it works again.
    QVERIFY(projectToLocal(geodesicSquare(26.5, 42.5, 100.0)).ok());
}

void TestProjection::sameResultsFromManyThreads()
{
    const std::vector<Vec2> lonLat = geodesicSquare(26.5, 42.5, 100.0);
    const std::vector<Vec2> expected = projectToLocal(lonLat).value->points;
    constexpr int kThreads = 4;
    std::vector<int> mismatches(kThreads, 0);
    std::vector<std::thread> threads;
    for (int t = 0; t < kThreads; ++t) {
        threads.emplace_back([&, t] {
            for (int i = 0; i < 50; ++i) {
                const Loaded<Projected> projected = projectToLocal(lonLat);
                if (!projected.ok() || projected.value->points != expected)
                    ++mismatches[std::size_t(t)];
            }
        });
    }
    for (std::thread &thread : threads)
        thread.join();
    QCOMPARE(mismatches, std::vector<int>(kThreads, 0));
}

QTEST_GUILESS_MAIN(TestProjection)
#include "test_projection.moc"
