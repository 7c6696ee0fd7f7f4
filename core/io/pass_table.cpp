// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/pass_table.h"

namespace furrow {

std::vector<PassRow> passTable(const Plan &plan)
{
    std::vector<PassRow> rows(plan.passes.size());
    for (std::size_t i = 0; i < plan.passes.size(); ++i) {
        const PlanPass &pass = plan.passes[i];
        rows[i].number = int(i) + 1;
        rows[i].zone = pass.zone + 1;
        rows[i].position = pass.index;
        rows[i].length = (pass.end - pass.start).norm();
    }
    // A pass-end turn names the pass it ends; it leads into the next pass in driving order.
    for (std::size_t t = 0; t < plan.turns.size(); ++t) {
        const PlanTurn &turn = plan.turns[t];
        if (turn.pass < 0 || std::size_t(turn.pass) >= rows.size())
            continue;
        const PassEndTurn at {int(t), turn.type, turn.side, turn.reason, turn.angle, turn.length, turn.time};
        rows[std::size_t(turn.pass)].end = at;
        if (std::size_t(turn.pass) + 1 < rows.size())
            rows[std::size_t(turn.pass) + 1].start = at;
    }
    return rows;
}

const char *reasonKey(TurnReason reason)
{
    switch (reason) {
    case TurnReason::Restricted: return "restricted";
    case TurnReason::RuleU: return "rule_u";
    case TurnReason::RuleOmega: return "rule_omega";
    case TurnReason::RuleReverse: return "rule_reverse";
    case TurnReason::RoomForAlpha: return "room_for_alpha";
    case TurnReason::NoRoomDelta: return "no_room_delta";
    case TurnReason::OutermostLoop: return "outermost_loop";
    case TurnReason::Fastest: return "fastest";
    case TurnReason::FallbackFits: return "fallback_fits";
    case TurnReason::ShallowCorner: return "shallow_corner";
    case TurnReason::ImplementReach: return "implement_reach";
    }
    return "rule_u";
}

} // namespace furrow
