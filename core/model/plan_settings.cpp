// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/plan_settings.h"

#include "model/field.h"

#include <cmath>

namespace furrow {

namespace {

void checkWidth(Problems &problems, const char *name, const std::optional<double> &width)
{
    if (!width)
        return;
    Problem p {ProblemCode::ParameterNotFinite};
    p.subject = name;
    p.values = {*width};
    if (!std::isfinite(*width)) {
        problems.push_back(p);
    } else if (*width <= 0.0) {
        p.code = ProblemCode::ParameterNotPositive;
        problems.push_back(p);
    } else if (*width > kMaximumFieldExtent) {
        p.code = ProblemCode::ParameterTooLarge;
        p.values = {*width, kMaximumFieldExtent};
        problems.push_back(p);
    }
}

} // namespace

Problems validate(const PlanSettings &settings, const Field *field)
{
    Problems problems;
    checkWidth(problems, "headland_width_m", settings.headlandWidth);
    checkWidth(problems, "band_width_m", settings.bandWidth);
    if (settings.zones.empty()) {
        Problem p {ProblemCode::ZonesEmpty};
        p.subject = "zones";
        problems.push_back(p);
    }
    if (settings.direction.mode == DrivingDirection::Mode::Angle && !std::isfinite(settings.direction.angle)) {
        Problem p {ProblemCode::ParameterNotFinite};
        p.subject = "direction_deg";
        p.values = {settings.direction.angle};
        problems.push_back(p);
    }
    if (!std::isfinite(settings.boundaryMargin) || settings.boundaryMargin < 0.0
        || settings.boundaryMargin > kMaximumBoundaryMargin) {
        Problem p {ProblemCode::ParameterNotFinite};
        p.subject = "boundary_margin_m";
        p.values = {settings.boundaryMargin};
        if (std::isfinite(settings.boundaryMargin))
            p.code = settings.boundaryMargin < 0.0 ? ProblemCode::ParameterNegative : ProblemCode::ParameterTooLarge;
        if (p.code == ProblemCode::ParameterTooLarge)
            p.values.push_back(kMaximumBoundaryMargin);
        problems.push_back(p);
    }
    const int vertices = field ? int(field->boundary.size()) : -1;
    if (settings.startNode < 1 || (field && settings.startNode > vertices)) {
        Problem p {ProblemCode::StartNodeOutOfRange};
        p.subject = "start_node";
        p.values = {double(settings.startNode), double(vertices)};
        problems.push_back(p);
    }
    return problems;
}

} // namespace furrow
