// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/loaded.h"
#include "model/field.h"
#include "model/project.h"

#include <string>
#include <string_view>

namespace furrow {

/// CSV: one vertex per line, x,y in metres; an optional header line; comma or semicolon.
Loaded<Field> fieldFromCsv(std::string_view text, const std::string &fileName);

/// GeoJSON Polygon, Feature or FeatureCollection in WGS 84 longitude/latitude, projected to
/// a local metric plane through PROJ; the GeoReference is kept for exports.
Loaded<Field> fieldFromGeoJson(std::string_view text, const std::string &fileName);

/// A field file chosen by its extension: .csv, .geojson or .json, a GIS file with one polygon
/// (.shp .gpkg .kml .gml, through io/gis_import.h) or an ISOXML TASKDATA.XML (.xml).
Loaded<Field> loadField(const std::string &path);

/// Any file Furrow opens: a .furrow project, or a field file made into a project with the
/// default machine and settings (the Shieh 1993 preset).
Loaded<Project> openFile(const std::string &path);

} // namespace furrow
