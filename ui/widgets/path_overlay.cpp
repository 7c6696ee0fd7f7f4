// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/path_overlay.h"

#include "geometry/piece_distance.h"
#include "stats/envelope.h"
#include "text/problem_text.h"
#include "widgets/plan_drawing.h"
#include "widgets/statistics_panel.h"

#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <limits>

namespace furrow {

namespace {

// A working piece drives a pass when its middle lies on the pass's line within this. [m]
constexpr double kOnPassTolerance = 1e-3;
// Where along a pass its number sits: near the start, so that neighbouring passes, driven
// the other way, have theirs at the other end. [fraction of the pass]
constexpr double kNumberPosition = 0.1;
constexpr double kLabelPadding = 2.0;     // [px]
constexpr double kArrowHalfWidth = 0.45;  // of the arrow's length
constexpr double kArrowSpacingShare = 0.8; // an arrow at most this share of the pass spacing
constexpr int kHighlightAlpha = 150;
constexpr int kFootprintAlpha = 110;
// The cells of a plan on cells: a thin dash-dotted outline (the boundary is solid and thicker,
// the obstacles' margins dashed), a badge with the driving order, a grey tint over a cell
// not planned.
constexpr double kCellOutlineWidth = 1.2; // [px]
constexpr double kBadgePadding = 4.0;     // [px] around a badge's number
constexpr double kBadgeOutlineWidth = 1.5; // [px]
constexpr int kUnplannedTintAlpha = 70;
// A transit piece shorter than this many arrow lengths on screen gets no arrow of its own.
constexpr double kTransitArrowRoom = 2.0;

// Fixed "paper" colours, as FieldStyle's: a warm yellow that no stroke of the path uses,
// and a tractor red.
QColor highlightColour() { return {0xf2, 0xc1, 0x1d}; }
QColor tractorColour() { return {0xc0, 0x39, 0x2b}; }

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

double pointToLine(const Vec2 &p, const Vec2 &a, const Vec2 &b)
{
    const Vec2 d = b - a;
    const double length = d.norm();
    return length > 0.0 ? std::abs(cross(d, p - a)) / length : (p - a).norm();
}

QPolygonF onScreen(const std::vector<Vec2> &points, const ViewTransform &view)
{
    QPolygonF polygon;
    for (const Vec2 &p : points)
        polygon << view.toScreen(toQPointF(p));
    return polygon;
}

bool isFinite(const Vec2 &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

// An arrowhead of `size` pixels with its tip `size / 2` ahead of `middle` along `u` (a unit
// vector), as the passes' arrows are drawn.
QPolygonF arrowHead(const QPointF &middle, const QPointF &u, double size)
{
    const QPointF side(-u.y(), u.x());
    const QPointF tip = middle + u * (size / 2.0);
    return {tip, tip - u * size + side * (size * kArrowHalfWidth), tip - u * size - side * (size * kArrowHalfWidth)};
}

// The cell (into Plan::cells) whose transit from the previous cell holds a piece, or -1.
int transitCellOf(const Plan &plan, int piece)
{
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        if (piece >= cell.transitFirstPiece && piece < cell.transitFirstPiece + cell.transitPieceCount)
            return int(c);
    }
    return -1;
}

// The cells' outlines and the tint of those not planned, under the path's marks.
void paintCellOutlines(QPainter &painter, const Plan &plan, const ViewTransform &view, PathPicture &picture)
{
    const QPen outline(PathOverlay::cellColour(), kCellOutlineWidth, Qt::DashDotLine);
    QColor tint(Qt::darkGray);
    tint.setAlpha(kUnplannedTintAlpha);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        QPolygonF polygon;
        for (const Vec2 &p : cell.polygon)
            if (isFinite(p))
                polygon << view.toScreen(toQPointF(p));
        picture.cellOutlines << polygon;
        if (polygon.size() < 3)
            continue;
        const bool planned = cell.order >= 0;
        painter.setPen(outline);
        painter.setBrush(planned ? QBrush(Qt::NoBrush) : QBrush(tint));
        painter.drawPolygon(polygon);
        if (!planned)
            picture.unplannedCells << int(c);
    }
}

// An arrow on every transit piece long enough on screen, in the transits' colour, pointing
// the way it is driven.
void paintTransitArrows(QPainter &painter, const Plan &plan, const FieldStyle &style, const ViewTransform &view,
                        const QRectF &visible, PathPicture &picture)
{
    painter.setPen(QPen(style.transit.darker(130), 1.0));
    painter.setBrush(style.transit);
    for (const PlanCell &cell : plan.cells)
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i) {
            if (i < 0 || std::size_t(i) >= plan.pieces.size() || !PlanDrawing::isDrawable(plan.pieces[std::size_t(i)]))
                continue;
            const PathPiece &piece = plan.pieces[std::size_t(i)];
            if (piece.length * view.scale() < kTransitArrowRoom * PathOverlay::kArrowSize)
                continue;
            const QPointF middle = view.toScreen(toQPointF(piece.pointAt(piece.length / 2.0)));
            if (!visible.contains(middle))
                continue;
            // The direction of travel on screen: the motion heading mapped through the view
            // (its y axis flipped), from two points a centimetre apart.
            const double heading = piece.headingAt(piece.length / 2.0) + (piece.gear == Gear::Reverse ? kPi : 0.0);
            const Vec2 ahead = piece.pointAt(piece.length / 2.0) + unitVector(heading) * 0.01;
            const QPointF d = view.toScreen(toQPointF(ahead)) - middle;
            const double length = std::hypot(d.x(), d.y());
            if (!(length > 0.0))
                continue;
            const QPolygonF arrow = arrowHead(middle, d / length, PathOverlay::kArrowSize);
            painter.drawPolygon(arrow);
            picture.transitArrowPieces << i;
            picture.transitArrows << arrow;
        }
}

