// SPDX-License-Identifier: GPL-3.0-or-later
// Planner speed (Google Benchmark; not a test). The field: the 99.3 ha pentagon
// (0,0) (1000,0) (1140,590) (500,1090) (-140,590), 3 m implement and spacing, R 5 m, return
// method, 12 m headland.
#include "pentagon.h"
#include "geometry/convex_polygon.h"
#include "planning/direction_search.h"
#include "planning/pass_lines.h"
#include "planning/planner.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>

using namespace furrow;
using bench::pentagon;

namespace {


void run(benchmark::State &state, const Field &field, const PlanSettings &s, bool coverage)
{
    const Machine m = bench::pentagonMachine();
    std::size_t pieces = 0;
    int passes = 0;
    for (auto _ : state) {
        auto plan = planField(field, m, s, PlanOptions {coverage});
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        pieces = plan.value().pieces.size();
        passes = plan.value().statistics.passes;
        benchmark::DoNotOptimize(plan);
    }
    state.counters["passes"] = passes;
    state.counters["pieces"] = double(pieces);
}

// The whole plan with its geometry (every piece of the path, every turn, the statistics).
void BM_PentagonPlan(benchmark::State &state)
{
    run(state, pentagon(), bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge), false);
}
BENCHMARK(BM_PentagonPlan)->Unit(benchmark::kMillisecond);

// The same with the worked, double-worked and unworked areas (union of every footprint).
void BM_PentagonPlanWithCoverage(benchmark::State &state)
{
    run(state, pentagon(), bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge), true);
}
BENCHMARK(BM_PentagonPlanWithCoverage)->Unit(benchmark::kMillisecond);

// The same plan with a hard boundary: the whole machine's outline checked at every turn,
// loop corner and move, and held inside (issue 9, part 3).
void BM_PentagonPlanHardBoundary(benchmark::State &state)
{
    PlanSettings s = bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge);
    s.boundary = BoundaryKind::Hard;
    run(state, pentagon(), s, false);
}
BENCHMARK(BM_PentagonPlanHardBoundary)->Unit(benchmark::kMillisecond);

// The same field with a trailed implement (l_a 3 m, the least headland that fits), without
// and with coverage: the implement's track through every turn and its swept footprint.
void runTrailed(benchmark::State &state, bool coverage)
{
    Machine m = bench::pentagonMachine();
    m.hitch = Hitch::Trailed;
    m.kinematicLength = 3.0;
    PlanSettings s = bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge);
    s.headlandWidth.reset();
    const Field field = pentagon();
    for (auto _ : state) {
        auto plan = planField(field, m, s, PlanOptions {coverage});
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        benchmark::DoNotOptimize(plan);
    }
}
void BM_PentagonTrailedPlan(benchmark::State &state) { runTrailed(state, false); }
BENCHMARK(BM_PentagonTrailedPlan)->Unit(benchmark::kMillisecond);
void BM_PentagonTrailedPlanWithCoverage(benchmark::State &state) { runTrailed(state, true); }
BENCHMARK(BM_PentagonTrailedPlanWithCoverage)->Unit(benchmark::kMillisecond);

// --direction auto: every degree over 180, refined to 0.01 degree, planned in the order of a
// lower bound of their time until it exceeds the best; the best plan in full. Counters: the
// plans it built, the bounds it computed, and its time in plans of the guiding direction
// (plans_worth, timed in the same run).
void BM_PentagonAutoDirection(benchmark::State &state)
{
    using Clock = std::chrono::steady_clock;
    const Machine m = bench::pentagonMachine();
    const Field field = pentagon();
    planning::DirectionSearchStats stats;
    double searchSeconds = 0.0, planSeconds = 0.0;
    for (auto _ : state) {
        stats = {};
        PlanOptions options {false};
        options.directionStats = &stats;
        const auto start = Clock::now();
        auto plan = planField(field, m, bench::pentagonSettings(DrivingDirection::Mode::Auto), options);
        const auto searched = Clock::now();
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        benchmark::DoNotOptimize(plan);
        state.PauseTiming();
        const auto one = Clock::now();
        auto single = planField(field, m, bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge), PlanOptions {false});
        planSeconds += std::chrono::duration<double>(Clock::now() - one).count();
        benchmark::DoNotOptimize(single);
        state.ResumeTiming();
        searchSeconds += std::chrono::duration<double>(searched - start).count();
    }
    state.counters["full_plans"] = stats.fullPlans;
    state.counters["bounds"] = stats.bounds;
    state.counters["quick_bounds"] = stats.quickBounds;
    state.counters["plans_worth"] = planSeconds > 0.0 ? searchSeconds / planSeconds : 0.0;
}
BENCHMARK(BM_PentagonAutoDirection)->Unit(benchmark::kMillisecond);

