// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/path_piece.h"
#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/problem.h"
#include "turns/turn.h"

#include <map>
#include <string>
#include <vector>

namespace furrow {

/// Why a turn was chosen: the rule that picked it, in words the report and the view can use.
enum class TurnReason {
    Restricted,         ///< the user restricted the method to this turn
    RuleU,              ///< Shieh rule 4: R <= spacing / 2, so the U turn
    RuleOmega,          ///< rule 4: U impossible, headland >= 3R + max(w/2, tractor/2)
    RuleReverse,        ///< rule 4: U impossible and the headland too narrow for omega
    RoomForAlpha,       ///< rule 3: both paths at least 2R + max(w/2, tractor/2) inside
    NoRoomDelta,        ///< rule 3: no room for the alpha turn's loop
    OutermostLoop,      ///< rule 3: the outermost loop's corners use the Fig. 1 sequence
    Fastest,            ///< policy fastest: the least time among the turns that fit
    FallbackFits,       ///< the rule's turn does not fit in the field here; the quickest that does
    ShallowCorner,      ///< a corner under 3 degrees: a plain fillet; its sliver is reported unworked
    ImplementReach,     ///< a trailed unit's corner whose overshoot carries the implement, l_a
                        ///< behind, to the swath's corner (turns/overshoot_corner.h; issue 9)
};

/// One candidate weighed at a turn, kept so the plan can say why.
struct TurnCandidate {
    TurnType type {TurnType::U};
    TurnSide side {TurnSide::Any};
    bool feasible {false};  ///< the turn can be built at all
    bool fits {false};      ///< it stays inside the field
    double time {0.0};      // [s]
    double length {0.0};    // [m]
};

/// A turn of the plan: which, where, and why.
struct PlanTurn {
    TurnType type {TurnType::U};
    TurnSide side {TurnSide::Any};
    TurnReason reason {TurnReason::RuleU};
    double angle {0.0};      // [rad] headland angle alpha at a pass end (signed as Trendafilov's
                             // Fig. 1), or the exterior angle of a loop corner
    int firstPiece {0};      ///< index into Plan::pieces
    int pieceCount {0};
    double length {0.0};     // [m]
    double time {0.0};       // [s] including gear shifts
    double headlandDepth {0.0}; // [m] the headland this turn needs
    Vec2 at {0.0, 0.0};      // [m] the loop's corner vertex, or where the pass ends
    double spacing {0.0};    // [m] pass-end turns: the distance between the two passes
    int pass {-1};           ///< pass ending here (pass-end turns), else -1
    int loop {-1};           ///< loop of a corner turn, else -1
    std::vector<TurnCandidate> candidates;
};

/// A working pass of return plowing, in the order worked.
struct PlanPass {
    Vec2 start;           // [m] where the implement is lowered
    Vec2 end;             // [m] where it is lifted
    int zone {0};
    int index {0};        ///< position across the field, counted from the guiding edge
};

/// A headland loop (continuous method) as a closed program polygon.
struct PlanLoop {
    std::vector<Vec2> polygon; // [m] in driving order
    double offset {0.0};       // [m] distance of the program path from the field boundary
};

/// A part of the field the plan leaves unworked, with why: the gaps in the union of the
/// implement's footprint, each put down to the turn next to it.
struct UnworkedArea {
    enum class Reason {
        LTurnCorner,      ///< an L turn cuts the corner (Shieh 1993: used only when asked for)
        CornerTip,        ///< the tip of a field corner the Fig. 1 sequence does not reach
        CornerSliver,     ///< the outer corner of a swath that a corner turn's overshoot misses
                          ///< (the alpha and delta overshoot R tan(phi/2) is shorter than the swath's)
        SequencingRemainder, ///< rule 7 ends the passes less than a spacing from the central
                          ///< region's farthest node; the strip beyond the last swath is left
        TooTightForLoops, ///< inside the innermost loop the machine can turn in (continuous method)
        Unexplained,      ///< none of the above: a gap the planner did not mean to leave
        ImplementOffTrack, ///< beside a trailed implement working off the tractor's line: still
                          ///< swinging in behind it after a turn, or cutting inside on a curve
        ObstacleMargin,   ///< within an obstacle's safety margin (issue 11), kept clear of the machine
        CellNotPlanned,   ///< a convex cell of the field (Plan::cells) too small or narrow for any plan
    };
    Reason reason {Reason::Unexplained};
    std::vector<Vec2> polygon; // [m]
    double area {0.0};         // [m2]
};

/// The four figures of Shieh (1993) and the rest, booked as the paper books them: net is
/// the motion at the working speed; turning is everything else, with the gear shifts.
struct PlanStatistics {
    double fieldArea {0.0};          // [m2]
    int passes {0};
    int loops {0};
    double netLength {0.0};          // [m]
    double netTime {0.0};            // [s]
    double turningLength {0.0};      // [m]
    double turningTime {0.0};        // [s] including gear shifts
    double totalTime {0.0};          // [s]
    double reverseLength {0.0};      // [m]
    int gearShifts {0};
    std::map<std::string, int> turns; ///< turn name -> count (transitions are not turns)
    /// What the automatic choices minimise (stats/objective.h), with coverage computed:
    int unworkedPlaces {0};          ///< the unworked parts of the field (Plan::unworked)
    double cleanupTime {0.0};        // [s] working them afterwards: area / (B v) + set-up per place
    double objective {0.0};          // [s] totalTime + cleanupTime (totalTime without coverage)
    double workedArea {0.0};         // [m2] union of the implement's footprint while working
    double coverageRatio {0.0};      ///< workedArea / fieldArea
    double doubleWorkedArea {0.0};   // [m2] footprint area beyond the union (worked twice or more)
    double efficiency {0.0};         ///< netTime / totalTime
    double unworkedArea {0.0};       // [m2] fieldArea - workedArea
    double unworkedExplained {0.0};  // [m2] the part of it put down to a turn (Plan::unworked)
    /// A field planned on cells (Plan::cells): the moves from each cell to the next, also
    /// booked in turningLength and turningTime (with their gear shifts, as every other move).
    double cellTransitLength {0.0};  // [m]
    double cellTransitTime {0.0};    // [s]
    /// The whole machine's outline (tractor and implement) along the path against the
    /// field's boundary (stats/envelope.h): the least signed distance, positive inside.
    double boundaryClearance {0.0};  // [m]
    double boundaryExcursion {0.0};  // [m] how far the outline gets past the boundary (0: inside)
    int excursionPiece {-1};         ///< the piece where the outline comes nearest, -1 without a path
    int excursionTurn {-1};          ///< the turn of that piece, -1 if it is not a turn's
    bool excursionByImplement {false}; ///< the implement's outline, not the tractor's, is nearest
    Vec2 excursionAt {0.0, 0.0};     // [m] the outline's point nearest to (or farthest past) the boundary
};

/// A convex cell of a field that is not convex or holds obstacles (issue 11), planned by the
/// convex planner as a field of its own and joined to the next by a transit. The ranges are
/// into the plan's vectors; a cell that could not be planned has none (counts 0) and its land
/// is reported unworked (UnworkedArea::Reason::CellNotPlanned).
struct PlanCell {
    std::vector<Vec2> polygon;  // [m] counter-clockwise, on the field's plane
    int order {-1};             ///< position in the driving order (0 first), -1 if not planned
    Method method {Method::Return}; ///< the cell's method: the plan's, or continuous loops where a
                                    ///< return-plowed strip is too narrow for its pass-end turns
    double headlandWidth {0.0}; // [m] the cell's own headland (return) or band (continuous)
    double direction {0.0};     // [rad, in [0, pi)] of the cell's passes (the plan's unless CellDirections::PerCell)
    int firstPiece {0};         ///< the cell's own pieces in Plan::pieces (the transit to it excluded)
    int pieceCount {0};
    int transitFirstPiece {0};  ///< the transit from the previous cell (Transit pieces), none for the first
    int transitPieceCount {0};
    int firstPass {0};          ///< into Plan::passes
    int passCount {0};
    int firstTurn {0};          ///< into Plan::turns
    int turnCount {0};
    int firstLoop {0};          ///< into Plan::loops
    int loopCount {0};
};

/// A plan: everything a view, a chart, a report and an exporter read; nothing downstream
/// recomputes geometry.
struct Plan {
    Field field;
    Machine machine;
    PlanSettings settings;
    double direction {0.0};      // [rad] direction of the working passes on the field's plane
    double headlandWidth {0.0};  // [m] return method: headland; continuous: band (0 if none)
    std::vector<PathPiece> pieces; ///< the tractor's reference point, in driving order
    std::vector<PlanTurn> turns;
    std::vector<PlanPass> passes;
    std::vector<PlanLoop> loops;
    std::vector<UnworkedArea> unworked;
    /// Empty for a convex field without obstacles (planned whole); else the cells the field
    /// was cut into (geometry/decomposition.h), in the decomposition's order; PlanCell::order
    /// gives the driving order. Plan::field stays the user's field.
    std::vector<PlanCell> cells;
    PlanStatistics statistics;
    Problems warnings;
};

} // namespace furrow
