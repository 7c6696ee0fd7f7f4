// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/zones.h"

#include <algorithm>
#include <cmath>

namespace furrow {

std::vector<int> zonePassOrder(ZoneMethod method, int count)
{
    std::vector<int> order;
    order.reserve(std::size_t(std::max(0, count)));
    if (method == ZoneMethod::Sequencing) {
        for (int i = 0; i < count; ++i)
            order.push_back(i);
        return order;
    }
    for (int lo = 0, hi = count - 1; lo <= hi; ++lo, --hi) {
        order.push_back(lo);
        if (hi != lo)
            order.push_back(hi);
    }
    if (method == ZoneMethod::Gathering)
        std::reverse(order.begin(), order.end());
    return order;
}

std::vector<int> zoneOfPasses(const std::vector<double> &positions, double from, double to, int zoneCount)
{
    std::vector<int> zones;
    zones.reserve(positions.size());
    const double width = (to - from) / std::max(1, zoneCount);
    for (double y : positions) {
        int zone = width > 0.0 ? int(std::floor((y - from) / width)) : 0;
        zones.push_back(std::clamp(zone, 0, std::max(0, zoneCount - 1)));
    }
    return zones;
}

} // namespace furrow
