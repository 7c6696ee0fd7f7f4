// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenarios/scenario_runner.h"

#include "io/plan_export.h"
#include "planning/planner.h"

#include <QPromise>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <utility>

namespace furrow {

namespace {

// With the planner's default options, so that a row shows exactly what the window would
// show for the same setup.
ScenarioResult planScenario(const Field &field, const Scenario &scenario, int index)
{
    ScenarioResult result;
    result.index = index;
    result.scenario = scenario;
    // Core reports problems as values; an exception is a defect (or no memory), and must
    // not end the whole run or cross into the GUI thread.
    try {
        Expected<Plan, Problems> plan = planField(field, scenario.machine, scenario.settings);
        if (plan.ok()) {
            result.statistics = plan.value().statistics;
            result.headlandWidth = plan.value().headlandWidth;
            result.direction = plan.value().direction;
            const PlanFigures figures = planFigures(plan.value());
            result.cells = figures.cells;
            result.cellsPlanned = figures.cellsPlanned;
            result.problems = plan.value().warnings;
        } else {
            result.problems = plan.error();
        }
    } catch (const std::exception &error) {
        Problem problem {ProblemCode::PlanInternalError};
        problem.detail = error.what();
        result.problems = {problem};
    }
    return result;
}

} // namespace

ScenarioRunner::ScenarioRunner(QObject *parent) : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<ScenarioResult>::resultReadyAt, this, &ScenarioRunner::onResultReady);
    connect(&watcher_, &QFutureWatcher<ScenarioResult>::finished, this, &ScenarioRunner::onFinished);
}

// The worker holds its own copies and writes only to its future: cancelled, it ends after
// the scenario it is planning, and nobody reads its result. The window does not wait for it.
ScenarioRunner::~ScenarioRunner() { watcher_.future().cancel(); }

void ScenarioRunner::run(const Field &field, std::vector<Scenario> scenarios)
{
    if (running_) {
        pending_.emplace(field, std::move(scenarios));
        cancel();
        return;
    }
    running_ = true;
    cancelled_ = false;
    total_ = int(scenarios.size());
    done_ = 0;
    emit started(total_);
    emit progressChanged(done_, total_);
    watcher_.setFuture(QtConcurrent::run(
        [field, scenarios = std::move(scenarios)](QPromise<ScenarioResult> &promise) {
            for (std::size_t i = 0; i < scenarios.size(); ++i) {
                if (promise.isCanceled())
                    return;
                promise.addResult(planScenario(field, scenarios[i], int(i)));
            }
        }));
}

void ScenarioRunner::cancel()
{
    if (!running_)
        return;
    cancelled_ = true;
    watcher_.future().cancel();
}

void ScenarioRunner::onResultReady(int resultIndex)
{
    // Results still queued when cancel() was called are not announced.
    if (cancelled_ || !running_)
        return;
    ++done_;
    emit resultReady(watcher_.resultAt(resultIndex));
    emit progressChanged(done_, total_);
}

void ScenarioRunner::onFinished()
{
    if (!running_)
        return;
    running_ = false;
    emit finished(cancelled_);
    if (pending_) {
        auto [field, scenarios] = std::move(*pending_);
        pending_.reset();
        run(field, std::move(scenarios));
    }
}

} // namespace furrow
