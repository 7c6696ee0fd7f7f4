// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/cell_table.h"

#include "stats/timeline.h"

#include <algorithm>
#include <tuple>

namespace furrow {

namespace {

// Length and time (with gear shifts) of the pieces [first, first + count), those outside
// the plan left out.
std::pair<double, double> sumOfPieces(const Plan &plan, const Timeline &timeline, int first, int count)
{
    double length = 0.0;
    double time = 0.0;
    for (int i = std::max(first, 0); i < first + count && std::size_t(i) < plan.pieces.size(); ++i) {
        length += plan.pieces[std::size_t(i)].length;
        const Timeline::Entry &entry = timeline.entries()[std::size_t(i)];
        time += entry.duration + entry.shift;
    }
    return {length, time};
}

std::vector<int> owners(const Plan &plan, std::size_t size, int PlanCell::*first, int PlanCell::*count)
{
    std::vector<int> owner(size, -1);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        for (int i = std::max(cell.*first, 0); i < cell.*first + cell.*count && std::size_t(i) < size; ++i)
            owner[std::size_t(i)] = int(c);
    }
    return owner;
}

} // namespace

std::vector<CellRow> cellTable(const Plan &plan)
{
    std::vector<CellRow> rows;
    if (plan.cells.empty())
        return rows;
    const Timeline timeline(plan.pieces, plan.machine);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        CellRow row;
        row.cell = int(c);
        row.order = cell.order;
        row.method = cell.method;
        row.headlandWidth = cell.headlandWidth;
        row.direction = cell.direction;
        Field polygon; // the area as core measures a ring
        polygon.boundary = cell.polygon;
        row.area = polygon.area();
        row.passes = cell.passCount;
        row.turns = cell.turnCount;
        row.loops = cell.loopCount;
        std::tie(row.length, row.time) = sumOfPieces(plan, timeline, cell.firstPiece, cell.pieceCount);
        std::tie(row.transitLength, row.transitTime)
            = sumOfPieces(plan, timeline, cell.transitFirstPiece, cell.transitPieceCount);
        rows.push_back(row);
    }
    // Planned cells by their order, the others after them as the decomposition numbers them.
    std::stable_sort(rows.begin(), rows.end(), [](const CellRow &a, const CellRow &b) {
        const bool aPlanned = a.order >= 0;
        const bool bPlanned = b.order >= 0;
        if (aPlanned != bPlanned)
            return aPlanned;
        return aPlanned && a.order < b.order;
    });
    return rows;
}

std::vector<int> cellOfPass(const Plan &plan)
{
    return owners(plan, plan.passes.size(), &PlanCell::firstPass, &PlanCell::passCount);
}

std::vector<int> cellOfTurn(const Plan &plan)
{
    return owners(plan, plan.turns.size(), &PlanCell::firstTurn, &PlanCell::turnCount);
}

} // namespace furrow
