// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/overshoot_corner.h"

#include "geometry/dubins.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

constexpr PieceKind kKind = PieceKind::Turn;
// Shorter working straights than this are left out (the builders' length tolerance). [m]
constexpr double kShortest = 1e-6;
// Longer cuts than this are typing errors of the caller. [m]
constexpr double kLargeCut = 1e4;

} // namespace

CornerReach cornerReach(const Machine &machine, double exteriorAngle, double settle)
{
    const double phi = std::abs(exteriorAngle);
    const double swathCorner = 0.5 * machine.implementWidth * std::tan(0.5 * std::min(phi, kPi - 1e-3));
    const bool trailed = machine.hitch == Hitch::Trailed;
    const double lag = trailed ? machine.kinematicLength : machine.implementOffset;
    CornerReach reach;
    reach.beyond = swathCorner + lag;
    reach.before = swathCorner + lag + (trailed ? settle * machine.kinematicLength : 0.0);
    return reach;
}

std::optional<Turn> overshootCornerTurn(const Machine &machine, const Vec2 &vertex, double headingIn,
                                        double exteriorAngle, double beyond, double before,
                                        const std::function<bool(const std::vector<PathPiece> &)> &accept)
{
    const double headingOut = headingIn + exteriorAngle;
    const Vec2 uIn = unitVector(headingIn);
    const Vec2 uOut = unitVector(headingOut);
    std::vector<PathPiece> in, out;
    if (beyond > kShortest)
        in = PathBuilder(vertex, headingIn).straight(beyond, Gear::Forward, kKind, SpeedClass::Working).take();
    if (before > kShortest)
        out = PathBuilder(vertex - before * uOut, headingOut)
                  .straight(before, Gear::Forward, kKind, SpeedClass::Working)
                  .take();
    // Negative: the loop leaves the edge that far before the corner and joins the next one
    // that far after it, as an L turn's cuts (the corner's tip is then left).
    const double from = std::max(beyond, -kLargeCut), to = std::max(before, -kLargeCut);
    auto whole = [&](const std::vector<PathPiece> &loop) {
        std::vector<PathPiece> pieces = in;
        pieces.insert(pieces.end(), loop.begin(), loop.end());
        pieces.insert(pieces.end(), out.begin(), out.end());
        return pieces;
    };
    const auto loop = shortestDubins(vertex + from * uIn, headingIn, vertex - to * uOut, headingOut,
                                     machine.turningRadius, kKind, SpeedClass::Curve, SpeedClass::Straight,
                                     [&](const std::vector<PathPiece> &pieces) { return !accept || accept(whole(pieces)); });
    if (!loop)
        return std::nullopt;
    // Outwards (the net turn clockwise, 2 pi - phi) the alpha turn's loop; else a keyhole.
    double sweep = 0.0;
    for (const PathPiece &piece : *loop)
        sweep += piece.sweep();
    const TurnType type = sweep < 0.0 ? TurnType::Alpha : TurnType::Keyhole;
    Turn turn = turnFromPieces(type, TurnSide::Left, whole(*loop), 0.0, machine);
    turn.entryCut = std::max(0.0, -from);
    turn.exitCut = std::max(0.0, -to);
    return turn;
}

} // namespace furrow
