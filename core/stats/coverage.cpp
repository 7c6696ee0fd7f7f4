// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/coverage.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/geometries/multi_point.hpp>
#include <boost/geometry/geometries/multi_polygon.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <limits>
#include <initializer_list>
#include <optional>

namespace furrow {

namespace bg = boost::geometry;

namespace {

using Point = bg::model::d2::point_xy<double>;
using Polygon = bg::model::polygon<Point>; // clockwise, closed
using MultiPolygon = bg::model::multi_polygon<Polygon>;

// Footprints are grown by this much on every side. Neighbouring swaths touch exactly (the
// spacing equals the width), and Boost.Geometry 1.74's union loses area where edges of two
// polygons coincide; a tenth of a millimetre of overlap makes them cross cleanly. It adds at
// most the path length times 0.2 mm to the worked area. [m]
constexpr double kOverlap = 1e-4;

Polygon toPolygon(const std::vector<Vec2> &points)
{
    Polygon polygon;
    for (const Vec2 &p : points)
        bg::append(polygon.outer(), Point(p.x(), p.y()));
    if (!points.empty())
        bg::append(polygon.outer(), Point(points.front().x(), points.front().y()));
    bg::correct(polygon);
    return polygon;
}

// Where the working-width segments of two consecutive samples cross (strictly inside both):
// the segment's turning centre lies within the width, so the strip between them would be a
// bow tie.
std::optional<Vec2> crossing(const WidthSegment &a, const WidthSegment &b)
{
    const Vec2 da = a.right - a.left;
    const Vec2 db = b.right - b.left;
    const double sideB1 = cross(da, b.left - a.left);
    const double sideB2 = cross(da, b.right - a.left);
    const double sideA1 = cross(db, a.left - b.left);
    const double sideA2 = cross(db, a.right - b.left);
    if (!(sideB1 * sideB2 < 0.0 && sideA1 * sideA2 < 0.0))
        return std::nullopt;
    const double t = cross(b.left - a.left, db) / cross(da, db);
    return a.left + t * da;
}

// A trailed implement's centre further than this off the tractor's line is off its track. [m]
constexpr double kOffTrack = 0.01;
// Off-track outlines follow the track in hulls of this many samples (a tenth of l_a apart).
constexpr std::size_t kOffTrackHullSamples = 10;

template <typename Ring>
std::vector<Vec2> ringOf(const Ring &ring)
{
    std::vector<Vec2> outline;
    for (const Point &p : ring)
        outline.emplace_back(p.x(), p.y());
    if (outline.size() > 1)
        outline.pop_back(); // Boost's rings are closed
    return outline;
}

std::vector<Vec2> outlineOf(const Polygon &polygon)
{
    return ringOf(polygon.outer());
}

// A gap of the overlay: its outline, area, centroid and the worked islands inside it.
Gap gapOf(const Polygon &polygon, double area)
{
    Point centroid;
    bg::centroid(polygon, centroid);
    Gap gap {outlineOf(polygon), area, Vec2(centroid.x(), centroid.y())};
    for (const auto &inner : polygon.inners())
        gap.islands.push_back(ringOf(inner));
    return gap;
}

// The convex outlines of Coverage::offTrack over the working samples of `track`.
std::vector<std::vector<Vec2>> offTrackOutlines(const std::vector<ImplementPose> &track, const Machine &machine)
{
    std::vector<std::vector<Vec2>> outlines;
    if (machine.hitch != Hitch::Trailed)
        return outlines;
    const double la = machine.kinematicLength;
    auto offset = [&](const ImplementPose &pose) { return la * std::abs(std::sin(pose.hitchAngle())); };
    bg::model::multi_point<Point> points;
    std::size_t samples = 0;
    auto flush = [&]() {
        if (samples > 0) {
            Polygon hull;
            bg::convex_hull(points, hull);
            outlines.push_back(outlineOf(hull));
        }
        bg::clear(points);
        samples = 0;
    };
    for (std::size_t k = 0; k < track.size(); ++k) {
        const ImplementPose &pose = track[k];
        const bool off = pose.working && offset(pose) > kOffTrack;
        if (!off || (samples > 0 && track[k - 1].piece != pose.piece)) {
            flush();
            if (!off)
                continue;
        }
        const double half = 0.5 * machine.implementWidth + offset(pose) + kOffTrack;
        const Vec2 line = pose.hitch - la * unitVector(pose.tractorHeading);
        const Vec2 acrossImplement = half * leftNormal(unitVector(pose.heading));
        const Vec2 acrossLine = half * leftNormal(unitVector(pose.tractorHeading));
        for (const Vec2 &p : std::initializer_list<Vec2> {pose.centre + acrossImplement, pose.centre - acrossImplement,
                                                          line + acrossLine, line - acrossLine})
            bg::append(points, Point(p.x(), p.y()));
        if (++samples == kOffTrackHullSamples) {
            flush();
            --k; // the last sample starts the next hull too
        }
    }
    flush();
    return outlines;
}

// Chords of the footprint's edges stay this close to the swept curve (as implementTrack's
// arcs do). [m]
constexpr double kChordError = 0.01;
// Relative loss of area beyond which a union counts as failed (rounding is far below).
constexpr double kUnionTolerance = 1e-9;

// Union of many polygons, pairwise in a balanced tree: far cheaper than adding one at a time.
MultiPolygon unionOf(std::vector<MultiPolygon> parts)
{
    if (parts.empty())
        return {};
    while (parts.size() > 1) {
        std::vector<MultiPolygon> next;
        next.reserve(parts.size() / 2 + 1);
        for (std::size_t i = 0; i + 1 < parts.size(); i += 2) {
            MultiPolygon merged;
            bg::union_(parts[i], parts[i + 1], merged);
            // A union is never smaller than either part: where Boost.Geometry 1.74 loses one
            // in a near-degenerate meeting of edges, try the other order, else keep the larger
            // part (at worst a footprint triangle's few square metres go uncounted).
            const double larger = std::max(std::abs(bg::area(parts[i])), std::abs(bg::area(parts[i + 1])));
            if (std::abs(bg::area(merged)) < larger * (1.0 - kUnionTolerance)) {
                merged.clear();
                bg::union_(parts[i + 1], parts[i], merged);
                if (std::abs(bg::area(merged)) < larger * (1.0 - kUnionTolerance))
                    merged = std::abs(bg::area(parts[i])) >= std::abs(bg::area(parts[i + 1])) ? parts[i] : parts[i + 1];
            }
            next.push_back(std::move(merged));
        }
        if (parts.size() % 2 == 1)
            next.push_back(std::move(parts.back()));
        parts = std::move(next);
    }
    return parts.front();
}

} // namespace

std::vector<std::vector<Vec2>> footprints(const std::vector<ImplementPose> &track, double width)
{
    const double half = 0.5 * width + kOverlap;
    std::vector<std::vector<Vec2>> polygons;
    // Right edge forward, left edge back: the strip's outline over samples [from, to].
    // The strip's outline over the samples `kept` (right edge forward, left edge back).
    std::function<void(const std::vector<std::size_t> &)> outlineOver = [&](const std::vector<std::size_t> &kept) {
        if (kept.size() < 2)
            return;
        std::vector<Vec2> right, left;
        bool forward = true; // every step moves both ends ahead of the width
        WidthSegment previous;
        for (std::size_t j = 0; j < kept.size(); ++j) {
            const ImplementPose &pose = track[kept[j]];
            const WidthSegment segment = widthSegment(pose, half);
            // Grow the ends too, so that strips end to end overlap.
            const double grow = j == 0 ? -kOverlap : (j + 1 == kept.size() ? kOverlap : 0.0);
            const Vec2 shift = grow * unitVector(pose.heading);
            if (j > 0) {
                const Vec2 ahead = unitVector(track[kept[j - 1]].heading);
                forward = forward && (segment.right - previous.right).dot(ahead) > 0.0
                    && (segment.left - previous.left).dot(ahead) > 0.0;
            }
            previous = segment;
            right.push_back(segment.right + shift);
            left.push_back(segment.left + shift);
        }
        const double turned = std::abs(wrapAngle(track[kept.back()].heading - track[kept.front()].heading));
        std::vector<Vec2> outline = std::move(right);
        outline.insert(outline.end(), left.rbegin(), left.rend());
        // Ends that only move ahead through less than a right angle cannot meet again.
        if ((forward && turned < 0.5 * kPi) || bg::is_valid(toPolygon(outline))) {
            polygons.push_back(std::move(outline));
        } else if (kept.size() > 2) {
            // The strip overlaps itself further along (a wide implement turning hard about a
            // point just outside its width): step by step, each quad is simple.
            for (std::size_t j = 0; j + 1 < kept.size(); ++j)
                outlineOver({kept[j], kept[j + 1]});
        } else {
            // A step too short or too skewed to be a proper quad: its convex hull.
            Polygon hull;
            bg::convex_hull(toPolygon(outline), hull);
            polygons.push_back(outlineOf(hull));
        }
    };
    // Samples [from, to], leaving out those the chords between their neighbours pass within
    // kChordError of (the swing-in tail of a trailed implement is sampled every l_a / 10).
    auto strip = [&](std::size_t from, std::size_t to) {
        if (to <= from)
            return;
        std::vector<std::size_t> kept {from};
        for (std::size_t k = from + 1; k < to; ++k) {
            const ImplementPose &last = track[kept.back()];
            const ImplementPose &next = track[k + 1];
            // An arc of length h turning by dtheta strays h dtheta / 8 from its chord; the
            // width's ends travel up to half the width times dtheta further.
            const double turned = std::abs(wrapAngle(next.heading - last.heading));
            const double travelled = (next.centre - last.centre).norm() + 0.5 * width * turned;
            if (travelled * turned / 8.0 > kChordError)
                kept.push_back(k);
        }
        kept.push_back(to);
        outlineOver(kept);
    };
    std::size_t k = 0;
    while (k < track.size()) {
        std::size_t end = k;
        while (end + 1 < track.size() && track[end + 1].piece == track[k].piece)
            ++end;
        if (track[k].working) {
            std::size_t from = k;
            for (std::size_t i = k; i < end; ++i) {
                const WidthSegment a = widthSegment(track[i], half);
                const WidthSegment b = widthSegment(track[i + 1], half);
                const auto x = crossing(a, b);
                if (!x)
                    continue;
                strip(from, i);
                // The segment turns about a point inside the width: the step's convex hull,
                // not a bow tie (two triangles meeting there break Boost.Geometry's union).
                Polygon hull;
                bg::convex_hull(toPolygon({a.left, a.right, b.right, b.left}), hull);
                polygons.push_back(outlineOf(hull));
                from = i + 1;
            }
            strip(from, end);
        }
        k = end + 1;
    }
    return polygons;
}

namespace {

// The implement's track over the path, for its footprints: a mounted implement's place
// depends on its piece alone, so its working pieces suffice.
std::vector<ImplementPose> footprintTrack(const std::vector<PathPiece> &pieces, const Machine &machine)
{
    if (machine.hitch == Hitch::Trailed)
        return implementTrack(pieces, machine, 0.0);
    std::vector<PathPiece> working;
    std::copy_if(pieces.begin(), pieces.end(), std::back_inserter(working),
                 [](const PathPiece &piece) { return piece.speed == SpeedClass::Working; });
    return implementTrack(working, machine, 0.0);
}

// computeCoverage from the footprints' outlines (of `track`); the off-track outlines only
// where asked for (they explain gaps, which a search's weighing does not need).
Coverage coverageOf(const std::vector<Vec2> &fieldBoundary, const std::vector<ImplementPose> &track,
                    const std::vector<std::vector<Vec2>> &outlines, const Machine &machine, bool offTrack,
                    const std::vector<std::vector<Vec2>> &holes = {})
{
    Coverage result;
    Polygon field = toPolygon(fieldBoundary);
    for (const std::vector<Vec2> &hole : holes) {
        if (hole.empty())
            continue;
        field.inners().emplace_back();
        for (const Vec2 &p : hole)
            bg::append(field.inners().back(), Point(p.x(), p.y()));
        bg::append(field.inners().back(), Point(hole.front().x(), hole.front().y()));
    }
    bg::correct(field);
    const double fieldArea = std::abs(bg::area(field));
    if (offTrack)
        result.offTrack = offTrackOutlines(track, machine);
    std::vector<MultiPolygon> parts;
    parts.reserve(outlines.size());
    for (const std::vector<Vec2> &outline : outlines) {
        Polygon polygon = toPolygon(outline);
        result.footprintArea += std::abs(bg::area(polygon));
        parts.push_back(MultiPolygon {polygon});
    }
    const MultiPolygon worked = unionOf(std::move(parts));
    const double unionArea = std::abs(bg::area(worked));
    MultiPolygon inside;
    bg::intersection(worked, field, inside);
    result.workedArea = std::abs(bg::area(inside));
    result.doubleWorkedArea = std::max(0.0, result.footprintArea - unionArea);
    result.unworkedArea = std::max(0.0, fieldArea - result.workedArea);
    MultiPolygon gaps;
    bg::difference(field, worked, gaps);
    for (const Polygon &gap : gaps) {
        const double area = std::abs(bg::area(gap));
        if (area < kSmallestGap)
            continue;
        result.gaps.push_back(gapOf(gap, area));
    }
    return result;
}

UnworkedAtCorners cornersOf(const std::vector<Vec2> &fieldBoundary, const std::vector<std::vector<Vec2>> &outlines,
                            const Machine &machine)
{
    // [m] along each edge from the corner: the corners' gaps lie within a few turning radii
    // and widths of it (a larger triangle finds more, at more cost; any size is a bound).
    const double reach = 4.0 * machine.turningRadius + 2.0 * machine.implementWidth;
    constexpr double kShareOfEdge = 0.45;   // two corners' triangles never meet on an edge
    constexpr double kClearOfChord = 1e-6;  // [m] a part this far inside the chord is whole
    // Boost.Geometry's overlays round their points to a grid of about 1e-7 of the inputs'
    // extent, so an area comes out within that times its outline's length: each part's and the
    // whole computation's own figure (along the field's boundary and the gaps') are taken this
    // many grids short.
    constexpr double kGrid = 1e-7;        // of the field's extent
    constexpr double kGridsShort = 4.0;
    const std::size_t n = fieldBoundary.size();
    if (n < 3 || n > kMostCornerWindows)
        return {};
    // Convex (the triangles then lie in the field), either way round.
    double turning = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = fieldBoundary[i], &b = fieldBoundary[(i + 1) % n], &c = fieldBoundary[(i + 2) % n];
        const double turn = cross(b - a, c - b);
        if (turn * turning < 0.0)
            return {};
        if (turn != 0.0)
            turning = turn;
    }
    // Each corner's reach, short enough that no two corners' discs (holding the triangles) meet.
    std::vector<double> reaches(n, reach);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            const double apart = kShareOfEdge * (fieldBoundary[i] - fieldBoundary[j]).norm();
            reaches[i] = std::min(reaches[i], apart);
            reaches[j] = std::min(reaches[j], apart);
        }