// Each cell's badge at its centroid: its 1-based place in the driving order, "—" for a cell
// not planned.
void paintCellBadges(QPainter &painter, const Plan &plan, const FieldStyle &style, const ViewTransform &view,
                     const QRectF &viewport, PathPicture &picture)
{
    const QLocale locale;
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QFontMetricsF metrics(font);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        const Vec2 anchor = PathOverlay::cellAnchor(cell);
        if (!isFinite(anchor))
            continue;
        const QPointF at = view.toScreen(toQPointF(anchor));
        if (!viewport.contains(at))
            continue;
        const bool planned = cell.order >= 0;
        const QString text = planned ? locale.toString(cell.order + 1) : PathOverlay::tr("—", "a cell not planned");
        const double height = metrics.height() + kBadgePadding;
        QRectF box(QPointF(), QSizeF(std::max(height, metrics.horizontalAdvance(text) + 2 * kBadgePadding), height));
        box.moveCenter(at);
        painter.setPen(QPen(planned ? PathOverlay::cellColour().darker(130) : style.mutedText, kBadgeOutlineWidth));
        painter.setBrush(planned ? PathOverlay::cellColour() : QColor(Qt::white));
        painter.drawRoundedRect(box, height / 2.0, height / 2.0);
        painter.setPen(planned ? QColor(Qt::white) : style.mutedText);
        painter.drawText(box, Qt::AlignCenter, text);
        picture.badgeCells << int(c);
        picture.badgeTexts << text;
        picture.badgeBoxes << box;
    }
}

} // namespace

QColor PathOverlay::cellColour() { return {0x00, 0x7c, 0x89}; }

