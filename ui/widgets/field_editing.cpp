// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/field_editing.h"

#include "widgets/field_painter.h"
#include "widgets/project_document.h"

#include <QAction>
#include <QKeyEvent>
#include <QLocale>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <utility>

namespace furrow {

namespace {

constexpr double kSelectionGap = 4.0; // [px] between a corner's marker and its selection ring
constexpr double kSelectionWidth = 2.5; // [px]

bool isFinite(const Vec2 &p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

Vec2 toVec2(QPointF p) { return {p.x(), p.y()}; }

double pixelDistance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// The start node (0-based) clamped to the corners there are; 0 for none.
int startIndex(const ProjectDocument &document)
{
    const int count = int(document.field().boundary.size());
    return count == 0 ? 0 : std::clamp(document.settings().startNode, 1, count) - 1;
}

} // namespace

// --- CornerEdits ---------------------------------------------------------------------------

QString CornerEdits::vertexMergeKey(int index) { return QStringLiteral("field/vertex/%1").arg(index); }

Vec2 CornerEdits::snapped(Vec2 point, double step)
{
    if (!(step > 0.0) || !std::isfinite(step) || !isFinite(point))
        return point;
    return {std::round(point.x() / step) * step, std::round(point.y() / step) * step};
}

int CornerEdits::cornerAt(const Field &field, const ViewTransform &view, QPointF pixel, double radius)
{
    int best = -1;
    double bestDistance = radius;
    for (std::size_t i = 0; i < field.boundary.size(); ++i) {
        if (!isFinite(field.boundary[i]))
            continue;
        // The same mapping FieldPainter draws the markers with.
        const double d = pixelDistance(view.toScreen(toQPointF(field.boundary[i])), pixel);
        if (d <= bestDistance) {
            best = int(i);
            bestDistance = d;
        }
    }
    return best;
}

int CornerEdits::edgeAt(const Field &field, const ViewTransform &view, QPointF pixel, double distance, Vec2 *nearest)
{
    const std::size_t n = field.boundary.size();
    if (n < 2)
        return -1;
    int best = -1;
    double bestDistance = distance;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = field.boundary[i];
        const Vec2 &b = field.boundary[(i + 1) % n];
        if (!isFinite(a) || !isFinite(b))
            continue;
        const QPointF pa = view.toScreen(toQPointF(a));
        const QPointF pb = view.toScreen(toQPointF(b));
        const QPointF d = pb - pa;
        const double squared = QPointF::dotProduct(d, d);
        if (squared <= 0.0)
            continue;
        // The mapping is linear, so the parameter along the edge is the same in metres.
        const double t = std::clamp(QPointF::dotProduct(pixel - pa, d) / squared, 0.0, 1.0);
        const double away = pixelDistance(pa + d * t, pixel);
        if (away <= bestDistance) {
            best = int(i);
            bestDistance = away;
            if (nearest)
                *nearest = a + (b - a) * t;
        }
    }
    return best;
}

void CornerEdits::commit(ProjectDocument &document, Field field, int startNode, const QString &text,
                         const QString &mergeKey)
{
    if (startNode == document.settings().startNode || field == document.field()) {
        document.editField(std::move(field), text, mergeKey);
        return;
    }
    // The field and the start node in one step, so that undo puts both back.
    PlanSettings settings = document.settings();
    settings.startNode = startNode;
    document.undoStack()->beginMacro(text);
    document.editField(std::move(field), text);
    document.editSettings(std::move(settings), text);
    document.undoStack()->endMacro();
}

void CornerEdits::moveCorner(ProjectDocument &document, int index, Vec2 to, const QString &text,
                             const QString &mergeKey)
{
    Field field = document.field();
    if (index < 0 || std::size_t(index) >= field.boundary.size())
        return;
    field.boundary[std::size_t(index)] = to;
    commit(document, std::move(field), document.settings().startNode, text, mergeKey);
}

void CornerEdits::insertCorner(ProjectDocument &document, int index, Vec2 at)
{
    Field field = document.field();
    const int count = int(field.boundary.size());
    index = std::clamp(index, 0, count);
    field.boundary.insert(field.boundary.begin() + index, at);
    // A corner inserted before the start node moves the start's number up by one.
    int startNode = document.settings().startNode;
    if (count > 0 && index <= startIndex(document))
        startNode = startIndex(document) + 2;
    commit(document, std::move(field), startNode, tr("Insert corner %1").arg(index + 1));
}

void CornerEdits::removeCorners(ProjectDocument &document, QList<int> indices)
{
    Field field = document.field();
    const int count = int(field.boundary.size());
    indices.erase(std::remove_if(indices.begin(), indices.end(), [count](int i) { return i < 0 || i >= count; }),
                  indices.end());
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices.isEmpty())
        return;

