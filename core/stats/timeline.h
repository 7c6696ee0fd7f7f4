// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "model/machine.h"

#include <vector>

namespace furrow {

/// When each piece of a path is driven, booked as Shieh (1993) books the plan's time and as
/// the statistics do (they are computed from it): every piece at the speed of its speed
/// class, and the gear-shift time at every change between forward and reverse, spent
/// standing at the start of the first piece in the new gear.
class Timeline {
public:
    struct Entry {
        double begin {0.0};    // [s] when the slot begins (the gear shift, if any, comes first)
        double shift {0.0};    // [s] gear-shift time spent at the piece's start
        double duration {0.0}; // [s] driving the piece
        double speed {0.0};    // [m/s]

        double moveBegin() const { return begin + shift; }
        double end() const { return begin + shift + duration; }
    };

    /// Where the tractor is at a time.
    struct Pose {
        Vec2 position {0.0, 0.0}; // [m] the tractor's reference point
        double heading {0.0};     // [rad] the tractor's yaw
        int piece {-1};           ///< index of the piece being driven (or shifted into); -1: no path
        double along {0.0};       // [m] distance driven on that piece
        bool shifting {false};    ///< standing while the gear is changed
    };

    Timeline() = default;
    Timeline(const std::vector<PathPiece> &pieces, const Machine &machine);

    const std::vector<Entry> &entries() const { return entries_; }
    /// The whole path with its gear shifts. [s]
    double totalTime() const { return entries_.empty() ? 0.0 : entries_.back().end(); }
    int gearShifts() const { return gearShifts_; }
    /// The entry under time t, clamped to the path; -1 when there are no pieces.
    int entryAt(double t) const;
    /// The tractor's pose at time t (clamped to 0..totalTime()).
    Pose poseAt(double t) const;

private:
    std::vector<PathPiece> pieces_;
    std::vector<Entry> entries_;
    int gearShifts_ {0};
};

} // namespace furrow