Vec2 PathOverlay::cellAnchor(const PlanCell &cell)
{
    // The area centroid (the shoelace formula's first moments).
    const std::size_t n = cell.polygon.size();
    if (n == 0)
        return {std::nan(""), std::nan("")};
    double twiceArea = 0.0;
    Vec2 moment(0.0, 0.0);
    Vec2 mean(0.0, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = cell.polygon[i];
        const Vec2 &b = cell.polygon[(i + 1) % n];
        const double w = cross(a, b);
        twiceArea += w;
        moment += (a + b) * w;
        mean += a / double(n);
    }
    // Below this share of the corners' spread squared the polygon is taken as degenerate.
    constexpr double kDegenerateArea = 1e-9;
    const Vec2 first = cell.polygon.front();
    double spread = 0.0;
    for (const Vec2 &p : cell.polygon)
        spread = std::max(spread, (p - first).squaredNorm());
    if (std::abs(twiceArea) <= kDegenerateArea * spread || !(std::abs(twiceArea) > 0.0))
        return mean;
    return moment / (3.0 * twiceArea);
}

int PathOverlay::cellAt(const Vec2 &metres) const
{
    if (!plan_)
        return -1;
    for (std::size_t c = 0; c < plan_->cells.size(); ++c) {
        QPolygonF polygon;
        for (const Vec2 &p : plan_->cells[c].polygon)
            polygon << toQPointF(p);
        if (polygon.size() >= 3 && polygon.containsPoint(toQPointF(metres), Qt::OddEvenFill))
            return int(c);
    }
    return -1;
}

QString PathOverlay::cellToolTip(int index) const
{
    if (!plan_ || index < 0 || std::size_t(index) >= plan_->cells.size())
        return QString();
    const QLocale locale;
    const PlanCell &cell = plan_->cells[std::size_t(index)];
    if (cell.order < 0) {
        // Core says why in its warning on this cell.
        const auto warning = std::find_if(plan_->warnings.begin(), plan_->warnings.end(), [index](const Problem &p) {
            return p.code == ProblemCode::PlanCellNotPlanned && p.index == index;
        });
        const QString why = warning != plan_->warnings.end()
            ? ProblemText::message(*warning)
            : StatisticsPanel::unworkedReasonExplanation(UnworkedArea::Reason::CellNotPlanned);
        return tr("Cell not planned\n%1").arg(why);
    }
    const int planned = int(std::count_if(plan_->cells.begin(), plan_->cells.end(),
                                          [](const PlanCell &c) { return c.order >= 0; }));
    QStringList lines;
    lines << tr("Cell %1 of %2 in the driving order").arg(locale.toString(cell.order + 1), locale.toString(planned));
    lines << (cell.method == Method::Return ? tr("Return plowing, headland %1")
                                            : tr("Continuous plowing, band of loops %1"))
                 .arg(StatisticsPanel::lengthText(cell.headlandWidth, locale));
    lines << tr("%1, %2, %3", "a cell's passes, turns and loops")
                 .arg(tr("%n pass(es)", nullptr, cell.passCount), tr("%n turn(s)", nullptr, cell.turnCount),
                      tr("%n loop(s)", nullptr, cell.loopCount));
    return lines.join(QLatin1Char('\n'));
}

QString PathOverlay::toolTipAt(const Vec2 &metres, double tolerance) const
{
    const QString piece = toolTip(pieceAt(metres, tolerance));
    if (!piece.isEmpty() || !cells_)
        return piece;
    return cellToolTip(cellAt(metres));
}

