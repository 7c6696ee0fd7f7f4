// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/plan_settings.h"

#include <optional>
#include <string>
#include <string_view>

namespace furrow {

// The names used in project files and on the command line: one place for all of them.
const char *name(Method value);
const char *name(ZoneMethod value);
const char *name(ContinuousTurns value);
const char *name(ReturnTurns value);
const char *name(TurnPolicy value);
const char *name(Hitch value);
const char *name(BoundaryKind value);
const char *name(CellDirections value);

std::optional<Method> parseMethod(std::string_view text);
std::optional<ZoneMethod> parseZoneMethod(std::string_view text);
std::optional<ContinuousTurns> parseContinuousTurns(std::string_view text);
std::optional<ReturnTurns> parseReturnTurns(std::string_view text);
std::optional<TurnPolicy> parseTurnPolicy(std::string_view text);
std::optional<Hitch> parseHitch(std::string_view text);
std::optional<BoundaryKind> parseBoundaryKind(std::string_view text);
std::optional<CellDirections> parseCellDirections(std::string_view text);

/// The allowed names of an enumeration, comma-separated, for messages.
std::string allowedMethods();
std::string allowedZoneMethods();
std::string allowedContinuousTurns();
std::string allowedReturnTurns();
std::string allowedTurnPolicies();
std::string allowedHitches();
std::string allowedBoundaryKinds();
std::string allowedCellDirections();

} // namespace furrow
