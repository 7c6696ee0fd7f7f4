// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "io/loaded.h"
#include "model/field.h"

#include <vector>

namespace furrow {

/// Longitude/latitude (WGS 84, degrees) to a local plane in metres through PROJ. The plane
/// is centred on the points given; the GeoReference says how to go back.
struct Projected {
    std::vector<Vec2> points; // [m]
    GeoReference reference;
};
Loaded<Projected> projectToLocal(const std::vector<Vec2> &longitudeLatitude);

/// Back from the local plane to WGS 84 longitude/latitude (degrees), for exports.
Loaded<std::vector<Vec2>> projectToWgs84(const std::vector<Vec2> &local, const GeoReference &reference);

} // namespace furrow