    // The start node stays on its corner, or passes to the next one left when it goes.
    int start = startIndex(document);
    for (int k = 0; k < count && indices.contains(start); ++k)
        start = (start + 1) % count;
    int startNode = 1;
    if (!indices.contains(start)) {
        const auto before = std::count_if(indices.begin(), indices.end(), [start](int i) { return i < start; });
        startNode = start + 1 - int(before);
    }

    for (auto i = indices.rbegin(); i != indices.rend(); ++i)
        field.boundary.erase(field.boundary.begin() + *i);
    const QString text = indices.size() == 1 ? tr("Delete corner %1").arg(indices.front() + 1)
                                             : tr("Delete %n corner(s)", nullptr, int(indices.size()));
    commit(document, std::move(field), startNode, text);
}

void CornerEdits::replaceCorners(ProjectDocument &document, std::vector<Vec2> boundary, const QString &text)
{
    Field field = document.field();
    field.boundary = std::move(boundary);
    const int count = int(field.boundary.size());
    const int startNode = document.settings().startNode;
    commit(document, std::move(field), startNode >= 1 && startNode <= std::max(count, 1) ? startNode : 1, text);
}

void CornerEdits::setStartNode(ProjectDocument &document, int index)
{
    if (index < 0 || std::size_t(index) >= document.field().boundary.size())
        return;
    PlanSettings settings = document.settings();
    settings.startNode = index + 1;
    document.editSettings(std::move(settings), tr("Start at corner %1").arg(index + 1));
}

// --- FieldEditing --------------------------------------------------------------------------

FieldEditing::FieldEditing(ProjectDocument *document, QObject *parent) : QObject(parent), document_(document)
{
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        cancelDrawing();
        selectCorner(-1);
    });
    connect(document_, &ProjectDocument::fieldChanged, this, &FieldEditing::onFieldChanged);
    onFieldChanged();
}

QRectF FieldEditing::extentToFit(const QRectF &world)
{
    if (world.width() > 0.0 || world.height() > 0.0)
        return world;
    QRectF square(0.0, 0.0, kEmptyFieldExtent, kEmptyFieldExtent);
    square.moveCenter(world.center());
    return square;
}

void FieldEditing::onFieldChanged()
{
    const Field &field = document_->field();
    const int count = int(field.boundary.size());
    if (dragged_ >= count)
        dragged_ = -1;
    if (selected_ >= count)
        selectCorner(-1);
    // An empty field is not yet a problem: there is nothing to draw red.
    problems_ = field.boundary.empty() ? Problems() : validate(field);
    const QString text = FieldPainter::problemText(problems_);
    if (text != problemText_) {
        problemText_ = text;
        emit fieldProblemChanged(problemText_);
    }
    emit changed();
}

void FieldEditing::setEnabled(bool enabled)
{
    if (enabled == enabled_)
        return;
    enabled_ = enabled;
    if (!enabled_) {
        cancelDrawing();
        dragged_ = -1;
        selectCorner(-1);
    }
    emit changed();
}

void FieldEditing::setSnapStep(double metres)
{
    snapStep_ = std::isfinite(metres) && metres > 0.0 ? metres : 0.0;
}

void FieldEditing::selectCorner(int index)
{
    if (index < -1 || index >= int(document_->field().boundary.size()))
        index = -1;
    if (index == selected_)
        return;
    selected_ = index;
    emit selectedCornerChanged(selected_);
    emit changed();
}

