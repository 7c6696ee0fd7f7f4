// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/plan_export.h"

#include "io/json.h"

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

std::string planSummaryJson(const Plan &plan)
{
    const PlanStatistics &s = plan.statistics;
    json::Value root = json::Value::object();
    root.insert("field_area_m2", json::Value(s.fieldArea));
    root.insert("passes", json::Value(s.passes));
    root.insert("loops", json::Value(s.loops));
    root.insert("net_length_m", json::Value(s.netLength));
    root.insert("turning_length_m", json::Value(s.turningLength));
    root.insert("net_time_s", json::Value(s.netTime));
    root.insert("turning_time_s", json::Value(s.turningTime));
    root.insert("total_time_s", json::Value(s.totalTime));
    root.insert("reverse_length_m", json::Value(s.reverseLength));
    root.insert("gear_shifts", json::Value(s.gearShifts));
    json::Value turns = json::Value::object();
    for (const auto &[turnName, count] : s.turns)
        turns.insert(turnName, json::Value(count));
    root.insert("turns", std::move(turns));
    root.insert("worked_area_m2", json::Value(s.workedArea));
    root.insert("coverage_ratio", json::Value(s.coverageRatio));
    root.insert("double_worked_area_m2", json::Value(s.doubleWorkedArea));
    root.insert("efficiency", json::Value(s.efficiency));
    root.insert("direction_deg", json::Value(degrees(plan.direction)));
    root.insert("headland_m", json::Value(plan.headlandWidth));
    root.insert("unworked_area_m2", json::Value(s.unworkedArea));
    root.insert("unworked_explained_m2", json::Value(s.unworkedExplained));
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

} // namespace furrow
