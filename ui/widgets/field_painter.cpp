// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/field_painter.h"

#include "geometry/decomposition.h"
#include "text/problem_text.h"
#include "widgets/display_units.h"
#include "widgets/path_overlay.h"

#include <QFontMetricsF>
#include <QLocale>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <utility>

namespace furrow {

namespace {

constexpr double kLegendSample = 24.0; // [px] length of a legend's line
constexpr double kLegendGap = 6.0;     // [px] between the line and its text

constexpr double kMetresPerKilometre = 1000.0;
// The scale bar is at most this long, and the grid lines at least this far apart. [px]
constexpr double kScaleBarMaximumLength = 160.0;
constexpr double kGridMinimumStep = 48.0;
constexpr double kScaleBarHeight = 6.0;  // [px]
constexpr double kLabelPadding = 3.0;    // [px] around a node number
constexpr double kLabelGap = 3.0;        // [px] between a node and its number
constexpr double kArrowLength = 12.0;    // [px] of the guiding edge's arrowhead
// Beyond this many pixels outside the picture, geometry is clipped before drawing, so that
// deep zoom never hands the rasteriser coordinates it cannot hold.
constexpr double kClipSlack = 256.0;
constexpr int kMaximumGridLines = 400;

bool isFinite(const Vec2 &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

double length(QPointF v) { return std::hypot(v.x(), v.y()); }

QPointF unit(QPointF v)
{
    const double l = length(v);
    return l > 0.0 ? v / l : QPointF();
}

// Twice the signed area of a polygon in whatever frame its points are in.
double twiceSignedArea(const QPolygonF &polygon)
{
    double sum = 0.0;
    for (qsizetype i = 0, n = polygon.size(); i < n; ++i) {
        const QPointF &a = polygon[i];
        const QPointF &b = polygon[(i + 1) % n];
        sum += a.x() * b.y() - b.x() * a.y();
    }
    return sum;
}

// The smallest 1, 2 or 5 x 10^k not shorter than `minimum`.
double niceAtLeast(double minimum)
{
    const double below = FieldPainter::niceLength(minimum);
    if (below >= minimum)
        return below;
    const double decade = std::pow(10.0, std::floor(std::log10(below) + 1e-9));
    const double leading = std::round(below / decade);
    return leading < 1.5 ? 2.0 * decade : leading < 3.5 ? 5.0 * decade : 10.0 * decade;
}

QPolygonF clippedToView(const QPolygonF &polygon, const QRectF &viewport)
{
    const QRectF limit = viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack);
    if (limit.contains(polygon.boundingRect()))
        return polygon;
    return polygon.intersected(QPolygonF(limit));
}

// Liang-Barsky: shortens the segment from-to to the part inside `box`; false if none is.
bool clipSegment(const QRectF &box, QPointF &from, QPointF &to)
{
    const QPointF d = to - from;
    double t0 = 0.0, t1 = 1.0;
    const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
    const double q[4] = {from.x() - box.left(), box.right() - from.x(), from.y() - box.top(), box.bottom() - from.y()};
    for (int i = 0; i < 4; ++i) {
        if (p[i] == 0.0) {
            if (q[i] < 0.0)
                return false;
            continue;
        }
        const double t = q[i] / p[i];
        if (p[i] < 0.0)
            t0 = std::max(t0, t);
        else
            t1 = std::min(t1, t);
        if (t0 > t1)
            return false;
    }
    const QPointF start = from;
    from = start + d * t0;
    to = start + d * t1;
    return true;
}

} // namespace

FieldPainter::FieldPainter(FieldStyle style) : style_(std::move(style)) {}

FieldPicture FieldPainter::paint(QPainter &painter, const Field &field, const ViewTransform &view,
                                 const QRectF &viewport) const
{
    return paint(painter, field, nullptr, false, view, viewport);
}

FieldPicture FieldPainter::paint(QPainter &painter, const Field &field, const PlanDrawing *plan, bool outOfDate,
                                 const ViewTransform &view, const QRectF &viewport,
                                 const QPainterPath *envelope) const
{
    FieldPicture picture;
    paintBackground(painter, view, viewport, picture);
    paintField(painter, field, view, viewport, picture);
    if (envelope)
        paintEnvelope(painter, *envelope, outOfDate, view, viewport, picture);
    if (plan)
        paintPlan(painter, *plan, outOfDate, view, viewport, picture);
    picture.cellsDrawn = plan && cellsShown_ && plan->cellCount() > 0;
    paintNodes(painter, field, view, viewport, picture);
    paintAnnotations(painter, field, view, viewport, picture);
    return picture;
}

QPen FieldPainter::strokePen(PlanDrawing::Stroke stroke) const
{
    QPen pen;
    switch (stroke) {
    case PlanDrawing::Stroke::WorkForward:
        pen = QPen(style_.work, style_.workWidth);
        break;
    case PlanDrawing::Stroke::WorkReverse:
        pen = QPen(style_.work, style_.workWidth, Qt::DashLine);
        break;
    case PlanDrawing::Stroke::TurnForward:
        pen = QPen(style_.turn, style_.turnWidth);
        break;
    case PlanDrawing::Stroke::TurnReverse:
        pen = QPen(style_.turn, style_.turnWidth, Qt::DashLine);
        break;
    case PlanDrawing::Stroke::Transit:
        pen = QPen(style_.transit, style_.transitWidth, Qt::DotLine);
        break;
    }
    pen.setCosmetic(true);
    pen.setCapStyle(Qt::FlatCap);
    pen.setJoinStyle(Qt::RoundJoin);
    return pen;
}

namespace {

// Lines in metres drawn in pixels: the painter's fast path for wide antialiased lines takes
// device coordinates only (a path through the view's transform paints ~30 times slower).
// Clipped first, so that deep zoom hands the rasteriser no coordinates it cannot hold.
void drawLinesInPixels(QPainter &painter, const QList<QLineF> &lines, const QPen &pen, const ViewTransform &view,
                       const QRectF &viewport)
{
    const QRectF limit = viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack);
    QList<QLineF> screen;
    screen.reserve(lines.size());
    for (const QLineF &line : lines) {
        QPointF from = view.toScreen(line.p1());
        QPointF to = view.toScreen(line.p2());
        if (clipSegment(limit, from, to))
            screen << QLineF(from, to);
    }
    painter.save();
    // Undo the view's transform that the caller set: back to the picture's own pixels.
    painter.setTransform(view.toQTransform().inverted(), true);
    painter.setPen(pen);
    painter.drawLines(screen);
    painter.restore();
}

} // namespace

