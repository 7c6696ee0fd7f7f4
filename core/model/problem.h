// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace furrow {

/// What is wrong. Core reports codes with the numbers needed to word them; ui/text words
/// them for people (translated). Keep the list grouped by what the problem concerns.
enum class ProblemCode {
    // Field boundary
    FieldTooFewVertices,      ///< values[0]: distinct vertices found
    FieldCoordinateNotFinite, ///< index: vertex
    FieldRepeatedVertex,      ///< index: vertex that repeats otherIndex (the one before it)
    FieldSelfIntersection,    ///< index, otherIndex: the two edges (edge i runs from vertex i to i+1)
    FieldZeroArea,            ///< values[0]: area [m2]
    FieldNotConvex,           ///< warning: index: the vertex where the boundary turns the wrong way (planned on convex cells)
    FieldTooLarge,            ///< values[0]: extent [m], values[1]: the limit [m]

    // Machine and plan parameters; subject names the parameter as in files ("implement_width_m")
    ParameterNotFinite,
    ParameterNotPositive,
    ParameterNegative,
    ParameterTooLarge,        ///< values[0]: value, values[1]: limit (in the parameter's SI unit)
    SpacingWiderThanImplement,///< values[0]: spacing [m], values[1]: implement width [m]
    TrailedWithoutKinematicLength,
    ZonesEmpty,
    StartNodeOutOfRange,      ///< values[0]: start node (1-based), values[1]: vertex count

    // Files
    FileUnreadable,           ///< detail: the system's reason
    FileWriteFailed,          ///< detail: the system's reason
    FileEmpty,
    FileTooLarge,             ///< values[0]: size [bytes], values[1]: limit
    FileFormatUnknown,        ///< detail: the extension
    JsonSyntax,               ///< detail: what was expected
    JsonWrongType,            ///< detail: the expected type
    JsonMissingKey,           ///< subject: the key
    JsonUnknownValue,         ///< detail: the value; subject: the allowed values, comma-separated
    SchemaVersionMissing,
    SchemaVersionUnsupported, ///< values[0]: found, values[1]: newest supported
    CsvBadNumber,             ///< detail: the text that is not a number
    CsvWrongColumnCount,      ///< values[0]: columns found
    CsvNoVertices,
    GeoJsonUnsupportedType,   ///< detail: the type found
    GeoJsonCoordinateOutOfRange, ///< values[0]: longitude, values[1]: latitude
    GeoJsonHoles,             ///< a polygon with interior rings: refused; values[0]: holes
    GeoJsonMultiPolygon,      ///< a MultiPolygon of several parts: refused; values[0]: parts
    GeoJsonSeveralPolygons,   ///< warning: only the first polygon was taken; values[0]: count
    ProjectionFailed,         ///< detail: PROJ's reason
    JsonDuplicateKey,         ///< subject: the key that appears a second time
    JsonUnknownKey,           ///< warning: subject: the key, ignored
    JsonNumberOutOfRange,     ///< detail: the number as written
    JsonTooDeep,              ///< values[0]: the nesting limit
    JsonTooManyValues,        ///< values[0]: the limit on values in one file
    SchemaVersionUnknown,     ///< values[0]: the version found (not a version that ever existed)
    TooManyVertices,          ///< values[0]: vertices found, values[1]: the limit
    TooManyProblems,          ///< values[0]: problems reported before reading stopped
    GeoJsonNoPolygon,         ///< the file holds no Polygon or MultiPolygon
    XmlSyntax,                ///< detail: the XML parser's description
    IsoxmlNotTaskData,        ///< detail: the root element found instead of ISO11783_TaskData
    IsoxmlNoPartfield,        ///< the task data holds no partfield (PFD)
    IsoxmlPartfieldNotFound,  ///< subject: the designator asked for, else values[0]: the position asked (1-based); values[1]: partfields in the file
    IsoxmlSeveralPartfields,  ///< warning: the first was taken; values[0]: partfields in the file; detail: the designator of the one taken
    IsoxmlNoBoundary,         ///< the partfield has no PLN of type 1 (with an exterior LSG); subject: its designator
    IsoxmlSeveralBoundaries,  ///< the partfield's boundary has several parts; values[0]: exterior rings found
    IsoxmlHoles,              ///< the partfield's boundary has a hole (LSG type 2)
    IsoxmlBadAttribute,       ///< subject: element and attribute ("PNT C"); detail: the value as written, empty if missing
    ExportNeedsGeoReference,  ///< the field has no place on Earth and no reference point was given; detail: the format ("ISOXML")
    // GIS files through GDAL/OGR (io/gis_import.h); layers and features named as in the file
    GisUnreadable,            ///< detail: GDAL's reason
    GisNoPolygon,             ///< subject: the layer looked in, empty for the whole file
    GisSeveralPolygons,       ///< values[0]: polygon features; subject: the layer looked in, empty for the whole file
    GisLayerNotFound,         ///< subject: the layer asked for; detail: the layers there are, comma-separated
    GisLayerNeeded,           ///< a feature was asked for without a layer; values[0]: layers; detail: their names
    GisFeatureNotFound,       ///< subject: the layer; index: the feature asked for (0-based); values[0]: features in the layer
    GisFeatureNotPolygon,     ///< subject: the layer; index: the feature (0-based); detail: its geometry type
    GisMultiPolygon,          ///< values[0]: the polygons (parts) of the feature
    MultiPolygonPartNotFound, ///< GIS or GeoJSON: index: the part asked for (0-based); values[0]: the feature's parts
    GisPolygonHoles,          ///< values[0]: the holes (interior rings)
    GisNoReference,           ///< the layer says nothing of its CRS; subject: the layer
    // Boundaries recorded by GPS (io/gis_import.h cleanRecordedBoundary)
    BoundarySimplified,       ///< warning; values[0]: corners read, values[1]: corners kept, values[2]: tolerance [m]
    ConvexHullPlanned,        ///< warning; values[0]: area added [m2], values[1]: deepest dent [m], values[2]: area read [m2]; index: the dent's corner
    DentTooDeep,              ///< warning: the dents are kept (the hull is not planned); index: the corner (0-based, as read); values[0]: depth [m], values[1]: tolerance [m], values[2], values[3]: x, y on the local plane [m]

