// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <optional>
#include <string>
#include <vector>

namespace furrow {

struct Field;

/// Shieh (1993): 1 continuous-plowing based, 2 return-plowing based.
enum class Method { Continuous, Return };

/// How one zone of return plowing is worked (Shieh 1993).
enum class ZoneMethod {
    Gathering,  ///< 內轉: from the zone's centre outwards
    Casting,    ///< 外轉: from the outside towards the centre
    Sequencing, ///< 單向: from one side to the other
};

/// Turn restriction of the continuous method (Fig. 10: 0 none, 1 L, 2 delta, 3 alpha).
enum class ContinuousTurns { Any, L, Delta, Alpha };

/// Turn restriction of the return method (Fig. 10: 0 none, 1 U, 2 reverse, 3 figure-8, 4 omega),
/// extended with the trailed turns of Trendafilov (2018).
enum class ReturnTurns { Any, U, Reverse, Figure8, Omega, OblongPear, ShortenedPear, Eight };

/// `paper`: Shieh's rules; `fastest`: the quickest turn that fits at every pass end.
enum class TurnPolicy { Paper, Fastest };

/// Whether the whole machine must stay inside the field's boundary (issue 9, part 3).
enum class BoundaryKind {
    Hard, ///< a fence, a ditch, a neighbour's crop: no part of the machine may cross it
    Soft, ///< a passable edge such as a farm road: turns may swing the machine over it
};

/// On a field planned on convex cells (issue 11): one driving direction for the whole field,
/// as farmers prefer, or each cell its own, chosen as the convex planner's `auto` chooses it
/// (the cells are still cut along the field's direction).
enum class CellDirections {
    Field,   ///< every cell's passes run in the plan's direction
    PerCell, ///< each cell's passes in the direction that plans it best
};

/// Largest boundary margin: beyond it the margin is a unit mistake, not a strip kept clear. [m]
inline constexpr double kMaximumBoundaryMargin = 100.0;

/// Where the working passes point.
struct DrivingDirection {
    enum class Mode { GuidingEdge, Angle, Auto };
    Mode mode {Mode::GuidingEdge};
    double angle {0.0}; // [rad] from the local +x axis, counter-clockwise, when mode is Angle
    bool operator==(const DrivingDirection &) const = default;
};

struct PlanSettings {
    Method method {Method::Continuous};
    /// Return method: headland width [m]; nullopt is `auto` (the least kB every turn fits).
    std::optional<double> headlandWidth;
    /// Continuous method: width of the band of loops between the boundary and a central
    /// return-plowed region [m]; nullopt is `auto`: loops all the way in (rule 6).
    std::optional<double> bandWidth;
    /// Zones of the return-plowed part, parallel to the guiding edge, numbered from it.
    std::vector<ZoneMethod> zones {ZoneMethod::Sequencing};
    int startNode {1};  ///< 1-based vertex where the rotation starts (Table 1's "rotation")
    ContinuousTurns continuousTurns {ContinuousTurns::Any};
    ReturnTurns returnTurns {ReturnTurns::Any};
    TurnPolicy policy {TurnPolicy::Paper};
    DrivingDirection direction;
    CellDirections cellDirections {CellDirections::Field};
    /// Shieh's rule 7 ends the passes up to one spacing short of the farthest node. With
    /// this set, one more, overlapping pass works that strip; without, it is left and
    /// reported (as the paper's Table 1 counts its passes).
    bool coverRemainder {true};
    /// Hard: the turns keep the tractor's and the implement's outlines `boundaryMargin`
    /// inside the boundary; where no manoeuvre can, the plan warns how far and where the
    /// machine leaves it. Soft: the path alone is checked, as before, with the margin.
    /// Soft by default while the hard boundary leaves the field on most plans of a long
    /// tractor (the Fig. 1 corners have no forward-only replacement yet).
    BoundaryKind boundary {BoundaryKind::Soft};
    double boundaryMargin {0.0}; // [m] strip along the boundary the machine keeps clear of

    bool operator==(const PlanSettings &) const = default;
};

/// Problems with the settings on their own and, when given, against the field.
Problems validate(const PlanSettings &settings, const Field *field = nullptr);

} // namespace furrow