void FieldPainter::paintEnvelope(QPainter &painter, const QPainterPath &envelope, bool outOfDate,
                                 const ViewTransform &view, const QRectF &viewport, FieldPicture &picture) const
{
    if (envelope.isEmpty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setClipRect(viewport);
    painter.setTransform(view.toQTransform(), true);
    if (outOfDate)
        painter.setOpacity(style_.outOfDateOpacity);
    // One fill of the winding path: the union, evenly tinted however often it overlaps.
    painter.setPen(Qt::NoPen);
    painter.setBrush(style_.envelope);
    painter.drawPath(envelope);
    painter.restore();
    picture.envelopeDrawn = true;
}

void FieldPainter::paintPlan(QPainter &painter, const PlanDrawing &plan, bool outOfDate, const ViewTransform &view,
                             const QRectF &viewport, FieldPicture &picture) const
{
    if (plan.isEmpty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setClipRect(viewport);
    // The paths are in metres; the view's transform puts them on screen, and cosmetic pens
    // and the (cosmetic) hatch keep their pixel sizes at any zoom.
    painter.setTransform(view.toQTransform(), true);
    if (outOfDate)
        painter.setOpacity(style_.outOfDateOpacity);
    if (!plan.unworked().isEmpty()) {
        QColor fill = style_.unworked;
        fill.setAlpha(50);
        QPen outline(style_.unworked, 1.0);
        outline.setCosmetic(true);
        painter.setPen(outline);
        painter.setBrush(fill);
        painter.drawPath(plan.unworked());
        painter.setBrush(QBrush(style_.unworked, Qt::BDiagPattern));
        painter.drawPath(plan.unworked());
        picture.unworkedDrawn = true;
    }
    painter.setBrush(Qt::NoBrush);
    // Transits under the turns under the work, so the work is never hidden.
    using Stroke = PlanDrawing::Stroke;
    for (const Stroke stroke : {Stroke::Transit, Stroke::TurnForward, Stroke::TurnReverse, Stroke::WorkForward,
                                Stroke::WorkReverse}) {
        if (plan.stroke(stroke).isEmpty())
            continue;
        if (plan.lines(stroke).isEmpty()) {
            painter.setPen(strokePen(stroke));
            painter.drawPath(plan.stroke(stroke));
        } else {
            drawLinesInPixels(painter, plan.lines(stroke), strokePen(stroke), view, viewport);
        }
        picture.strokes << stroke;
    }
    painter.restore();
    picture.pathPieces = plan.pieceCount();
    if (!plan.pathBounds().isNull())
        picture.pathBounds = view.toScreen(plan.pathBounds());
    picture.planOutOfDate = outOfDate;
}

void FieldPainter::paintBackground(QPainter &painter, const ViewTransform &view, const QRectF &viewport,
                                   FieldPicture &picture) const
{
    painter.save();
    painter.fillRect(viewport, style_.background);
    const double step = niceAtLeast(kGridMinimumStep / view.scale());
    const QRectF world = view.toWorld(viewport);
    const double firstX = std::ceil(world.left() / step) * step;
    const double firstY = std::ceil(world.top() / step) * step;
    if (std::isfinite(step) && world.width() / step < kMaximumGridLines && world.height() / step < kMaximumGridLines) {
        picture.gridStep = step;
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setPen(QPen(style_.grid, 0.0));
        for (double x = firstX; x <= world.right(); x += step) {
            const double px = std::round(view.toScreen({x, 0.0}).x());
            painter.drawLine(QPointF(px, viewport.top()), QPointF(px, viewport.bottom()));
        }
        for (double y = firstY; y <= world.bottom(); y += step) {
            const double py = std::round(view.toScreen({0.0, y}).y());
            painter.drawLine(QPointF(viewport.left(), py), QPointF(viewport.right(), py));
        }
    }
    painter.restore();
}

void FieldPainter::paintField(QPainter &painter, const Field &field, const ViewTransform &view,
                              const QRectF &viewport, FieldPicture &picture) const
{
    QPolygonF screen;
    for (const Vec2 &p : field.boundary)
        if (isFinite(p))
            screen << view.toScreen(toQPointF(p));
    picture.boundary = screen;
    if (screen.isEmpty())
        return;

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    QPen outline(style_.boundary, style_.boundaryWidth);
    outline.setJoinStyle(Qt::RoundJoin);
    painter.setPen(outline);
    painter.setBrush(style_.fill);
    if (screen.size() >= 3)
        painter.drawPolygon(clippedToView(screen, viewport));
    else if (screen.size() == 2)
        painter.drawLine(screen[0], screen[1]);
    paintObstacles(painter, field, view, viewport, picture);

    // The guiding edge, node 1 -> node 2: the return passes run parallel to it and the
    // loops start along it (Shieh 1993, rule 8).
    if (field.boundary.size() >= 2 && isFinite(field.boundary[0]) && isFinite(field.boundary[1])) {
        const QPointF a = view.toScreen(toQPointF(field.boundary[0]));
        const QPointF b = view.toScreen(toQPointF(field.boundary[1]));
        QPen edge(style_.guidingEdge, style_.guidingEdgeWidth);
        edge.setCapStyle(Qt::RoundCap);
        painter.setPen(edge);
        QPointF from = a, to = b;
        if (clipSegment(viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack), from, to)) {
            painter.drawLine(from, to);
            picture.guidingEdgeDrawn = true;
            const QPointF direction = unit(b - a);
            if (length(b - a) > 3.0 * kArrowLength) {
                const QPointF tip = (a + b) / 2.0 + direction * (kArrowLength / 2.0);
                const QPointF side(-direction.y(), direction.x());
                const QPolygonF arrow {tip, tip - direction * kArrowLength + side * (kArrowLength * 0.55),
                                       tip - direction * kArrowLength - side * (kArrowLength * 0.55)};
                painter.setPen(QPen(style_.guidingEdge.darker(130), 1.0));
                painter.setBrush(style_.guidingEdge);
                painter.drawPolygon(arrow);
            }
        }
    }
    painter.restore();
}

QString FieldPainter::obstacleLabel(const Field &field, int index)
{
    if (index >= 0 && std::size_t(index) < field.obstacles.size() && !field.obstacles[std::size_t(index)].name.empty())
        return QString::fromStdString(field.obstacles[std::size_t(index)].name);
    return tr("Obstacle %1").arg(QLocale().toString(index + 1));
}

QPainterPath FieldPainter::marginOutline(const Obstacle &obstacle)
{
    if (!(obstacle.margin > 0.0) || !std::isfinite(obstacle.margin) || obstacle.ring.size() < 3)
        return {};
    if (!std::all_of(obstacle.ring.begin(), obstacle.ring.end(), [](const Vec2 &p) { return isFinite(p); }))
        return {};
    // Core's grown ring, the one the planner keeps the machine out of.
    const std::vector<Vec2> grown = grownObstacle(obstacle);
    QPolygonF ring;
    for (const Vec2 &p : grown)
        if (isFinite(p))
            ring << toQPointF(p);
    if (ring.size() < 3)
        return {};
    QPainterPath path;
    path.addPolygon(ring);
    path.closeSubpath();
    return path;
}

void FieldPainter::paintObstacles(QPainter &painter, const Field &field, const ViewTransform &view,
                                  const QRectF &viewport, FieldPicture &picture) const
{
    if (field.obstacles.empty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(Qt::NoPen);
    for (const Obstacle &obstacle : field.obstacles) {
        QPolygonF screen;
        for (const Vec2 &p : obstacle.ring)
            if (isFinite(p))
                screen << view.toScreen(toQPointF(p));
        picture.obstacles << screen;
        if (screen.size() < 3)
            continue;
        // The paper shows through, hatched: not field.
        const QPolygonF clipped = clippedToView(screen, viewport);
        painter.setBrush(style_.obstacleFill);
        painter.drawPolygon(clipped);
        painter.setBrush(QBrush(style_.obstacleHatch, Qt::BDiagPattern));
        painter.drawPolygon(clipped);
    }
    painter.restore();
}

void FieldPainter::paintObstacleMarks(QPainter &painter, const Field &field, const ViewTransform &view,
                                      const QRectF &viewport, FieldPicture &picture) const
{
    if (field.obstacles.empty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QRectF visible = viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack);
    const QTransform toScreen = view.toQTransform();
    QPen marginPen(style_.obstacleMargin, 1.2, Qt::DashLine);
    marginPen.setCosmetic(true);
    QPen ringPen(style_.obstacleHatch, 1.5);
    ringPen.setJoinStyle(Qt::RoundJoin);
    for (std::size_t k = 0; k < field.obstacles.size(); ++k) {
        QPainterPath margin = marginOutline(field.obstacles[k]);
        if (!margin.isEmpty()) {
            margin = toScreen.map(margin);
            if (margin.boundingRect().intersects(visible)) {
                painter.setPen(marginPen);
                painter.setBrush(Qt::NoBrush);
                painter.drawPath(margin);
            }
        }
        picture.obstacleMargins << margin;
        const QPolygonF &screen = k < std::size_t(picture.obstacles.size()) ? picture.obstacles[qsizetype(k)]
                                                                              : QPolygonF();
        if (screen.size() >= 2) {
            painter.setPen(ringPen);
            painter.setBrush(Qt::NoBrush);
            painter.drawPolygon(clippedToView(screen, viewport));
        }
    }
    // Labels after every ring, so that no ring covers a neighbour's label.
    const QFontMetricsF metrics(painter.font());
    QColor back = style_.background;
    back.setAlpha(220);
    for (std::size_t k = 0; k < field.obstacles.size(); ++k) {
        const QString label = obstacleLabel(field, int(k));
        picture.obstacleLabels << label;
        if (k >= std::size_t(picture.obstacles.size()))
            continue;
        const QPolygonF &screen = picture.obstacles[qsizetype(k)];
        const QRectF box = screen.boundingRect();
        if (screen.size() < 3 || !visible.contains(box.center()))
            continue;
        QRectF text(QPointF(), QSizeF(metrics.horizontalAdvance(label) + 2 * kLabelPadding, metrics.height()));
        text.moveCenter(box.center());
        // Too small to hold its name: the name goes above it, so that the obstacle shows.
        if (text.width() > box.width() || text.height() > box.height())
            text.moveBottom(box.top() - kLabelGap - style_.obstacleNodeRadius);
        painter.setPen(Qt::NoPen);
        painter.setBrush(back);
        painter.drawRoundedRect(text, 3.0, 3.0);
        painter.setPen(style_.text);
        painter.drawText(text, Qt::AlignCenter, label);
    }
    // The corners: small squares, below the boundary's numbered nodes.
    painter.setPen(QPen(style_.node, 1.2));
    painter.setBrush(Qt::white);
    const double side = 2.0 * style_.obstacleNodeRadius;
    for (const QPolygonF &screen : picture.obstacles)
        for (const QPointF &at : screen)
            if (visible.contains(at))
                painter.drawRect(QRectF(at.x() - side / 2.0, at.y() - side / 2.0, side, side));
    painter.restore();
}

void FieldPainter::paintNodes(QPainter &painter, const Field &field, const ViewTransform &view,
                              const QRectF &viewport, FieldPicture &picture) const
{
    // The obstacles' outlines, margins, names and corners over the path, so that they read.
    paintObstacleMarks(painter, field, view, viewport, picture);

    struct Node { int number; QPointF at; };
    QList<Node> nodes;
    for (std::size_t i = 0; i < field.boundary.size(); ++i)
        if (isFinite(field.boundary[i]))
            nodes.push_back({int(i) + 1, view.toScreen(toQPointF(field.boundary[i]))});
    if (nodes.isEmpty())
        return;

    QPolygonF screen;
    for (const Node &node : nodes)
        screen << node.at;
    // Positive: the interior lies to the left of each edge in screen coordinates.
    const double sense = twiceSignedArea(screen) >= 0.0 ? 1.0 : -1.0;
    const QRectF visible = viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack);

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    QFont font = painter.font();
    font.setBold(true);
    painter.setFont(font);
    const QFontMetricsF metrics(font);

    const qsizetype n = nodes.size();
    // Numbers 1 and 2 name the guiding edge: draw them first so they always win a place.
    QList<qsizetype> order;
    for (qsizetype i = 0; i < n; ++i)
        order << i;
    std::stable_sort(order.begin(), order.end(), [&](qsizetype l, qsizetype r) {
        return (nodes[l].number <= 2) > (nodes[r].number <= 2);
    });

    QList<QRectF> taken;
    for (const qsizetype i : order) {
        const Node &node = nodes[i];
        if (!visible.contains(node.at))
            continue;
        const QPointF before = nodes[(i + n - 1) % n].at;
        const QPointF after = nodes[(i + 1) % n].at;
        // Outward: the bisector of the two edges' outward normals.
        const QPointF e0 = unit(node.at - before);
        const QPointF e1 = unit(after - node.at);
        QPointF outward = unit(QPointF(e0.y(), -e0.x()) * sense + QPointF(e1.y(), -e1.x()) * sense);
        if (length(outward) == 0.0)
            outward = n >= 2 ? unit(QPointF(e0.y(), -e0.x()) * sense) : QPointF(0.0, -1.0);
        if (length(outward) == 0.0)
            outward = QPointF(0.0, -1.0);

        const QString text = QLocale().toString(node.number);
        const QSizeF size(metrics.horizontalAdvance(text) + 2 * kLabelPadding, metrics.height() + kLabelPadding);
        // Distance from the node to the box centre so the box just clears the marker.
        const double reach = style_.nodeRadius + kLabelGap
            + 0.5 * std::min(size.width() / std::max(std::abs(outward.x()), 1e-9),
                             size.height() / std::max(std::abs(outward.y()), 1e-9));
        QRectF box(QPointF(), size);
        box.moveCenter(node.at + outward * reach);
        const bool overlaps = std::any_of(taken.begin(), taken.end(), [&](const QRectF &r) { return r.intersects(box); });

        const bool start = node.number == 1;
        painter.setPen(QPen(style_.node, 1.5));
        painter.setBrush(start ? style_.guidingEdge : QColor(Qt::white));
        painter.drawEllipse(node.at, style_.nodeRadius, style_.nodeRadius);
        if (overlaps)
            continue;
        taken << box;
        QColor back(Qt::white);
        back.setAlpha(225);
        painter.setPen(QPen(start ? style_.guidingEdge : style_.node, 1.0));
        painter.setBrush(back);
        painter.drawRoundedRect(box, 3.0, 3.0);
        painter.setPen(style_.text);
        painter.drawText(box, Qt::AlignCenter, text);
        picture.nodeNumbers << node.number;
        picture.nodes << node.at;
        picture.nodeLabels << box;
    }
    painter.restore();
}

void FieldPainter::paintAnnotations(QPainter &painter, const Field &field, const ViewTransform &view,
                                    const QRectF &viewport, FieldPicture &picture) const
{
    if (field.boundary.empty())
        return;
    const QLocale locale;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    const QFont baseFont = painter.font();
    const QFontMetricsF baseMetrics(baseFont);
    const double m = style_.margin;

    // Title: the field's name, then its area and corner count.
    QFont titleFont = baseFont;
    titleFont.setBold(true);
    titleFont.setPointSizeF(baseFont.pointSizeF() > 0 ? baseFont.pointSizeF() * 1.2 : 12.0);
    const QFontMetricsF titleMetrics(titleFont);
    const QString name = field.name.empty() ? tr("Unnamed field") : QString::fromStdString(field.name);
    const double area = field.obstacles.empty() ? field.area() : field.netArea();
    const int corners = int(field.boundary.size());
    const QString facts = std::isfinite(area)
        ? tr("Area %1 · %n corner(s)", nullptr, corners).arg(areaSummary(field, locale))
        : tr("%n corner(s)", nullptr, corners);
    const double titleWidth = std::max(titleMetrics.horizontalAdvance(name), baseMetrics.horizontalAdvance(facts));
    const QRectF titleBox(viewport.left() + m, viewport.top() + m, titleWidth + 2 * kLabelPadding * 2,
                          titleMetrics.height() + baseMetrics.height() + 2 * kLabelPadding);
    QColor back = style_.background;
    back.setAlpha(220);
    painter.setPen(Qt::NoPen);
    painter.setBrush(back);
    painter.drawRoundedRect(titleBox, 4.0, 4.0);
    painter.setFont(titleFont);
    painter.setPen(style_.text);
    const QRectF inner = titleBox.adjusted(2 * kLabelPadding, kLabelPadding, 0, 0);
    painter.drawText(QRectF(inner.topLeft(), QSizeF(inner.width(), titleMetrics.height())),
                     Qt::AlignLeft | Qt::AlignVCenter, name);
    painter.setFont(baseFont);
    painter.setPen(style_.mutedText);
    painter.drawText(QRectF(inner.left(), inner.top() + titleMetrics.height(), inner.width(), baseMetrics.height()),
                     Qt::AlignLeft | Qt::AlignVCenter, facts);

    // Scale bar, bottom left: two halves, black and white, as on a map.
    const double barLength = niceLength(kScaleBarMaximumLength / view.scale());
    const double barPixels = barLength * view.scale();
    if (std::isfinite(barPixels) && barPixels >= 1.0) {
        const QRectF bar(viewport.left() + m + 2 * kLabelPadding, viewport.bottom() - m - kScaleBarHeight,
                         barPixels, kScaleBarHeight);
        const QString label = lengthText(barLength, locale);
        const QRectF labelBox(bar.left(), bar.top() - baseMetrics.height() - 2.0,
                              std::max(bar.width(), baseMetrics.horizontalAdvance(label)), baseMetrics.height());
        painter.setPen(Qt::NoPen);
        painter.setBrush(back);
        painter.drawRoundedRect(labelBox.united(bar).adjusted(-2 * kLabelPadding, -kLabelPadding, 2 * kLabelPadding,
                                                              kLabelPadding),
                                4.0, 4.0);
        painter.setRenderHint(QPainter::Antialiasing, false);
        painter.setPen(QPen(style_.text, 1.0));
        painter.setBrush(style_.text);
        painter.drawRect(QRectF(bar.left(), bar.top(), bar.width() / 2.0, bar.height()));
        painter.setBrush(Qt::white);
        painter.drawRect(QRectF(bar.left() + bar.width() / 2.0, bar.top(), bar.width() / 2.0, bar.height()));
        painter.setRenderHint(QPainter::Antialiasing, true);
        painter.drawText(labelBox, Qt::AlignLeft | Qt::AlignBottom, label);
        picture.scaleBarLength = barLength;
        picture.scaleBar = bar;
    }

    // Legend, bottom right, one entry a line: the orange edge, then what the path's
    // strokes mean (only those drawn).
    enum class Sample { Line, Hatch, Tint, Obstacle };
    struct Entry { QString text; QPen pen; Sample sample; };
    QList<Entry> entries;
    if (picture.guidingEdgeDrawn) {
        QPen edge(style_.guidingEdge, style_.guidingEdgeWidth);
        edge.setCapStyle(Qt::RoundCap);
        entries.push_back({legendText(LegendEntry::GuidingEdge), edge, Sample::Line});
    }
    using Stroke = PlanDrawing::Stroke;
    const auto drawn = [&picture](Stroke stroke) { return picture.strokes.contains(stroke); };
    if (drawn(Stroke::WorkForward) || drawn(Stroke::WorkReverse))
        entries.push_back({legendText(LegendEntry::Work), strokePen(Stroke::WorkForward), Sample::Line});
    if (drawn(Stroke::TurnForward) || drawn(Stroke::TurnReverse))
        entries.push_back({legendText(LegendEntry::Turn), strokePen(Stroke::TurnForward), Sample::Line});
    if (drawn(Stroke::WorkReverse) || drawn(Stroke::TurnReverse)) {
        QPen reverse = strokePen(Stroke::TurnReverse);
        reverse.setColor(style_.text);
        entries.push_back({legendText(LegendEntry::Reversing), reverse, Sample::Line});
    }
    if (drawn(Stroke::Transit))
        entries.push_back({legendText(LegendEntry::Transit), strokePen(Stroke::Transit), Sample::Line});
    if (picture.unworkedDrawn)
        entries.push_back({legendText(LegendEntry::Unworked), QPen(style_.unworked, 1.0), Sample::Hatch});
    if (picture.envelopeDrawn)
        entries.push_back({legendText(LegendEntry::Envelope), QPen(Qt::NoPen), Sample::Tint});
    if (!picture.obstacles.isEmpty())
        entries.push_back({legendText(LegendEntry::Obstacle), QPen(style_.obstacleHatch, 1.0), Sample::Obstacle});
    const bool anyMargin = std::any_of(picture.obstacleMargins.begin(), picture.obstacleMargins.end(),
                                       [](const QPainterPath &margin) { return !margin.isEmpty(); });
    if (anyMargin)
        entries.push_back({legendText(LegendEntry::ObstacleMargin), QPen(style_.obstacleMargin, 1.2, Qt::DashLine),
                           Sample::Line});
    if (picture.cellsDrawn)
        entries.push_back({legendText(LegendEntry::Cell), QPen(PathOverlay::cellColour(), 1.2, Qt::DashDotLine),
                           Sample::Line});
    if (!entries.isEmpty()) {
        const double sample = kLegendSample;
        const double gap = kLegendGap;
        double textWidth = 0.0;
        for (const Entry &entry : entries)
            textWidth = std::max(textWidth, baseMetrics.horizontalAdvance(entry.text));
        const double lineHeight = baseMetrics.height();
        const double width = sample + gap + textWidth;
        const double height = lineHeight * double(entries.size());
        const QRectF box(viewport.right() - m - width - 4 * kLabelPadding, viewport.bottom() - m - height,
                         width + 4 * kLabelPadding, height);
        painter.setPen(Qt::NoPen);
        painter.setBrush(back);
        picture.legendBox = box.adjusted(0, -kLabelPadding, 0, kLabelPadding);
        painter.drawRoundedRect(picture.legendBox, 4.0, 4.0);
        const double x0 = box.left() + 2 * kLabelPadding + style_.guidingEdgeWidth / 2.0;
        for (qsizetype i = 0; i < entries.size(); ++i) {
            const Entry &entry = entries[i];
            const QRectF line(box.left(), box.top() + lineHeight * double(i), box.width(), lineHeight);
            const double y = line.center().y();
            const QRectF swatch(x0 - style_.guidingEdgeWidth / 2.0, y - lineHeight * 0.3,
                                sample - style_.guidingEdgeWidth / 2.0, lineHeight * 0.6);
            if (entry.sample == Sample::Tint) {
                painter.setPen(Qt::NoPen);
                painter.setBrush(style_.envelope);
                painter.drawRect(swatch);
            } else if (entry.sample == Sample::Obstacle) {
                painter.setPen(entry.pen);
                painter.setBrush(style_.obstacleFill);
                painter.drawRect(swatch);
                painter.setBrush(QBrush(style_.obstacleHatch, Qt::BDiagPattern));
                painter.drawRect(swatch);
            } else if (entry.sample == Sample::Hatch) {
                QColor fill = style_.unworked;
                fill.setAlpha(50);
                painter.setPen(entry.pen);
                painter.setBrush(fill);
                painter.drawRect(swatch);
                painter.setBrush(QBrush(style_.unworked, Qt::BDiagPattern));
                painter.drawRect(swatch);
            } else {
                painter.setPen(entry.pen);
                painter.setBrush(Qt::NoBrush);
                painter.drawLine(QPointF(x0, y), QPointF(x0 + sample - style_.guidingEdgeWidth, y));
            }
            painter.setPen(style_.text);
            painter.drawText(QRectF(x0 + sample + gap - style_.guidingEdgeWidth / 2.0, line.top(), textWidth + gap,
                                    line.height()),
                             Qt::AlignLeft | Qt::AlignVCenter, entry.text);
            picture.legend << entry.text;
        }
    }
    painter.restore();
}

QString FieldPainter::legendText(LegendEntry entry)
{
    switch (entry) {
    case LegendEntry::GuidingEdge:
        return tr("guiding edge (corner 1 → 2)");
    case LegendEntry::Work:
        return tr("working path");
    case LegendEntry::Turn:
        return tr("turn");
    case LegendEntry::Reversing:
        return tr("reversing (dashed)");
    case LegendEntry::Transit:
        return tr("transit between parts");
    case LegendEntry::Unworked:
        return tr("unworked");
    case LegendEntry::Envelope:
        return tr("machine's swept envelope");
    case LegendEntry::Obstacle:
        return tr("obstacle (not worked)");
    case LegendEntry::ObstacleMargin:
        return tr("obstacle's safety margin");
    case LegendEntry::Cell:
        return tr("convex cell (its number: the driving order)");
    }
    return {};
}

double FieldPainter::legendWidth(const QFont &font) const
{
    const QFontMetricsF metrics(font);
    double textWidth = 0.0;
    for (int entry = 0; entry < kLegendEntryCount; ++entry)
        textWidth = std::max(textWidth, metrics.horizontalAdvance(legendText(LegendEntry(entry))));
    return kLegendSample + kLegendGap + textWidth + 4 * kLabelPadding;
}

QRectF FieldPainter::fieldArea(const QRectF &viewport, const QFont &font, const QSizeF &fieldSize) const
{
    const QFontMetricsF metrics(font);
    QFont titleFont = font;
    titleFont.setPointSizeF(font.pointSizeF() > 0 ? font.pointSizeF() * 1.2 : 12.0);
    // Room for a two-digit node number beside its marker.
    const double labelRoom = style_.nodeRadius + kLabelGap + metrics.horizontalAdvance(QStringLiteral("00"))
        + 2 * kLabelPadding;
    const double top = style_.margin + QFontMetricsF(titleFont).height() + metrics.height() + 2 * kLabelPadding;
    const double bottom = style_.margin + kScaleBarHeight + metrics.height() + 2 * kLabelPadding;
    const auto fitted = [&](double right, double bottomBand) {
        QRectF area = viewport.adjusted(style_.margin + labelRoom, top + labelRoom / 2.0,
                                        -(style_.margin + labelRoom + right), -(bottomBand + labelRoom / 2.0));
        if (area.width() < 1.0 || area.height() < 1.0) {
            area = QRectF(QPointF(), QSizeF(std::max(area.width(), 1.0), std::max(area.height(), 1.0)));
            area.moveCenter(viewport.center());
        }
        return area;
    };
    // The legend (bottom right) must not cover the field: it gets a strip on the right or a
    // band at the bottom, whichever leaves the field drawn larger.
    const QRectF besideLegend = fitted(legendWidth(font) + style_.margin, bottom);
    const double legendHeight = metrics.height() * kLegendEntryCount + 2 * kLabelPadding + style_.margin;
    const QRectF aboveLegend = fitted(0.0, std::max(bottom, legendHeight));
    if (fieldSize.isEmpty())
        return besideLegend.width() >= viewport.width() / 2.0 ? besideLegend : aboveLegend;
    const auto scale = [&fieldSize](const QRectF &area) {
        return std::min(area.width() / fieldSize.width(), area.height() / fieldSize.height());
    };
    return scale(besideLegend) >= scale(aboveLegend) ? besideLegend : aboveLegend;
}

QRectF FieldPainter::bounds(const Field &field)
{
    bool any = false;
    double minX = 0, minY = 0, maxX = 0, maxY = 0;
    for (const Vec2 &p : field.boundary) {
        if (!isFinite(p))
            continue;
        if (!any) {
            minX = maxX = p.x();
            minY = maxY = p.y();
            any = true;
        }
        minX = std::min(minX, p.x());
        maxX = std::max(maxX, p.x());
        minY = std::min(minY, p.y());
        maxY = std::max(maxY, p.y());
    }
    if (!any)
        return {};
    return QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
}

double FieldPainter::niceLength(double maximum)
{
    if (!(maximum > 0.0) || !std::isfinite(maximum))
        return 0.0;
    const double decade = std::pow(10.0, std::floor(std::log10(maximum)));
    for (const double leading : {5.0, 2.0, 1.0})
        if (leading * decade <= maximum * (1.0 + 1e-12))
            return leading * decade;
    return decade / 2.0;
}

QString FieldPainter::areaText(double squareMetres, const QLocale &locale)
{
    return furrow::areaText(squareMetres, locale); // in the unit of the preferences
}

QString FieldPainter::areaSummary(const Field &field, const QLocale &locale)
{
    if (field.obstacles.empty())
        return areaText(field.area(), locale);
    return tr("%1 net, %n obstacle(s)", nullptr, int(field.obstacles.size()))
        .arg(areaText(field.netArea(), locale));
}

QString FieldPainter::lengthText(double metres, const QLocale &locale)
{
    if (metres >= kMetresPerKilometre)
        return tr("%1 km").arg(locale.toString(metres / kMetresPerKilometre, 'g', 6));
    return tr("%1 m").arg(locale.toString(metres, 'g', 6));
}

QString FieldPainter::problemText(const Problems &problems)
{
    QStringList lines;
    for (const Problem &problem : problems) {
        if (!problem.isError())
            continue;
        const QString line = ProblemText::message(problem);
        if (!lines.contains(line))
            lines << line;
    }
    return lines.join(QLatin1Char('\n'));
}

namespace {

// Where an obstacle's problem (subject "obstacles", index the obstacle) is, into `picture`:
// a corner, one or two edges, or the whole obstacle (also the other of an overlapping pair).
void markObstacleProblem(const Field &field, const Problem &problem, FieldPicture &picture)
{
    if (problem.subject != "obstacles")
        return;
    const auto exists = [&field](int obstacle) {
        return obstacle >= 0 && std::size_t(obstacle) < field.obstacles.size();
    };
    if (!exists(problem.index))
        return;
    const std::vector<Vec2> &ring = field.obstacles[std::size_t(problem.index)].ring;
    const auto drawable = [&ring](int corner) {
        return corner >= 0 && std::size_t(corner) < ring.size() && isFinite(ring[std::size_t(corner)]);
    };
    const auto wholeObstacle = [&picture](int obstacle) {
        if (!picture.problemObstacles.contains(obstacle))
            picture.problemObstacles << obstacle;
    };
    switch (problem.code) {
    case ProblemCode::ObstacleRepeatedVertex:
    case ProblemCode::ObstacleOutsideField:
        if (drawable(problem.otherIndex)) {
            const std::pair<int, int> corner {problem.index, problem.otherIndex};
            if (!picture.problemObstacleCorners.contains(corner))
                picture.problemObstacleCorners << corner;
        } else {
            wholeObstacle(problem.index);
        }
        break;
    case ProblemCode::ObstacleSelfIntersection: {
        const int edges[2] = {problem.otherIndex, problem.values.empty() ? -1 : int(problem.values[0])};
        for (const int edge : edges) {
            const std::pair<int, int> marked {problem.index, edge};
            if (drawable(edge) && drawable(int((std::size_t(edge) + 1) % ring.size()))
                && !picture.problemObstacleEdges.contains(marked))
                picture.problemObstacleEdges << marked;
        }
        break;
    }
    case ProblemCode::ObstaclesOverlap:
        wholeObstacle(problem.index);
        if (exists(problem.otherIndex))
            wholeObstacle(problem.otherIndex);
        break;
    case ProblemCode::ObstacleCoordinateNotFinite: // nowhere to draw it; the banner says it
        break;
    default:
        wholeObstacle(problem.index);
        break;
    }
}

} // namespace

void FieldPainter::paintProblems(QPainter &painter, const Field &field, const Problems &problems,
                                 const ViewTransform &view, const QRectF &viewport, FieldPicture &picture) const
{
    if (!hasErrors(problems))
        return;
    constexpr double kMarkGap = 5.0;   // [px] between a corner's marker and the ring around it
    constexpr double kMarkWidth = 2.5; // [px] of that ring
    const int n = int(field.boundary.size());
    const auto drawable = [&](int i) { return i >= 0 && i < n && isFinite(field.boundary[std::size_t(i)]); };
    const auto screenAt = [&](int i) { return view.toScreen(toQPointF(field.boundary[std::size_t(i)])); };
    picture.fieldInvalid = true;
    for (const Problem &problem : problems) {
        switch (problem.code) {
        case ProblemCode::FieldSelfIntersection:
            for (const int edge : {problem.index, problem.otherIndex})
                if (drawable(edge) && drawable((edge + 1) % n) && !picture.problemEdges.contains(edge))
                    picture.problemEdges << edge;
            break;
        case ProblemCode::FieldNotConvex:
        case ProblemCode::FieldRepeatedVertex:
            if (drawable(problem.index) && !picture.problemCorners.contains(problem.index))
                picture.problemCorners << problem.index;
            break;
        default:
            markObstacleProblem(field, problem, picture);
            break;
        }
    }

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    // The whole boundary red over the green, so that it reads as "not plannable".
    QPolygonF screen;
    for (int i = 0; i < n; ++i)
        if (drawable(i))
            screen << screenAt(i);
    constexpr int kTintAlpha = 40; // of 255: the field's green shows through the red
    QPen outline(style_.invalid, style_.boundaryWidth, Qt::DashLine);
    outline.setJoinStyle(Qt::RoundJoin);
    painter.setPen(outline);
    QColor tint = style_.invalid;
    tint.setAlpha(kTintAlpha);
    painter.setBrush(tint);
    if (screen.size() >= 3) {
        // The obstacles stay untinted: holes in the red as they are in the green.
        QPainterPath tinted;
        tinted.setFillRule(Qt::OddEvenFill);
        tinted.addPolygon(clippedToView(screen, viewport));
        tinted.closeSubpath();
        for (const Obstacle &obstacle : field.obstacles) {
            QPolygonF ring;
            for (const Vec2 &p : obstacle.ring)
                if (isFinite(p))
                    ring << view.toScreen(toQPointF(p));
            if (ring.size() >= 3) {
                tinted.addPolygon(clippedToView(ring, viewport));
                tinted.closeSubpath();
            }
        }
        painter.drawPath(tinted);
    } else if (screen.size() == 2) {
        painter.drawLine(screen[0], screen[1]);
    }
    // Where it goes wrong: the crossing edges thick, the bad corners ringed.
    QPen edgePen(style_.invalid, style_.guidingEdgeWidth);
    edgePen.setCapStyle(Qt::RoundCap);
    const QRectF limit = viewport.adjusted(-kClipSlack, -kClipSlack, kClipSlack, kClipSlack);
    for (const int edge : picture.problemEdges) {
        QPointF from = screenAt(edge);
        QPointF to = screenAt((edge + 1) % n);
        painter.setPen(edgePen);
        if (clipSegment(limit, from, to))
            painter.drawLine(from, to);
    }
    painter.setPen(QPen(style_.invalid, kMarkWidth));
    for (const int corner : picture.problemCorners) {
        const double radius = style_.nodeRadius + kMarkGap;
        if (limit.contains(screenAt(corner)))
            painter.drawEllipse(screenAt(corner), radius, radius);
    }
    // An obstacle's problems marked as the boundary's are: its crossing edges thick, its bad
    // corners ringed, and the whole obstacle outlined where no one corner is at fault.
    const auto obstacleAt = [&](int obstacle, int corner) {
        const std::vector<Vec2> &ring = field.obstacles[std::size_t(obstacle)].ring;
        return view.toScreen(toQPointF(ring[std::size_t(corner) % ring.size()]));
    };
    painter.setPen(edgePen);
    for (const auto &[obstacle, edge] : picture.problemObstacleEdges) {
        QPointF from = obstacleAt(obstacle, edge);
        QPointF to = obstacleAt(obstacle, edge + 1);
        if (clipSegment(limit, from, to))
            painter.drawLine(from, to);
    }
    painter.setPen(QPen(style_.invalid, kMarkWidth));
    painter.setBrush(Qt::NoBrush);
    for (const auto &[obstacle, corner] : picture.problemObstacleCorners) {
        const double radius = style_.obstacleNodeRadius + kMarkGap;
        if (limit.contains(obstacleAt(obstacle, corner)))
            painter.drawEllipse(obstacleAt(obstacle, corner), radius, radius);
    }
    QPen whole(style_.invalid, kMarkWidth);
    whole.setJoinStyle(Qt::RoundJoin);
    painter.setPen(whole);
    for (const int obstacle : picture.problemObstacles) {
        QPolygonF ring;
        for (const Vec2 &p : field.obstacles[std::size_t(obstacle)].ring)
            if (isFinite(p))
                ring << view.toScreen(toQPointF(p));
        if (ring.size() >= 2)
            painter.drawPolygon(clippedToView(ring, viewport));
    }
    painter.restore();

    picture.problemText = problemText(problems);
    picture.problemBanner = paintMessage(painter, picture.problemText, style_.invalid, viewport);
}

QRectF FieldPainter::paintMessage(QPainter &painter, const QString &text, const QColor &accent,
                                  const QRectF &viewport) const
{
    if (text.isEmpty())
        return {};
    constexpr double kWidthFraction = 0.45; // of the viewport, at most
    constexpr double kSmallestWidth = 120.0; // [px]
    painter.save();
    const QFontMetricsF metrics(painter.font());
    const double m = style_.margin;
    const double width = std::max(viewport.width() * kWidthFraction, kSmallestWidth);
    const QRectF needed = metrics.boundingRect(QRectF(0.0, 0.0, width, 1e6), Qt::TextWordWrap, text);
    QRectF box(0.0, 0.0, needed.width() + 4 * kLabelPadding, needed.height() + 2 * kLabelPadding);
    box.moveTopRight(QPointF(viewport.right() - m, viewport.top() + m));
    QColor back(Qt::white);
    back.setAlpha(235);
    painter.setRenderHint(QPainter::Antialiasing, true);
    painter.setPen(QPen(accent, 1.5));
    painter.setBrush(back);
    painter.drawRoundedRect(box, 4.0, 4.0);
    painter.setPen(style_.text);
    painter.drawText(box.adjusted(2 * kLabelPadding, kLabelPadding, -2 * kLabelPadding, -kLabelPadding),
                     Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, text);
    painter.restore();
    return box;
}

} // namespace furrow