void PathOverlay::setPlan(std::shared_ptr<const Plan> plan)
{
    plan_ = std::move(plan);
    timeline_ = plan_ ? Timeline(plan_->pieces, plan_->machine) : Timeline();
    implementTrack_.clear();
    pieceStart_.clear();
    if (plan_ && plan_->machine.hitch == Hitch::Trailed) {
        // Samples as coverage takes them: dense where the implement swings, sparse once it
        // runs straight behind, where the interpolation is exact.
        implementTrack_ = implementTrack(plan_->pieces, plan_->machine, 0.0);
        double s = 0.0;
        for (const PathPiece &piece : plan_->pieces) {
            pieceStart_.push_back(s);
            s += piece.length;
        }
    }
    passOfPiece_.assign(plan_ ? plan_->pieces.size() : 0, -1);
    if (plan_) {
        // The planner numbers a working piece's group by its pass (or its loop): a piece is
        // the pass's when it lies on the pass's line.
        for (std::size_t i = 0; i < plan_->pieces.size(); ++i) {
            const PathPiece &piece = plan_->pieces[i];
            if (piece.kind != PieceKind::Work || piece.isArc() || piece.group < 0
                || std::size_t(piece.group) >= plan_->passes.size())
                continue;
            const PlanPass &pass = plan_->passes[std::size_t(piece.group)];
            if (pointToLine(piece.pointAt(piece.length / 2.0), pass.start, pass.end) <= kOnPassTolerance)
                passOfPiece_[i] = piece.group;
        }
    }
    setHighlight({});
}

bool PathOverlay::setHighlight(PlanHighlight highlight)
{
    const bool known = plan_
        && ((highlight.kind == PlanHighlight::Kind::Turn && highlight.index >= 0
             && std::size_t(highlight.index) < plan_->turns.size())
            || (highlight.kind == PlanHighlight::Kind::Pass && highlight.index >= 0
                && std::size_t(highlight.index) < plan_->passes.size()));
    highlight_ = known ? highlight : PlanHighlight {};
    highlightPieces_ = piecesOf(highlight_);
    highlightPath_ = QPainterPath();
    for (const int i : highlightPieces_)
        PlanDrawing::addPiece(highlightPath_, plan_->pieces[std::size_t(i)]);
    return known || highlight.kind == PlanHighlight::Kind::None;
}

std::vector<int> PathOverlay::piecesOf(PlanHighlight highlight) const
{
    std::vector<int> pieces;
    if (!plan_ || highlight.index < 0)
        return pieces;
    if (highlight.kind == PlanHighlight::Kind::Turn && std::size_t(highlight.index) < plan_->turns.size()) {
        const PlanTurn &turn = plan_->turns[std::size_t(highlight.index)];
        for (int i = turn.firstPiece; i < turn.firstPiece + turn.pieceCount; ++i)
            if (i >= 0 && std::size_t(i) < plan_->pieces.size() && PlanDrawing::isDrawable(plan_->pieces[std::size_t(i)]))
                pieces.push_back(i);
    } else if (highlight.kind == PlanHighlight::Kind::Pass) {
        for (std::size_t i = 0; i < passOfPiece_.size(); ++i)
            if (passOfPiece_[i] == highlight.index && PlanDrawing::isDrawable(plan_->pieces[i]))
                pieces.push_back(int(i));
    }
    return pieces;
}

int PathOverlay::passOfPiece(int piece) const
{
    return piece >= 0 && std::size_t(piece) < passOfPiece_.size() ? passOfPiece_[std::size_t(piece)] : -1;
}

