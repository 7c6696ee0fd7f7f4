// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The turn at each pass end (Shieh 1993, rules 4 and 5; Trendafilov 2018's trailed turns at
// the pass end's own headland angle; or the quickest that fits).

#include "planning/pass_lines.h"

#include <optional>

namespace furrow::planning {

struct PassEndOption {
    const Turn *turn {nullptr};
    Placement placement; ///< where the turn's pieces go
    double endA {0};   // x where the path leaves pass A
    double startB {0}; // x where the path joins pass B
    double cost {0};   // [s] turn time plus the work it adds beyond the central region
    bool fits {false};
};

struct PassEndChoice {
    std::optional<PassEndOption> option;
    TurnReason reason {TurnReason::RuleU};
    std::vector<TurnCandidate> candidates;
    double alpha {kPi / 2};
};

/// The turn from pass A (heading +x if dir > 0) to pass B at that end of A; none fits when
/// the choice has no option. currentX: where the path is on A.
PassEndChoice choosePassEnd(Context &ctx, const PassLine &a, const PassLine &b, double dir, double currentX);

} // namespace furrow::planning