// The same with every direction planned (the search before the bound; what it must match).
void BM_PentagonAutoDirectionExhaustive(benchmark::State &state)
{
    const Machine m = bench::pentagonMachine();
    const Field field = pentagon();
    planning::DirectionSearchStats stats;
    for (auto _ : state) {
        stats = {};
        PlanOptions options {false};
        options.exhaustiveDirectionSearch = true;
        options.directionStats = &stats;
        auto plan = planField(field, m, bench::pentagonSettings(DrivingDirection::Mode::Auto), options);
        benchmark::DoNotOptimize(plan);
    }
    state.counters["full_plans"] = stats.fullPlans;
}
BENCHMARK(BM_PentagonAutoDirectionExhaustive)->Unit(benchmark::kMillisecond);

// --direction auto on the pentagon scaled to 1 000 ha, return method: with the 12 m headland
// (arg 0), with it and two zones, casting then sequencing (arg 1: the bound must count the
// moves between far passes), and with the automatic headland and a gathering zone (arg 2: the
// headland grows until the turns between far passes fit, a search per headland). Counters as
// BM_PentagonAutoDirection's, plans_worth against one plan in the guiding direction.
void BM_LargeAutoDirection(benchmark::State &state)
{
    using Clock = std::chrono::steady_clock;
    constexpr double kHectares = 1000.0;
    const Machine m = bench::pentagonMachine();
    const Field field = pentagon(std::sqrt(kHectares / 99.3));
    PlanSettings settings = bench::pentagonSettings(DrivingDirection::Mode::Auto);
    if (state.range(0) == 1)
        settings.zones = {ZoneMethod::Casting, ZoneMethod::Sequencing};
    if (state.range(0) == 2) {
        settings.headlandWidth.reset();
        settings.zones = {ZoneMethod::Gathering};
    }
    PlanSettings guiding = settings;
    guiding.direction.mode = DrivingDirection::Mode::GuidingEdge;
    planning::DirectionSearchStats stats;
    double searchSeconds = 0.0, planSeconds = 0.0;
    for (auto _ : state) {
        stats = {};
        PlanOptions options {false};
        options.directionStats = &stats;
        const auto start = Clock::now();
        auto plan = planField(field, m, settings, options);
        const auto searched = Clock::now();
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        benchmark::DoNotOptimize(plan);
        state.PauseTiming();
        const auto one = Clock::now();
        auto single = planField(field, m, guiding, PlanOptions {false});
        planSeconds += std::chrono::duration<double>(Clock::now() - one).count();
        benchmark::DoNotOptimize(single);
        state.ResumeTiming();
        searchSeconds += std::chrono::duration<double>(searched - start).count();
    }
    state.counters["full_plans"] = stats.fullPlans;
    state.counters["bounds"] = stats.bounds;
    state.counters["plans_worth"] = planSeconds > 0.0 ? searchSeconds / planSeconds : 0.0;
}
BENCHMARK(BM_LargeAutoDirection)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1);

// Plan time against field size, 1 ha to 1 000 ha: the pentagon scaled.
void BM_PlanBySize(benchmark::State &state)
{
    const double hectares = double(state.range(0));
    const double scale = std::sqrt(hectares / 99.3);
    run(state, pentagon(scale), bench::pentagonSettings(DrivingDirection::Mode::GuidingEdge), false);
    state.counters["ha"] = hectares;
}
BENCHMARK(BM_PlanBySize)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

// Issue 11: the pentagon with three obstacles (a pond, a pylon's foot, a copse, each with its
// margin), at a fixed direction: decomposed into convex cells, each planned, joined by
// transits. The goal: under 50 ms.
Field pentagonWithObstacles()
{
    Field field = pentagon();
    field.obstacles = {
        Obstacle {"pond", {{300, 300}, {380, 290}, {400, 360}, {320, 380}}, 3.0},
        Obstacle {"pylon", {{700, 500}, {710, 500}, {710, 510}, {700, 510}}, 2.0},
        Obstacle {"copse", {{450, 700}, {520, 680}, {560, 740}, {500, 790}, {440, 760}}, 4.0},
    };
    return field;
}

