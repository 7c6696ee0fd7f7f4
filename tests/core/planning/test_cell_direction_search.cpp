// SPDX-License-Identifier: GPL-3.0-or-later
// `--direction auto` on a field planned on convex cells with one direction for the whole field
// (planning/cell_planner.h, issue 11): the lower bound it prunes by (the cells' own plans and
// the transits' straight lines) never exceeds a plan's objective, the pruned search finds what
// planning every direction finds, a parcel whose best direction is along none of its
// boundary's edges is found by the sweep, and the search joins few plans.
#include "planning/cell_planner.h"

#include "cell_fields.h"
#include "core/random_parcels.h"
#include "pentagon.h"
#include "planning/direction_search.h"
#include "planning/planner.h"
#include "test_scale.h"

#include <QTest>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

using namespace furrow;

namespace {

constexpr unsigned kSeed = 20261217;
// The bound and the plan's objective are sums of the same cells' times: only rounding apart.
constexpr double kBoundTolerance = 1e-9; // relative
// The search's plans joined (the quick ones and the final one) on BM_PentagonWithObstaclesSearched's
// field: the budget is 20 plans' time, and every direction's cells, planned for its bound,
// cost about half a plan's time of their own (22 directions on 17 December: 5 plans).
constexpr int kMostPlans = 8;

// The options of the plans the search compares (its final plan is then the one it kept).
PlanOptions quickOptions()
{
    PlanOptions options;
    options.coverage = false;
    options.explain = false;
    options.clearance = false;
    return options;
}

PlanSettings angleSettings(const PlanSettings &settings, double direction)
{
    PlanSettings s = settings;
    s.direction.mode = DrivingDirection::Mode::Angle;
    s.direction.angle = direction;
    return s;
}

// Random settings for a random parcel: either method, now and then a fixed headland or band,
// a hard boundary, one direction per cell.
PlanSettings randomSettings(std::mt19937 &random, int k)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    PlanSettings s;
    s.method = k % 3 == 0 ? Method::Continuous : Method::Return;
    s.direction.mode = DrivingDirection::Mode::Auto;
    if (unit(random) < 0.3) {
        if (s.method == Method::Return)
            s.headlandWidth = 12.0 + 12.0 * unit(random);
        else
            s.bandWidth = 12.0 + 12.0 * unit(random);
    }
    if (unit(random) < 0.2)
        s.boundary = BoundaryKind::Hard;
    if (k % 5 == 4)
        s.cellDirections = CellDirections::PerCell;
    return s;
}

Machine randomMachine(std::mt19937 &random)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Machine machine = test::cellMachine();
    machine.implementWidth = machine.passSpacing = 3.0 + 3.0 * unit(random);
    machine.turningRadius = 3.0 + 3.0 * unit(random);
    return machine;
}

// A 600 x 300 m field crossed by three ditches 8 m wide and 280 m long at 32 degrees, 2 m kept
// clear of each: its boundary's edges run at 0 and 90 degrees, but the cells between the
// ditches are worked best along them, which the boundary's longest edges never suggest.
Field ditchedField()
{
    Field field;
    field.name = "ditched field";
    field.boundary = {{0, 0}, {600, 0}, {600, 300}, {0, 300}};
    const double angle = 32.0 * kPi / 180.0;
    const Vec2 along(std::cos(angle), std::sin(angle));
    const Vec2 across(-along.y(), along.x());
    constexpr double kLength = 280.0; // [m]
    constexpr double kWidth = 8.0;    // [m]
    int k = 0;
    for (const Vec2 &centre : {Vec2(170, 150), Vec2(300, 150), Vec2(430, 150)}) {
        Obstacle ditch;
        ditch.name = "ditch " + std::to_string(++k);
        ditch.margin = 2.0;
        ditch.ring = {centre - 0.5 * kLength * along - 0.5 * kWidth * across, centre + 0.5 * kLength * along - 0.5 * kWidth * across,
                      centre + 0.5 * kLength * along + 0.5 * kWidth * across, centre - 0.5 * kLength * along + 0.5 * kWidth * across};
        field.obstacles.push_back(ditch);
    }
    return field;
}