    struct Box {
        Vec2 low, high;
        bool meets(const Box &o) const { return (low.array() <= o.high.array()).all() && (o.low.array() <= high.array()).all(); }
    };
    auto boxOf = [](std::initializer_list<Vec2> first, const std::vector<Vec2> &points) {
        Box box {Vec2::Constant(std::numeric_limits<double>::infinity()), Vec2::Constant(-std::numeric_limits<double>::infinity())};
        for (const std::vector<Vec2> &some : {std::vector<Vec2>(first), points})
            for (const Vec2 &p : some) {
                box.low = box.low.cwiseMin(p);
                box.high = box.high.cwiseMax(p);
            }
        return box;
    };
    const Box fieldBox = boxOf({}, fieldBoundary);
    const double grid = kGridsShort * kGrid * (fieldBox.high - fieldBox.low).norm(); // [m]
    std::vector<Box> boxes;
    boxes.reserve(outlines.size());
    for (const std::vector<Vec2> &outline : outlines)
        boxes.push_back(boxOf({}, outline));
    UnworkedAtCorners result;
    bool partPlace = false; // a part of a gap that reaches past its triangle: one place at least
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &corner = fieldBoundary[i];
        const Vec2 &before = fieldBoundary[(i + n - 1) % n], &after = fieldBoundary[(i + 1) % n];
        if ((before - corner).norm() <= 0.0 || (after - corner).norm() <= 0.0 || reaches[i] <= 0.0)
            continue;
        const Vec2 a = corner + reaches[i] * (before - corner).normalized();
        const Vec2 b = corner + reaches[i] * (after - corner).normalized();
        const double side = cross(b - a, corner - a); // the corner's side of the chord
        if (std::abs(side) <= 0.0)
            continue; // a straight corner
        const Polygon window = toPolygon({corner, a, b});
        const Box windowBox = boxOf({corner, a, b}, {});
        std::vector<MultiPolygon> near;
        for (std::size_t k = 0; k < outlines.size(); ++k)
            if (boxes[k].meets(windowBox))
                near.push_back(MultiPolygon {toPolygon(outlines[k])});
        MultiPolygon left;
        if (near.empty())
            left.push_back(window);
        else
            bg::difference(window, unionOf(std::move(near)), left);
        const Vec2 chord = (b - a).normalized();
        for (const Polygon &part : left) {
            // Boost.Geometry's perimeter of a polygon counts its holes' too.
            const double area = std::abs(bg::area(part)) - grid * double(bg::perimeter(part));
            if (area <= 0.0)
                continue;
            result.area += area;
            bool whole = true;
            for (const Point &p : part.outer())
                whole = whole && cross(chord, Vec2(p.x(), p.y()) - a) * (side > 0.0 ? 1.0 : -1.0) > kClearOfChord;
            if (area < kSmallestGap)
                continue;
            if (whole)
                ++result.places;
            else
                partPlace = true;
        }
    }
    result.places += partPlace ? 1 : 0;
    result.area = std::max(0.0, result.area - grid * double(bg::perimeter(toPolygon(fieldBoundary))));
    return result;
}

} // namespace

