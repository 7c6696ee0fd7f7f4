// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furrow {

/// A named machine with the plan settings that go with it.
struct Preset {
    std::string name;     ///< shown to people and accepted by --preset
    std::string key;      ///< short name for the command line: "shieh1993", "trendafilov2018"
    Machine machine;
    PlanSettings settings;
};

/// "Shieh 1993 (Fig. 10)": exactly the setup screen of Shieh (1993), Fig. 10, with the
/// plan of Table 1, row 1 (continuous method, band 21 m, one sequencing zone).
Preset shiehPreset();

/// "Trendafilov 2018": B 3.6 m, l_a 3 m, R 3.7 m, trailed, curved parts 3 km/h, straight
/// parts 7 km/h (Trendafilov 2018, worked example).
Preset trendafilovPreset();

std::vector<Preset> presets();

/// By display name or key, case-insensitively.
std::optional<Preset> findPreset(std::string_view nameOrKey);

} // namespace furrow
