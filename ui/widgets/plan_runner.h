// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/problem.h"
#include "planning/plan.h"

#include <QFutureWatcher>
#include <QObject>

#include <memory>
#include <optional>

namespace furrow {

/// Runs core's planner off the GUI thread, newest request first.
///
/// At most one plan is computed at a time (the machine has few cores and a plan cannot be
/// interrupted). A request made while one runs waits, replacing any request that was
/// already waiting; when the running plan finishes, its result is dropped if a newer
/// request exists (a generation counter says which), and the newest one starts. So a burst
/// of edits costs at most two plans, and an older result never replaces a newer one.
class PlanRunner : public QObject {
    Q_OBJECT

public:
    explicit PlanRunner(QObject *parent = nullptr);
    ~PlanRunner() override;

    /// Plans these inputs (copied) as soon as the planner is free.
    void request(const Field &field, const Machine &machine, const PlanSettings &settings);
    /// Forgets the plan and the problems (another project was opened); a running plan's
    /// result will be dropped.
    void clear();

    /// The last plan that could be made; null before the first. It may be of older inputs
    /// (see isCurrent()).
    std::shared_ptr<const Plan> plan() const { return plan_; }
    /// Why the newest finished request could not be planned; empty when it could.
    const Problems &problems() const { return problems_; }
    /// Whether a request is running or waiting.
    bool isBusy() const { return running_ || pending_.has_value(); }
    /// Whether plan() is the plan of the newest request (nothing newer is asked for, and
    /// the newest request did not fail).
    bool isCurrent() const { return plan_ && !isBusy() && problems_.empty() && planGeneration_ == generation_; }
    /// How many finished plans were dropped because a newer request had been made.
    int droppedResults() const { return droppedResults_; }

signals:
    /// A request was made; the current plan, if any, is now out of date.
    void planStarted();
    /// plan() is the newest request's plan.
    void planReady();
    /// The newest request cannot be planned; plan() stays the last good one.
    void planFailed(const furrow::Problems &problems);

private:
    struct Request {
        Field field;
        Machine machine;
        PlanSettings settings;
        quint64 generation {0};
    };
    struct Outcome {
        std::shared_ptr<const Plan> plan;
        Problems problems;
        quint64 generation {0};
    };

    void start(Request request);
    void onFinished();

    QFutureWatcher<Outcome> watcher_;
    /// A plan was started and its result not yet taken. (Not the watcher's own state: the
    /// thread may be done before the GUI thread has handled its result.)
    bool running_ {false};
    std::optional<Request> pending_;
    std::shared_ptr<const Plan> plan_;
    Problems problems_;
    quint64 generation_ {0};     ///< of the newest request
    quint64 planGeneration_ {0}; ///< of the request plan_ answers
    int droppedResults_ {0};
};

} // namespace furrow
