// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// ISOXML (ISO 11783-10, version 4.3): the plan out to a tractor terminal as a TASKDATA.XML,
// and partfield boundaries in from one. The element and attribute codes are the standard's
// (the TaskFile and Common schemas V4-3, tests/fixtures/isoxml/).

#include "geometry/vec2.h"
#include "io/loaded.h"
#include "model/field.h"
#include "planning/plan.h"
#include "util/expected.h"

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace furrow {

/// The file a task data directory holds (ISO 11783-10 names it in capitals).
inline constexpr const char *kTaskDataFileName = "TASKDATA.XML";

/// What a TASKDATA.XML says besides the plan.
struct IsoxmlExportOptions {
    std::string customer {"Customer"}; ///< CTR designator (at most 32 characters are written)
    std::string farm {"Farm"};         ///< FRM designator
    /// Longitude, latitude [deg] (WGS 84) where a field drawn in local metres has its (0,0).
    /// Ignored when the field has its own GeoReference; required when it has none.
    std::optional<Vec2> referencePoint;
};

/// The TASKDATA.XML of a plan: customer CTR1, farm FRM1, partfield PFD1 with the field's
/// boundary (PLN type 1), the headland (PLN type 10: the boundary outside, the headland's
/// inner edge as a hole) when the plan has one, and guidance group GGP1 whose pattern GPN1
/// holds one LSG type 5 per pass (PNT type 6 where the pass starts, 7 where it ends).
/// Points are WGS 84 with 9 decimals (0.1 mm). Fails with ExportNeedsGeoReference for a
/// field without a GeoReference when no reference point is given, or with the projection's
/// problems.
Expected<std::string, Problems> isoxmlTaskData(const Plan &plan, const IsoxmlExportOptions &options);

/// Writes `directory`/TASKDATA.XML atomically, making the directory if it is missing.
/// Returns the problems (FileWriteFailed naming the directory or file, with the system's
/// reason; or those of isoxmlTaskData), empty on success.
Problems writeIsoxml(const std::string &directory, const Plan &plan, const IsoxmlExportOptions &options);

/// Whether the text is XML whose root element is ISO11783_TaskData.
bool isIsoxmlTaskData(std::string_view text);

/// A partfield of a TASKDATA.XML, for a choice among several.
struct IsoxmlPartfield {
    std::string name;        ///< PFD designator (C)
    std::string id;          ///< PFD id (A), e.g. "PFD1"
    double area {0.0};       // [m2] as the file states it (PFD D)
    bool hasBoundary {false};///< it holds a PLN of type 1
    std::size_t holes {0};     ///< line strings of type 2 in its PLNs of type 1
    std::size_t obstacles {0}; ///< its PLNs of type 6
};

/// The partfields of a TASKDATA.XML in file order; problems if it cannot be read as one.
Loaded<std::vector<IsoxmlPartfield>> isoxmlPartfields(std::string_view text, const std::string &fileName);

/// Which partfield to import: by position (0-based) or by designator; neither: the first.
struct IsoxmlChoice {
    std::optional<std::size_t> index;
    std::optional<std::string> name;
    /// The boundary's holes (LSG type 2 in its PLN type 1) and the partfield's obstacles (PLN
    /// type 6, their exterior LSG) become the field's obstacles, margin 0, named by the PLN's
    /// designator (B); otherwise a hole is refused (IsoxmlHoles) and obstacles are not read.
    /// The window and furrow-cli read them (FieldFileChoice); off here, the file as it was.
    bool obstacles {false};
};

/// A partfield's boundary (its PLN of type 1, exterior LSG type 1) projected to a local
/// plane through PROJ, with its GeoReference; named by the partfield's designator. Refused
/// with the reason: malformed XML (line and column), another root element, no partfield or
/// none matching the choice, no PLN type 1, several of them or several exterior rings, holes
/// (LSG type 2) unless choice.obstacles, fewer than 3 points, bad PNT coordinates, and
/// whatever validate() finds (an obstacle's problems placed at its PNT or LSG).
/// Several partfields without a choice: the first, with a warning saying how many there are.
Loaded<Field> fieldFromIsoxml(std::string_view text, const std::string &fileName, const IsoxmlChoice &choice = {});

} // namespace furrow
