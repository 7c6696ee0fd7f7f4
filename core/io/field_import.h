// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/loaded.h"
#include "model/field.h"
#include "model/project.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace furrow {

/// How a field file is read.
struct FieldFileChoice {
    /// A polygon's holes (GeoJSON, GIS files: interior rings; ISOXML: LSG type 2 and PLN type
    /// 6) become the field's obstacles, margin 0; otherwise a polygon with holes is refused
    /// (GeoJsonHoles, GisPolygonHoles, IsoxmlHoles). Off by default (issue 11).
    bool holesAsObstacles {false};
    /// GeoJSON and GIS files: the part (0-based) of a multipolygon to read as the field; a
    /// polygon is its own part 0. None: a multipolygon of several parts is refused with the
    /// count (GeoJsonMultiPolygon, GisMultiPolygon); a part it lacks: MultiPolygonPartNotFound.
    std::optional<int> part;
    /// ISOXML: the partfield by its position in the file (0-based) or by its designator (PFD
    /// C); none: the first (IsoxmlChoice).
    std::optional<std::size_t> partfieldIndex;
    std::optional<std::string> partfieldName;
};

/// CSV: one vertex per line, x,y in metres; an optional header line; comma or semicolon.
Loaded<Field> fieldFromCsv(std::string_view text, const std::string &fileName);

/// GeoJSON Polygon, Feature or FeatureCollection in WGS 84 longitude/latitude, projected to
/// a local metric plane through PROJ; the GeoReference is kept for exports. The polygon's
/// holes become obstacles on the same plane when `choice.holesAsObstacles`, their problems
/// placed at their corners in the file.
Loaded<Field> fieldFromGeoJson(std::string_view text, const std::string &fileName,
                               const FieldFileChoice &choice = {});

/// A field file chosen by its extension: .csv, .geojson or .json, a GIS file with one polygon
/// (.shp .gpkg .kml .gml, through io/gis_import.h) or an ISOXML TASKDATA.XML (.xml).
Loaded<Field> loadField(const std::string &path, const FieldFileChoice &choice = {});

/// Any file Furrow opens: a .furrow project, or a field file made into a project with the
/// default machine and settings (the Shieh 1993 preset).
Loaded<Project> openFile(const std::string &path, const FieldFileChoice &choice = {});

/// The project a field read from a field file opens as (openFile): named after the field,
/// with the default machine and settings (the Shieh 1993 preset).
Project projectOfField(Field field);

} // namespace furrow
