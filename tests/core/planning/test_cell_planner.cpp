// SPDX-License-Identifier: GPL-3.0-or-later
// Fields that are not convex or hold obstacles, planned on convex cells (issue 11,
// planning/cell_planner.h): the cells' order, Fields2Cover's sample parcels, random L, U, T and
// comb parcels with obstacles, and convex fields planned as before.
#include "planning/cell_planner.h"

#include "cell_fields.h"
#include "core/random_parcels.h"
#include "io/field_import.h"
#include "io/project_file.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "stats/objective.h"
#include "stats/statistics.h"
#include "test_scale.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

using namespace furrow;

namespace {

constexpr double kInsideTolerance = 1e-6; // [m]

bool warnsOfTransit(const Plan &plan)
{
    return std::any_of(plan.warnings.begin(), plan.warnings.end(),
                       [](const Problem &p) { return p.code == ProblemCode::PlanTransitionLeavesField; });
}

bool insideRing(const std::vector<Vec2> &ring, const Vec2 &p)
{
    bool inside = false;
    for (std::size_t i = 0, n = ring.size(); i < n; ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % n];
        if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
            inside = !inside;
    }
    return inside;
}

double distanceToRing(const Vec2 &p, const std::vector<Vec2> &ring)
{
    double least = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i];
        const Vec2 ab = ring[(i + 1) % ring.size()] - a;
        const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
        least = std::min(least, (p - (a + t * ab)).norm());
    }
    return least;
}

// Points along the path's reference point, a metre apart at most.
std::vector<Vec2> pathPoints(const Plan &plan)
{
    std::vector<Vec2> points;
    for (const PathPiece &piece : plan.pieces) {
        const int steps = std::max(1, int(std::ceil(piece.length)));
        for (int k = 0; k <= steps; ++k)
            points.push_back(piece.pointAt(piece.length * k / steps));
    }
    return points;
}

// How many path points lie outside the field or inside an obstacle: on the transits between
// cells (`transits`), or elsewhere.
int pointsOutside(const Plan &plan, const Field &field, bool transits = false)
{
    std::vector<bool> between(plan.pieces.size(), false);
    for (const PlanCell &cell : plan.cells)
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i)
            between[std::size_t(i)] = true;
    int outside = 0;
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        if (between[i] != transits)
            continue;
        const PathPiece &piece = plan.pieces[i];
        const int steps = std::max(1, int(std::ceil(piece.length)));
        for (int k = 0; k <= steps; ++k) {
            const Vec2 p = piece.pointAt(piece.length * k / steps);
            bool bad = !insideRing(field.boundary, p) && distanceToRing(p, field.boundary) > kInsideTolerance;
            for (const Obstacle &obstacle : field.obstacles)
                bad = bad || (insideRing(obstacle.ring, p) && distanceToRing(p, obstacle.ring) > kInsideTolerance);
            if (bad && qEnvironmentVariableIsSet("FURROW_DEBUG_OUTSIDE"))
                qInfo("piece %zu kind %d group %d at (%.2f, %.2f)", i, int(piece.kind), piece.group, p.x(), p.y());
            outside += bad ? 1 : 0;
        }
    }
    return outside;
}

// How far each transit keeps the whole machine (tractor and implement outlines, a trailed
// implement on its own track) from the obstacles' margins and, on a hard boundary, the field's
// edge (a soft one is a passable edge the machine may cross), less what the poses it joins
// already keep (a cell's path may end with the machine over a soft edge): below zero, the
// transit gets the machine further past than its ends do. [m]
std::vector<double> transitClearances(const Plan &plan)
{
    std::vector<KeptRing> kept = keptRings(plan.field);
    if (plan.settings.boundary == BoundaryKind::Soft)
        kept.erase(kept.begin());
    if (kept.empty())
        return {};
    const RingsClearance rings(kept, plan.machine);
    const auto atRest = [&](const Vec2 &at, double heading) {
        PathPiece rest;
        rest.start = at;
        rest.heading = heading;
        const BoundaryClearance c = rings({rest}, true);
        return c.piece >= 0 ? c.clearance : std::numeric_limits<double>::infinity();
    };
    std::vector<double> out;
    for (const PlanCell &cell : plan.cells) {
        if (cell.transitPieceCount == 0)
            continue;
        const auto first = plan.pieces.begin() + cell.transitFirstPiece;
        const std::vector<PathPiece> transit(first, first + cell.transitPieceCount);
        const BoundaryClearance c = rings(transit, true);
        const double ends = std::min({0.0, atRest(transit.front().start, transit.front().heading),
                                      atRest(transit.back().end(), transit.back().endHeading())});
        out.push_back(c.piece >= 0 ? c.clearance - ends : std::numeric_limits<double>::infinity());
    }
    return out;
}

