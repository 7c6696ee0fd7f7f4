// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Fields in from vector GIS files through GDAL/OGR: Shapefile, GeoPackage, KML, GML and
// GeoJSON. The layers and polygon features of a file are listed so that people can choose
// one; the chosen one is taken from its CRS to WGS 84 and then to Furrow's local plane
// (io/projection.h), and a boundary recorded by GPS is simplified and, when it is convex
// within a tolerance, planned as its convex hull.
//
// A layer that does not say which CRS it is in is refused rather than guessed at: a
// Shapefile without its .prj could hold degrees, feet or metres of any zone, and a wrong
// guess gives a field of the wrong size without a word. Fields in local metres come in
// through CSV.

#include "geometry/vec2.h"
#include "io/loaded.h"
#include "model/field.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace furrow {

/// Douglas–Peucker tolerance for boundaries recorded by GPS: well below a tractor's
/// steering accuracy, well above the receiver's noise. [m]
inline constexpr double kDefaultSimplifyTolerance = 0.1;
/// The deepest dent that the convex hull may plan over. [m]
inline constexpr double kDefaultConvexTolerance = 0.5;
/// A listing stops after this many polygon features (a cadastre holds millions). [features]
inline constexpr std::size_t kMaximumListedPolygons = 10'000;

/// How a boundary read from a GIS file is made plannable.
struct BoundaryCleanup {
    double simplifyTolerance {kDefaultSimplifyTolerance}; // [m] 0 keeps every corner
    double convexTolerance {kDefaultConvexTolerance};     // [m] the deepest dent the hull may span (0: none)
};

/// What cleanRecordedBoundary() did to a boundary.
struct CleanedBoundary {
    std::vector<Vec2> boundary;       ///< to plan [m], in the user's orientation
    std::size_t originalCorners {0};
    std::size_t simplifiedCorners {0};
    double originalArea {0.0};        // [m2] of the boundary as read
    double addedArea {0.0};           // [m2] that the convex hull adds to the simplified boundary
    double deepestDent {0.0};         // [m] of the simplified boundary below its hull
    int deepestDentCorner {-1};       ///< corner of the boundary as read (0-based), -1 if none
    Vec2 deepestDentPlace {0.0, 0.0}; // [m] on the local plane
    bool hullPlanned() const { return addedArea > 0.0; }
};

/// Simplifies `ring` (implicitly closed, [m]) by `cleanup.simplifyTolerance` and, when no
/// corner of the result lies deeper than `cleanup.convexTolerance` inside its convex hull,
/// replaces it by that hull. The hull keeps the ring's orientation and starts at its
/// corner nearest the ring's first. Warnings BoundarySimplified and ConvexHullPlanned
/// say what changed; with a deeper dent the simplified ring is kept as it is, not convex
/// (planned on convex cells), and the warning DentTooDeep gives the deepest dent's place and
/// depth. A boundary that crosses itself is refused with validate()'s problems at the
/// corners as read.
Loaded<CleanedBoundary> cleanRecordedBoundary(const std::vector<Vec2> &ring, const BoundaryCleanup &cleanup = {});

/// One part (polygon) of a multipolygon feature, as listed so that people can choose it.
struct GisPart {
    int partIndex {0};                ///< 0-based among the feature's parts (people see it from 1)
    int holes {0};                    ///< its interior rings
    std::size_t corners {0};          ///< corners of its outer ring, the closing one not counted
    std::optional<double> area;       // [m2] less its holes, on the Earth (equal-area); none without a CRS
};

/// One feature of a layer that holds a polygon.
struct GisFeature {
    std::string layer;
    int featureIndex {0};             ///< 0-based position in its layer (people see it from 1)
    std::int64_t fid {-1};            ///< the feature's id in the file (-1 when it has none)
    std::string name;                 ///< its "name" attribute, empty if none
    std::string geometryType;         ///< OGR's name for it: "Polygon", "Multi Polygon", ...
    int parts {0};                    ///< polygons in the geometry
    int holes {0};                    ///< interior rings over all parts
    std::size_t corners {0};          ///< corners of the outer rings, closing ones not counted
    std::optional<double> area;       // [m2] parts less holes, on the Earth (equal-area); none without a CRS
    /// Each part of a multipolygon of several parts, in the geometry's order (listGisFile
    /// only): each is a field of its own, chosen by GisChoice::part. Empty for one polygon.
    std::vector<GisPart> partList;
};

struct GisLayer {
    std::string name;
    std::string crs;                  ///< the CRS's name ("WGS 84 / UTM zone 35N"); empty when none
    std::size_t featureCount {0};     ///< all features, polygons or not
    std::vector<GisFeature> polygons;
};

struct GisContents {
    std::vector<GisLayer> layers;
    bool truncated {false};           ///< more than kMaximumListedPolygons polygons; the rest not listed
    std::size_t polygonCount() const;
};

/// The layers of a vector file and their polygon features, in the file's order. Problems
/// name the file: a missing or unreadable one (FileUnreadable), one GDAL cannot read
/// (GisUnreadable with GDAL's reason).
Loaded<GisContents> listGisFile(const std::string &path);

/// Which feature to import and how.
struct GisChoice {
    std::string layer;                ///< empty: any layer
    std::optional<int> featureIndex;  ///< 0-based in the layer; none: the only polygon there is
    BoundaryCleanup cleanup;
    /// Interior rings become the field's obstacles (margin 0, corners as read, not simplified);
    /// otherwise a polygon with holes is refused (GisPolygonHoles). Off until the window shows
    /// obstacles and the planner plans around them (issue 11).
    bool holesAsObstacles {false};
    /// 0-based part of a multipolygon feature, imported as the field (a plan covers one part:
    /// parts apart cannot be driven as one). None: a multipolygon of several parts is refused
    /// (GisMultiPolygon); a part the feature lacks is refused (MultiPolygonPartNotFound). A
    /// polygon is its own part 0.
    std::optional<int> part;
};

struct GisImport {
    std::optional<Field> field;        ///< the field to plan, when it can be planned
    Problems problems;                 ///< all naming the file
    std::optional<GisFeature> feature; ///< the feature read, also when it was refused
    std::optional<int> part;           ///< the part read (0-based), when one was chosen
    std::optional<CleanedBoundary> cleaned;
    bool ok() const { return field.has_value(); }
};

/// Imports one polygon feature as a field on the local plane, keeping the GeoReference.
/// Without a feature chosen, the file's only polygon is taken; several are refused
/// (GisSeveralPolygons) so that people choose. A multipolygon of several parts without a
/// part chosen (choice.part), a polygon
/// with holes (unless choice.holesAsObstacles), a layer without a CRS and a boundary not
/// convex within the tolerance are refused with the reason; obstacles read from holes are
/// checked by validate() (their problems name the file). The field is named after the feature's name attribute, or the
/// file.
GisImport importGisField(const std::string &path, const GisChoice &choice = {});

/// Whether Furrow reads files with this extension (".shp", as fileExtension() gives it)
/// through GDAL.
bool isGisExtension(const std::string &extension);

} // namespace furrow
