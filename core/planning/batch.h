// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Batch planning: many projects or field files planned in parallel threads, each on its own
// (a bad input leaves the others planned), the results in the order of the inputs.
//
// planField is safe to run in several threads at once: it keeps everything it builds in its
// own planning::Context (the turn cache included); the only statics of core/planning,
// core/turns and core/io are constant tables (function-local, initialised once, thread-safe
// since C++11) and an atomic counter; PROJ gets one context per call, GDAL registers once.

#include "io/report_csv.h"
#include "model/problem.h"
#include "model/project.h"
#include "planning/plan.h"
#include "planning/planner.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace furrow {

/// What became of one input of a batch.
struct BatchResult {
    std::string file;                   ///< the input as given
    std::optional<PlanFigures> figures; ///< nothing: not planned (problems says why)
    Problems problems;                  ///< reading's and planning's: errors when not planned, else warnings

    bool ok() const { return figures.has_value(); }
};

/// Called with how many inputs are done of how many. Workers call it one at a time (under a
/// lock), with `done` rising by one each call up to `total`; it should return quickly.
using BatchProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Called in the worker that made it with each plan before it is dropped (the batch keeps
/// only the figures); returns the problems of what it did with it (e.g. a file it could not
/// write), which count as the input's errors. May run in several threads at once.
using BatchPlanned = std::function<Problems(std::size_t index, const Project &project, const Plan &plan)>;

struct BatchOptions {
    /// Worker threads; 0: std::thread::hardware_concurrency() (1 where that is unknown).
    /// Never more threads than inputs.
    unsigned threads {0};
    BatchProgress progress;
    BatchPlanned planned;
    /// How each input is planned; the defaults are the window's and `furrow-cli plan`'s.
    PlanOptions planOptions;
};

/// The worker threads planBatch() uses for `inputs` inputs with `requested` threads.
unsigned batchThreadCount(unsigned requested, std::size_t inputs);

/// Opens each file (openFile: a .furrow project, or a field file with the default machine
/// and settings) and plans it (planField), several at once. One result per file, in the
/// order of `files`; a file that cannot be read or planned gets its problems and the batch
/// goes on. An exception in one input (out of memory) becomes its PlanInternalError.
std::vector<BatchResult> planBatch(const std::vector<std::string> &files, const BatchOptions &options = {});

/// The summary's rows (summaryCsv with SummaryCsvOptions::problemColumn): each named by its
/// file, with its figures, or with `wording` of its problems where it was not planned.
std::vector<SummaryRow> batchSummaryRows(const std::vector<BatchResult> &results,
                                         const std::function<std::string(const BatchResult &)> &wording);

} // namespace furrow
