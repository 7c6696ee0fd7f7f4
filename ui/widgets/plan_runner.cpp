// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/plan_runner.h"

#include "planning/planner.h"

#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <utility>

namespace furrow {

PlanRunner::PlanRunner(QObject *parent) : QObject(parent)
{
    connect(&watcher_, &QFutureWatcher<Outcome>::finished, this, &PlanRunner::onFinished);
}

// A plan still running keeps its own copies of the inputs and writes only to its future;
// its result is simply never read.
PlanRunner::~PlanRunner() = default;

void PlanRunner::request(const Field &field, const Machine &machine, const PlanSettings &settings)
{
    Request next {field, machine, settings, ++generation_};
    if (running_)
        pending_ = std::move(next);
    else
        start(std::move(next));
    emit planStarted();
}

void PlanRunner::clear()
{
    // A new generation makes the running plan stale; the waiting one goes too.
    ++generation_;
    pending_.reset();
    plan_.reset();
    problems_.clear();
    planGeneration_ = 0;
}

void PlanRunner::start(Request request)
{
    running_ = true;
    watcher_.setFuture(QtConcurrent::run([request = std::move(request)] {
        Outcome outcome;
        outcome.generation = request.generation;
        // Core reports problems as values; an exception here is a defect (or no memory),
        // and it must not cross into the GUI thread's event loop.
        try {
            Expected<Plan, Problems> result = planField(request.field, request.machine, request.settings);
            if (result.ok())
                outcome.plan = std::make_shared<const Plan>(std::move(result).value());
            else
                outcome.problems = result.error();
        } catch (const std::exception &error) {
            Problem problem {ProblemCode::PlanInternalError};
            problem.detail = error.what();
            outcome.problems = {problem};
        }
        return outcome;
    }));
}

void PlanRunner::onFinished()
{
    Outcome outcome = watcher_.future().takeResult();
    running_ = false;
    if (pending_) {
        Request next = std::move(*pending_);
        pending_.reset();
        start(std::move(next));
    }
    if (outcome.generation != generation_) {
        ++droppedResults_;
        return;
    }
    if (outcome.plan) {
        plan_ = std::move(outcome.plan);
        planGeneration_ = outcome.generation;
        problems_.clear();
        emit planReady();
    } else {
        problems_ = std::move(outcome.problems);
        emit planFailed(problems_);
    }
}

} // namespace furrow
