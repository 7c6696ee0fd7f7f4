// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "model/machine.h"

#include <vector>

namespace furrow {

/// The speed a piece is driven at. [m/s]
double speedOf(SpeedClass speed, const Machine &machine);

/// Time to drive one piece, without gear shifts. [s]
double travelTime(const PathPiece &piece, const Machine &machine);

/// Time to drive a sequence: every piece at its speed, plus the gear-shift time for every
/// change between forward and reverse inside it. [s]
double travelTime(const std::vector<PathPiece> &pieces, const Machine &machine);

} // namespace furrow
