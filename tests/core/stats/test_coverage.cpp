// SPDX-License-Identifier: GPL-3.0-or-later
// Coverage from the implement's real track (core/stats/coverage.h): mounted as the rigid
// strips always were, trailed against an independent raster of the implement's lowered
// positions (the doc's pursuit form, ../shared/docs/trailed-kinematics.md).
#include "planning/planner.h"
#include "stats/coverage.h"

#include <QTest>

#include <algorithm>
#include <cmath>

using namespace furrow;

namespace {

// The raster: 2 cm cells, the implement's width segment marked every centimetre of it at
// every centimetre of the tractor's motion. Marking the cells a segment passes through grows
// the region by at most half a cell along its outline: about 0.1 % of these fields.
constexpr double kCell = 0.02;   // [m]
constexpr double kRasterStep = 0.01; // [m]

struct Raster {
    Vec2 origin;
    int columns {0}, rows {0};
    std::vector<char> cells;

    Raster(const Vec2 &low, const Vec2 &high)
        : origin(low), columns(int(std::ceil((high.x() - low.x()) / kCell))),
          rows(int(std::ceil((high.y() - low.y()) / kCell))), cells(std::size_t(columns) * std::size_t(rows), 0)
    {
    }
    void mark(const Vec2 &p)
    {
        const int i = int(std::floor((p.x() - origin.x()) / kCell));
        const int j = int(std::floor((p.y() - origin.y()) / kCell));
        if (i >= 0 && j >= 0 && i < columns && j < rows)
            cells[std::size_t(j) * std::size_t(columns) + std::size_t(i)] = 1;
    }
    void markSegment(const Vec2 &centre, double heading, double width)
    {
        const Vec2 across = leftNormal(unitVector(heading));
        const int n = int(std::ceil(width / kRasterStep));
        for (int k = 0; k <= n; ++k)
            mark(centre + (-0.5 * width + width * k / n) * across);
    }
    double area() const { return double(std::count(cells.begin(), cells.end(), 1)) * kCell * kCell; }
};

enum class Model { Pursuit, Rigid };

// Worked area of a rectangular field [0, W] x [0, H] by rasterising the implement along the
// path: `Pursuit` follows the hitch (Q <- P - l_a (P - Q)/|P - Q|, held straight when
// reversing), `Rigid` is the old reading: l_a straight behind the tractor's yaw.
double rasterWorkedArea(const Plan &plan, double width, double height, Model model)
{
    const Machine &m = plan.machine;
    const double la = m.hitch == Hitch::Trailed ? m.kinematicLength : 0.0;
    Raster raster({0, 0}, {width, height});
    Vec2 q = plan.pieces.front().start - la * unitVector(plan.pieces.front().heading);
    for (const PathPiece &piece : plan.pieces) {
        const int n = std::max(1, int(std::ceil(piece.length / kRasterStep)));
        for (int k = 0; k <= n; ++k) {
            const double s = piece.length * k / n;
            const Vec2 p = piece.pointAt(s);
            const double yaw = piece.headingAt(s);
            if (model == Model::Rigid || piece.gear == Gear::Reverse || la == 0.0)
                q = p - la * unitVector(yaw);
            else if ((p - q).norm() > 0.0)
                q = p - la * (p - q).normalized();
            if (piece.speed != SpeedClass::Working)
                continue;
            const Vec2 drawbar = p - q;
            const double heading = la > 0.0 ? std::atan2(drawbar.y(), drawbar.x()) : yaw;
            raster.markSegment(q, heading, m.implementWidth);
        }
    }
    return raster.area();
}

bool properlyCross(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d)
{
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return d1 * d2 < 0.0 && d3 * d4 < 0.0;
}

bool isSimple(const std::vector<Vec2> &polygon)
{
    const std::size_t n = polygon.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 2; j < n; ++j) {
            if (i == 0 && j == n - 1)
                continue;
            if (properlyCross(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n]))
                return false;
        }
    return true;
}

Machine trailedMachine(double radius, double implementWidth, double kinematicLength)
{
    Machine m;
    m.hitch = Hitch::Trailed;
    m.turningRadius = radius;
    m.implementWidth = implementWidth;
    m.passSpacing = implementWidth;
    m.kinematicLength = kinematicLength;
    return m;
}

Field rectangle(double width, double height)
{
    Field field;
    field.name = "rectangle";
    field.boundary = {{0, 0}, {width, 0}, {width, height}, {0, height}};
    return field;
}

PathPiece workStraight(Vec2 start, double heading, double length)
{
    PathPiece p;
    p.start = start;
    p.heading = heading;
    p.length = length;
    p.kind = PieceKind::Work;
    p.speed = SpeedClass::Working;
    return p;
}

} // namespace

class TestCoverage : public QObject {
    Q_OBJECT

private slots:
    void mountedStripsAreRigid();
    void foldIsSweptNotBowTied();
    void trailedPlanAgainstRaster_data();
    void trailedPlanAgainstRaster();
};

