// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/problem.h"
#include "planning/plan.h"
#include "planning/scenarios.h"

#include <QFutureWatcher>
#include <QObject>

#include <optional>
#include <vector>

namespace furrow {

/// What planning one scenario gave: its figures, or why it could not be planned.
struct ScenarioResult {
    int index {0};                           ///< position in the list run
    Scenario scenario;
    std::optional<PlanStatistics> statistics; ///< nullopt: not plannable, see problems
    double headlandWidth {0.0};               // [m] the plan's headland (or band), auto resolved
    double direction {0.0};                   // [rad] the plan's pass direction, auto resolved
    int cells {0};                            ///< convex cells planned on (Plan::cells), 0: planned whole
    int cellsPlanned {0};                     ///< of them, those the plan works
    Problems problems;                        ///< errors when not plannable, else the plan's warnings
};

/// Plans a list of scenarios off the GUI thread, one after the other (the machine has few
/// cores, and the window's own PlanRunner needs one), announcing each result as it finishes.
///
/// cancel() stops at the next scenario: the one being planned cannot be interrupted, but its
/// result is dropped, and no result is announced after cancel(). Keeps only the figures of
/// each plan, not its path, so a long list costs little memory.
class ScenarioRunner : public QObject {
    Q_OBJECT

public:
    explicit ScenarioRunner(QObject *parent = nullptr);
    /// Cancels and waits for the scenario being planned (it holds copies only).
    ~ScenarioRunner() override;

    /// Plans `scenarios` on `field` (copied). A run already going is cancelled first.
    void run(const Field &field, std::vector<Scenario> scenarios);
    /// Stops at the next scenario; finished(true) follows once the worker is idle.
    void cancel();

    /// Whether the worker is planning (also after cancel() until it is idle).
    bool isRunning() const { return running_; }
    /// Scenarios of the current or last run, and how many of them were announced.
    int total() const { return total_; }
    int done() const { return done_; }

signals:
    void started(int total);
    /// A scenario was planned (or found not plannable); done() counts it.
    void resultReady(const furrow::ScenarioResult &result);
    void progressChanged(int done, int total);
    /// The worker is idle: every scenario was planned, or the run was cancelled.
    void finished(bool cancelled);

private:
    void onResultReady(int resultIndex);
    void onFinished();

    QFutureWatcher<ScenarioResult> watcher_;
    bool running_ {false};
    bool cancelled_ {false};
    /// A run waiting for the cancelled one to end (run() while running).
    std::optional<std::pair<Field, std::vector<Scenario>>> pending_;
    int total_ {0};
    int done_ {0};
};

} // namespace furrow

Q_DECLARE_METATYPE(furrow::ScenarioResult)
