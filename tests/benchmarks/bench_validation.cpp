// SPDX-License-Identifier: GPL-3.0-or-later
// Field validation speed (Google Benchmark; not a test). Issue 10: a GPS trace at 10 Hz gives
// boundaries of 200 000 corners. The rings: a circle of radius 5 km (convex, valid), and the
// same circle with two neighbouring corners swapped so that exactly two edges cross, and the
// circle with a grid of obstacles (pylons' feet, issue 11), each checked against the boundary
// and its neighbours.
#include "model/field.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <utility>

using namespace furrow;

namespace {

constexpr double kRadius = 5'000.0; // [m]

Field circle(int corners)
{
    Field field;
    field.boundary.reserve(std::size_t(corners));
    for (int i = 0; i < corners; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / corners; // [rad]
        field.boundary.emplace_back(kRadius * std::cos(angle), kRadius * std::sin(angle));
    }
    return field;
}

void BM_ValidateCircle(benchmark::State &state)
{
    const Field field = circle(int(state.range(0)));
    std::size_t problems = 0;
    for (auto _ : state) {
        const Problems found = validate(field);
        problems = found.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["problems"] = double(problems);
    state.SetComplexityN(state.range(0));
}

void BM_ValidateOneCrossing(benchmark::State &state)
{
    Field field = circle(int(state.range(0)));
    std::swap(field.boundary[1000], field.boundary[1001]);
    std::size_t problems = 0;
    for (auto _ : state) {
        const Problems found = validate(field);
        problems = found.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["problems"] = double(problems);
}

void BM_ValidateCircleWithObstacles(benchmark::State &state)
{
    constexpr double kPitch = 200.0; // [m] between pylons
    constexpr double kSide = 1.0;    // [m]
    constexpr double kMargin = 5.0;  // [m]
    Field field = circle(200'000);
    const int grid = int(state.range(0)); // pylons a side
    for (int i = 0; i < grid * grid; ++i) {
        const double x = -0.5 * kPitch * grid + kPitch * (i % grid);
        const double y = -0.5 * kPitch * grid + kPitch * (i / grid);
        field.obstacles.push_back({"", {{x, y}, {x + kSide, y}, {x + kSide, y + kSide}, {x, y + kSide}}, kMargin});
    }
    std::size_t problems = 0;
    for (auto _ : state) {
        const Problems found = validate(field);
        problems = found.size();
        benchmark::DoNotOptimize(found);
    }
    state.counters["obstacles"] = double(grid * grid);
    state.counters["problems"] = double(problems);
}

} // namespace

BENCHMARK(BM_ValidateCircle)->Arg(1'000)->Arg(10'000)->Arg(50'000)->Arg(200'000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateOneCrossing)->Arg(200'000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
BENCHMARK(BM_ValidateCircleWithObstacles)->Arg(20)->Unit(benchmark::kMillisecond);
