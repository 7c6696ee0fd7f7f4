// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// What the parts of the planner share while they put a plan together (internal to
// core/planning): the turns built once per plan, the plan being assembled, and the test of
// whether a turn stays inside the field.

#include "geometry/convex_polygon.h"
#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "planning/plan.h"
#include "stats/envelope.h"
#include "turns/turn.h"
#include "util/expected.h"

#include <algorithm>
#include <map>
#include <tuple>
#include <vector>

namespace furrow::planning {

inline constexpr double kFitTolerance = 1e-6;  // [m]
inline constexpr double kJoinTolerance = 1e-6; // [m] where a piece must start where the last ended
inline constexpr double kBoundaryTolerance = 1e-3; // [m] how far a plan's machine may get past a hard boundary (1 mm)

// Turns are the same wherever the same turn is needed: build each once per plan.
class TurnCache {
public:
    explicit TurnCache(const Machine &machine) : machine_(machine) {}

    const Expected<Turn, Problem> &passEnd(TurnType type, TurnSide side, double spacing, double offset);
    const Expected<Turn, Problem> &corner(TurnType type, double exteriorAngle);
    const Expected<Turn, Problem> &trailed(TurnType type, TurnSide side, double spacing, double alpha);

private:
    using Key = std::tuple<int, int, double, double>; // type, side, spacing, angle or offset
    using Map = std::map<Key, Expected<Turn, Problem>>;

    template <typename Build>
    const Expected<Turn, Problem> &find(Map &map, const Key &key, Build build)
    {
        auto it = map.find(key);
        if (it == map.end()) {
            Machine m = machine_;
            m.passSpacing = std::get<2>(key); // the turn's own spacing (casting zones turn wide)
            it = map.emplace(key, build(m)).first;
        }
        return it->second;
    }

    Machine machine_;
    Map passEnd_, corner_, trailed_;
};

// A circle holding every point of a turn, in the turn's own frame.
struct Circle {
    Vec2 centre {0.0, 0.0};
    double radius {0.0};
};

struct Context {
    Machine machine;
    PlanSettings settings;
    ConvexPolygon field; ///< pass frame, counter-clockwise
    ConvexPolygon central; ///< the return-plowed region, pass frame
    double w {0}, s {0}, R {0};
    double halfWidth {0}; // [m] half the wider of implement and tractor
    double trail {0};     // [m] how far the path's reference point leads the implement's centre
    bool trailed {false};
    double headland {0};  // [m] return: headland; continuous: band (0: loops only)
    TurnCache cache;
    Problems warnings;
    double drift {0.0}; ///< [m] largest miss of a corner by the path (a planner defect if not ~0)
    bool explain {true}; ///< weigh and keep every candidate turn (off while searching)
    bool connectors {false}; ///< join passes by a plain move where no turn fits the headland
    std::map<const Turn *, Circle> circles; ///< enclosing circles of the cached turns
    /// Hard boundary (issue 9, part 3): turns keep the machine's outline, not only the
    /// path, `boundaryMargin` inside the field; soft: the path, with the margin added.
    bool hardBoundary {true};
    double boundaryMargin {0.0}; // [m]
    MachineShape shape;          ///< the outline around the path's reference point
    /// How much further in than w/2 the loops run: the margin, and on a hard boundary the
    /// part of the tractor wider than the implement.
    double loopInset {0.0};      // [m]
    /// The cached turns' outlines at a rotation (and mirror, and driven reversed in time):
    /// for each edge of the field, how near they come to it from the turn's origin
    /// (stats/envelope.h leastAlong with the edge's inward normal). [m]
    std::map<std::tuple<const Turn *, double, bool, bool>, std::vector<double>> outlineReach;
    /// The loops being driven are driven reversed in time (the return method's headland):
    /// the outline is checked on the path as it is driven, the tractor facing the other way.
    bool reversedInTime {false};

