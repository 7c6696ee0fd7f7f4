// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <optional>
#include <string>

namespace furrow {

enum class Hitch { Mounted, Trailed };

/// km/h <-> m/s: people see km/h, the core computes in SI.
inline constexpr double kMetresPerSecondPerKmh = 1000.0 / 3600.0;
inline constexpr double fromKmh(double kmh) { return kmh * kMetresPerSecondPerKmh; }
inline constexpr double toKmh(double metresPerSecond) { return metresPerSecond / kMetresPerSecondPerKmh; }

/// The tractor and its implement (Shieh 1993, Fig. 10; Trendafilov 2018 for trailed units).
/// Defaults are the values of Shieh's setup screen.
struct Machine {
    std::string name;
    double tractorLength {3.0};      // [m]
    double tractorWidth {1.0};       // [m]
    double forwardSpeed {0.9};       // [m/s] working speed
    double reverseSpeed {0.5};       // [m/s]
    double turningSpeed {0.6};       // [m/s]
    double gearShiftTime {5.0};      // [s] per change between forward and reverse
    double turningRadius {1.4};      // [m] minimum turning radius R
    double implementWidth {3.0};     // [m] working width B
    double passSpacing {3.0};        // [m] distance between neighbouring passes (the paper's loop gap)
    double implementOffset {0.6};    // [m] implement-to-tractor distance
    Hitch hitch {Hitch::Mounted};
    double kinematicLength {0.0};    // [m] l_a of a trailed unit (Trendafilov 2018)
    std::optional<double> curveSpeed;    // [m/s] arcs of headland turns; default: turningSpeed
    std::optional<double> straightSpeed; // [m/s] straights of headland turns; default: forwardSpeed
    /// Coming back to one place the plan leaves unworked and setting up to work it, what the
    /// automatic choices add per place to the time to work the unworked land (issue 9 part 4).
    double unworkedSetUpTime {60.0}; // [s]

    double effectiveCurveSpeed() const { return curveSpeed.value_or(turningSpeed); }
    double effectiveStraightSpeed() const { return straightSpeed.value_or(forwardSpeed); }

    bool operator==(const Machine &) const = default;
};

/// Limits beyond which a value is not a farm machine (catches unit mistakes: mm typed as m).
inline constexpr double kMaximumMachineDimension = 100.0; // [m]
inline constexpr double kMaximumSpeed = fromKmh(60.0);    // [m/s]
inline constexpr double kMaximumGearShiftTime = 600.0;    // [s]
inline constexpr double kMaximumUnworkedSetUpTime = 600.0; // [s] ten minutes to come back to a place

/// Every problem with the machine; parameters are named as in project files.
Problems validate(const Machine &machine);

} // namespace furrow