void FieldEditing::startDrawing()
{
    if (!enabled_)
        return;
    drawn_.clear();
    hover_.reset();
    dragged_ = -1;
    selectCorner(-1);
    if (!drawing_) {
        drawing_ = true;
        emit drawingChanged(true);
    }
    emit statusMessage(tr("Click to place the field's corners; Enter, a double click or a click on the first corner "
                          "closes the field; Esc removes the last corner."));
    emit changed();
}

void FieldEditing::cancelDrawing()
{
    if (!drawing_)
        return;
    drawing_ = false;
    drawn_.clear();
    hover_.reset();
    emit drawingChanged(false);
    emit statusMessage(tr("Drawing cancelled."));
    emit changed();
}

bool FieldEditing::finishDrawing()
{
    if (!drawing_)
        return false;
    if (drawn_.size() < 3) {
        emit statusMessage(tr("A field needs at least three corners; %n placed so far.", nullptr, int(drawn_.size())));
        return false;
    }
    std::vector<Vec2> corners = std::move(drawn_);
    drawn_.clear();
    hover_.reset();
    drawing_ = false;
    emit drawingChanged(false);
    const int count = int(corners.size());
    // The drawn corners go in as drawn, even when they cannot be planned: they stay
    // editable, drawn red with the reason.
    CornerEdits::replaceCorners(*document_, std::move(corners), tr("Draw field"));
    emit statusMessage(tr("Field drawn with %n corner(s).", nullptr, count));
    emit changed();
    return true;
}

void FieldEditing::removeLastDrawnCorner()
{
    if (drawn_.empty()) {
        cancelDrawing();
        return;
    }
    drawn_.pop_back();
    emit changed();
}

Vec2 FieldEditing::worldPoint(QPointF pixel, const ViewTransform &view) const
{
    return CornerEdits::snapped(toVec2(view.toWorld(pixel)), snapStep_);
}

bool FieldEditing::mousePress(const QMouseEvent &event, const ViewTransform &view)
{
    if (!enabled_ || event.button() != Qt::LeftButton)
        return false;
    if (drawing_) {
        if (drawn_.size() >= 3
            && pixelDistance(view.toScreen(toQPointF(drawn_.front())), event.position()) <= kCornerHitRadius) {
            finishDrawing();
            return true;
        }
        const Vec2 corner = worldPoint(event.position(), view);
        // A second click on the same place (snapped) adds no repeated corner.
        if (drawn_.empty() || (corner - drawn_.back()).norm() >= kVertexTolerance)
            drawn_.push_back(corner);
        hover_ = corner;
        emit changed();
        return true;
    }
    const Field &field = document_->field();
    const int corner = CornerEdits::cornerAt(field, view, event.position(), kCornerHitRadius);
    selectCorner(corner);
    if (corner < 0)
        return false; // the view pans
    dragged_ = corner;
    dragOffset_ = field.boundary[std::size_t(corner)] - toVec2(view.toWorld(event.position()));
    return true;
}

bool FieldEditing::mouseMove(const QMouseEvent &event, const ViewTransform &view)
{
    if (!enabled_)
        return false;
    if (drawing_) {
        hover_ = worldPoint(event.position(), view);
        emit changed();
        return false; // the view still pans with the middle button
    }
    if (dragged_ < 0 || !(event.buttons() & Qt::LeftButton))
        return false;
    const Vec2 to = CornerEdits::snapped(toVec2(view.toWorld(event.position())) + dragOffset_, snapStep_);
    CornerEdits::moveCorner(*document_, dragged_, to, tr("Move corner %1").arg(dragged_ + 1),
                            CornerEdits::vertexMergeKey(dragged_));
    return true;
}

bool FieldEditing::mouseRelease(const QMouseEvent &event)
{
    if (!enabled_ || event.button() != Qt::LeftButton)
        return false;
    if (dragged_ >= 0) {
        dragged_ = -1;
        // The drag was one step; the next edit is another.
        document_->endEditSession();
        return true;
    }
    return drawing_;
}

