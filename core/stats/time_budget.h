// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/plan.h"
#include "turns/turn.h"

#include <map>

namespace furrow {

/// Where a plan's time goes, by what the tractor does. The parts add up to
/// PlanStatistics::totalTime: every piece's travel time is booked once, and the gear shifts
/// are booked on their own.
struct TimeBudget {
    double work {0.0};                ///< [s] forward Work pieces (passes, loop edges)
    std::map<TurnType, double> turns; ///< [s] forward pieces of the plan's turns, by type
    double reversing {0.0};           ///< [s] every piece driven in reverse, whatever its kind
    double gearShifts {0.0};          ///< [s] every change between forward and reverse
    double transits {0.0};            ///< [s] forward Transit pieces (moves between parts)

    double total() const;
};

/// The plan's time by what the tractor does. Unlike Shieh's net/turning booking (which goes
/// by speed: the α turn's overshoots are net), this goes by PieceKind, so an overshoot is
/// part of its turn.
TimeBudget timeBudget(const Plan &plan);

} // namespace furrow