Coverage computeCoverage(const std::vector<Vec2> &fieldBoundary, const std::vector<PathPiece> &pieces, const Machine &machine)
{
    const std::vector<ImplementPose> track = footprintTrack(pieces, machine);
    return coverageOf(fieldBoundary, track, footprints(track, machine.implementWidth), machine, true);
}

Coverage computeCoverage(const std::vector<Vec2> &fieldBoundary, const std::vector<std::vector<Vec2>> &holes,
                         const std::vector<PathPiece> &pieces, const Machine &machine)
{
    const std::vector<ImplementPose> track = footprintTrack(pieces, machine);
    return coverageOf(fieldBoundary, track, footprints(track, machine.implementWidth), machine, true, holes);
}

Coverage computeTrailedCoverage(const std::vector<Vec2> &fieldBoundary, const std::vector<std::vector<Vec2>> &holes,
                                const std::vector<ImplementPose> &track, const Machine &machine)
{
    return coverageOf(fieldBoundary, track, footprints(track, machine.implementWidth), machine, true, holes);
}

std::vector<GapPart> splitGap(const Gap &gap, const std::vector<std::vector<Vec2>> &parts)
{
    std::vector<GapPart> out;
    if (gap.polygon.size() < 3)
        return out;
    const auto keep = [&](const MultiPolygon &pieces, int label) {
        for (const Polygon &piece : pieces) {
            const double area = std::abs(bg::area(piece));
            if (area < kSmallestGap)
                continue;
            out.push_back({label, gapOf(piece, area)});
        }
    };
    Polygon whole = toPolygon(gap.polygon);
    for (const std::vector<Vec2> &island : gap.islands) {
        if (island.size() < 3)
            continue;
        whole.inners().emplace_back();
        for (const Vec2 &p : island)
            bg::append(whole.inners().back(), Point(p.x(), p.y()));
        bg::append(whole.inners().back(), Point(island.front().x(), island.front().y()));
    }
    bg::correct(whole);
    MultiPolygon left {whole};
    for (std::size_t i = 0; i < parts.size() && !left.empty(); ++i) {
        if (parts[i].size() < 3)
            continue;
        const Polygon part = toPolygon(parts[i]);
        MultiPolygon shared, rest;
        bg::intersection(left, part, shared);
        if (shared.empty())
            continue;
        keep(shared, int(i));
        bg::difference(left, part, rest);
        left = std::move(rest);
    }
    keep(left, -1);
    return out;
}

