// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/plan_drawing.h"

#include "stats/envelope.h"

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// Pieces closer than this to where the stroke's last piece ended continue it (one polyline
// with proper joins); farther ones start a new subpath. [m]
constexpr double kJoinTolerance = 1e-6;
// An arc flatter than this sweep, or of a larger radius, is drawn as its chord: a circle's
// box that large would lose the arc in rounding, and the chord is within 1e-4 m of it. [rad], [m]
constexpr double kSmallestSweep = 1e-9;
constexpr double kLargestArcRadius = 1e6;
// Chords of one arc at most (a full circle of 1 km radius within 1 cm needs ~700).
constexpr int kMaximumChords = 1024;

bool isFinite(const Vec2 &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

} // namespace

void PlanDrawing::addPiece(QPainterPath &path, const PathPiece &piece)
{
    const QPointF start = toQPointF(piece.start);
    const QPointF end = toQPointF(piece.end());
    if (path.elementCount() == 0 || std::hypot(path.currentPosition().x() - start.x(),
                                               path.currentPosition().y() - start.y()) > kJoinTolerance)
        path.moveTo(start);
    const double sweep = piece.sweep();
    if (!piece.isArc() || std::abs(sweep) < kSmallestSweep || 1.0 / std::abs(piece.curvature) > kLargestArcRadius) {
        path.lineTo(end);
        return;
    }
    // The centre lies 1/curvature to the left of the direction of motion (right when the
    // curvature is negative); the arc sweeps curvature * length counter-clockwise.
    const double radius = 1.0 / std::abs(piece.curvature);
    const Vec2 centre = piece.start + leftNormal(unitVector(piece.motionHeading())) / piece.curvature;
    const double startAngle = std::atan2(piece.start.y() - centre.y(), piece.start.x() - centre.x());
    const QRectF circle(centre.x() - radius, centre.y() - radius, 2.0 * radius, 2.0 * radius);
    // QPainterPath measures angles for a y-down plane (a point at angle a is at
    // (cx + r cos a, cy - r sin a)); in the field's y-up plane that is the angle -a.
    path.arcTo(circle, -degrees(startAngle), -degrees(sweep));
}

namespace {

// The piece as chords within kChordTolerance of it.
void addChords(QList<QLineF> &lines, const PathPiece &piece)
{
    const double radius = piece.isArc() ? 1.0 / std::abs(piece.curvature) : 0.0;
    int count = 1;
    if (piece.isArc() && radius > PlanDrawing::kChordTolerance) {
        // A chord of angle a strays r (1 - cos(a/2)) from its arc.
        const double step = 2.0 * std::acos(1.0 - PlanDrawing::kChordTolerance / radius);
        count = std::clamp(int(std::ceil(std::abs(piece.sweep()) / step)), 1, kMaximumChords);
    }
    QPointF from = toQPointF(piece.start);
    for (int i = 1; i <= count; ++i) {
        const QPointF to = toQPointF(piece.pointAt(piece.length * double(i) / double(count)));
        lines << QLineF(from, to);
        from = to;
    }
}

} // namespace

bool PlanDrawing::isDrawable(const PathPiece &piece)
{
    return isFinite(piece.start) && std::isfinite(piece.heading) && std::isfinite(piece.length)
        && std::isfinite(piece.curvature) && piece.length > 0.0;
}

PlanDrawing::Stroke PlanDrawing::strokeOf(const PathPiece &piece)
{
    const bool reverse = piece.gear == Gear::Reverse;
    switch (piece.kind) {
    case PieceKind::Work:
        return reverse ? Stroke::WorkReverse : Stroke::WorkForward;
    case PieceKind::Turn:
        return reverse ? Stroke::TurnReverse : Stroke::TurnForward;
    case PieceKind::Transit:
        return Stroke::Transit;
    }
    return Stroke::Transit;
}

PlanDrawing::PlanDrawing(const Plan &plan)
{
    for (std::size_t i = 0; i < plan.pieces.size(); ++i) {
        const PathPiece &piece = plan.pieces[i];
        if (!isDrawable(piece))
            continue;
        const Stroke stroke = strokeOf(piece);
        addPiece(strokes_[std::size_t(stroke)], piece);
        if (stroke == Stroke::WorkForward || stroke == Stroke::TurnForward)
            addChords(lines_[std::size_t(stroke)], piece);
        drawnPieces_.push_back(int(i));
        ++pieceCount_;
    }
    for (const QPainterPath &path : strokes_)
        if (!path.isEmpty())
            pathBounds_ = pathBounds_.isNull() ? path.boundingRect() : pathBounds_.united(path.boundingRect());

    unworked_.setFillRule(Qt::WindingFill);
    for (const UnworkedArea &area : plan.unworked) {
        QPolygonF polygon;
        for (const Vec2 &p : area.polygon)
            if (isFinite(p))
                polygon << toQPointF(p);
        if (polygon.size() >= 3) {
            unworked_.addPolygon(polygon);
            unworked_.closeSubpath();
        }
    }

    cellCount_ = int(plan.cells.size());
    for (const PlanCell &cell : plan.cells) {
        QPolygonF polygon;
        for (const Vec2 &p : cell.polygon)
            if (isFinite(p))
                polygon << toQPointF(p);
        if (polygon.size() >= 3) {
            cellOutlines_.addPolygon(polygon);
            cellOutlines_.closeSubpath();
        }
    }
}

QPainterPath PlanDrawing::envelopePath(const Plan &plan)
{
    QPainterPath path;
    path.setFillRule(Qt::WindingFill);
    const SweptEnvelope envelope = sweptEnvelope(plan.machine, plan.pieces);
    for (const auto *polygons : {&envelope.implement, &envelope.tractor})
        for (const std::vector<Vec2> &polygon : *polygons) {
            // Every hull is counter-clockwise: windings add up and never cancel.
            QPolygonF points;
            for (const Vec2 &p : polygon)
                if (std::isfinite(p.x()) && std::isfinite(p.y()))
                    points << QPointF(p.x(), p.y());
            if (points.size() < 3)
                continue;
            path.addPolygon(points);
            path.closeSubpath();
        }
    return path;
}

} // namespace furrow
