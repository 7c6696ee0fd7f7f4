// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"

#include <string>

namespace furrow {

/// What a .furrow project file holds.
struct Project {
    std::string name;
    Field field;
    Machine machine;
    PlanSettings settings;

    bool operator==(const Project &) const = default;
};

} // namespace furrow
