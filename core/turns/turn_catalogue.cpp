// SPDX-License-Identifier: GPL-3.0-or-later
#include "turns/turn_catalogue.h"

#include "turns/corner_turns.h"
#include "turns/pass_end_turns.h"
#include "turns/trailed_turns.h"
#include "turns/turn_checks.h"

#include <cmath>

namespace furrow {

const char *name(TurnFamily family)
{
    switch (family) {
    case TurnFamily::PassEnd: return "pass_end";
    case TurnFamily::Corner: return "corner";
    case TurnFamily::Trailed: return "trailed";
    }
    return "";
}

const std::vector<TurnCatalogueEntry> &turnCatalogue()
{
    // Pass-end and corner turns are mirror images left and right (same figures); trailed
    // turns are different manoeuvres each way (Trendafilov 2018, Table 1).
    static const std::vector<TurnCatalogueEntry> catalogue {
        {TurnType::U, TurnFamily::PassEnd, false},
        {TurnType::Reverse, TurnFamily::PassEnd, false},
        {TurnType::Figure8, TurnFamily::PassEnd, false},
        {TurnType::Omega, TurnFamily::PassEnd, false},
        {TurnType::L, TurnFamily::Corner, false},
        {TurnType::Delta, TurnFamily::Corner, false},
        {TurnType::Alpha, TurnFamily::Corner, false},
        {TurnType::OuterCorner, TurnFamily::Corner, false},
        {TurnType::OblongPear, TurnFamily::Trailed, true},
        {TurnType::ShortenedPear, TurnFamily::Trailed, true},
        {TurnType::Eight, TurnFamily::Trailed, true},
    };
    return catalogue;
}

TurnFamily familyOf(TurnType type)
{
    for (const TurnCatalogueEntry &entry : turnCatalogue())
        if (entry.type == type)
            return entry.family;
    return TurnFamily::PassEnd;
}

Expected<Turn, Problem> buildTurn(TurnType type, const Machine &machine, double angle, TurnSide side)
{
    switch (familyOf(type)) {
    case TurnFamily::PassEnd: {
        if (const auto problem = turn_checks::angleProblem("alpha_deg", angle, kPi / 2.0, true))
            return *problem;
        // cos/sin rather than 1/tan(pi/2); the 1e-16 m left at 90 degrees is below the
        // builders' length tolerance, so no extension straight appears there.
        const double ends = machine.passSpacing * std::cos(angle) / std::sin(angle);
        return passEndTurn(type, machine, side, side == TurnSide::Right ? -ends : ends);
    }
    case TurnFamily::Corner:
        return cornerTurn(type, machine, angle, side);
    case TurnFamily::Trailed:
        return trailedTurn(type, machine, angle, side);
    }
    return trailedTurn(type, machine, angle, side);
}

} // namespace furrow
