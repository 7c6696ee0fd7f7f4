// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/timing.h"

namespace furrow {

double speedOf(SpeedClass speed, const Machine &m)
{
    switch (speed) {
    case SpeedClass::Working: return m.forwardSpeed;
    case SpeedClass::Curve: return m.effectiveCurveSpeed();
    case SpeedClass::Straight: return m.effectiveStraightSpeed();
    case SpeedClass::Turning: return m.turningSpeed;
    case SpeedClass::Reverse: return m.reverseSpeed;
    }
    return m.turningSpeed;
}

double travelTime(const PathPiece &piece, const Machine &machine)
{
    return piece.length / speedOf(piece.speed, machine);
}

double travelTime(const std::vector<PathPiece> &pieces, const Machine &machine)
{
    double time = 0.0;
    for (const PathPiece &piece : pieces)
        time += travelTime(piece, machine);
    return time + gearChanges(pieces) * machine.gearShiftTime;
}

} // namespace furrow
