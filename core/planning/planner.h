// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/problem.h"
#include "planning/plan.h"
#include "util/expected.h"

namespace furrow {

struct PlanOptions {
    /// Compute the worked, double-worked and unworked areas (the union of the footprints).
    /// The direction and headland searches leave it off for the plans they only compare.
    bool coverage {true};
    /// Weigh every candidate turn and keep them in the plan (PlanTurn::candidates), so it
    /// can say why each turn was chosen. Off for the plans a search only compares.
    bool explain {true};
};

/// Plans the tractor's path over a convex field (Shieh 1993, with the trailed turns of
/// Trendafilov 2018 at every pass end's own headland angle). Invalid input or a plan that
/// cannot be driven (no turn fits the headland) gives the problems instead.
Expected<Plan, Problems> planField(const Field &field, const Machine &machine, const PlanSettings &settings,
                                   const PlanOptions &options = {});

} // namespace furrow