    // Turns (core/turns); detail names the turn as in files ("u", "oblong_pear")
    TurnNeedsWiderSpacing,    ///< values[0]: pass spacing [m], values[1]: the least the turn needs [m]
    TurnNeedsNarrowerSpacing, ///< values[0]: pass spacing [m], values[1]: the most the turn allows [m]
    TurnKinematicLengthTooLong, ///< values[0]: kinematic length [m], values[1]: the longest the turn allows [m], values[2]: alpha [deg]
    TurnRadiusBelowKinematicLength, ///< values[0]: turning radius [m], values[1]: kinematic length [m]
    TurnWrongFamily,          ///< a builder was asked for a turn it does not build; subject: its family ("corner")
    AngleOutOfRange,          ///< subject: the angle ("alpha_deg"); values[0]: angle [deg], values[1]: largest size [deg], values[2]: 1 if that size is allowed
    // Planning (core/planning)
    PlanHeadlandTooWide,      ///< subject: "headland_width_m" or "band_width_m"; values[0]: width [m]; values[kLeastHeadlandValue], if present: the least headland that fits [m] (return method, headland fixed)
    PlanTurnDoesNotFit,       ///< index: pass (0-based); values[0]: headland [m]; values[kLeastHeadlandValue], if present: the least headland that fits [m] (headland fixed); detail: the turns tried
    PlanRestrictedTurnReplaced, ///< warning; index: pass or corner; detail: "restricted,used"
    PlanTransitionLeavesField,///< no move between two parts of the plan stays inside; index: loop or -1
    PlanNoAutoHeadland,       ///< values[0]: the widest headland tried [m]
    PlanCornerDoesNotFit,     ///< index: loop (0-based); values[0]: exterior angle [deg], values[1]: R [m]
    PlanConnectorUsed,        ///< warning: no turn fits the headland at some pass ends; values[0]: headland [m]
    PlanInternalError,        ///< warning: a planner defect; detail: what, values[0]: by how much [m]
    PlanMachineLeavesField,   ///< hard boundary, the plan refused: no manoeuvre keeps the machine's outline inside; it would leave the field or its margin; values[0]: by how much [m], values[1], values[2]: where (x, y) [m], values[3]: the margin [m]; values[kLeastWidthInsideValue], if present: the least headland or band (subject "headland_width_m" or "band_width_m") with which it stays inside [m] (width fixed); index: the turn or -1; detail: "tractor" or "implement"