PathPicture PathOverlay::paint(QPainter &painter, const FieldStyle &style, bool outOfDate, const ViewTransform &view,
                               const QRectF &viewport) const
{
    PathPicture picture;
    if (!plan_)
        return picture;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setClipRect(viewport);
    if (outOfDate)
        painter.setOpacity(style.outOfDateOpacity);
    const bool cells = cells_ && !plan_->cells.empty();
    if (cells)
        paintCellOutlines(painter, *plan_, view, picture);

    if (!highlightPath_.isEmpty()) {
        QColor glow = highlightColour();
        glow.setAlpha(kHighlightAlpha);
        QPen pen(glow, kHighlightWidth);
        pen.setCosmetic(true);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        painter.save();
        painter.setTransform(view.toQTransform(), true);
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(highlightPath_);
        painter.restore();
        picture.highlightedPieces = QList<int>(highlightPieces_.begin(), highlightPieces_.end());
        picture.highlightBounds = view.toScreen(highlightPath_.boundingRect())
                                      .adjusted(-kHighlightWidth / 2, -kHighlightWidth / 2, kHighlightWidth / 2,
                                                kHighlightWidth / 2);
    }

    const QRectF visible = viewport.adjusted(-kArrowSize, -kArrowSize, kArrowSize, kArrowSize);
    if (arrows_) {
        // As large as fits between neighbouring passes, so that arrows never run together.
        const double size = std::min(kArrowSize, kArrowSpacingShare * plan_->machine.passSpacing * view.scale());
        if (size >= kSmallestArrow) {
            painter.setPen(QPen(style.work.darker(140), 1.0));
            painter.setBrush(style.work);
            for (std::size_t p = 0; p < plan_->passes.size(); ++p) {
                const PlanPass &pass = plan_->passes[p];
                const QPointF a = view.toScreen(toQPointF(pass.start));
                const QPointF b = view.toScreen(toQPointF(pass.end));
                const QPointF d = b - a;
                const double length = std::hypot(d.x(), d.y());
                const QPointF middle = (a + b) / 2.0;
                if (length <= 0.0 || !visible.contains(middle))
                    continue;
                const QPointF u = d / length;
                const QPointF side(-u.y(), u.x());
                const QPointF tip = middle + u * (size / 2.0);
                const QPolygonF arrow {tip, tip - u * size + side * (size * kArrowHalfWidth),
                                       tip - u * size - side * (size * kArrowHalfWidth)};
                painter.drawPolygon(arrow);
                picture.arrowPasses << int(p);
                picture.arrows << arrow;
            }
        }
    }

    if (passNumbers_) {
        const QLocale locale;
        const QFontMetricsF metrics(painter.font());
        QList<QRectF> taken;
        QColor back(Qt::white);
        back.setAlpha(230);
        for (std::size_t p = 0; p < plan_->passes.size(); ++p) {
            const PlanPass &pass = plan_->passes[p];
            const QPointF at = view.toScreen(toQPointF(pass.start + (pass.end - pass.start) * kNumberPosition));
            if (!viewport.contains(at))
                continue;
            const QString text = locale.toString(qlonglong(p) + 1);
            QRectF box(QPointF(), QSizeF(metrics.horizontalAdvance(text) + 2 * kLabelPadding, metrics.height()));
            box.moveCenter(at);
            if (std::any_of(taken.begin(), taken.end(), [&box](const QRectF &r) { return r.intersects(box); })) {
                ++picture.passNumbersHidden;
                continue;
            }
            taken << box;
            painter.setPen(QPen(style.work, 1.0));
            painter.setBrush(back);
            painter.drawRoundedRect(box, 2.0, 2.0);
            painter.setPen(style.text);
            painter.drawText(box, Qt::AlignCenter, text);
            picture.passNumbers << int(p) + 1;
            picture.passNumberBoxes << box;
        }
    }

    if (cells) {
        painter.save();
        paintTransitArrows(painter, *plan_, style, view, visible, picture);
        paintCellBadges(painter, *plan_, style, view, viewport, picture);
        painter.restore();
    }

    if (playbackTime_ && !timeline_.entries().empty()) {
        const Timeline::Pose pose = timeline_.poseAt(*playbackTime_);
        const auto [implementCentre, implementHeading] = implementAt(pose);
        const MachineOutline outline = machineOutline(plan_->machine, pose, implementCentre, implementHeading);
        picture.implement = onScreen(outline.implement, view);
        picture.tractor = onScreen(outline.tractor, view);
        picture.machineAt = view.toScreen(toQPointF(pose.position));
        painter.setOpacity(1.0);
        QColor footprint = style.work;
        footprint.setAlpha(kFootprintAlpha);
        painter.setPen(QPen(style.work.darker(150), 1.0));
        painter.setBrush(footprint);
        painter.drawPolygon(picture.implement);
        painter.setPen(QPen(style.node, 1.5));
        painter.setBrush(tractorColour());
        painter.drawPolygon(picture.tractor);
        picture.machineDrawn = true;
    }
    painter.restore();
    return picture;
}

