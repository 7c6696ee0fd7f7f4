// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// The whole machine against the field's boundary (issue 9, part 3): the tractor's outline
// and the implement's, swept along the plan's path.

#include "geometry/convex_polygon.h"
#include "geometry/implement_track.h"
#include "geometry/path_piece.h"
#include "model/machine.h"

#include <array>
#include <memory>
#include <vector>

namespace furrow {

/// Depth of the implement's outline along the direction of travel. The machine has no
/// such parameter; the implement is its working width across its heading, the segment
/// whose sweep is the worked land (../docs/trailed-kinematics.md). [m]
inline constexpr double kImplementDepth = 0.0;

/// A rectangle fixed to a body: x forward, y to the left of the body's heading. [m]
struct BodyRectangle {
    double rear {0.0};      // [m] x of the rear edge
    double front {0.0};     // [m] x of the front edge
    double halfWidth {0.0}; // [m]

    /// Rear right, front right, front left, rear left (counter-clockwise).
    std::array<Vec2, 4> corners() const;
};

/// Where the machine's parts lie around the path's reference point.
///
/// Mounted: the reference point is the middle of the implement's working width; the
/// tractor's rear is the implement offset ahead of it. Trailed: the reference point is the
/// hitch at the tractor's rear; the implement's middle runs the kinematic length behind it
/// on its own track (the tractrix, ../docs/trailed-kinematics.md). The front overhang of the
/// tractor in a turn is all of its length ahead of the reference point.
struct MachineShape {
    BodyRectangle tractor;   ///< in the tractor's frame at the reference point
    BodyRectangle implement; ///< in the implement's frame at its middle (heading of the implement)
    bool trailed {false};
    double trail {0.0};      // [m] kinematic length l_a behind the hitch (trailed)

    /// The farthest any point of the outline gets from the reference point. [m]
    double reach() const;
};

MachineShape machineShape(const Machine &machine);

/// The machine's outline at a pose; a trailed implement is drawn where its middle is
/// (`implementCentre`, `implementHeading`).
struct MachineOutline {
    std::array<Vec2, 4> tractor;   // [m] counter-clockwise
    std::array<Vec2, 4> implement; // [m] counter-clockwise
};
MachineOutline machineOutline(const MachineShape &shape, const Vec2 &position, double heading,
                              const Vec2 &implementCentre, double implementHeading);
/// The outline with the implement aligned behind the tractor (mounted, or trailed at rest).
MachineOutline machineOutline(const MachineShape &shape, const Vec2 &position, double heading);

/// The track of a point fixed to the body over a piece: the body turns about the piece's
/// centre, so the point runs a concentric arc (a parallel straight on a straight). The
/// result is a forward piece (or a zero-length one at the centre of turning).
PathPiece bodyPointTrack(const PathPiece &piece, const Vec2 &bodyPoint);

/// The tracks of every corner of the rigid parts over the pieces: the tractor's, and the
/// implement's when it is mounted. The least insideMargin over them is exact, since a
/// rectangle is nearest to a line at a corner.
std::vector<PathPiece> rigidOutlineTracks(const MachineShape &shape, const std::vector<PathPiece> &pieces);

/// Where the machine comes nearest to (or farthest past) the boundary.
struct BoundaryClearance {
    enum class Part { Tractor, Implement };
    double clearance {0.0}; // [m] least signed distance of the outline from the boundary, positive inside
    int piece {-1};         ///< index of the piece where it is, -1 if there are none
    Part part {Part::Tractor};
    Vec2 point {0.0, 0.0};  // [m] the outline's point there

    /// How far the outline gets past the boundary, 0 if it stays inside. [m]
    double excursion() const { return clearance < 0.0 ? -clearance : 0.0; }
};

/// Least distance of a piece's track from the boundary, and where (exact for straights and
/// arcs). [m]
struct TrackClearance {
    double clearance {0.0}; // [m]
    Vec2 point {0.0, 0.0};  // [m]
};
TrackClearance trackClearance(const ConvexPolygon &boundary, const PathPiece &track);

/// The least of `direction`·p over the points of the tracks (exact for straights and arcs):
/// with an edge's inward normal, how near the tracks come to that edge's line, less the
/// line's own offset. [m]
double leastAlong(const std::vector<PathPiece> &tracks, const Vec2 &direction);

/// A trailed implement's track along the path (implementTrack with its own sampling: at
/// most a tenth of the kinematic length apart where it swings). Empty for a mounted one.
std::vector<ImplementPose> trailedImplementTrack(const Machine &machine, const std::vector<PathPiece> &pieces);

/// The least clearance of the whole machine over the path: the rigid parts exactly, a
/// trailed implement's corners at the samples of its track.
BoundaryClearance boundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                    const std::vector<PathPiece> &pieces);
/// The same with the trailed implement's track of `pieces` already computed
/// (trailedImplementTrack), so that a plan whose coverage needs it too computes it once.
BoundaryClearance boundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                    const std::vector<PathPiece> &pieces, const std::vector<ImplementPose> &trailedTrack);
/// The same for the rigid parts alone (a trailed implement left out): cheap, for the
/// plans a search only compares.
BoundaryClearance rigidBoundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                         const std::vector<PathPiece> &pieces);

/// A ring the machine keeps to one side of, with a margin: a field's boundary that need not
/// be convex (kept inside) or an obstacle (kept outside; issue 11).
struct KeptRing {
    std::vector<Vec2> ring;  // [m] implicitly closed, either orientation
    bool keepInside {true};  ///< the boundary: inside; an obstacle: outside
    double margin {0.0};     // [m] subtracted from the distance (an obstacle's safety margin)
};

/// boundaryClearance against rings that need not be convex: the least signed distance of the
/// outline over the path from each ring less its margin, positive on the kept side. Where an
/// outline's track crosses a ring it is counted as reaching it (-margin), not how far past.
/// Arcs are taken by chords (1 cm off at most); a track with no ring within the reach of
/// concern is not measured: the path starts inside, so any excursion crosses a ring and is
/// found there.
BoundaryClearance ringsClearance(const std::vector<KeptRing> &rings, const Machine &machine,
                                 const std::vector<PathPiece> &pieces, bool trailedTrack);

/// ringsClearance with the rings' index built once, for the many paths a search weighs (the
/// transits between cells, planning/cell_planner.cpp).
class RingsClearance {
public:
    RingsClearance(std::vector<KeptRing> rings, const Machine &machine);
    ~RingsClearance();
    RingsClearance(const RingsClearance &) = delete;
    RingsClearance &operator=(const RingsClearance &) = delete;

    BoundaryClearance operator()(const std::vector<PathPiece> &pieces, bool trailedTrack) const;

private:
    struct Index;
    std::vector<KeptRing> rings_;
    Machine machine_;
    MachineShape shape_;
    double widestMargin_ {0.0}; // [m]
    std::unique_ptr<Index> index_;
};

/// The swept envelope for drawing: convex polygons (counter-clockwise) whose union is the
/// area the outline covers, each the hull of the outline at two neighbouring samples.
struct SweptEnvelope {
    std::vector<std::vector<Vec2>> tractor;   // [m]
    std::vector<std::vector<Vec2>> implement; // [m]
};
inline constexpr double kEnvelopeStep = 0.5;                // [m] largest step of the reference point on arcs
inline constexpr double kEnvelopeAngleStep = 5.0 * kPi / 180.0; // [rad] largest turn of the body between samples
SweptEnvelope sweptEnvelope(const Machine &machine, const std::vector<PathPiece> &pieces);

} // namespace furrow
