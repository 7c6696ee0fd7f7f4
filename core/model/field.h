// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "model/problem.h"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace furrow {

enum class Orientation { CounterClockwise, Clockwise, Degenerate };

/// Where the local plane sits on the Earth, kept so that exports can go back to WGS 84.
struct GeoReference {
    double originLongitude {0.0}; // [deg] WGS 84 of the local origin
    double originLatitude {0.0};  // [deg]
    std::string projection;       ///< PROJ definition of the local plane (metres, origin at 0,0)
    bool operator==(const GeoReference &) const = default;
};

/// Something inside a field that the machine keeps out of (a pond, a pylon, a tree, a wet
/// spot): a hole in the field, on the same local plane as the boundary.
struct Obstacle {
    std::string name;                   ///< for people; may be empty
    std::vector<Vec2> ring;             // [m] implicitly closed, either orientation
    double margin {0.0};                // [m] the distance the machine keeps from the ring

    bool operator==(const Obstacle &) const = default;
};

/// A field: a name and its boundary on a local plane in metres.
///
/// The vertex order is the user's and is kept: it sets the rotation of the continuous
/// loops and the guiding edge (Shieh 1993, rule 8). The boundary is implicitly closed; the
/// last vertex must not repeat the first.
struct Field {
    std::string name;
    std::vector<Vec2> boundary;         // [m]
    std::optional<GeoReference> geo;    ///< set when the field came in longitude/latitude
    /// Holes inside the boundary, in the user's order (issue 11); the planner plans around them
    /// on convex cells (planning/cell_planner.h).
    std::vector<Obstacle> obstacles;

    /// Signed area of the boundary, positive when counter-clockwise; obstacles not counted. [m2]
    double signedArea() const;
    /// Area inside the boundary, obstacles not counted. [m2]
    double area() const;
    /// Area inside the boundary less the obstacles' areas (margins not counted), for a field
    /// that validate() accepts. [m2]
    double netArea() const;
    Orientation orientation() const;
    /// Largest distance between two vertices. [m]
    double extent() const;

    /// Exact equality (an edit that changes nothing is no edit).
    bool operator==(const Field &) const = default;
};

/// Fields larger than this across are refused as absurd. [m]
inline constexpr double kMaximumFieldExtent = 100'000.0;
/// Vertices closer than this are the same vertex. [m]
inline constexpr double kVertexTolerance = 1e-3;
/// Fields smaller than this are refused as having no area. [m2]
inline constexpr double kMinimumFieldArea = 1.0;
/// Obstacles smaller than this are refused as having no area (a pylon's foot is larger). [m2]
inline constexpr double kMinimumObstacleArea = 0.01;
/// A safety margin wider than this around an obstacle is taken for a typing error. [m]
inline constexpr double kMaximumObstacleMargin = 100.0;
/// A field holds at most this many obstacles (every pair is checked for overlap). [obstacles]
inline constexpr std::size_t kMaximumObstacles = 1000;

/// Every problem with the field: the boundary's in vertex order (subject "boundary"), then
/// each obstacle's in obstacle order (subject "obstacles", index the obstacle). Empty when
/// the field is well formed. A boundary that is not convex is a warning (FieldNotConvex at each
/// corner that turns the wrong way): the planner plans it on convex cells.
Problems validate(const Field &field);

/// The example field of Shieh (1993), Table 1: a convex hexagon in metres, node 5 corrected
/// from the printed (950000,10000) mm to (95000,10000) mm.
Field shiehHexagonField();

} // namespace furrow