Field loadFixture(const char *name)
{
    const Loaded<Field> loaded = loadField(std::string(FURROW_FIXTURES_DIR) + "/fields2cover/" + name);
    if (!loaded.ok())
        return {};
    return *loaded.value;
}

PlanSettings returnSettings(double direction)
{
    PlanSettings s;
    s.method = Method::Return;
    s.direction.mode = DrivingDirection::Mode::Angle;
    s.direction.angle = direction;
    return s;
}

} // namespace

class TestCellPlanner : public QObject {
    Q_OBJECT

private slots:
    void exactOrderIsTheLeast();
    void heuristicOrderVisitsEveryCell();
    void convexFieldPlannedWhole();
    void fields2coverParcels_data();
    void fields2coverParcels();
    void pondPlannedAround();
    void oneDirectionPerCell();
    void randomParcels();
};

void TestCellPlanner::exactOrderIsTheLeast()
{
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 100.0);
    for (int n = 1; n <= 7; ++n) {
        std::vector<std::vector<double>> cost(std::size_t(n), std::vector<double>(std::size_t(n), 0.0));
        for (auto &row : cost)
            for (double &c : row)
                c = unit(random); // not symmetric
        const std::vector<int> order = planning::cellOrder(cost);
        QCOMPARE(int(order.size()), n);
        // Against every order.
        std::vector<int> every(static_cast<std::size_t>(n));
        std::iota(every.begin(), every.end(), 0);
        double least = std::numeric_limits<double>::infinity();
        do
            least = std::min(least, planning::orderCost(every, cost));
        while (std::next_permutation(every.begin(), every.end()));
        QVERIFY2(std::abs(planning::orderCost(order, cost) - least) < 1e-9, qPrintable(QString::number(n)));
    }
}

void TestCellPlanner::heuristicOrderVisitsEveryCell()
{
    // Cells along a line: the best order walks it end to end, cost 19.
    const int n = 20;
    std::vector<std::vector<double>> cost(std::size_t(n), std::vector<double>(std::size_t(n), 0.0));
    std::vector<int> place(static_cast<std::size_t>(n));
    std::iota(place.begin(), place.end(), 0);
    std::shuffle(place.begin(), place.end(), std::mt19937(5));
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            cost[std::size_t(i)][std::size_t(j)] = std::abs(place[std::size_t(i)] - place[std::size_t(j)]);
    std::vector<int> order = planning::cellOrder(cost);
    QCOMPARE(int(order.size()), n);
    QCOMPARE(planning::orderCost(order, cost), double(n - 1));
    std::sort(order.begin(), order.end());
    for (int i = 0; i < n; ++i)
        QCOMPARE(order[std::size_t(i)], i);
}

void TestCellPlanner::convexFieldPlannedWhole()
{
    // The paper's planner, untouched: no cells, the same figures as planned before issue 11
    // (test_planner_shieh checks them against Table 1).
    const Preset preset = shiehPreset();
    const auto plan = planField(shiehHexagonField(), preset.machine, preset.settings);
    QVERIFY(plan.ok());
    QVERIFY(plan.value().cells.empty());
    QCOMPARE(plan.value().statistics.cellTransitTime, 0.0);
    QCOMPARE(plan.value().statistics.fieldArea, shiehHexagonField().area());
}

void TestCellPlanner::fields2coverParcels_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("direction");
    QTest::newRow("test parcel, auto") << "test.geojson" << -2.0;
    QTest::newRow("test parcel, guiding edge") << "test.geojson" << -1.0;
    QTest::newRow("test parcel at 30 deg") << "test.geojson" << radians(30.0);
    QTest::newRow("field1") << "test_2_cell_field1.geojson" << -1.0;
    QTest::newRow("field1, auto") << "test_2_cell_field1.geojson" << -2.0;
    QTest::newRow("field2") << "test_2_cell_field2.geojson" << -1.0;
    QTest::newRow("field2, auto") << "test_2_cell_field2.geojson" << -2.0;
    QTest::newRow("field2 at 100 deg") << "test_2_cell_field2.geojson" << radians(100.0);
}

