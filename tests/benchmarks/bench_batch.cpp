// SPDX-License-Identifier: GPL-3.0-or-later
// Batch planning speed (Google Benchmark; not a test). The batch: 1 000 convex fields
// of 1 to 100 ha as CSV files, planned with the default machine and plan (field files get
// Shieh's), and the summary CSV written, as `furrow-cli batch FIELD... --summary-csv FILE`
// does. The target: under 5 s on 2 cores. The argument is the number of threads.
#include "core/planning/random_fields.h"
#include "io/file_access.h"
#include "io/report_csv.h"
#include "planning/batch.h"

#include <benchmark/benchmark.h>

#include <sys/resource.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

using namespace furrow;

namespace {

constexpr int kFieldCount = 1000;
constexpr double kSmallestField = 1.0e4;   // [m2] 1 ha
constexpr double kLargestField = 100.0e4;  // [m2] 100 ha
constexpr unsigned kSeed = 8;              // issue 8

// The batch's field files, written once into a folder of their own and removed at exit.
class FieldFiles {
public:
    FieldFiles()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "furrow-bench-batch-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr)
            return;
        folder_ = pattern;
        std::mt19937 random(kSeed);
        std::uniform_real_distribution<double> area(kSmallestField, kLargestField);
        for (int i = 0; i < kFieldCount; ++i) {
            // A random convex shape, scaled to an area drawn evenly from 1 to 100 ha.
            Field field = testing::randomConvexField(random, 100.0, 500.0);
            const double scale = std::sqrt(area(random) / field.area());
            std::string text = "x,y\n";
            for (const Vec2 &p : field.boundary)
                text += csvNumber(p.x() * scale) + "," + csvNumber(p.y() * scale) + "\n";
            const std::string path = (folder_ / ("field-" + std::to_string(i) + ".csv")).string();
            if (!writeFileAtomically(path, text).empty())
                return;
            files_.push_back(path);
        }
    }
    ~FieldFiles()
    {
        std::error_code ignored;
        if (!folder_.empty())
            std::filesystem::remove_all(folder_, ignored);
    }

    const std::vector<std::string> &files() const { return files_; }
    std::string summaryPath() const { return (folder_ / "summary.csv").string(); }

private:
    std::filesystem::path folder_;
    std::vector<std::string> files_;
};

// The CPU time of every thread of this process so far [s]: on a busy machine the wall time
// says little, and this over the number of threads is what a quiet one would take.
double processCpuSeconds()
{
    rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval &t) { return double(t.tv_sec) + double(t.tv_usec) * 1e-6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

const FieldFiles &fieldFiles()
{
    static const FieldFiles files;
    return files;
}

void BM_Batch1000Fields(benchmark::State &state)
{
    const FieldFiles &input = fieldFiles();
    if (input.files().size() != std::size_t(kFieldCount)) {
        state.SkipWithError("could not write the field files");
        return;
    }
    BatchOptions options;
    options.threads = unsigned(state.range(0));
    std::size_t failed = 0;
    double hectares = 0.0;
    const double cpuBefore = processCpuSeconds();
    for (auto _ : state) {
        const std::vector<BatchResult> results = planBatch(input.files(), options);
        SummaryCsvOptions csv;
        csv.problemColumn = true;
        const std::string text = summaryCsv(batchSummaryRows(results, [](const BatchResult &) { return std::string("not planned"); }), csv);
        if (!writeFileAtomically(input.summaryPath(), text).empty()) {
            state.SkipWithError("could not write the summary");
            return;
        }
        failed = 0;
        hectares = 0.0;
        for (const BatchResult &r : results) {
            failed += r.ok() ? 0 : 1;
            hectares += r.ok() ? r.figures->statistics.fieldArea / 1.0e4 : 0.0;
        }
    }
    state.counters["process_cpu_s"] = (processCpuSeconds() - cpuBefore) / double(state.iterations());
    state.counters["fields"] = double(input.files().size());
    state.counters["failed"] = double(failed);
    state.counters["planned_ha"] = hectares;
}
BENCHMARK(BM_Batch1000Fields)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

} // namespace

BENCHMARK_MAIN();
