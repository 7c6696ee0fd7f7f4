// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Checks shared by the turn builders of core/turns. Not part of the turn library's API.

#include "model/machine.h"
#include "model/problem.h"
#include "turns/turn.h"

#include <optional>
#include <vector>

namespace furrow::turn_checks {

/// Lengths below this are rounding, not geometry: a straight this short is left out. [m]
inline constexpr double kLengthTolerance = 1e-9;

/// The first error validate(Machine) finds, except Shieh's rule 1 (spacing no wider than
/// the implement): that is a rule for planning passes, and the turn library builds its
/// turns for any spacing. For the same reason the spacing may exceed the machine's size
/// limit (a gathering or casting zone turns across most of the field), up to
/// kMaximumFieldExtent.
std::optional<Problem> machineError(const Machine &machine);

/// AngleOutOfRange for `subject` ("alpha_deg", "exterior_angle_deg"): the angle's size must be
/// more than 0 and at most (or, if !maxIncluded, less than) maxSize.
/// Returns nothing when the angle is allowed; NaN is never allowed.
std::optional<Problem> angleProblem(const char *subject, double angle, double maxSize, bool maxIncluded);

/// A problem with one turn: detail names the turn, values as the code documents.
Problem turnProblem(ProblemCode code, TurnType type, std::vector<double> values);

} // namespace furrow::turn_checks
