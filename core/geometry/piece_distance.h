// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"

namespace furrow {

/// The point of a piece nearest to p: how far along the piece it lies and how far from p.
struct NearestOnPiece {
    double along {0.0};    // [m] 0..length
    double distance {0.0}; // [m]
};
NearestOnPiece nearestOnPiece(const PathPiece &piece, const Vec2 &p);

} // namespace furrow