bool FieldEditing::mouseDoubleClick(const QMouseEvent &event, const ViewTransform &view)
{
    if (!enabled_ || event.button() != Qt::LeftButton)
        return false;
    if (drawing_) {
        // The press before the double click placed the last corner, unless the double click
        // came alone (some platforms and tools send only it).
        const Vec2 corner = worldPoint(event.position(), view);
        if (drawn_.empty()
            || ((corner - drawn_.back()).norm() >= kVertexTolerance
                && pixelDistance(view.toScreen(toQPointF(drawn_.back())), event.position()) > kCornerHitRadius))
            drawn_.push_back(corner);
        finishDrawing();
        return true;
    }
    const Field &field = document_->field();
    const int corner = CornerEdits::cornerAt(field, view, event.position(), kCornerHitRadius);
    if (corner >= 0) {
        selectCorner(corner);
        return true;
    }
    Vec2 onEdge;
    const int edge = CornerEdits::edgeAt(field, view, event.position(), kEdgeHitDistance, &onEdge);
    if (edge < 0)
        return false; // the view fits the field
    // Not snapped: the new corner lies on the edge, so the shape does not change.
    CornerEdits::insertCorner(*document_, edge + 1, onEdge);
    selectCorner(edge + 1);
    return true;
}

bool FieldEditing::keyPress(const QKeyEvent &event)
{
    if (!enabled_)
        return false;
    if (drawing_) {
        switch (event.key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter:
            finishDrawing();
            return true;
        case Qt::Key_Escape:
        case Qt::Key_Backspace:
            removeLastDrawnCorner();
            return true;
        default:
            return false;
        }
    }
    if (selected_ < 0)
        return false;
    if (event.key() == Qt::Key_Delete || event.key() == Qt::Key_Backspace) {
        const int corner = selected_;
        selectCorner(-1);
        CornerEdits::removeCorners(*document_, {corner});
        return true;
    }
    if (event.key() == Qt::Key_Escape) {
        selectCorner(-1);
        return true;
    }
    return false;
}

Qt::CursorShape FieldEditing::cursorAt(QPointF pixel, const ViewTransform &view) const
{
    if (!enabled_)
        return Qt::CrossCursor;
    if (drawing_) {
        const bool closes = drawn_.size() >= 3
            && pixelDistance(view.toScreen(toQPointF(drawn_.front())), pixel) <= kCornerHitRadius;
        return closes ? Qt::PointingHandCursor : Qt::CrossCursor;
    }
    const bool grabbable = CornerEdits::cornerAt(document_->field(), view, pixel, kCornerHitRadius) >= 0;
    return grabbable ? Qt::SizeAllCursor : Qt::CrossCursor;
}

bool FieldEditing::populateContextMenu(QMenu &menu, QPointF pixel, const ViewTransform &view)
{
    if (!enabled_)
        return false;
    if (drawing_) {
        QAction *close = menu.addAction(tr("Close field"), this, [this] { finishDrawing(); });
        close->setObjectName(QStringLiteral("closeFieldAction"));
        close->setEnabled(drawn_.size() >= 3);
        QAction *undo = menu.addAction(tr("Remove last corner"), this, [this] { removeLastDrawnCorner(); });
        undo->setObjectName(QStringLiteral("removeLastCornerAction"));
        undo->setEnabled(!drawn_.empty());
        QAction *cancel = menu.addAction(tr("Cancel drawing"), this, [this] { cancelDrawing(); });
        cancel->setObjectName(QStringLiteral("cancelDrawingAction"));
        return true;
    }
    const Field &field = document_->field();
    const int corner = CornerEdits::cornerAt(field, view, pixel, kCornerHitRadius);
    if (corner >= 0) {
        selectCorner(corner);
        QAction *remove = menu.addAction(tr("Delete corner %1").arg(corner + 1), this, [this, corner] {
            selectCorner(-1);
            CornerEdits::removeCorners(*document_, {corner});
        });
        remove->setObjectName(QStringLiteral("deleteCornerAction"));
        QAction *start = menu.addAction(tr("Set corner %1 as start node").arg(corner + 1), this,
                                        [this, corner] { CornerEdits::setStartNode(*document_, corner); });
        start->setObjectName(QStringLiteral("setStartNodeAction"));
        start->setEnabled(document_->settings().startNode != corner + 1);
    } else {
        Vec2 onEdge;
        const int edge = CornerEdits::edgeAt(field, view, pixel, kEdgeHitDistance, &onEdge);
        if (edge >= 0) {
            QAction *insert = menu.addAction(tr("Insert corner here"), this, [this, edge, onEdge] {
                CornerEdits::insertCorner(*document_, edge + 1, onEdge);
                selectCorner(edge + 1);
            });
            insert->setObjectName(QStringLiteral("insertCornerAction"));
        }
    }
    menu.addSeparator();
    QAction *draw = menu.addAction(tr("Draw a new field"), this, [this] { startDrawing(); });
    draw->setObjectName(QStringLiteral("drawFieldAction"));
    return true;
}

