// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/names.h"

#include <array>
#include <utility>

namespace furrow {

namespace {

template <typename E, std::size_t N>
using Table = std::array<std::pair<E, const char *>, N>;

constexpr Table<Method, 2> kMethods {{{Method::Continuous, "continuous"}, {Method::Return, "return"}}};
constexpr Table<ZoneMethod, 3> kZoneMethods {{{ZoneMethod::Gathering, "gathering"},
                                             {ZoneMethod::Casting, "casting"},
                                             {ZoneMethod::Sequencing, "sequencing"}}};
constexpr Table<ContinuousTurns, 4> kContinuousTurns {{{ContinuousTurns::Any, "any"},
                                                      {ContinuousTurns::L, "l"},
                                                      {ContinuousTurns::Delta, "delta"},
                                                      {ContinuousTurns::Alpha, "alpha"}}};
constexpr Table<ReturnTurns, 8> kReturnTurns {{{ReturnTurns::Any, "any"},
                                              {ReturnTurns::U, "u"},
                                              {ReturnTurns::Reverse, "reverse"},
                                              {ReturnTurns::Figure8, "figure8"},
                                              {ReturnTurns::Omega, "omega"},
                                              {ReturnTurns::OblongPear, "oblong_pear"},
                                              {ReturnTurns::ShortenedPear, "shortened_pear"},
                                              {ReturnTurns::Eight, "eight"}}};
constexpr Table<TurnPolicy, 2> kPolicies {{{TurnPolicy::Paper, "paper"}, {TurnPolicy::Fastest, "fastest"}}};
constexpr Table<Hitch, 2> kHitches {{{Hitch::Mounted, "mounted"}, {Hitch::Trailed, "trailed"}}};
constexpr Table<BoundaryKind, 2> kBoundaryKinds {{{BoundaryKind::Hard, "hard"}, {BoundaryKind::Soft, "soft"}}};
constexpr Table<CellDirections, 2> kCellDirections {{{CellDirections::Field, "field"},
                                                   {CellDirections::PerCell, "per_cell"}}};

template <typename E, std::size_t N>
const char *lookup(const Table<E, N> &table, E value)
{
    for (const auto &[e, text] : table)
        if (e == value)
            return text;
    return "";
}

template <typename E, std::size_t N>
std::optional<E> parse(const Table<E, N> &table, std::string_view text)
{
    for (const auto &[e, name] : table)
        if (text == name)
            return e;
    return std::nullopt;
}

template <typename E, std::size_t N>
std::string allowed(const Table<E, N> &table)
{
    std::string out;
    for (const auto &[e, name] : table) {
        if (!out.empty())
            out += ", ";
        out += name;
    }
    return out;
}

} // namespace

const char *name(Method value) { return lookup(kMethods, value); }
const char *name(ZoneMethod value) { return lookup(kZoneMethods, value); }
const char *name(ContinuousTurns value) { return lookup(kContinuousTurns, value); }
const char *name(ReturnTurns value) { return lookup(kReturnTurns, value); }
const char *name(TurnPolicy value) { return lookup(kPolicies, value); }
const char *name(BoundaryKind value) { return lookup(kBoundaryKinds, value); }
const char *name(CellDirections value) { return lookup(kCellDirections, value); }
const char *name(Hitch value) { return lookup(kHitches, value); }

std::optional<Method> parseMethod(std::string_view text) { return parse(kMethods, text); }
std::optional<ZoneMethod> parseZoneMethod(std::string_view text) { return parse(kZoneMethods, text); }
std::optional<ContinuousTurns> parseContinuousTurns(std::string_view text) { return parse(kContinuousTurns, text); }
std::optional<ReturnTurns> parseReturnTurns(std::string_view text) { return parse(kReturnTurns, text); }
std::optional<TurnPolicy> parseTurnPolicy(std::string_view text) { return parse(kPolicies, text); }
std::optional<BoundaryKind> parseBoundaryKind(std::string_view text) { return parse(kBoundaryKinds, text); }
std::optional<CellDirections> parseCellDirections(std::string_view text) { return parse(kCellDirections, text); }
std::optional<Hitch> parseHitch(std::string_view text) { return parse(kHitches, text); }

std::string allowedMethods() { return allowed(kMethods); }
std::string allowedZoneMethods() { return allowed(kZoneMethods); }
std::string allowedContinuousTurns() { return allowed(kContinuousTurns); }
std::string allowedReturnTurns() { return allowed(kReturnTurns); }
std::string allowedTurnPolicies() { return allowed(kPolicies); }
std::string allowedBoundaryKinds() { return allowed(kBoundaryKinds); }
std::string allowedCellDirections() { return allowed(kCellDirections); }
std::string allowedHitches() { return allowed(kHitches); }

} // namespace furrow
