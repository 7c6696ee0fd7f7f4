// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/plan_settings.h"

#include <vector>

namespace furrow {

/// The order in which one zone's passes are worked (Shieh 1993): indices 0..count-1 count
/// across the zone from the side of the guiding edge.
/// - sequencing: from one side to the other;
/// - casting (外轉): from the outside towards the centre: 0, n-1, 1, n-2, ...;
/// - gathering (內轉): from the centre outwards: casting computed outside-in and reversed,
///   as the paper does with its stack.
std::vector<int> zonePassOrder(ZoneMethod method, int count);

/// The zone of each pass: passes at across-field positions `positions` (sorted, from the
/// guiding edge) in `zoneCount` strips of equal width between `from` and `to`.
std::vector<int> zoneOfPasses(const std::vector<double> &positions, double from, double to, int zoneCount);

} // namespace furrow
