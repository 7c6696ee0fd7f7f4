// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "model/problem.h"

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

/// A field: a name and its boundary on a local plane in metres.
///
/// The vertex order is the user's and is kept: it sets the rotation of the continuous
/// loops and the guiding edge (Shieh 1993, rule 8). The boundary is implicitly closed; the
/// last vertex must not repeat the first.
struct Field {
    std::string name;
    std::vector<Vec2> boundary;         // [m]
    std::optional<GeoReference> geo;    ///< set when the field came in longitude/latitude

    /// Signed area, positive when counter-clockwise. [m2]
    double signedArea() const;
    double area() const;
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

/// Every problem with the field, in vertex order. Empty when the field can be planned.
Problems validate(const Field &field);

/// The example field of Shieh (1993), Table 1: a convex hexagon in metres, node 5 corrected
/// from the printed (950000,10000) mm to (95000,10000) mm.
Field shiehHexagonField();

} // namespace furrow