double sharedArea(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
{
    if (a.size() < 3 || b.size() < 3)
        return 0.0;
    MultiPolygon shared;
    bg::intersection(toPolygon(a), toPolygon(b), shared);
    return std::abs(bg::area(shared));
}

Coverage computeWorkedCoverage(const std::vector<Vec2> &fieldBoundary, const std::vector<PathPiece> &pieces,
                               const Machine &machine)
{
    const std::vector<ImplementPose> track = footprintTrack(pieces, machine);
    return coverageOf(fieldBoundary, track, footprints(track, machine.implementWidth), machine, false);
}

UnworkedAtCorners unworkedAtCorners(const std::vector<Vec2> &fieldBoundary, const std::vector<PathPiece> &pieces,
                                    const Machine &machine)
{
    return cornersOf(fieldBoundary, footprints(footprintTrack(pieces, machine), machine.implementWidth), machine);
}

std::optional<Coverage> computeCoverageUnless(const std::vector<Vec2> &fieldBoundary, const std::vector<PathPiece> &pieces,
                                              const Machine &machine,
                                              const std::function<bool(const UnworkedAtCorners &)> &enough)
{
    const std::vector<ImplementPose> track = footprintTrack(pieces, machine);
    const std::vector<std::vector<Vec2>> outlines = footprints(track, machine.implementWidth);
    if (enough(cornersOf(fieldBoundary, outlines, machine)))
        return std::nullopt;
    return coverageOf(fieldBoundary, track, outlines, machine, false);
}

} // namespace furrow