// BM_PentagonWithObstaclesSearched's field (tests/benchmarks/bench_planner.cpp): the 99.3 ha
// pentagon with a pond, a pylon and a copse.
Field pentagonWithObstacles()
{
    Field field = testing::pentagon();
    field.obstacles = {
        Obstacle {"pond", {{300, 300}, {380, 290}, {400, 360}, {320, 380}}, 3.0},
        Obstacle {"pylon", {{700, 500}, {710, 500}, {710, 510}, {700, 510}}, 2.0},
        Obstacle {"copse", {{450, 700}, {520, 680}, {560, 740}, {500, 790}, {440, 760}}, 4.0},
    };
    return field;
}

// The directions of a ring's longest edges, as the search before the sweep weighed them: at
// most six, none within a degree of another.
std::vector<double> longestEdgeDirections(const std::vector<Vec2> &ring)
{
    std::vector<std::pair<double, double>> edges; // length, direction in [0, pi)
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 d = ring[(i + 1) % ring.size()] - ring[i];
        double a = std::fmod(std::atan2(d.y(), d.x()), kPi);
        edges.emplace_back(d.norm(), a < 0.0 ? a + kPi : a);
    }
    std::stable_sort(edges.begin(), edges.end(), [](const auto &a, const auto &b) { return a.first > b.first; });
    std::vector<double> out;
    for (const auto &edge : edges) {
        const double d = edge.second;
        const bool seen = std::any_of(out.begin(), out.end(), [d](double o) {
            const double apart = std::abs(o - d);
            return std::min(apart, kPi - apart) < kPi / 180.0;
        });
        if (!seen)
            out.push_back(d);
        if (out.size() == 6)
            break;
    }
    return out;
}

} // namespace

class TestCellDirectionSearch : public QObject {
    Q_OBJECT

private slots:
    void boundBelowPlans();
    void sameAsExhaustive();
    void sweepFindsDirectionAlongNoEdge();
    void obstaclesPentagonWithinBudget();
    void perCellCutAlongTheSearchedDirection();
};

