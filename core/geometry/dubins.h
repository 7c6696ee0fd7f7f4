// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"

#include <functional>
#include <optional>
#include <vector>

namespace furrow {

/// Forward-only shortest paths between two poses with curvature at most 1/R (Dubins 1957):
/// every one of the six words (LSL, RSR, LSR, RSL, RLR, LRL) that exists, each built as
/// pieces and checked to end at the goal. Transitions between loops, zones and from the
/// centre to the headland are made of these.
std::vector<std::vector<PathPiece>> dubinsCandidates(const Vec2 &from, double fromHeading, const Vec2 &to,
                                                     double toHeading, double radius, PieceKind kind,
                                                     SpeedClass arcSpeed, SpeedClass straightSpeed);

/// The shortest candidate for which `accept` is true, if any.
std::optional<std::vector<PathPiece>> shortestDubins(const Vec2 &from, double fromHeading, const Vec2 &to,
                                                     double toHeading, double radius, PieceKind kind,
                                                     SpeedClass arcSpeed, SpeedClass straightSpeed,
                                                     const std::function<bool(const std::vector<PathPiece> &)> &accept);

} // namespace furrow
