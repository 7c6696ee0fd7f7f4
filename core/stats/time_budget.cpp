// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/time_budget.h"

#include "model/timing.h"

namespace furrow {

double TimeBudget::total() const
{
    double sum = work + reversing + gearShifts + transits;
    for (const auto &[type, time] : turns)
        sum += time;
    return sum;
}

TimeBudget timeBudget(const Plan &plan)
{
    TimeBudget budget;
    const Machine &m = plan.machine;
    const int turnCount = int(plan.turns.size());
    for (const PathPiece &piece : plan.pieces) {
        const double time = travelTime(piece, m);
        if (piece.gear == Gear::Reverse) {
            budget.reversing += time;
            continue;
        }
        switch (piece.kind) {
        case PieceKind::Work:
            budget.work += time;
            break;
        case PieceKind::Turn:
            // A turn piece points at its turn; one that does not is a move, not a turn.
            if (piece.group >= 0 && piece.group < turnCount)
                budget.turns[plan.turns[std::size_t(piece.group)].type] += time;
            else
                budget.transits += time;
            break;
        case PieceKind::Transit:
            budget.transits += time;
            break;
        }
    }
    // As computeStatistics() counts them, so that the parts add up to its total.
    budget.gearShifts = gearChanges(plan.pieces) * m.gearShiftTime;
    return budget;
}

} // namespace furrow