void TestCoverage::mountedStripsAreRigid()
{
    // Two passes side by side and a quarter annulus: 2 x 30 x 3 m + pi/4 (6.5^2 - 3.5^2).
    Machine m;
    m.implementWidth = 3.0;
    const std::vector<Vec2> field {{-20, -20}, {60, -20}, {60, 60}, {-20, 60}};
    PathBuilder arc({0, 10}, 0.0);
    arc.arc(5.0, kPi / 2, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    std::vector<PathPiece> path {workStraight({0, 0}, 0.0, 30.0), workStraight({30, 3}, kPi, 30.0)};
    path.push_back(arc.pieces().front());
    const Coverage c = computeCoverage(field, path, m);
    const double annulus = 0.25 * kPi * (6.5 * 6.5 - 3.5 * 3.5);
    const double expected = 180.0 + annulus;
    // The arc is flattened to chords 1 cm inside its outer edge; 0.1 mm of overlap per side.
    QVERIFY2(std::abs(c.workedArea - expected) < 0.05, qPrintable(QString::number(c.workedArea - expected)));
    QVERIFY(c.doubleWorkedArea < 0.05);
    // Not on the tractor's yaw shifted anywhere: the strip is centred on the path.
    const std::vector<Vec2> firstPass {{0, -1.5}, {30, -1.5}, {30, 1.5}, {0, 1.5}};
    QVERIFY(std::abs(computeCoverage(firstPass, path, m).workedArea - 90.0) < 1e-6);
}

void TestCoverage::foldIsSweptNotBowTied()
{
    // A 6 m trailed implement (l_a 2 m) comes out of a 90 degree kink: tan(phi) > 2 l_a / B
    // for its first metres, so its width segment turns about a point inside the width.
    Machine m = trailedMachine(5.0, 6.0, 2.0);
    PathPiece lead = workStraight({0, 0}, 0.0, 10.0);
    lead.speed = SpeedClass::Straight;
    lead.kind = PieceKind::Turn;
    const std::vector<PathPiece> path {lead, workStraight({10, 0}, kPi / 2, 25.0)};
    const auto track = implementTrack(path, m, 0.0);
    const auto polygons = footprints(track, m.implementWidth);
    QVERIFY(polygons.size() > 3); // strips split around the fold's steps
    const std::vector<Vec2> field {{-20, -20}, {40, -20}, {40, 40}, {-20, 40}};
    const Coverage c = computeCoverage(field, path, m);
    Raster raster({-20, -20}, {40, 40});
    Vec2 q(8.0, 0.0); // aligned behind the hitch at the end of the lead
    for (int k = 0; k <= 2500; ++k) {
        const Vec2 p(10.0, 25.0 * k / 2500);
        q = p - 2.0 * (p - q).normalized();
        const Vec2 drawbar = p - q;
        raster.markSegment(q, std::atan2(drawbar.y(), drawbar.x()), 6.0);
    }
    const double reference = raster.area();
    qInfo("fold: coverage %.3f m2, raster %.3f m2", c.workedArea, reference);
    QVERIFY2(std::abs(c.workedArea - reference) < 0.01 * reference,
             qPrintable(QString("coverage %1 m2, raster %2 m2").arg(c.workedArea).arg(reference)));
    // No polygon is a bow tie: no two edges that do not share a corner cross.
    for (const std::vector<Vec2> &polygon : polygons)
        QVERIFY(isSimple(polygon));
}

void TestCoverage::trailedPlanAgainstRaster_data()
{
    QTest::addColumn<double>("width");
    QTest::addColumn<double>("height");
    QTest::addColumn<int>("method");
    QTest::addColumn<double>("radius");
    QTest::addColumn<double>("implement");
    QTest::addColumn<double>("kinematic");
    // The machine: R 3 m, a 3 m implement, l_a 3 m, on 0.2-0.5 ha fields.
    QTest::newRow("0.2 ha continuous") << 50.0 << 40.0 << int(Method::Continuous) << 3.0 << 3.0 << 3.0;
    QTest::newRow("0.2 ha return") << 50.0 << 40.0 << int(Method::Return) << 3.0 << 3.0 << 3.0;
    QTest::newRow("0.48 ha continuous") << 80.0 << 60.0 << int(Method::Continuous) << 3.0 << 3.0 << 3.0;
    // Trendafilov's worked example: B 3.6 m, l_a 3 m, R 3.7 m.
    QTest::newRow("0.3 ha Trendafilov return") << 60.0 << 50.0 << int(Method::Return) << 3.7 << 3.6 << 3.0;
}

void TestCoverage::trailedPlanAgainstRaster()
{
    QFETCH(double, width);
    QFETCH(double, height);
    QFETCH(int, method);
    QFETCH(double, radius);
    QFETCH(double, implement);
    QFETCH(double, kinematic);
    PlanSettings settings;
    settings.method = Method(method);
    settings.policy = TurnPolicy::Fastest;
    settings.headlandWidth = std::nullopt; // the least that fits
    const auto planned = planField(rectangle(width, height), trailedMachine(radius, implement, kinematic), settings);
    QVERIFY2(planned.ok(), "the plan fails");
    const Plan &plan = planned.value();
    const double field = width * height;
    const double track = plan.statistics.workedArea;
    const double raster = rasterWorkedArea(plan, width, height, Model::Pursuit);
    const double rigid = rasterWorkedArea(plan, width, height, Model::Rigid);
    qInfo("coverage %.4f from the track, %.4f rasterised, %.4f rigid (the old reading)", track / field,
          raster / field, rigid / field);
    QVERIFY2(std::abs(track - raster) < 0.01 * raster, qPrintable(QString("%1 m2 vs %2 m2").arg(track).arg(raster)));
    // The rigid shift overstated what these small fields get.
    QVERIFY(rigid - track > 0.01 * field);
    // Every unworked place still has its reason.
    for (const UnworkedArea &area : plan.unworked)
        QVERIFY2(area.reason != UnworkedArea::Reason::Unexplained,
                 qPrintable(QString("%1 m2 unexplained").arg(area.area)));
}

QTEST_GUILESS_MAIN(TestCoverage)
#include "test_coverage.moc"
