// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/machine.h"

#include <cmath>

namespace furrow {

namespace {

enum class Rule { Positive, NonNegative };

// Checks one parameter; returns whether it is usable for further checks.
bool check(Problems &problems, const char *name, double value, Rule rule, double limit)
{
    auto report = [&](ProblemCode code, std::vector<double> values = {}) {
        Problem p {code};
        p.subject = name;
        p.values = std::move(values);
        if (p.values.empty())
            p.values = {value};
        problems.push_back(std::move(p));
        return false;
    };
    if (!std::isfinite(value))
        return report(ProblemCode::ParameterNotFinite);
    if (rule == Rule::Positive && value <= 0.0)
        return report(ProblemCode::ParameterNotPositive);
    if (rule == Rule::NonNegative && value < 0.0)
        return report(ProblemCode::ParameterNegative);
    if (value > limit)
        return report(ProblemCode::ParameterTooLarge, {value, limit});
    return true;
}

} // namespace

Problems validate(const Machine &m)
{
    Problems problems;
    check(problems, "tractor_length_m", m.tractorLength, Rule::Positive, kMaximumMachineDimension);
    check(problems, "tractor_width_m", m.tractorWidth, Rule::Positive, kMaximumMachineDimension);
    check(problems, "forward_speed_mps", m.forwardSpeed, Rule::Positive, kMaximumSpeed);
    check(problems, "reverse_speed_mps", m.reverseSpeed, Rule::Positive, kMaximumSpeed);
    check(problems, "turning_speed_mps", m.turningSpeed, Rule::Positive, kMaximumSpeed);
    check(problems, "gear_shift_time_s", m.gearShiftTime, Rule::NonNegative, kMaximumGearShiftTime);
    check(problems, "turning_radius_m", m.turningRadius, Rule::Positive, kMaximumMachineDimension);
    const bool widthOk = check(problems, "implement_width_m", m.implementWidth, Rule::Positive, kMaximumMachineDimension);
    const bool spacingOk = check(problems, "pass_spacing_m", m.passSpacing, Rule::Positive, kMaximumMachineDimension);
    check(problems, "implement_offset_m", m.implementOffset, Rule::NonNegative, kMaximumMachineDimension);
    const bool kinematicOk = check(problems, "kinematic_length_m", m.kinematicLength, Rule::NonNegative, kMaximumMachineDimension);
    if (m.curveSpeed)
        check(problems, "curve_speed_mps", *m.curveSpeed, Rule::Positive, kMaximumSpeed);
    if (m.straightSpeed)
        check(problems, "straight_speed_mps", *m.straightSpeed, Rule::Positive, kMaximumSpeed);
    check(problems, "unworked_setup_time_s", m.unworkedSetUpTime, Rule::NonNegative, kMaximumUnworkedSetUpTime);

    // Shieh (1993), rule 1: a spacing wider than the implement leaves unworked strips.
    if (widthOk && spacingOk && m.passSpacing > m.implementWidth + 1e-9) {
        Problem p {ProblemCode::SpacingWiderThanImplement};
        p.subject = "pass_spacing_m";
        p.values = {m.passSpacing, m.implementWidth};
        problems.push_back(std::move(p));
    }
    if (kinematicOk && m.hitch == Hitch::Trailed && m.kinematicLength <= 0.0) {
        Problem p {ProblemCode::TrailedWithoutKinematicLength};
        p.subject = "kinematic_length_m";
        p.values = {m.kinematicLength};
        problems.push_back(std::move(p));
    }
    return problems;
}

} // namespace furrow
