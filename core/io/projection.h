// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "io/loaded.h"
#include "util/expected.h"
#include "model/field.h"

#include <string>
#include <vector>

namespace furrow {

/// Longitude/latitude (WGS 84, degrees) to a local plane in metres through PROJ. The plane
/// is centred on the points given; the GeoReference says how to go back.
struct Projected {
    std::vector<Vec2> points; // [m]
    GeoReference reference;
};
Loaded<Projected> projectToLocal(const std::vector<Vec2> &longitudeLatitude);

/// WGS 84 longitude/latitude (degrees) onto the local plane of `reference`, for rings that
/// belong to a field already projected (its obstacles). Out-of-range points are refused
/// (GeoJsonCoordinateOutOfRange with their index), as projectToLocal() refuses them.
Loaded<std::vector<Vec2>> projectToPlane(const std::vector<Vec2> &longitudeLatitude, const GeoReference &reference);

/// Back from the local plane to WGS 84 longitude/latitude (degrees), for exports.
Loaded<std::vector<Vec2>> projectToWgs84(const std::vector<Vec2> &local, const GeoReference &reference);

/// The PROJ definition of the local plane Furrow uses around a point: a transverse
/// Mercator (conformal, so angles on the field are kept) with scale 1 on the meridian
/// through the point and the point at (0,0), on the WGS 84 datum.
std::string localPlaneDefinition(double originLongitude, double originLatitude);

/// Where a field drawn in local metres lies when its (0,0) is put at `longitudeLatitude`
/// (WGS 84 degrees): Furrow's local plane there, for the exports that need the Earth (KML,
/// ISOXML). Problems (checkGeoReference) when the point is not on the Earth.
Expected<GeoReference, Problems> geoReferenceAt(const Vec2 &longitudeLatitude);

/// Problems with a reference read from a file: an origin that is not on the Earth, or a
/// projection PROJ cannot use. Empty when exports can go back to WGS 84 through it.
Problems checkGeoReference(const GeoReference &reference);

} // namespace furrow