PathOverlay::MachineOutline PathOverlay::machineOutline(const Machine &machine, const Timeline::Pose &pose)
{
    const double trail = machine.hitch == Hitch::Trailed ? machine.kinematicLength : 0.0;
    return machineOutline(machine, pose, pose.position - unitVector(pose.heading) * trail, pose.heading);
}

PathOverlay::MachineOutline PathOverlay::machineOutline(const Machine &machine, const Timeline::Pose &pose,
                                                        const Vec2 &implementCentre, double implementHeading)
{
    // Core's outline has no implement depth (the working width is a segment); the view draws
    // it kImplementDepth deep about its middle so that it shows.
    MachineShape shape = machineShape(machine);
    shape.implement.rear = -kImplementDepth / 2.0;
    shape.implement.front = kImplementDepth / 2.0;
    const furrow::MachineOutline outline = furrow::machineOutline(shape, pose.position, pose.heading, implementCentre,
                                                                  implementHeading);
    return {std::vector<Vec2>(outline.tractor.begin(), outline.tractor.end()),
            std::vector<Vec2>(outline.implement.begin(), outline.implement.end())};
}

std::pair<Vec2, double> PathOverlay::implementAt(const Timeline::Pose &pose) const
{
    if (!plan_ || implementTrack_.empty() || pose.piece < 0 || std::size_t(pose.piece) >= pieceStart_.size())
        return {pose.position, pose.heading};
    // The samples of this piece, in the order of their arc length.
    const double s = pieceStart_[std::size_t(pose.piece)] + pose.along;
    const auto before = [](const ImplementPose &sample, std::pair<int, double> key) {
        return sample.piece < key.first || (sample.piece == key.first && sample.s < key.second);
    };
    auto next = std::lower_bound(implementTrack_.begin(), implementTrack_.end(), std::pair {pose.piece, s}, before);
    if (next == implementTrack_.end())
        next = std::prev(implementTrack_.end());
    if (next == implementTrack_.begin() || next->piece != pose.piece || next->s <= s)
        return {next->centre, next->heading};
    const ImplementPose &a = *std::prev(next);
    const ImplementPose &b = *next;
    if (a.piece != pose.piece || b.s - a.s <= 0.0)
        return {b.centre, b.heading};
    const double t = std::clamp((s - a.s) / (b.s - a.s), 0.0, 1.0);
    return {a.centre + (b.centre - a.centre) * t, a.heading + wrapAngle(b.heading - a.heading) * t};
}

int PathOverlay::pieceAt(const Vec2 &metres, double tolerance) const
{
    if (!plan_)
        return -1;
    int best = -1;
    double nearest = tolerance;
    for (std::size_t i = 0; i < plan_->pieces.size(); ++i) {
        const PathPiece &piece = plan_->pieces[i];
        if (!PlanDrawing::isDrawable(piece))
            continue;
        const double distance = nearestOnPiece(piece, metres).distance;
        // Work wins a tie with the turn it touches: the pass is what people point at.
        if (distance < nearest || (best >= 0 && distance == nearest && piece.kind == PieceKind::Work)) {
            nearest = distance;
            best = int(i);
        }
    }
    return best;
}