// The same field with the driving direction searched (`auto`, range(0) 0), or one fixed
// direction with each cell in its own (CellDirections::PerCell, range(0) 1): within 20 plans
// of BM_PentagonWithObstacles, compared in one run.
void BM_PentagonWithObstaclesSearched(benchmark::State &state)
{
    const Field field = pentagonWithObstacles();
    const bool perCell = state.range(0) == 1;
    PlanSettings s = bench::pentagonSettings(perCell ? DrivingDirection::Mode::Angle : DrivingDirection::Mode::Auto);
    s.direction.angle = 0.3;
    if (perCell)
        s.cellDirections = CellDirections::PerCell;
    const Machine m = bench::pentagonMachine();
    for (auto _ : state) {
        auto plan = planField(field, m, s, PlanOptions {false});
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        benchmark::DoNotOptimize(plan);
    }
}
BENCHMARK(BM_PentagonWithObstaclesSearched)->ArgName("per_cell")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// `auto` with one direction per cell: the cut searched as for one direction over the field
// (planning/cell_planner.h), each cell weighing its own there. Counters: the directions the
// search weighed and the plans it joined (the final one included).
void BM_PentagonWithObstaclesAutoPerCell(benchmark::State &state)
{
    const Field field = pentagonWithObstacles();
    PlanSettings s = bench::pentagonSettings(DrivingDirection::Mode::Auto);
    s.cellDirections = CellDirections::PerCell;
    const Machine m = bench::pentagonMachine();
    planning::DirectionSearchStats stats;
    for (auto _ : state) {
        stats = {};
        PlanOptions options {false};
        options.directionStats = &stats;
        auto plan = planField(field, m, s, options);
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        benchmark::DoNotOptimize(plan);
    }
    state.counters["directions"] = stats.directions;
    state.counters["full_plans"] = stats.fullPlans;
}
BENCHMARK(BM_PentagonWithObstaclesAutoPerCell)->Unit(benchmark::kMillisecond);

void BM_PentagonWithObstacles(benchmark::State &state)
{
    const Field field = pentagonWithObstacles();
    PlanSettings s = bench::pentagonSettings(DrivingDirection::Mode::Angle);
    s.direction.angle = 0.3;
    std::size_t cells = 0;
    const Machine m = bench::pentagonMachine();
    for (auto _ : state) {
        auto plan = planField(field, m, s, PlanOptions {false});
        if (!plan.ok()) {
            state.SkipWithError("planning failed");
            return;
        }
        cells = plan.value().cells.size();
        benchmark::DoNotOptimize(plan);
    }
    state.counters["cells"] = double(cells);
    state.counters["ha"] = field.netArea() / 1e4;
}
BENCHMARK(BM_PentagonWithObstacles)->Unit(benchmark::kMillisecond);

// The pass lines of a 1 km wide region on a 3 m spacing (333 lines), its boundary a regular
// polygon of state.range(0) corners (a field's dozen; a recorded boundary's hull, thousands):
// read by sweeping the polygon once (passLinesAt, what the planner and the direction
// search's bounds call per direction) against each line read over every edge (as before).
ConvexPolygon regularPolygon(int corners, double radius)
{
    std::vector<Vec2> points;
    for (int i = 0; i < corners; ++i) {
        const double t = 2.0 * kPi * (i + 0.3) / corners;
        points.push_back({radius * std::cos(t), radius * std::sin(t)});
    }
    return makeConvexPolygon(points);
}

std::vector<double> lineYs(const ConvexPolygon &polygon, double spacing)
{
    std::vector<double> ys;
    for (double y = polygon.minY() + 0.5 * spacing; y < polygon.maxY(); y += spacing)
        ys.push_back(y);
    return ys;
}

void BM_PassLinesSwept(benchmark::State &state)
{
    const ConvexPolygon loop = regularPolygon(int(state.range(0)), 500.0);
    const ConvexPolygon central = offsetInward(loop, 1.5);
    const std::vector<double> ys = lineYs(central, 3.0);
    for (auto _ : state)
        benchmark::DoNotOptimize(planning::passLinesAt(ys, 3.0, central, loop));
    state.counters["lines"] = double(ys.size());
}
BENCHMARK(BM_PassLinesSwept)->ArgName("corners")->Arg(12)->Arg(2000)->Unit(benchmark::kMicrosecond);

void BM_PassLinesScanned(benchmark::State &state)
{
    const ConvexPolygon loop = regularPolygon(int(state.range(0)), 500.0);
    const ConvexPolygon central = offsetInward(loop, 1.5);
    const std::vector<double> ys = lineYs(central, 3.0);
    for (auto _ : state) {
        std::vector<planning::PassLine> lines;
        for (double y : ys) {
            planning::PassLine line;
            const auto cover = central.extentBetween(y - 1.5, y + 1.5);
            const auto span = loop.spanAtY(y);
            line.crosses = planning::crossing(central, y, line.crossLo, line.crossHi, line.edgeLo, line.edgeHi);
            if (cover && span) {
                line.workLo = std::min(cover->first, span->first);
                line.workHi = std::max(cover->second, span->second);
            }
            lines.push_back(line);
        }
        benchmark::DoNotOptimize(lines);
    }
    state.counters["lines"] = double(ys.size());
}
BENCHMARK(BM_PassLinesScanned)->ArgName("corners")->Arg(12)->Arg(2000)->Unit(benchmark::kMicrosecond);

} // namespace

BENCHMARK_MAIN();
