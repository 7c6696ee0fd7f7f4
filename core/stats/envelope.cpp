// SPDX-License-Identifier: GPL-3.0-or-later
#include "stats/envelope.h"

#include "geometry/decomposition.h"

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/index/rtree.hpp>

#include <algorithm>
#include <map>
#include <cmath>
#include <limits>

namespace furrow {

namespace {

Vec2 rotated(const Vec2 &v, double angle)
{
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

std::array<Vec2, 4> placedCorners(const BodyRectangle &rectangle, const Vec2 &origin, double heading)
{
    std::array<Vec2, 4> out = rectangle.corners();
    for (Vec2 &p : out)
        p = origin + rotated(p, heading);
    return out;
}

// Andrew's monotone chain; counter-clockwise, collinear points dropped.
std::vector<Vec2> convexHull(std::vector<Vec2> points)
{
    std::sort(points.begin(), points.end(),
              [](const Vec2 &a, const Vec2 &b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
    if (points.size() < 3)
        return points;
    std::vector<Vec2> hull(2 * points.size());
    std::size_t k = 0;
    for (const Vec2 &p : points) {
        while (k >= 2 && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0)
            --k;
        hull[k++] = p;
    }
    for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
        const Vec2 &p = points[i];
        while (k >= lower && cross(hull[k - 1] - hull[k - 2], p - hull[k - 2]) <= 0.0)
            --k;
        hull[k++] = p;
    }
    hull.resize(k - 1);
    return hull;
}

void keepNearest(BoundaryClearance &best, const TrackClearance &found, int piece, BoundaryClearance::Part part)
{
    // The same clearance (within rounding) is kept where the path gets there first, so the
    // order the pieces are tried in does not change the answer.
    constexpr double kTie = 1e-9; // [m]
    if (best.piece < 0 || found.clearance < best.clearance - kTie
        || (found.clearance <= best.clearance + kTie && piece < best.piece)) {
        best.clearance = found.clearance;
        best.point = found.point;
        best.piece = piece;
        best.part = part;
    }
}

} // namespace

std::array<Vec2, 4> BodyRectangle::corners() const
{
    return {Vec2(rear, -halfWidth), Vec2(front, -halfWidth), Vec2(front, halfWidth), Vec2(rear, halfWidth)};
}

double MachineShape::reach() const
{
    double far = 0.0;
    for (const Vec2 &p : tractor.corners())
        far = std::max(far, p.norm());
    for (const Vec2 &p : implement.corners())
        far = std::max(far, trailed ? trail + p.norm() : p.norm());
    return far;
}

MachineShape machineShape(const Machine &machine)
{
    MachineShape shape;
    shape.trailed = machine.hitch == Hitch::Trailed;
    shape.trail = shape.trailed ? machine.kinematicLength : 0.0;
    // The same picture as the playback's machine: mounted, the tractor starts the offset
    // ahead of the implement's middle; trailed, at the hitch.
    const double tractorRear = shape.trailed ? 0.0 : machine.implementOffset;
    shape.tractor = {tractorRear, tractorRear + machine.tractorLength, 0.5 * machine.tractorWidth};
    shape.implement = {-0.5 * kImplementDepth, 0.5 * kImplementDepth, 0.5 * machine.implementWidth};
    return shape;
}

MachineOutline machineOutline(const MachineShape &shape, const Vec2 &position, double heading,
                              const Vec2 &implementCentre, double implementHeading)
{
    return {placedCorners(shape.tractor, position, heading),
            placedCorners(shape.implement, implementCentre, implementHeading)};
}

MachineOutline machineOutline(const MachineShape &shape, const Vec2 &position, double heading)
{
    return machineOutline(shape, position, heading, position - shape.trail * unitVector(heading), heading);
}

PathPiece bodyPointTrack(const PathPiece &piece, const Vec2 &bodyPoint)
{
    PathPiece track;
    track.start = piece.start + rotated(bodyPoint, piece.heading);
    track.gear = Gear::Forward;
    track.kind = piece.kind;
    track.speed = piece.speed;
    track.group = piece.group;
    if (!piece.isArc()) {
        // A translation: the point moves as the reference point does.
        track.heading = piece.motionHeading();
        track.length = piece.length;
        return track;
    }
    // The body turns by the yaw change about the centre of the reference point's arc.
    const Vec2 centre = piece.start + leftNormal(unitVector(piece.motionHeading())) / piece.curvature;
    const double turn = piece.sweep();
    const Vec2 radial = track.start - centre;
    const double radius = radial.norm();
    if (radius < 1e-12 || turn == 0.0)
        return track; // the point at the centre of turning stays where it is
    const double sense = turn > 0.0 ? 1.0 : -1.0;
    const Vec2 velocity = sense * leftNormal(radial);
    track.heading = std::atan2(velocity.y(), velocity.x());
    track.curvature = sense / radius;
    track.length = radius * std::abs(turn);
    return track;
}

std::vector<PathPiece> rigidOutlineTracks(const MachineShape &shape, const std::vector<PathPiece> &pieces)
{
    std::vector<PathPiece> tracks;
    tracks.reserve(pieces.size() * (shape.trailed ? 4 : 8));
    for (const PathPiece &piece : pieces) {
        for (const Vec2 &corner : shape.tractor.corners())
            tracks.push_back(bodyPointTrack(piece, corner));
        if (!shape.trailed)
            for (const Vec2 &corner : shape.implement.corners())
                tracks.push_back(bodyPointTrack(piece, corner));
    }
    return tracks;
}

TrackClearance trackClearance(const ConvexPolygon &boundary, const PathPiece &track)
{
    TrackClearance best {std::numeric_limits<double>::infinity(), track.start};
    const Vec2 end = track.end();
    const bool arc = track.isArc() && track.length > 0.0;
    Vec2 centre(0.0, 0.0);
    double radius = 0.0, startAngle = 0.0;
    if (arc) {
        centre = track.start + leftNormal(unitVector(track.motionHeading())) / track.curvature;
        radius = 1.0 / std::abs(track.curvature);
        const Vec2 r0 = track.start - centre;
        startAngle = std::atan2(r0.y(), r0.x());
    }
    auto consider = [&](std::size_t edge, const Vec2 &p) {
        const double d = boundary.edgeDistance(edge, p);
        if (d < best.clearance)
            best = {d, p};
    };
    for (std::size_t i = 0; i < boundary.size(); ++i) {
        consider(i, track.start);
        consider(i, end);
        if (!arc)
            continue;
        // On an arc the point nearest the edge's line is where the radius points outward.
        const Vec2 inward = leftNormal((boundary.vertex(i + 1) - boundary.vertex(i)).normalized());
        const double outwardAngle = std::atan2(-inward.y(), -inward.x());
        double along = track.curvature > 0.0 ? outwardAngle - startAngle : startAngle - outwardAngle;
        along = std::fmod(along, kTwoPi);
        if (along < 0.0)
            along += kTwoPi;
        if (along * radius <= track.length)
            consider(i, centre - radius * inward);
    }
    return best;
}

double leastAlong(const std::vector<PathPiece> &tracks, const Vec2 &direction)
{
    double least = std::numeric_limits<double>::infinity();
    const Vec2 unit = direction.normalized();
    const double farAngle = std::atan2(-unit.y(), -unit.x());
    for (const PathPiece &track : tracks) {
        least = std::min({least, direction.dot(track.start), direction.dot(track.end())});
        if (!track.isArc() || track.length <= 0.0)
            continue;
        // On an arc the least is where its radius points against the direction, if it gets there.
        const Vec2 centre = track.start + leftNormal(unitVector(track.motionHeading())) / track.curvature;
        const double radius = 1.0 / std::abs(track.curvature);
        const Vec2 r0 = track.start - centre;
        const double startAngle = std::atan2(r0.y(), r0.x());
        double along = track.curvature > 0.0 ? farAngle - startAngle : startAngle - farAngle;
        along = std::fmod(along, kTwoPi);
        if (along < 0.0)
            along += kTwoPi;
        if (along * radius <= track.length)
            least = std::min(least, direction.dot(centre - radius * unit));
    }
    return least;
}

std::vector<ImplementPose> trailedImplementTrack(const Machine &machine, const std::vector<PathPiece> &pieces)
{
    if (machine.hitch != Hitch::Trailed || machine.kinematicLength <= 0.0)
        return {};
    // implementTrack's own sampling: at most a tenth of l_a apart where the implement
    // swings, only the ends of straights it runs aligned on (a straight's corners are
    // nearest to a line at an end).
    return implementTrack(pieces, machine, 0.0);
}

BoundaryClearance boundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                    const std::vector<PathPiece> &pieces)
{
    return boundaryClearance(boundary, machine, pieces, trailedImplementTrack(machine, pieces));
}

BoundaryClearance boundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                    const std::vector<PathPiece> &pieces, const std::vector<ImplementPose> &trailedTrack)
{
    BoundaryClearance best = rigidBoundaryClearance(boundary, machine, pieces);
    if (boundary.empty())
        return best;
    const MachineShape shape = machineShape(machine);
    // Between samples a trailed implement's corners are taken to move straight, and a
    // straight is nearest to a line at one of its ends: the samples are the test.
    double implementReach = 0.0;
    for (const Vec2 &p : shape.implement.corners())
        implementReach = std::max(implementReach, p.norm());
    for (const ImplementPose &sample : trailedTrack) {
        if (boundary.insideMargin(sample.centre) - implementReach >= best.clearance)
            continue; // no corner of it can be nearer than the nearest found
        for (const Vec2 &corner : placedCorners(shape.implement, sample.centre, sample.heading)) {
            PathPiece point;
            point.start = corner;
            keepNearest(best, trackClearance(boundary, point), sample.piece, BoundaryClearance::Part::Implement);
        }
    }
    return best;
}

BoundaryClearance rigidBoundaryClearance(const ConvexPolygon &boundary, const Machine &machine,
                                         const std::vector<PathPiece> &pieces)
{
    BoundaryClearance best;
    if (boundary.empty())
        return best;
    const MachineShape shape = machineShape(machine);
    const std::array<Vec2, 4> tractor = shape.tractor.corners();
    const std::array<Vec2, 4> implement = shape.implement.corners();
    const double reach = shape.reach();
    // Every piece's lower bound on the clearance of the outline over it: its points lie
    // within `reach` of the reference point, a straight's are no nearer than its ends, an
    // arc's no farther from its chord than its sagitta (within its diameter of the start
    // past a half turn). Pieces in the order of that bound, until it exceeds the nearest found.
    std::vector<std::pair<double, std::size_t>> order;
    order.reserve(pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        const PathPiece &piece = pieces[i];
        const double startMargin = boundary.insideMargin(piece.start);
        double lowerBound = std::min(startMargin, boundary.insideMargin(piece.end())) - reach;
        if (piece.isArc()) {
            const double radius = 1.0 / std::abs(piece.curvature);
            const double turn = std::abs(piece.sweep());
            lowerBound = turn <= kPi ? lowerBound - radius * (1.0 - std::cos(0.5 * turn))
                                     : startMargin - reach - 2.0 * radius;
        }
        order.emplace_back(lowerBound, i);
    }
    std::sort(order.begin(), order.end());
    for (const auto &[lowerBound, i] : order) {
        if (best.piece >= 0 && lowerBound > best.clearance + 1e-9)
            break;
        for (const Vec2 &corner : tractor)
            keepNearest(best, trackClearance(boundary, bodyPointTrack(pieces[i], corner)), int(i),
                        BoundaryClearance::Part::Tractor);
        if (!shape.trailed)
            for (const Vec2 &corner : implement)
                keepNearest(best, trackClearance(boundary, bodyPointTrack(pieces[i], corner)), int(i),
                            BoundaryClearance::Part::Implement);
    }
    return best;
}

namespace {

namespace bgi = boost::geometry::index;
using RingPoint = boost::geometry::model::d2::point_xy<double>;
using RingBox = boost::geometry::model::box<RingPoint>;
using RingEdge = std::pair<RingBox, std::pair<std::size_t, std::size_t>>; // box, (ring, edge)

// A track's chords: a straight is one, an arc as many as keep them within kChordError of it.
std::vector<std::pair<Vec2, Vec2>> chordsOf(const PathPiece &track)
{
    constexpr double kChordError = 0.01; // [m]
    if (!track.isArc() || track.length <= 0.0)
        return {{track.start, track.end()}};
    const double radius = 1.0 / std::abs(track.curvature);
    // The sagitta of a chord spanning angle a is r (1 - cos(a/2)).
    const double step = 2.0 * std::acos(std::max(0.0, 1.0 - kChordError / radius));
    const int count = std::clamp(int(std::ceil(std::abs(track.sweep()) / std::max(step, 1e-3))), 1, 720);
    std::vector<std::pair<Vec2, Vec2>> chords;
    Vec2 previous = track.start;
    for (int k = 1; k <= count; ++k) {
        const Vec2 next = track.pointAt(track.length * k / count);
        chords.emplace_back(previous, next);
        previous = next;
    }
    return chords;
}

double segmentPointDistance(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 ab = b - a;
    const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
    return (p - (a + t * ab)).norm();
}

bool segmentsCross(const Vec2 &a, const Vec2 &b, const Vec2 &c, const Vec2 &d)
{
    const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
    return ((d1 > 0.0) != (d2 > 0.0)) && ((d3 > 0.0) != (d4 > 0.0)) && d1 != 0.0 && d2 != 0.0;
}

} // namespace

// The rings' edges in an R-tree, built once per RingsClearance.
struct RingsClearance::Index {
    bgi::rtree<RingEdge, bgi::rstar<16>> tree;
};

RingsClearance::RingsClearance(std::vector<KeptRing> rings, const Machine &machine)
    : rings_(std::move(rings)), machine_(machine), shape_(machineShape(machine)), index_(std::make_unique<Index>())
{
    std::vector<RingEdge> edges;
    for (std::size_t r = 0; r < rings_.size(); ++r) {
        const std::vector<Vec2> &ring = rings_[r].ring;
        widestMargin_ = std::max(widestMargin_, rings_[r].margin);
        for (std::size_t i = 0; i < ring.size(); ++i) {
            const Vec2 &a = ring[i];
            const Vec2 &b = ring[(i + 1) % ring.size()];
            edges.emplace_back(RingBox {RingPoint {std::min(a.x(), b.x()), std::min(a.y(), b.y())},
                                        RingPoint {std::max(a.x(), b.x()), std::max(a.y(), b.y())}},
                               std::pair {r, i});
        }
    }
    index_->tree = bgi::rtree<RingEdge, bgi::rstar<16>>(edges.begin(), edges.end());
}

RingsClearance::~RingsClearance() = default;

BoundaryClearance RingsClearance::operator()(const std::vector<PathPiece> &pieces, bool trailedTrack) const
{
    BoundaryClearance best;
    if (index_->tree.empty() || pieces.empty())
        return best;
    const MachineShape &shape = shape_;
    const std::vector<KeptRing> &rings = rings_;
    // The reach of concern: the outline nearer a ring than this is measured. It is wide enough
    // to hold the machine's own reach past its path and every margin.
    const double concern = shape.reach() + widestMargin_ + 1.0; // [m]
    // The edges near the piece being measured (queried once per piece), and per ring the
    // least distance of a chord from them and whether it crosses one.
    std::vector<RingEdge> near;
    struct RingMeasure {
        std::size_t ring;
        double distance;
        bool crosses;
    };
    std::vector<RingMeasure> byRing;
    const auto measure = [&](const Vec2 &a, const Vec2 &b, int piece, BoundaryClearance::Part part) {
        const Vec2 low = a.cwiseMin(b) - Vec2(concern, concern);
        const Vec2 high = a.cwiseMax(b) + Vec2(concern, concern);
        byRing.clear();
        for (const RingEdge &edge : near) {
            const RingBox &box = edge.first;
            if (box.min_corner().x() > high.x() || box.max_corner().x() < low.x() || box.min_corner().y() > high.y()
                || box.max_corner().y() < low.y())
                continue;
            const std::vector<Vec2> &ring = rings[edge.second.first].ring;
            const Vec2 &c = ring[edge.second.second];
            const Vec2 &d = ring[(edge.second.second + 1) % ring.size()];
            auto found = std::find_if(byRing.begin(), byRing.end(), [&](const RingMeasure &m) { return m.ring == edge.second.first; });
            if (found == byRing.end()) {
                byRing.push_back(RingMeasure {edge.second.first, std::numeric_limits<double>::infinity(), false});
                found = byRing.end() - 1;
            }
            found->crosses = found->crosses || segmentsCross(a, b, c, d);
            found->distance = std::min({found->distance, segmentPointDistance(a, c, d), segmentPointDistance(b, c, d),
                                        segmentPointDistance(c, a, b), segmentPointDistance(d, a, b)});
        }
        for (const RingMeasure &entry : byRing) {
            const KeptRing &kept = rings[entry.ring];
            const double distance = entry.crosses ? 0.0 : entry.distance;
            const bool onKeptSide = entry.crosses || insideRing(kept.ring, 0.5 * (a + b)) == kept.keepInside;
            const double clearance = (onKeptSide ? distance : -distance) - kept.margin;
            keepNearest(best, TrackClearance {clearance, a}, piece, part);
        }
    };
    const auto queryNear = [&](const Vec2 &low, const Vec2 &high) {
        near.clear();
        index_->tree.query(bgi::intersects(RingBox {RingPoint {low.x() - concern, low.y() - concern},
                                                    RingPoint {high.x() + concern, high.y() + concern}}),
                           std::back_inserter(near));
    };
    const double reach = shape.reach();
    for (std::size_t i = 0; i < pieces.size(); ++i) {
        // The piece's reference points lie in this box (an arc within its circle's), the
        // outline within its reach of them.
        const PathPiece &piece = pieces[i];
        Vec2 low = piece.start.cwiseMin(piece.end());
        Vec2 high = piece.start.cwiseMax(piece.end());
        if (piece.isArc()) {
            const double radius = 1.0 / std::abs(piece.curvature);
            const Vec2 centre = piece.start + leftNormal(unitVector(piece.motionHeading())) / piece.curvature;
            low = low.cwiseMin(centre - Vec2(radius, radius));
            high = high.cwiseMax(centre + Vec2(radius, radius));
        }
        queryNear(low - Vec2(reach, reach), high + Vec2(reach, reach));
        if (near.empty())
            continue;
        for (const Vec2 &corner : shape.tractor.corners())
            for (const auto &[from, to] : chordsOf(bodyPointTrack(piece, corner)))
                measure(from, to, int(i), BoundaryClearance::Part::Tractor);
        if (!shape.trailed)
            for (const Vec2 &corner : shape.implement.corners())
                for (const auto &[from, to] : chordsOf(bodyPointTrack(piece, corner)))
                    measure(from, to, int(i), BoundaryClearance::Part::Implement);
    }
    if (shape.trailed && trailedTrack) {
        for (const ImplementPose &sample : trailedImplementTrack(machine_, pieces))
            for (const Vec2 &corner : placedCorners(shape.implement, sample.centre, sample.heading)) {
                queryNear(corner, corner);
                measure(corner, corner, sample.piece, BoundaryClearance::Part::Implement);
            }
    }
    return best;
}

BoundaryClearance ringsClearance(const std::vector<KeptRing> &rings, const Machine &machine,
                                 const std::vector<PathPiece> &pieces, bool trailedTrack)
{
    return RingsClearance(rings, machine)(pieces, trailedTrack);
}

SweptEnvelope sweptEnvelope(const Machine &machine, const std::vector<PathPiece> &pieces)
{
    SweptEnvelope envelope;
    const MachineShape shape = machineShape(machine);
    auto hullOf = [](const std::array<Vec2, 4> &a, const std::array<Vec2, 4> &b) {
        std::vector<Vec2> points(a.begin(), a.end());
        points.insert(points.end(), b.begin(), b.end());
        return convexHull(std::move(points));
    };
    for (const PathPiece &piece : pieces) {
        if (piece.length <= 0.0)
            continue;
        // A straight is one translation (the hull of its two ends is exact); an arc is cut
        // so that the hulls follow its curve.
        int steps = 1;
        if (piece.isArc())
            steps = std::max(1, int(std::ceil(std::max(std::abs(piece.sweep()) / kEnvelopeAngleStep,
                                                       piece.length / kEnvelopeStep))));
        MachineOutline previous = machineOutline(shape, piece.start, piece.heading);
        for (int j = 1; j <= steps; ++j) {
            const double s = piece.length * double(j) / double(steps);
            const MachineOutline next = machineOutline(shape, piece.pointAt(s), piece.headingAt(s));
            envelope.tractor.push_back(hullOf(previous.tractor, next.tractor));
            if (!shape.trailed)
                envelope.implement.push_back(hullOf(previous.implement, next.implement));
            previous = next;
        }
    }
    const std::vector<ImplementPose> samples = trailedImplementTrack(machine, pieces);
    for (std::size_t i = 1; i < samples.size(); ++i)
        envelope.implement.push_back(
            hullOf(placedCorners(shape.implement, samples[i - 1].centre, samples[i - 1].heading),
                   placedCorners(shape.implement, samples[i].centre, samples[i].heading)));
    return envelope;
}

} // namespace furrow