QString PathOverlay::toolTip(int index) const
{
    if (!plan_ || index < 0 || std::size_t(index) >= plan_->pieces.size())
        return QString();
    const QLocale locale;
    const PathPiece &piece = plan_->pieces[std::size_t(index)];
    const Timeline::Entry &entry = timeline_.entries()[std::size_t(index)];
    QStringList lines;
    switch (piece.kind) {
    case PieceKind::Work: {
        const int pass = passOfPiece(index);
        if (pass >= 0)
            lines << tr("Working: %1").arg(StatisticsPanel::passTitle(*plan_, pass));
        else if (piece.group >= 0 && std::size_t(piece.group) < plan_->loops.size())
            lines << tr("Working: headland loop %1").arg(locale.toString(piece.group + 1));
        else
            lines << tr("Working");
        break;
    }
    case PieceKind::Turn:
        if (piece.group >= 0 && std::size_t(piece.group) < plan_->turns.size()) {
            const PlanTurn &turn = plan_->turns[std::size_t(piece.group)];
            lines << StatisticsPanel::turnTitle(*plan_, piece.group);
            lines << tr("Why: %1").arg(StatisticsPanel::turnReasonText(turn.reason));
            lines << tr("The whole turn: %1, %2 (with gear shifts)")
                         .arg(StatisticsPanel::lengthText(turn.length, locale),
                              StatisticsPanel::durationText(turn.time, locale));
        } else {
            lines << tr("Turning");
        }
        break;
    case PieceKind::Transit:
        if (const int cell = transitCellOf(*plan_, index); cell >= 0 && plan_->cells[std::size_t(cell)].order > 0)
            lines << tr("Transit from cell %1 to cell %2 in the driving order")
                         .arg(locale.toString(plan_->cells[std::size_t(cell)].order),
                              locale.toString(plan_->cells[std::size_t(cell)].order + 1));
        else
            lines << tr("Transit between parts of the field");
        break;
    }
    const QString shape = piece.isArc() ? tr("arc of radius %1").arg(StatisticsPanel::lengthText(
                                              1.0 / std::abs(piece.curvature), locale))
                                        : tr("straight");
    const QString gear = piece.gear == Gear::Reverse ? tr("reversing") : tr("forward");
    lines << tr("This piece: %1, %2, %3 long, %4 to drive")
                 .arg(shape, gear, StatisticsPanel::lengthText(piece.length, locale),
                      StatisticsPanel::durationText(entry.duration, locale));
    lines << tr("Driven from %1 to %2 after the start")
                 .arg(StatisticsPanel::durationText(entry.moveBegin(), locale),
                      StatisticsPanel::durationText(entry.end(), locale));
    return lines.join(QLatin1Char('\n'));
}

QString PathOverlay::activityText(double seconds) const
{
    if (!plan_ || timeline_.entries().empty())
        return tr("No plan");
    const Timeline::Pose pose = timeline_.poseAt(seconds);
    const PathPiece &piece = plan_->pieces[std::size_t(pose.piece)];
    if (pose.shifting)
        return piece.gear == Gear::Reverse ? tr("Shifting into reverse") : tr("Shifting into forward");
    const QLocale locale;
    QString what;
    switch (piece.kind) {
    case PieceKind::Work: {
        const int pass = passOfPiece(pose.piece);
        if (pass >= 0)
            what = tr("Working %1").arg(StatisticsPanel::passTitle(*plan_, pass));
        else if (piece.group >= 0 && std::size_t(piece.group) < plan_->loops.size())
            what = tr("Working headland loop %1").arg(locale.toString(piece.group + 1));
        else
            what = tr("Working");
        break;
    }
    case PieceKind::Turn:
        what = piece.group >= 0 && std::size_t(piece.group) < plan_->turns.size()
            ? StatisticsPanel::turnTitle(*plan_, piece.group)
            : tr("Turning");
        break;
    case PieceKind::Transit:
        if (const int cell = transitCellOf(*plan_, pose.piece); cell >= 0 && plan_->cells[std::size_t(cell)].order >= 0)
            what = tr("Moving to cell %1").arg(locale.toString(plan_->cells[std::size_t(cell)].order + 1));
        else
            what = tr("Moving to the next part of the field");
        break;
    }
    return piece.gear == Gear::Reverse ? tr("%1, reversing").arg(what) : what;
}

} // namespace furrow