void FieldEditing::paint(QPainter &painter, const FieldPainter &fieldPainter, const ViewTransform &view,
                         const QRectF &viewport, FieldPicture &picture) const
{
    const FieldStyle &style = fieldPainter.style();
    const Field &field = document_->field();
    if (!drawing_ && hasErrors(problems_))
        fieldPainter.paintProblems(painter, field, problems_, view, viewport, picture);

    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    if (!drawing_ && selected_ >= 0 && std::size_t(selected_) < field.boundary.size()
        && isFinite(field.boundary[std::size_t(selected_)])) {
        QPen ring(style.selection, kSelectionWidth);
        painter.setPen(ring);
        painter.setBrush(Qt::NoBrush);
        const double radius = style.nodeRadius + kSelectionGap;
        painter.drawEllipse(view.toScreen(toQPointF(field.boundary[std::size_t(selected_)])), radius, radius);
    }

    if (drawing_) {
        QPolygonF placed;
        for (const Vec2 &p : drawn_)
            placed << view.toScreen(toQPointF(p));
        QPen line(style.boundary, style.boundaryWidth);
        line.setJoinStyle(Qt::RoundJoin);
        painter.setPen(line);
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(placed);
        if (hover_ && !placed.isEmpty()) {
            // Where the next corner would go, and how the field would close.
            QPen rubber(style.boundary, 1.0, Qt::DashLine);
            painter.setPen(rubber);
            const QPointF next = view.toScreen(toQPointF(*hover_));
            painter.drawLine(placed.back(), next);
            if (placed.size() >= 2)
                painter.drawLine(next, placed.front());
        }
        for (qsizetype i = 0; i < placed.size(); ++i) {
            painter.setPen(QPen(style.node, 1.5));
            painter.setBrush(i == 0 ? style.guidingEdge : QColor(Qt::white));
            painter.drawEllipse(placed[i], style.nodeRadius, style.nodeRadius);
        }
        if (placed.size() >= 3 && hover_
            && pixelDistance(view.toScreen(toQPointF(*hover_)), placed.front()) <= kCornerHitRadius) {
            // A click here closes the field.
            painter.setPen(QPen(style.selection, kSelectionWidth));
            painter.setBrush(Qt::NoBrush);
            const double radius = style.nodeRadius + kSelectionGap;
            painter.drawEllipse(placed.front(), radius, radius);
        }
    }
    painter.restore();

    if (drawing_) {
        const QLocale locale;
        QString hint = tr("Drawing a field: click to place corners; Enter, a double click or a click on the first "
                          "corner closes it; Esc removes the last corner.");
        // No scale bar while there is no field: the grid's spacing says the scale.
        if (picture.gridStep > 0.0)
            hint += QLatin1Char('\n')
                + tr("Grid lines every %1.").arg(FieldPainter::lengthText(picture.gridStep, locale));
        if (snapStep_ > 0.0)
            hint += QLatin1Char(' ')
                + tr("Corners snap to a %1 grid.").arg(FieldPainter::lengthText(snapStep_, locale));
        fieldPainter.paintMessage(painter, hint, style.selection, viewport);
    }
}

} // namespace furrow
