// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/batch.h"

#include "io/field_import.h"
#include "io/plan_export.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace furrow {

namespace {

Problem internalError(const std::string &what)
{
    Problem p {ProblemCode::PlanInternalError};
    p.detail = what;
    return p;
}

// Reads and plans one input; never throws.
BatchResult planOne(const std::string &file, std::size_t index, const BatchOptions &options)
{
    BatchResult result;
    result.file = file;
    try {
        Loaded<Project> loaded = openFile(file);
        result.problems = std::move(loaded.problems);
        if (!loaded.ok() || hasErrors(result.problems))
            return result;
        const Project &project = *loaded.value;
        auto plan = planField(project.field, project.machine, project.settings, options.planOptions);
        if (!plan.ok()) {
            const Problems &errors = plan.error();
            result.problems.insert(result.problems.end(), errors.begin(), errors.end());
            return result;
        }
        const Problems &warnings = plan.value().warnings;
        result.problems.insert(result.problems.end(), warnings.begin(), warnings.end());
        if (options.planned) {
            const Problems done = options.planned(index, project, plan.value());
            result.problems.insert(result.problems.end(), done.begin(), done.end());
            if (hasErrors(done))
                return result;
        }
        result.figures = planFigures(plan.value());
    } catch (const std::exception &error) {
        result.figures.reset();
        result.problems.push_back(internalError(error.what()));
    }
    // A file's problems name the file, so each reads on its own.
    for (Problem &p : result.problems)
        if (p.file.empty())
            p.file = file;
    return result;
}

} // namespace

unsigned batchThreadCount(unsigned requested, std::size_t inputs)
{
    const unsigned wanted = requested != 0 ? requested : std::max(1u, std::thread::hardware_concurrency());
    return unsigned(std::max<std::size_t>(1, std::min<std::size_t>(wanted, inputs)));
}

std::vector<BatchResult> planBatch(const std::vector<std::string> &files, const BatchOptions &options)
{
    std::vector<BatchResult> results(files.size());
    std::atomic<std::size_t> next {0};
    std::mutex progressLock;
    std::size_t done = 0; // guarded by progressLock
    // Each worker takes the next input until none is left: cheap fields and 100 ha ones
    // share the threads evenly without a queue. Each writes only its own results[i].
    auto work = [&] {
        for (std::size_t i = next++; i < files.size(); i = next++) {
            results[i] = planOne(files[i], i, options);
            const std::lock_guard lock(progressLock);
            ++done;
            if (options.progress)
                options.progress(done, files.size());
        }
    };
    const unsigned threads = batchThreadCount(options.threads, files.size());
    if (threads == 1) {
        work();
        return results;
    }
    {
        std::vector<std::jthread> workers;
        workers.reserve(threads);
        try {
            for (unsigned t = 0; t < threads; ++t)
                workers.emplace_back(work);
        } catch (const std::system_error &) {
            // No more threads to be had: those started take every input; with none, this one.
            if (workers.empty())
                work();
        }
    } // joined here
    return results;
}

std::vector<SummaryRow> batchSummaryRows(const std::vector<BatchResult> &results,
                                         const std::function<std::string(const BatchResult &)> &wording)
{
    std::vector<SummaryRow> rows;
    rows.reserve(results.size());
    for (const BatchResult &r : results)
        rows.push_back({r.file, r.figures, r.ok() ? std::string() : wording(r)});
    return rows;
}

} // namespace furrow