void TestCellPlanner::fields2coverParcels()
{
    QFETCH(QString, file);
    QFETCH(double, direction);
    const Field field = loadFixture(file.toUtf8().constData());
    QVERIFY(field.boundary.size() >= 3);
    const Problems problems = validate(field);
    QVERIFY(!hasErrors(problems)); // not convex, but planned
    PlanSettings settings = returnSettings(direction);
    if (direction == -1.0)
        settings.direction.mode = DrivingDirection::Mode::GuidingEdge;
    else if (direction == -2.0)
        settings.direction.mode = DrivingDirection::Mode::Auto;
    const auto plan = planField(field, test::cellMachine(), settings);
    QVERIFY2(plan.ok(), plan.ok() ? "" : qPrintable(QString::number(int(plan.error().front().code))));
    const Plan &p = plan.value();
    const bool convex = std::none_of(problems.begin(), problems.end(), [](const Problem &q) { return q.code == ProblemCode::FieldNotConvex; });
    QCOMPARE(p.cells.empty(), convex);
    qInfo("%s: %.1f ha, %zu cells, coverage %.4f, %.0f s (transits %.0f s), unexplained %.1f m2, path points outside: "
          "%d in cells, %d on transits", qPrintable(file), field.area() / 1e4, p.cells.size(), p.statistics.coverageRatio,
          p.statistics.totalTime, p.statistics.cellTransitTime, p.statistics.unworkedArea - p.statistics.unworkedExplained,
          pointsOutside(p, field), pointsOutside(p, field, true));
    // One path: every piece starts where the last ended; the cells' own paths inside the field.
    QVERIFY(continuity(p.pieces).maxPositionGap < 1e-6);
    QCOMPARE(pointsOutside(p, field), 0);
    // A transit that finds no Dubins path inside says so.
    if (pointsOutside(p, field, true) > 0)
        QVERIFY(warnsOfTransit(p));
    QCOMPARE(pointsOutside(p, field, true), 0);
    QVERIFY2(p.statistics.coverageRatio >= 0.97, qPrintable(QString::number(p.statistics.coverageRatio)));
}

void TestCellPlanner::pondPlannedAround()
{
    // A pond in a 300 x 200 m field with a 3 m margin: planned around, every cell in the order
    // and its ranges, the statistics over the whole field less the pond.
    const Field field = test::pondField();
    const auto plan = planField(field, test::cellMachine(), returnSettings(0.0));
    QVERIFY(plan.ok());
    const Plan &p = plan.value();
    QCOMPARE(p.cells.size(), std::size_t(4));
    QCOMPARE(p.field, field);
    QCOMPARE(p.statistics.fieldArea, field.netArea());
    std::vector<int> orders;
    int pieces = 0, passes = 0;
    for (const PlanCell &cell : p.cells) {
        QVERIFY(cell.order >= 0);
        orders.push_back(cell.order);
        pieces += cell.pieceCount + cell.transitPieceCount;
        passes += cell.passCount;
        for (int i = cell.firstPiece; i < cell.firstPiece + cell.pieceCount; ++i)
            QVERIFY(p.pieces[std::size_t(i)].kind != PieceKind::Transit || p.pieces[std::size_t(i)].group < 0);
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i)
            QCOMPARE(p.pieces[std::size_t(i)].kind, PieceKind::Transit);
    }
    std::sort(orders.begin(), orders.end());
    QCOMPARE(orders, (std::vector<int> {0, 1, 2, 3}));
    QCOMPARE(pieces, int(p.pieces.size()));
    QCOMPARE(passes, int(p.passes.size()));
    QVERIFY(p.statistics.cellTransitTime > 0.0);
    QVERIFY(p.statistics.cellTransitTime < p.statistics.turningTime);
    QCOMPARE(pointsOutside(p, field), 0);
    if (pointsOutside(p, field, true) > 0)
        QVERIFY(warnsOfTransit(p));
    // 0.964 on 17 December: each cell's own headland and a hard edge at the pond (issue 11's
    // first design; 0.97 is the goal).
    QVERIFY2(p.statistics.coverageRatio > 0.95, qPrintable(QString::number(p.statistics.coverageRatio)));
    // The whole machine keeps the field and the pond's margin on every transit, and no transit
    // is warned of.
    for (double clearance : transitClearances(p))
        QVERIFY2(clearance >= -1e-3, qPrintable(QString::number(clearance)));
    QVERIFY(!warnsOfTransit(p));
    // With a hard field boundary, the whole machine keeps inside the field and clear of the
    // pond's margin over the whole plan, transits included.
    PlanSettings hard = returnSettings(0.0);
    hard.boundary = BoundaryKind::Hard;
    const auto fenced = planField(field, test::cellMachine(), hard);
    QVERIFY(fenced.ok());
    for (double clearance : transitClearances(fenced.value()))
        QVERIFY2(clearance >= -1e-3, qPrintable(QString::number(clearance)));
    QVERIFY(!warnsOfTransit(fenced.value()));
    QVERIFY2(fenced.value().statistics.boundaryClearance >= -1e-3, qPrintable(QString::number(fenced.value().statistics.boundaryClearance)));
    QVERIFY2(fenced.value().statistics.coverageRatio > 0.95, qPrintable(QString::number(fenced.value().statistics.coverageRatio)));
    for (const UnworkedArea &area : p.unworked)
        QVERIFY2(area.reason != UnworkedArea::Reason::Unexplained || area.area < 1.0, qPrintable(QString::number(area.area)));
}

