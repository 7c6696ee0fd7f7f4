// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/implement_track.h"
#include "geometry/path_piece.h"
#include "geometry/vec2.h"
#include "model/machine.h"

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace furrow {

/// The implement's footprint while it is lowered: the union of its working-width segment
/// (across its heading at its centre) swept along its track (implementTrack), as polygons.
/// One strip per working piece; where the segment's turning centre lies within the working
/// width (a trailed implement swinging in hard: |tan phi| > 2 l_a / width), the strip is
/// split and each step of that fold is the convex hull of the segment's two positions (it
/// claims a sliver of (d1 d2) dtheta beside the turning centre, d1 and d2 its distances to
/// the width's ends: within 0.1 % of the worked area on the tested fields, and robust where
/// the exact two triangles were not). A strip that overlaps itself goes step by step. Every
/// polygon is grown a tenth of a millimetre where it meets the next (Boost.Geometry's union
/// needs edges that cross, not coincide).
std::vector<std::vector<Vec2>> footprints(const std::vector<ImplementPose> &track, double width);

/// Gaps smaller than this are rounding, not unworked land. [m2]
inline constexpr double kSmallestGap = 1e-3;

struct Gap {
    std::vector<Vec2> polygon;   // [m]
    double area {0.0};           // [m2]
    Vec2 centroid {0.0, 0.0};    // [m] of its area (a long sliver's vertices crowd at its thin end)
    std::vector<std::vector<Vec2>> islands; ///< worked land inside the gap's outline [m] (area excludes it)
};

struct Coverage {
    double workedArea {0.0};       // [m2] union of the footprints, inside the field
    double footprintArea {0.0};    // [m2] sum of the footprints' areas
    double doubleWorkedArea {0.0}; // [m2] footprintArea - union: worked more than once
    double unworkedArea {0.0};     // [m2] field area - workedArea
    std::vector<Gap> gaps;         ///< the unworked parts of the field, largest first not implied
    /// Where a trailed implement works off the tractor's line by more than a centimetre
    /// (swinging in behind it after a turn, cutting inside on a curve): convex outlines of
    /// its footprint and of the strip the tractor's line stands for, each side grown by the
    /// offset, so that a gap left beside it can be put down to it. [m]
    std::vector<std::vector<Vec2>> offTrack;
};

/// Coverage of a field by the machine's footprint along the whole path `pieces` (the turns
/// too: a trailed implement comes out of them still swinging in), worked where the pieces are
/// driven at the working speed (Boost.Geometry).
Coverage computeCoverage(const std::vector<Vec2> &field, const std::vector<PathPiece> &pieces, const Machine &machine);

/// computeCoverage of a field with holes (its obstacles, issue 11): the land inside the
/// boundary and outside every hole.
Coverage computeCoverage(const std::vector<Vec2> &field, const std::vector<std::vector<Vec2>> &holes,
                         const std::vector<PathPiece> &pieces, const Machine &machine);
/// computeCoverage (no holes: `holes` empty) of a trailed unit with its implement's track of
/// `pieces` already computed (implementTrack(pieces, machine, 0.0), as boundaryClearance
/// needs it too), so that a plan computes it once.
Coverage computeTrailedCoverage(const std::vector<Vec2> &field, const std::vector<std::vector<Vec2>> &holes,
                                const std::vector<ImplementPose> &track, const Machine &machine);

/// The area two simple polygons share (Boost.Geometry's intersection; either orientation). [m2]
double sharedArea(const std::vector<Vec2> &a, const std::vector<Vec2> &b);

/// A share of a gap: in parts[label], or outside every part (label -1).
struct GapPart {
    int label {-1};
    Gap gap;
};

/// A gap cut along the parts (each a simple ring): its share in each part, in their order (a
/// part's share less the earlier parts'), and what is left outside them, each piece a gap of
/// its own (none smaller than the gaps computeCoverage finds). A gap of a plan on cells may
/// join a cell left unplanned, an obstacle's margin and a cell's own strip past its last pass,
/// whose reasons differ.
std::vector<GapPart> splitGap(const Gap &gap, const std::vector<std::vector<Vec2>> &parts);

/// computeCoverage without Coverage::offTrack (the same figures and gaps, not what explains
/// them): what the objective weighs.
Coverage computeWorkedCoverage(const std::vector<Vec2> &field, const std::vector<PathPiece> &pieces,
                               const Machine &machine);

/// What computeCoverage surely finds unworked, from the field's corners alone: no more area
/// than its unworkedArea and no more places than its gaps.
struct UnworkedAtCorners {
    double area {0.0}; // [m2]
    int places {0};
};

/// A lower bound of computeCoverage's unworked area and places, at a fraction of its cost
/// (the automatic choices' objective prunes by it): the union of only the footprints that
/// reach a small triangle at each corner of a convex field, and of the triangle what they
/// leave. Each part left is unworked land; a part clear of the triangle's inner side is a
/// whole gap of its own, one place. Nothing for a field that is not convex or has more than
/// kMostCornerWindows corners.
UnworkedAtCorners unworkedAtCorners(const std::vector<Vec2> &field, const std::vector<PathPiece> &pieces,
                                    const Machine &machine);

inline constexpr std::size_t kMostCornerWindows = 64;

/// computeCoverage (without Coverage::offTrack) unless the corners' bound says enough: the
/// footprints once, `enough` sees unworkedAtCorners' figures, and where it answers true
/// nothing more is computed (none).
std::optional<Coverage> computeCoverageUnless(const std::vector<Vec2> &field, const std::vector<PathPiece> &pieces,
                                              const Machine &machine,
                                              const std::function<bool(const UnworkedAtCorners &)> &enough);

} // namespace furrow
