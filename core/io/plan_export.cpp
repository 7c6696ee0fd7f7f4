// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/plan_export.h"

#include "io/json.h"
#include "model/names.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

const char *kindName(PieceKind kind)
{
    switch (kind) {
    case PieceKind::Work: return "work";
    case PieceKind::Turn: return "turn";
    case PieceKind::Transit: return "transit";
    }
    return "turn";
}

double degreesIn0To360(double radiansValue)
{
    double d = std::fmod(degrees(radiansValue), 360.0);
    if (d < 0.0)
        d += 360.0;
    if (d >= 360.0)
        d -= 360.0;
    return d;
}

} // namespace

PlanFigures planFigures(const Plan &plan)
{
    PlanFigures figures {plan.statistics, plan.direction, plan.headlandWidth, plan.settings.boundary,
                         plan.settings.boundaryMargin};
    figures.cells = int(plan.cells.size());
    figures.cellsPlanned = int(std::count_if(plan.cells.begin(), plan.cells.end(), [](const PlanCell &c) { return c.order >= 0; }));
    figures.cellDirections = plan.settings.cellDirections;
    return figures;
}

std::vector<SummaryEntry> summaryEntries(const PlanFigures &figures)
{
    const PlanStatistics &s = figures.statistics;
    return {
        {"field_area_m2", s.fieldArea},
        {"passes", s.passes},
        {"loops", s.loops},
        {"net_length_m", s.netLength},
        {"turning_length_m", s.turningLength},
        {"net_time_s", s.netTime},
        {"turning_time_s", s.turningTime},
        {"total_time_s", s.totalTime},
        {"reverse_length_m", s.reverseLength},
        {"gear_shifts", s.gearShifts},
        {"turns", s.turns},
        {"worked_area_m2", s.workedArea},
        {"coverage_ratio", s.coverageRatio},
        {"double_worked_area_m2", s.doubleWorkedArea},
        {"efficiency", s.efficiency},
        {"direction_deg", degrees(figures.direction)},
        {"headland_m", figures.headlandWidth},
        {"unworked_area_m2", s.unworkedArea},
        {"unworked_explained_m2", s.unworkedExplained},
        {"unworked_places", s.unworkedPlaces},
        {"cleanup_time_s", s.cleanupTime},
        {"objective_s", s.objective},
        {"boundary", std::string(name(figures.boundary))},
        {"boundary_margin_m", figures.boundaryMargin},
        {"boundary_excursion_m", s.boundaryExcursion},
        // Last, so that the columns before keep their places.
        {"cells", figures.cells},
        {"cells_planned", figures.cellsPlanned},
        {"cell_transit_length_m", s.cellTransitLength},
        {"cell_transit_time_s", s.cellTransitTime},
        {"cell_directions", std::string(name(figures.cellDirections))},
    };
}

std::string planSummaryJson(const Plan &plan)
{
    json::Value root = json::Value::object();
    for (const SummaryEntry &entry : summaryEntries(planFigures(plan))) {
        if (const int *count = std::get_if<int>(&entry.value)) {
            root.insert(entry.key, json::Value(*count));
        } else if (const double *number = std::get_if<double>(&entry.value)) {
            root.insert(entry.key, json::Value(*number));
        } else if (const std::string *word = std::get_if<std::string>(&entry.value)) {
            root.insert(entry.key, json::Value(*word));
        } else {
            json::Value turns = json::Value::object();
            for (const auto &[turnName, count] : std::get<std::map<std::string, int>>(entry.value))
                turns.insert(turnName, json::Value(count));
            root.insert(entry.key, std::move(turns));
        }
    }
    return json::write(root);
}

std::string pathCsv(const Plan &plan)
{
    std::string out = "x_m,y_m,heading_deg,kind,gear,piece\n";
    auto row = [&](const Vec2 &p, double heading, const PathPiece &piece, std::size_t index) {
        out += json::formatNumber(p.x());
        out += ',';
        out += json::formatNumber(p.y());
        out += ',';
        out += json::formatNumber(degreesIn0To360(heading));
        out += ',';
        out += kindName(piece.kind);
        out += ',';
        out += piece.gear == Gear::Forward ? "forward" : "reverse";
        out += ',';
        out += std::to_string(index);
        out += '\n';
    };
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const PathPiece &piece = plan.pieces[i];
        const int steps = std::max(1, int(std::ceil(piece.length / kPathCsvStep - 1e-9)));
        for (int k = 0; k <= steps; ++k) {
            const double s = piece.length * k / steps;
            row(piece.pointAt(s), piece.headingAt(s), piece, i);
        }
    }
    return out;
}

ConvexPolygon headlandInnerEdge(const Plan &plan)
{
    if (plan.headlandWidth <= 0.0)
        return {};
    std::vector<Vec2> counterClockwise = plan.field.boundary;
    if (plan.field.orientation() == Orientation::Clockwise)
        std::reverse(counterClockwise.begin(), counterClockwise.end());
    return offsetInward(makeConvexPolygon(counterClockwise), plan.headlandWidth);
}

} // namespace furrow
