// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/timeline.h"

#include "model/timing.h"

#include <algorithm>
#include <cmath>

namespace furrow {

Timeline::Timeline(const std::vector<PathPiece> &pieces, const Machine &machine) : pieces_(pieces)
{
    entries_.reserve(pieces.size());
    double clock = 0.0;
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        Entry slot;
        slot.begin = clock;
        // The same changes gearChanges() counts: between consecutive pieces.
        if (i > 0 && pieces[i].gear != pieces[i - 1].gear) {
            slot.shift = machine.gearShiftTime;
            ++gearShifts_;
        }
        slot.speed = speedOf(pieces[i].speed, machine);
        slot.duration = travelTime(pieces[i], machine);
        clock = slot.end();
        entries_.push_back(slot);
    }
}

int Timeline::entryAt(double t) const
{
    if (entries_.empty())
        return -1;
    // The first entry that ends after t; the last one at or past the end.
    const auto it = std::upper_bound(entries_.begin(), entries_.end(), t,
                                     [](double time, const Entry &slot) { return time < slot.end(); });
    return it == entries_.end() ? int(entries_.size()) - 1 : int(it - entries_.begin());
}

Timeline::Pose Timeline::poseAt(double t) const
{
    Pose pose;
    const int index = entryAt(t);
    if (index < 0)
        return pose;
    const Entry &slot = entries_[std::size_t(index)];
    const PathPiece &piece = pieces_[std::size_t(index)];
    const double clamped = std::clamp(t, 0.0, totalTime());
    pose.piece = index;
    pose.shifting = clamped < slot.moveBegin();
    const double moving = std::max(0.0, clamped - slot.moveBegin());
    pose.along = slot.duration > 0.0 ? std::clamp(moving / slot.duration, 0.0, 1.0) * piece.length : 0.0;
    pose.position = piece.pointAt(pose.along);
    pose.heading = piece.headingAt(pose.along);
    return pose;
}

} // namespace furrow