    // Obstacles (holes) in a field (model/field.h, issue 11); subject "obstacles", index: the obstacle (0-based)
    ObstacleTooFewVertices,   ///< values[0]: distinct corners found
    ObstacleCoordinateNotFinite, ///< otherIndex: the corner
    ObstacleRepeatedVertex,   ///< otherIndex: the corner that repeats the one before it
    ObstacleSelfIntersection, ///< otherIndex and values[0]: the two edges (edge i runs from corner i to i+1)
    ObstacleZeroArea,         ///< values[0]: area [m2]
    ObstacleOutsideField,     ///< otherIndex: its first corner not inside the field, or -1 when its edges cross or touch the boundary
    ObstaclesOverlap,         ///< otherIndex: the other obstacle; values[0]: their distance [m] (0 when they overlap), values[1]: the sum of their margins [m]
    ObstacleMarginOutOfRange, ///< values[0]: the margin [m] (NaN, negative or too large), values[1]: the largest allowed [m]
    TooManyObstacles,         ///< subject "obstacles"; values[0]: obstacles found, values[1]: the limit
    PlanObstaclesNotPlanned,  ///< no longer reported (the planner plans around obstacles on cells); values[0]: the field's obstacles
    PlanCellNotPlanned,       ///< warning: a convex cell of the field (Plan::cells) no plan fits (too small or narrow), left unworked; subject "cells", index: the cell, values[0]: its area [m2]
};

/// Where PlanTurnDoesNotFit and PlanHeadlandTooWide keep the least headland that fits the
/// plan (the automatic headland's answer), when the user fixed one that does not: values[1].
inline constexpr std::size_t kLeastHeadlandValue = 1;
/// Where PlanMachineLeavesField keeps the least headland or band that holds the machine
/// inside a hard boundary, when the user fixed one that does not: values[4].
inline constexpr std::size_t kLeastWidthInsideValue = 4;

enum class Severity { Error, Warning };

/// One problem found in a field, a machine, plan settings or a file, with where it is.
struct Problem {
    ProblemCode code;
    Severity severity {Severity::Error};
    std::string subject;      ///< parameter name, key or JSON path the problem concerns
    int index {-1};           ///< vertex or edge (0-based), -1 if none
    int otherIndex {-1};      ///< a second vertex or edge, -1 if none
    std::vector<double> values; ///< numbers for the message (see the code's comment)
    std::string detail;       ///< text for the message (see the code's comment)

    // Where: any of these may be empty or 0.
    std::string file;
    int line {0};             ///< 1-based
    int column {0};           ///< 1-based
    std::string jsonPath;     ///< e.g. "/field/boundary/3/0"

    bool isError() const { return severity == Severity::Error; }
};

using Problems = std::vector<Problem>;

inline bool hasErrors(const Problems &problems)
{
    for (const Problem &p : problems)
        if (p.isError())
            return true;
    return false;
}

} // namespace furrow
