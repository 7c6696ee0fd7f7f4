// SPDX-License-Identifier: GPL-3.0-or-later
// Re-planning and redrawing after one corner is moved (Google Benchmark; not a test): the
// issue's 99.3 ha pentagon with a 3 m implement, as a corner drag does it: planField with
// the window's options, then the path view's drawing (PlanDrawing, PathOverlay with pass
// numbers and arrows) painted by FieldPainter into a 1600 x 1000 image. The goal is under
// 30 ms a move, so that a drag follows the mouse.
#include "pentagon.h"
#include "planning/planner.h"
#include "widgets/field_painter.h"
#include "widgets/path_overlay.h"
#include "widgets/plan_drawing.h"

#include <QGuiApplication>
#include <QImage>
#include <QPainter>

#include <benchmark/benchmark.h>

#include <memory>

using namespace furrow;
using bench::pentagon;

namespace {

constexpr int kImageWidth = 1600;  // [px]
constexpr int kImageHeight = 1000; // [px]
constexpr double kMove = 0.5;      // [m] the corner moves this far and back, alternately


// Corner 3 moved alternately out and back, so that every iteration plans a new field.
Field moved(int iteration)
{
    Field field = pentagon();
    field.boundary[2].x() += iteration % 2 == 0 ? kMove : -kMove;
    return field;
}

std::shared_ptr<const Plan> plan(const Field &field, benchmark::State &state)
{
    auto result = planField(field, bench::pentagonMachine(), bench::pentagonSettings());
    if (!result.ok()) {
        state.SkipWithError("planning failed");
        return nullptr;
    }
    return std::make_shared<const Plan>(std::move(result.value()));
}

void paint(const std::shared_ptr<const Plan> &plan, QImage &image)
{
    const FieldPainter painter;
    const PlanDrawing drawing(*plan);
    PathOverlay overlay;
    overlay.setPlan(plan);
    overlay.setPassNumbersVisible(true);
    overlay.setDirectionArrowsVisible(true);
    const QRectF viewport(0, 0, kImageWidth, kImageHeight);
    QPainter p(&image);
    const ViewTransform view = ViewTransform::fitting(FieldPainter::bounds(plan->field),
                                                      painter.fieldArea(viewport, p.font()));
    painter.paint(p, plan->field, &drawing, false, view, viewport);
    overlay.paint(p, painter.style(), false, view, viewport);
    benchmark::DoNotOptimize(image.constBits());
}

// The whole step of a drag: plan the moved field, build the drawing, paint it.
void BM_MoveVertexPlanAndPaint(benchmark::State &state)
{
    QImage image(kImageWidth, kImageHeight, QImage::Format_ARGB32_Premultiplied);
    int iteration = 0;
    std::size_t pieces = 0;
    for (auto _ : state) {
        const std::shared_ptr<const Plan> p = plan(moved(iteration++), state);
        if (!p)
            return;
        paint(p, image);
        pieces = p->pieces.size();
    }
    state.counters["pieces"] = double(pieces);
}
BENCHMARK(BM_MoveVertexPlanAndPaint)->Unit(benchmark::kMillisecond);

// Its parts: planning alone, and building and painting alone.
void BM_MoveVertexPlanOnly(benchmark::State &state)
{
    int iteration = 0;
    for (auto _ : state) {
        const std::shared_ptr<const Plan> p = plan(moved(iteration++), state);
        if (!p)
            return;
        benchmark::DoNotOptimize(p);
    }
}
BENCHMARK(BM_MoveVertexPlanOnly)->Unit(benchmark::kMillisecond);

void BM_BuildAndPaintOnly(benchmark::State &state)
{
    QImage image(kImageWidth, kImageHeight, QImage::Format_ARGB32_Premultiplied);
    const std::shared_ptr<const Plan> p = plan(pentagon(), state);
    if (!p)
        return;
    for (auto _ : state)
        paint(p, image);
}
BENCHMARK(BM_BuildAndPaintOnly)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv)
{
    // Painting text needs a QGuiApplication; no window is shown.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication application(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