void TestCellPlanner::oneDirectionPerCell()
{
    // The L field cut at 30 degrees: with one direction per cell each cell keeps the direction
    // that plans it best by the objective (its time and the time to work what it leaves), the
    // field's own among those weighed; with one for the field every cell runs in the plan's.
    const Field field = test::lShapedField();
    const Machine machine = test::cellMachine();
    PlanSettings settings = returnSettings(30.0 * kPi / 180.0);
    settings.cellDirections = CellDirections::PerCell;
    const auto plan = planField(field, machine, settings);
    QVERIFY(plan.ok());
    settings.cellDirections = CellDirections::Field;
    const auto together = planField(field, machine, settings);
    QVERIFY(together.ok());
    for (const PlanCell &cell : together.value().cells)
        QVERIFY(std::abs(cell.direction - together.value().direction) < 1e-9);
    const Plan &p = plan.value();
    PlanOptions expected;
    expected.coverage = false;
    expected.keepExpectedUnworked = true;
    const auto objective = [&](const std::vector<Vec2> &polygon, double direction) {
        Field cellField;
        cellField.boundary = polygon;
        const auto cellPlan = planField(cellField, machine, returnSettings(direction), expected);
        if (!cellPlan.ok())
            return std::numeric_limits<double>::infinity();
        double left = 0.0;
        for (const UnworkedArea &area : cellPlan.value().unworked)
            left += area.area;
        return cellPlan.value().statistics.totalTime + cleanupTime(left, int(cellPlan.value().unworked.size()), machine);
    };
    int turned = 0;
    for (const PlanCell &cell : p.cells) {
        QVERIFY(cell.order >= 0);
        QVERIFY(cell.direction >= 0.0 && cell.direction < kPi);
        const double own = objective(cell.polygon, cell.direction);
        const double field = objective(cell.polygon, p.direction);
        QVERIFY2(own <= field + 1e-6, qPrintable(QStringLiteral("%1 > %2").arg(own).arg(field)));
        turned += std::abs(cell.direction - p.direction) > 1e-6 ? 1 : 0;
        // The cell's passes run in its direction.
        for (int i = cell.firstPass; i < cell.firstPass + cell.passCount; ++i) {
            const Vec2 along = p.passes[std::size_t(i)].end - p.passes[std::size_t(i)].start;
            QVERIFY(std::abs(cross(along.normalized(), unitVector(cell.direction))) < 1e-6);
        }
    }
    QVERIFY(turned > 0);
    QVERIFY(continuity(p.pieces).maxPositionGap < 1e-6);
    QCOMPARE(pointsOutside(p, field), 0);
}