void TestCellDirectionSearch::boundBelowPlans()
{
    // The bound the search orders and prunes by: for random L, U, T and comb parcels with
    // obstacles, random machines and settings, at random directions, never above the
    // objective of the plan at that direction.
    std::mt19937 random(kSeed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int count = testing::scaledCount(40, 4); // every shape once under the sanitizers
    constexpr int kDirections = 4;
    int checked = 0;
    double tightest = 0.0, loosest = 1.0, sum = 0.0;
    for (int k = 0; k < count; ++k) {
        const auto shape = testing::ParcelShape(k % 4);
        const Field field = testing::randomParcel(shape, random, 150.0 + 250.0 * unit(random), 40.0, 3);
        const Machine machine = randomMachine(random);
        const PlanSettings settings = randomSettings(random, k);
        for (int d = 0; d < kDirections; ++d) {
            const double direction = unit(random) * kPi;
            const auto plan = planField(field, machine, angleSettings(settings, direction), quickOptions());
            const double bound = planning::cellPlanLowerBound(field, machine, settings, direction);
            QVERIFY(std::isfinite(bound) && bound >= 0.0);
            if (!plan.ok())
                continue;
            const double objective = planning::cellPlanObjective(plan.value());
            QVERIFY2(bound <= objective * (1.0 + kBoundTolerance),
                     qPrintable(QStringLiteral("parcel %1 (%2) at %3 rad: bound %4 s above the objective %5 s")
                                    .arg(k)
                                    .arg(testing::shapeName(shape))
                                    .arg(direction)
                                    .arg(bound)
                                    .arg(objective)));
            ++checked;
            const double ratio = bound / objective;
            tightest = std::max(tightest, ratio);
            loosest = std::min(loosest, ratio);
            sum += ratio;
        }
    }
    QVERIFY(checked >= count * kDirections / 2);
    qInfo("%d plans: bound / objective from %.3f to %.3f, mean %.3f", checked, loosest, tightest, sum / checked);
}

void TestCellDirectionSearch::sameAsExhaustive()
{
    // Pruned by the bound, the search finds the direction and the objective that planning
    // every direction of its stages finds, with fewer plans, and never does worse than the
    // directions of the boundary's longest edges.
    std::mt19937 random(kSeed + 1);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int count = testing::scaledCount(12, 2); // an L and a U under the sanitizers
    int pruned = 0, every = 0, better = 0;
    for (int k = 0; k < count; ++k) {
        const auto shape = testing::ParcelShape(k % 4);
        const Field field = testing::randomParcel(shape, random, 150.0 + 200.0 * unit(random), 40.0, 2);
        const Machine machine = randomMachine(random);
        PlanSettings settings = randomSettings(random, k);
        settings.cellDirections = CellDirections::Field;
        planning::DirectionSearchStats fast, exhaustive;
        PlanOptions options = quickOptions();
        options.directionStats = &fast;
        const auto plan = planField(field, machine, settings, options);
        options.exhaustiveDirectionSearch = true;
        options.directionStats = &exhaustive;
        const auto all = planField(field, machine, settings, options);
        const QByteArray label = QStringLiteral("parcel %1 (%2)").arg(k).arg(testing::shapeName(shape)).toUtf8();
        QVERIFY2(plan.ok() == all.ok(), label.constData());
        QCOMPARE(fast.directions, exhaustive.directions);
        QCOMPARE(exhaustive.fullPlans, exhaustive.directions);
        QVERIFY2(fast.fullPlans <= exhaustive.fullPlans, label.constData());
        pruned += fast.fullPlans;
        every += exhaustive.fullPlans;
        if (!plan.ok())
            continue;
        QCOMPARE(plan.value().direction, all.value().direction);
        const double found = planning::cellPlanObjective(plan.value());
        QCOMPARE(found, planning::cellPlanObjective(all.value()));
        // Never worse than the boundary's longest edges alone (the search before the sweep),
        // which it weighs first.
        double edges = std::numeric_limits<double>::infinity();
        for (double direction : longestEdgeDirections(field.boundary)) {
            const auto atEdge = planField(field, machine, angleSettings(settings, direction), quickOptions());
            if (atEdge.ok())
                edges = std::min(edges, planning::cellPlanObjective(atEdge.value()));
        }
        QVERIFY2(found <= edges, label.constData());
        if (found < edges)
            ++better;
    }
    qInfo("%d parcels: %d plans pruned, %d exhaustive; %d better than the longest edges' directions", count, pruned,
          every, better);
    QVERIFY(pruned < every);
}

void TestCellDirectionSearch::sweepFindsDirectionAlongNoEdge()
{
    // The ditched field's best direction runs along the ditches, at 32 degrees: along none of
    // the boundary's edges, so the boundary's longest edges alone (the search before the
    // sweep) miss it.
    const Field field = ditchedField();
    const Machine machine = test::cellMachine();
    PlanSettings settings = test::cellSettings();
    settings.direction.mode = DrivingDirection::Mode::Auto;
    const auto plan = planField(field, machine, settings, quickOptions());
    QVERIFY(plan.ok());
    QVERIFY(!plan.value().cells.empty());
    const double found = planning::cellPlanObjective(plan.value());
    double edges = std::numeric_limits<double>::infinity();
    for (double direction : longestEdgeDirections(field.boundary)) {
        const auto atEdge = planField(field, machine, angleSettings(settings, direction), quickOptions());
        QVERIFY(atEdge.ok());
        edges = std::min(edges, planning::cellPlanObjective(atEdge.value()));
    }
    const double degrees = plan.value().direction * 180.0 / kPi;
    qInfo("searched: %.2f degrees, %.0f s; best edge direction: %.0f s", degrees, found, edges);
    QVERIFY2(found < edges, qPrintable(QStringLiteral("%1 s, edges %2 s").arg(found).arg(edges)));
    // Along the ditches, to the refinement's last step.
    QVERIFY2(std::abs(degrees - 32.0) <= 2.5, qPrintable(QString::number(degrees)));
    // The caller's options: the same direction planned with everything.
    const auto full = planField(field, machine, settings);
    QVERIFY(full.ok());
    QCOMPARE(full.value().direction, plan.value().direction);
}

void TestCellDirectionSearch::obstaclesPentagonWithinBudget()
{
    // BM_PentagonWithObstaclesSearched's search (per_cell:0): its plans, the final one with
    // explanations included, within kMostPlans; and far fewer than the exhaustive search's.
    const Field field = pentagonWithObstacles();
    const Machine machine = testing::pentagonMachine();
    PlanSettings settings;
    settings.method = Method::Return;
    settings.headlandWidth = 12.0;
    settings.direction.mode = DrivingDirection::Mode::Auto;
    planning::DirectionSearchStats stats;
    PlanOptions options {false};
    options.directionStats = &stats;
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    const auto plan = planField(field, machine, settings, options);
    const auto searched = Clock::now();
    QVERIFY(plan.ok());
    const auto fixed = planField(field, machine, angleSettings(settings, 0.3), PlanOptions {false});
    const auto planned = Clock::now();
    QVERIFY(fixed.ok());
    const double ratio = std::chrono::duration<double>(searched - start).count() / std::chrono::duration<double>(planned - searched).count();
    qInfo("%d directions, %d bounds, %d plans (the final one included), %.1f plans' time; direction %.2f degrees, "
          "objective %.0f s",
          stats.directions, stats.bounds, stats.fullPlans, ratio, plan.value().direction * 180.0 / kPi,
          planning::cellPlanObjective(plan.value()));
    QVERIFY2(stats.fullPlans <= kMostPlans, QByteArray::number(stats.fullPlans).constData());
    QCOMPARE(stats.bounds, stats.directions);
}

void TestCellDirectionSearch::perCellCutAlongTheSearchedDirection()
{
    // One direction per cell with `auto`: the cells are cut along the direction searched for
    // one direction over the field, and each weighs its own there (as at a fixed direction),
    // one plan more than that search.
    const Field field = ditchedField();
    const Machine machine = test::cellMachine();
    PlanSettings settings = test::cellSettings();
    settings.direction.mode = DrivingDirection::Mode::Auto;
    planning::DirectionSearchStats fieldStats, perCellStats;
    PlanOptions options = quickOptions();
    options.directionStats = &fieldStats;
    const auto one = planField(field, machine, settings, options);
    settings.cellDirections = CellDirections::PerCell;
    options.directionStats = &perCellStats;
    const auto perCell = planField(field, machine, settings, options);
    QVERIFY(one.ok() && perCell.ok());
    QCOMPARE(perCell.value().direction, one.value().direction);
    const auto atCut = planField(field, machine, angleSettings(settings, one.value().direction), quickOptions());
    QVERIFY(atCut.ok());
    QCOMPARE(perCell.value().cells.size(), atCut.value().cells.size());
    for (std::size_t c = 0; c < atCut.value().cells.size(); ++c)
        QCOMPARE(perCell.value().cells[c].direction, atCut.value().cells[c].direction);
    QCOMPARE(perCellStats.fullPlans, fieldStats.fullPlans + 1);
    QCOMPARE(perCellStats.directions, fieldStats.directions);
}

QTEST_GUILESS_MAIN(TestCellDirectionSearch)
#include "test_cell_direction_search.moc"
