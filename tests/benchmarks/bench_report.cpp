// SPDX-License-Identifier: GPL-3.0-or-later
// The PDF report of the 99.3 ha pentagon (issue 8: under 1 s): laid out, painted and encoded
// in memory as File ▸ Export ▸ PDF report does with the window's plan, and with the planning
// that furrow-cli plan --report-pdf adds.
#include "pentagon.h"
#include "report/report.h"
#include "widgets/project_document.h"

#include <benchmark/benchmark.h>

#include <QApplication>

namespace {

furrow::Project pentagonProject()
{
    furrow::Project project;
    project.name = "pentagon";
    project.field = furrow::bench::pentagon();
    project.machine = furrow::bench::pentagonMachine();
    project.settings = furrow::bench::pentagonSettings();
    return project;
}

// The report of a plan already made.
void BM_PentagonPdfReport(benchmark::State &state)
{
    furrow::ProjectDocument document;
    if (!furrow::planForReport(document, pentagonProject(), QString()).empty()) {
        state.SkipWithError("the pentagon cannot be planned");
        return;
    }
    furrow::ReportInput input;
    input.document = &document;
    qsizetype bytes = 0;
    for (auto _ : state) {
        const QByteArray pdf = furrow::pdfReport(input);
        bytes = pdf.size();
        benchmark::DoNotOptimize(pdf.constData());
    }
    state.counters["kB"] = double(bytes) / 1024.0;
    state.counters["passes"] = double(document.plan()->passes.size());
}
BENCHMARK(BM_PentagonPdfReport)->Unit(benchmark::kMillisecond);

// Planning the project too, as furrow-cli plan --report-pdf does.
void BM_PentagonPdfReportWithPlanning(benchmark::State &state)
{
    for (auto _ : state) {
        furrow::ProjectDocument document;
        if (!furrow::planForReport(document, pentagonProject(), QString()).empty()) {
            state.SkipWithError("the pentagon cannot be planned");
            return;
        }
        furrow::ReportInput input;
        input.document = &document;
        const QByteArray pdf = furrow::pdfReport(input);
        benchmark::DoNotOptimize(pdf.constData());
    }
}
BENCHMARK(BM_PentagonPdfReportWithPlanning)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char **argv)
{
    // The report paints widgets' charts; no window is shown.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication application(argc, argv);
    QApplication::setApplicationName(QStringLiteral("furrow-bench-report"));
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