void TestCellPlanner::randomParcels()
{
    std::mt19937 random(20261217);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int count = testing::scaledCount(500, 24);
    int planned = 0, refused = 0, leavingTransits = 0, unexplainedPlaces = 0, transits = 0, outlinePast = 0, plansOutside = 0;
    double leastCoverage = 1.0, unexplained = 0.0, area = 0.0, worstOutline = 0.0;
    for (int k = 0; k < count; ++k) {
        const auto shape = testing::ParcelShape(k % 4);
        const Field field = testing::randomParcel(shape, random, 150.0 + 250.0 * unit(random), 40.0, 3);
        Machine machine = test::cellMachine();
        machine.implementWidth = machine.passSpacing = 3.0 + 3.0 * unit(random);
        machine.turningRadius = 3.0 + 3.0 * unit(random);
        PlanSettings settings = returnSettings(unit(random) * kPi);
        if (k % 3 == 0)
            settings.method = Method::Continuous;
        const QString label = QStringLiteral("parcel %1 (%2, %3 obstacles)").arg(k).arg(testing::shapeName(shape)).arg(field.obstacles.size());
        // FURROW_DUMP_PARCEL=k writes parcel k as a project to look at (furrow /tmp/parcel.furrow).
        if (qEnvironmentVariableIsSet("FURROW_DUMP_PARCEL") && qEnvironmentVariableIntValue("FURROW_DUMP_PARCEL") == k)
            saveProject(Project {"parcel", field, machine, settings}, "/tmp/parcel.furrow");
        const auto plan = planField(field, machine, settings);
        if (!plan.ok()) {
            ++refused;
            continue;
        }
        ++planned;
        const Plan &p = plan.value();
        QVERIFY2(!p.cells.empty(), qPrintable(label));
        if (const int outside = pointsOutside(p, field); outside > 0) {
            ++plansOutside;
            qWarning("%s: %d path points outside", qPrintable(label), outside);
        }
        // A transit whose path leaves the field, or that takes the machine's outline further
        // past the field's edge or an obstacle's margin than its ends already are, is warned of.
        if (pointsOutside(p, field, true) > 0) {
            ++leavingTransits;
            QVERIFY2(warnsOfTransit(p), qPrintable(label));
        }
        for (double clearance : transitClearances(p)) {
            ++transits;
            if (clearance < -1e-3) {
                ++outlinePast;
                worstOutline = std::min(worstOutline, clearance);
                QVERIFY2(warnsOfTransit(p), qPrintable(label + QStringLiteral(": transit %1 m").arg(clearance)));
            }
        }
        for (const UnworkedArea &gap : p.unworked) {
            unexplainedPlaces += gap.reason == UnworkedArea::Reason::Unexplained && gap.area >= 1.0 ? 1 : 0;
            // FURROW_DEBUG_GAPS lists the unexplained places with the cell they lie in.
            if (gap.reason == UnworkedArea::Reason::Unexplained && gap.area >= 1.0 && qEnvironmentVariableIsSet("FURROW_DEBUG_GAPS")) {
                Vec2 c(0, 0);
                for (const Vec2 &q : gap.polygon)
                    c += q / double(gap.polygon.size());
                int cellAt = -1;
                for (std::size_t ci = 0; ci < p.cells.size(); ++ci)
                    if (insideRing(p.cells[ci].polygon, c))
                        cellAt = int(ci);
                qInfo("%s: gap %.1f m2 at (%.1f, %.1f), cell %d method %d planned %d, corners %zu, k %d", qPrintable(label), gap.area, c.x(), c.y(), cellAt,
                      cellAt >= 0 ? int(p.cells[std::size_t(cellAt)].method) : -1, cellAt >= 0 ? p.cells[std::size_t(cellAt)].order : -9, gap.polygon.size(), k);
            }
        }
        QVERIFY2(continuity(p.pieces).maxPositionGap < 1e-6, qPrintable(label));
        leastCoverage = std::min(leastCoverage, p.statistics.coverageRatio);
        // The places without a reason (the field's area less the worked differs from the sum of
        // the gaps by the overlays' rounding, more with clang's floating point).
        for (const UnworkedArea &gap : p.unworked)
            unexplained += gap.reason == UnworkedArea::Reason::Unexplained ? gap.area : 0.0;
        area += p.statistics.fieldArea;
    }
    qInfo("%d parcels: %d planned, %d refused; least coverage %.4f; unexplained %.3f%% of the land (%d places of 1 m2 "
          "or more); %d plans with a transit leaving the field (warned); %d of %d transits take the machine's outline "
          "past an edge or margin (warned, at worst %.2f m)", count, planned, refused, leastCoverage,
          100.0 * unexplained / std::max(area, 1.0), unexplainedPlaces, leavingTransits, outlinePast, transits, -worstOutline);
    QCOMPARE(refused, 0);
    QCOMPARE(plansOutside, 0);
    // Every unworked place has its reason but a few strips beside a pass running nearly along
    // a cell's side (17 December: 3 places of 1 m2 or more in 500 parcels, 0.004 % of the land;
    // it was 0.69 %, 66 places).
    QVERIFY2(unexplained < 1e-4 * area, qPrintable(QString::number(unexplained / area)));
    QVERIFY2(unexplainedPlaces <= std::max(5, count / 50), qPrintable(QString::number(unexplainedPlaces)));
}

QTEST_APPLESS_MAIN(TestCellPlanner)
#include "test_cell_planner.moc"
