// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/presets.h"

#include <algorithm>
#include <cctype>

namespace furrow {

Preset shiehPreset()
{
    Preset preset;
    preset.name = "Shieh 1993 (Fig. 10)";
    preset.key = "shieh1993";
    Machine &m = preset.machine;
    // Shieh (1993), Fig. 10, in mm, s and mm/s.
    m.name = preset.name;
    m.tractorLength = 3.000;
    m.tractorWidth = 1.000;
    m.forwardSpeed = 0.900;
    m.reverseSpeed = 0.500;
    m.turningSpeed = 0.600;
    m.gearShiftTime = 5.0;
    m.turningRadius = 1.400;
    m.passSpacing = 3.000;
    m.implementWidth = 3.000;
    m.implementOffset = 0.600;
    m.hitch = Hitch::Mounted;
    m.kinematicLength = 0.0;
    // Table 1, row 1.
    PlanSettings &s = preset.settings;
    s.method = Method::Continuous;
    s.bandWidth = 21.0;
    s.headlandWidth = 21.0;
    s.zones = {ZoneMethod::Sequencing};
    s.startNode = 1;
    s.coverRemainder = false; // Table 1 counts the passes of rule 7 as printed
    return preset;
}

Preset trendafilovPreset()
{
    Preset preset;
    preset.name = "Trendafilov 2018";
    preset.key = "trendafilov2018";
    Machine &m = preset.machine;
    m.name = preset.name;
    // Trendafilov (2018), worked example.
    m.implementWidth = 3.6;
    m.passSpacing = 3.6;
    m.kinematicLength = 3.0;
    m.turningRadius = 3.7;
    m.hitch = Hitch::Trailed;
    m.curveSpeed = fromKmh(3.0);
    m.straightSpeed = fromKmh(7.0);
    // Not given by the paper: a plausible tractor for a 3.6 m trailed implement.
    m.forwardSpeed = fromKmh(7.0);
    m.turningSpeed = fromKmh(3.0);
    m.reverseSpeed = fromKmh(3.0);
    m.tractorLength = 4.0;
    m.tractorWidth = 2.0;
    m.implementOffset = 1.0;
    m.gearShiftTime = 5.0;
    PlanSettings &s = preset.settings;
    s.method = Method::Return;
    s.headlandWidth = std::nullopt; // auto: the least kB every turn fits
    s.policy = TurnPolicy::Fastest;
    return preset;
}

std::vector<Preset> presets() { return {shiehPreset(), trendafilovPreset()}; }

std::optional<Preset> findPreset(std::string_view nameOrKey)
{
    auto lower = [](std::string_view text) {
        std::string out(text);
        std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        return out;
    };
    const std::string wanted = lower(nameOrKey);
    for (Preset &preset : presets())
        if (lower(preset.name) == wanted || lower(preset.key) == wanted)
            return preset;
    return std::nullopt;
}

} // namespace furrow
