// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// A plan out to a GIS as vector features through GDAL/OGR: KML (Google Earth), GeoJSON,
// Shapefile and GeoPackage. Every format holds the same features:
//   layer "boundary"  the field (polygon)
//   layer "headland"  the headland's (continuous method: the band's) inner boundary (polygon),
//                     when the plan has a headland or band
//   layer "passes"    every working pass, from where the implement is lowered to where it
//                     is lifted (line)
//   layer "turns"     every turn, pass ends and loop corners (line through its arcs)
//   layer "path"      the tractor's path in runs of one kind and gear (line)
// with the properties (keys as the report CSVs write them, numbers in SI units):
//   kind       "boundary", "headland", "pass", "turn", "path"
//   name       what Google Earth lists: the field's name, "pass 3", "turn 4: omega", ...
//   area_m2, width_m                          boundary, headland
//   pass, zone, position, length_m, time_s   passes (1-based pass and zone numbers; the
//                                            time at the working speed)
//   turn_no, turn, side, alpha_deg, reason, pass, loop, length_m, time_s   turns
//   path_kind ("work", "headland_loop", "turn", "transit"), gear ("forward", "reverse"),
//   pass, loop, turn_no, length_m, time_s     path
// A GeoJSON file has one FeatureCollection (each feature's kind names its layer); KML (OGR's KML driver)
// one folder per layer, each placemark styled with the screen's colour and width for its kind
// (FieldStyle; polygons as outlines) and its properties as ExtendedData; a GeoPackage one
// table per layer; Shapefiles one .shp (with .shx, .dbf, .prj, .cpg) per layer, since
// polygons and lines cannot share one.

#include "geometry/vec2.h"
#include "model/problem.h"
#include "planning/plan.h"

#include <optional>
#include <string>
#include <vector>

namespace furrow {

enum class GisFormat { Kml, GeoJson, Shapefile, GeoPackage };

struct GisExportOptions {
    /// Longitude, latitude [deg] (WGS 84) where a field drawn in local metres has its (0,0)
    /// (as IsoxmlExportOptions). Ignored when the field has its own GeoReference.
    std::optional<Vec2> referencePoint;
    /// The document's name (KML's top folder, GeoJSON's "name"): the project's; the field's
    /// name when empty.
    std::string name;
};

/// Largest distance between an arc of the path and the chords written for it. [m]
inline constexpr double kGisArcChordError = 0.01;

/// Where the features land on the Earth:
/// - the field has a GeoReference: WGS 84 longitude/latitude, back through it;
/// - else a reference point is given: WGS 84, the field's (0,0) at that point on a local
///   transverse Mercator (projection.h localPlaneDefinition);
/// - else GeoJSON, Shapefile and GeoPackage are written in the field's own metres under an
///   engineering CRS (kGisLocalCrsWkt) that the file names (GeoJSON: a "crs" member, as
///   RFC 7946 allows only WGS 84; Shapefile: the .prj; GeoPackage: the layers' CRS), and KML,
///   which holds only longitude/latitude, is refused with ExportNeedsGeoReference.
///
/// Writes `path` atomically: GDAL writes into memory, then each file is written beside its
/// target under a temporary name and renamed over it (writeFileAtomically), so a failed
/// export leaves the files there were as they were. Returns the problems, empty on success:
/// FileWriteFailed naming the file with the system's or GDAL's reason, ExportNeedsGeoReference,
/// or those of the projection.
Problems writeGisExport(GisFormat format, const std::string &path, const Plan &plan,
                        const GisExportOptions &options = {});

/// The Shapefile files an export to `path` writes, in layer order: one .shp per layer (each
/// with .shx, .dbf, .prj and .cpg beside it). A `path` ending in .shp names their common
/// stem ("plan.shp": plan_boundary.shp, plan_headland.shp, plan_passes.shp, plan_turns.shp,
/// plan_path.shp); any other `path` is a folder that holds boundary.shp ... path.shp and is
/// made if missing (its parent must exist). Every layer's file is written, the headland's
/// without features when the plan has no headland, so no file of an earlier export is left.
std::vector<std::string> shapefilePaths(const std::string &path);

/// The engineering CRS of a field drawn in local metres: x east, y north, no place on Earth.
extern const char *const kGisLocalCrsWkt;

/// The file extension each format's files get (".kml", ".geojson", ".shp", ".gpkg").
const char *gisExtension(GisFormat format);

} // namespace furrow
