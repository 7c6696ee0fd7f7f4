// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/problem.h"
#include "turns/turn.h"
#include "util/expected.h"

#include <optional>
#include <string_view>
#include <vector>

namespace furrow {

/// Where a turn is used, and so which builder makes it.
enum class TurnFamily {
    PassEnd, ///< "pass_end": return plowing, between two passes (pass_end_turns.h)
    Corner,  ///< "corner": continuous plowing, at a corner of a loop (corner_turns.h)
    Trailed, ///< "trailed": trailed units at a headland angle (trailed_turns.h)
};

const char *name(TurnFamily family);

struct TurnCatalogueEntry {
    TurnType type;
    TurnFamily family;
    bool sided; ///< left and right differ in more than a mirror image (listed both ways)
};

/// Every turn type once, in the order of TurnType: pass-end, corner, trailed.
const std::vector<TurnCatalogueEntry> &turnCatalogue();

TurnFamily familyOf(TurnType type);

/// Any turn at one angle, as the command line and the planner ask for it. `angle` is the
/// headland angle alpha in radians, the angle between the headland boundary and the pass
/// (pi/2 for a rectangular field):
/// - pass-end turns: passEndTurn() with offset = s / tan(alpha) for Left (and Any) and
///   -s / tan(alpha) for Right: the neighbouring passes meet a boundary at alpha s apart,
///   so their ends are that far apart along the pass; 0 < |alpha| <= pi/2.
/// - corner turns: cornerTurn() at exterior angle phi = alpha (0 < |phi| < pi).
/// - trailed turns: trailedTurn() at alpha (0 < |alpha| <= pi/2).
Expected<Turn, Problem> buildTurn(TurnType type, const Machine &machine, double angle, TurnSide side);

} // namespace furrow
