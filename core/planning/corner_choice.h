// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The turn at each corner of a loop (Shieh 1993, rule 3; or the quickest that fits).

#include "planning/plan_building.h"

#include <optional>

namespace furrow::planning {

// Corners of loops (continuous method; the headland of the return method).

struct Corner {
    Vec2 vertex;
    double headingIn {0};
    double exteriorAngle {0};
    double offsetBefore {0}; // [m] distance of the path before the corner from the boundary
    double offsetAfter {0};
    bool outermost {false};
    double roomIn {0};       // [m] length of the edge before the corner (for the L turn's cut)
    double roomOut {0};
    int loop {0};
};

struct CornerChoice {
    const Turn *turn {nullptr};
    std::optional<Turn> cut; ///< a corner cut made for this corner, pieces already placed
    TurnReason reason {TurnReason::RoomForAlpha};
    std::vector<TurnCandidate> candidates;
};

/// The corner turn the policy picks, or none when nothing can be driven inside the field.
CornerChoice chooseCorner(Context &ctx, const Corner &corner);

} // namespace furrow::planning