    Context(const Machine &m, const PlanSettings &ps)
        : machine(m), settings(ps), cache(m), hardBoundary(ps.boundary == BoundaryKind::Hard),
          boundaryMargin(ps.boundaryMargin), shape(machineShape(m)),
          loopInset(ps.boundaryMargin
                    + (hardBoundary ? std::max(0.0, 0.5 * (m.tractorWidth - m.implementWidth)) : 0.0))
    {
    }
};

// The path as it is put together, piece by piece, always continuous.
class Assembler {
public:
    std::vector<PathPiece> pieces;
    std::vector<PlanTurn> turns;
    Vec2 position {0, 0};
    double heading {0};

    void begin(const Vec2 &p, double h)
    {
        position = p;
        heading = h;
    }

    // Forward work along the current heading up to the point abreast of `to`.
    void work(const Vec2 &to, int group)
    {
        const double length = (to - position).dot(unitVector(heading));
        if (length <= 1e-9)
            return;
        PathPiece piece;
        piece.start = position;
        piece.heading = heading;
        piece.length = length;
        piece.gear = Gear::Forward;
        piece.kind = PieceKind::Work;
        piece.speed = SpeedClass::Working;
        piece.group = group;
        push(piece);
    }

    void append(const std::vector<PathPiece> &placedPieces, int group)
    {
        for (PathPiece piece : placedPieces) {
            piece.group = group;
            push(piece);
        }
    }

    void turn(const Turn &turn, const std::vector<PathPiece> &placedPieces, PlanTurn record)
    {
        record.type = turn.type;
        record.side = turn.side;
        record.firstPiece = int(pieces.size());
        record.pieceCount = int(placedPieces.size());
        record.length = turn.length;
        record.time = turn.time;
        record.headlandDepth = turn.headlandDepth;
        append(placedPieces, int(turns.size()));
        turns.push_back(std::move(record));
    }

    // Appends another path (which must start where this one is), with its turns.
    void extend(const Assembler &other)
    {
        const int offset = int(pieces.size());
        for (PlanTurn turn : other.turns) {
            turn.firstPiece += offset;
            turns.push_back(std::move(turn));
        }
        for (const PathPiece &piece : other.pieces)
            push(piece);
    }

private:
    void push(const PathPiece &piece)
    {
        pieces.push_back(piece);
        position = piece.end();
        heading = piece.endHeading();
    }
};

bool isTrailedType(TurnType type);
inline bool hasReverse(const Turn &turn) { return turn.reverseLength > 0.0; }
inline Placement placementAt(const Vec2 &origin, double heading) { return {origin, heading, false}; }

/// The same path driven backwards in time (see the definition).
Assembler reversedInTime(const Assembler &path);
/// Whether placed pieces stay inside the field: with a hard boundary the machine's outline
/// `boundaryMargin` inside; with a soft one the path `margin` + `boundaryMargin` inside.
bool fitsInside(const Context &ctx, const std::vector<PathPiece> &pieces, double margin);
/// Whether a turn placed there stays inside the field, as fitsInside (a trailed
/// implement's outline from its track through the turn, starting aligned).
bool turnFits(Context &ctx, const Turn &turn, const Placement &at, double margin);
/// The tracks of the outline's corners over pieces (stats/envelope.h), and the trailed
/// implement's corners at its samples as points.
std::vector<PathPiece> outlineTracks(const Context &ctx, const std::vector<PathPiece> &pieces);

/// Where the return method's headland fixed by the user is refused (PlanTurnDoesNotFit,
/// PlanHeadlandTooWide), the least headland k·B that gives a plan, found by the automatic
/// headland's own search, as that problem's values[1]; nothing is added if none does.
void addLeastHeadland(Problems &problems, const Field &field, const Machine &machine, const PlanSettings &settings);

/// Where a plan with a hard boundary and a headland (return) or band (continuous) fixed by
/// the user is refused for the machine's outline (PlanMachineLeavesField), the least wider
/// k·B with which the planner keeps the machine inside, as values[kLeastWidthInsideValue]
/// and subject "headland_width_m" or "band_width_m"; nothing is added if none of the next
/// six (below half the field's extent) does.
void addLeastWidthInside(Problems &problems, const Field &field, const Machine &machine, const PlanSettings &settings);

} // namespace furrow::planning
