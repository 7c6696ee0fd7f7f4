// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/field_editing.h"

#include "widgets/field_painter.h"
#include "widgets/project_document.h"

#include <QAction>
#include <QInputDialog>
#include <QKeyEvent>
#include <QKeySequence>
#include <QLineEdit>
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

// The corner of `ring` whose marker is nearest `pixel`, if nearer than `best` [px] (which it
// lowers); -1 if none. The same mapping FieldPainter draws the markers with.
int ringCornerAt(const std::vector<Vec2> &ring, const ViewTransform &view, QPointF pixel, double &best)
{
    int found = -1;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        if (!isFinite(ring[i]))
            continue;
        const double d = pixelDistance(view.toScreen(toQPointF(ring[i])), pixel);
        if (d <= best) {
            found = int(i);
            best = d;
        }
    }
    return found;
}

// The edge of the closed `ring` (from corner i to i + 1) nearest `pixel`, if nearer than
// `best` [px] (which it lowers), and its point nearest `pixel` [m]; -1 if none.
int ringEdgeAt(const std::vector<Vec2> &ring, const ViewTransform &view, QPointF pixel, double &best, Vec2 *nearest)
{
    const std::size_t n = ring.size();
    if (n < 2)
        return -1;
    int found = -1;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % n];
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
        if (away <= best) {
            found = int(i);
            best = away;
            if (nearest)
                *nearest = a + (b - a) * t;
        }
    }
    return found;
}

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
    double best = radius;
    return ringCornerAt(field.boundary, view, pixel, best);
}

int CornerEdits::edgeAt(const Field &field, const ViewTransform &view, QPointF pixel, double distance, Vec2 *nearest)
{
    double best = distance;
    return ringEdgeAt(field.boundary, view, pixel, best, nearest);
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

// --- ObstacleEdits -------------------------------------------------------------------------

bool ObstacleEdits::valid(const Field &field, int obstacle)
{
    return obstacle >= 0 && std::size_t(obstacle) < field.obstacles.size();
}

QString ObstacleEdits::displayName(const Field &field, int index) { return FieldPainter::obstacleLabel(field, index); }

QString ObstacleEdits::cornerMergeKey(ObstacleCorner at)
{
    return QStringLiteral("field/obstacle/%1/corner/%2").arg(at.obstacle).arg(at.corner);
}

QString ObstacleEdits::marginMergeKey(int obstacle) { return QStringLiteral("field/obstacle/%1/margin").arg(obstacle); }

QString ObstacleEdits::nameMergeKey(int obstacle) { return QStringLiteral("field/obstacle/%1/name").arg(obstacle); }

void ObstacleEdits::addObstacle(ProjectDocument &document, Obstacle obstacle, const QString &text)
{
    Field field = document.field();
    field.obstacles.push_back(std::move(obstacle));
    const int index = int(field.obstacles.size()) - 1;
    document.editField(std::move(field), text.isEmpty() ? tr("Add obstacle %1").arg(index + 1) : text);
}

int ObstacleEdits::addSquareObstacle(ProjectDocument &document)
{
    const Field &field = document.field();
    const QRectF box = FieldPainter::bounds(field);
    const double extent = field.boundary.empty() ? 0.0 : field.extent();
    const double side = std::max(kSmallestNewSide, std::isfinite(extent) ? extent * kNewObstacleShare : 0.0);
    const QPointF centre = box.isNull() ? QPointF() : box.center();
    const double h = side / 2.0;
    Obstacle obstacle;
    obstacle.ring = {Vec2(centre.x() - h, centre.y() - h), Vec2(centre.x() + h, centre.y() - h),
                     Vec2(centre.x() + h, centre.y() + h), Vec2(centre.x() - h, centre.y() + h)};
    addObstacle(document, std::move(obstacle));
    return int(document.field().obstacles.size()) - 1;
}

void ObstacleEdits::removeObstacle(ProjectDocument &document, int index)
{
    Field field = document.field();
    if (!valid(field, index))
        return;
    const QString text = tr("Delete %1").arg(displayName(field, index));
    field.obstacles.erase(field.obstacles.begin() + index);
    document.editField(std::move(field), text);
}

void ObstacleEdits::moveCorner(ProjectDocument &document, ObstacleCorner at, Vec2 to, const QString &text,
                               const QString &mergeKey)
{
    Field field = document.field();
    if (!valid(field, at.obstacle) || at.corner < 0)
        return;
    std::vector<Vec2> &ring = field.obstacles[std::size_t(at.obstacle)].ring;
    if (std::size_t(at.corner) >= ring.size())
        return;
    ring[std::size_t(at.corner)] = to;
    document.editField(std::move(field), text, mergeKey);
}

void ObstacleEdits::insertCorner(ProjectDocument &document, int obstacle, int index, Vec2 at)
{
    Field field = document.field();
    if (!valid(field, obstacle))
        return;
    std::vector<Vec2> &ring = field.obstacles[std::size_t(obstacle)].ring;
    index = std::clamp(index, 0, int(ring.size()));
    ring.insert(ring.begin() + index, at);
    const QString text = tr("Insert corner %1 of %2").arg(index + 1).arg(displayName(field, obstacle));
    document.editField(std::move(field), text);
}

bool ObstacleEdits::removeCorners(ProjectDocument &document, int obstacle, QList<int> indices)
{
    Field field = document.field();
    if (!valid(field, obstacle))
        return false;
    std::vector<Vec2> &ring = field.obstacles[std::size_t(obstacle)].ring;
    const int count = int(ring.size());
    indices.erase(std::remove_if(indices.begin(), indices.end(), [count](int i) { return i < 0 || i >= count; }),
                  indices.end());
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    if (indices.isEmpty())
        return true;
    if (count - int(indices.size()) < kMinimumCorners)
        return false;
    for (auto i = indices.rbegin(); i != indices.rend(); ++i)
        ring.erase(ring.begin() + *i);
    const QString name = displayName(field, obstacle);
    const QString text = indices.size() == 1 ? tr("Delete corner %1 of %2").arg(indices.front() + 1).arg(name)
                                             : tr("Delete %n corner(s) of %1", nullptr, int(indices.size())).arg(name);
    document.editField(std::move(field), text);
    return true;
}

void ObstacleEdits::replaceCorners(ProjectDocument &document, int obstacle, std::vector<Vec2> ring,
                                   const QString &text)
{
    Field field = document.field();
    if (!valid(field, obstacle))
        return;
    field.obstacles[std::size_t(obstacle)].ring = std::move(ring);
    document.editField(std::move(field), text);
}

void ObstacleEdits::setMargin(ProjectDocument &document, int obstacle, double metres, const QString &mergeKey)
{
    Field field = document.field();
    if (!valid(field, obstacle))
        return;
    field.obstacles[std::size_t(obstacle)].margin = metres;
    const QString text = tr("Safety margin of %1").arg(displayName(field, obstacle));
    document.editField(std::move(field), text, mergeKey);
}

void ObstacleEdits::setName(ProjectDocument &document, int obstacle, const QString &name, const QString &mergeKey)
{
    Field field = document.field();
    if (!valid(field, obstacle))
        return;
    const QString text = tr("Rename %1").arg(displayName(field, obstacle));
    field.obstacles[std::size_t(obstacle)].name = name.trimmed().toStdString();
    document.editField(std::move(field), text, mergeKey);
}

ObstacleCorner ObstacleEdits::cornerAt(const Field &field, const ViewTransform &view, QPointF pixel, double radius)
{
    ObstacleCorner found;
    double best = radius;
    for (std::size_t k = 0; k < field.obstacles.size(); ++k) {
        const int corner = ringCornerAt(field.obstacles[k].ring, view, pixel, best);
        if (corner >= 0)
            found = {int(k), corner};
    }
    return found;
}

ObstacleCorner ObstacleEdits::edgeAt(const Field &field, const ViewTransform &view, QPointF pixel, double distance,
                                     Vec2 *nearest)
{
    ObstacleCorner found;
    double best = distance;
    for (std::size_t k = 0; k < field.obstacles.size(); ++k) {
        const int edge = ringEdgeAt(field.obstacles[k].ring, view, pixel, best, nearest);
        if (edge >= 0)
            found = {int(k), edge};
    }
    return found;
}

int ObstacleEdits::obstacleAt(const Field &field, Vec2 point)
{
    for (int k = int(field.obstacles.size()) - 1; k >= 0; --k) {
        QPolygonF ring;
        for (const Vec2 &p : field.obstacles[std::size_t(k)].ring)
            if (isFinite(p))
                ring << toQPointF(p);
        // Hit-testing a click, not geometry for planning: Qt's even-odd test is enough here.
        if (ring.size() >= 3 && ring.containsPoint(toQPointF(point), Qt::OddEvenFill))
            return k;
    }
    return -1;
}

// --- FieldEditing --------------------------------------------------------------------------

FieldEditing::FieldEditing(ProjectDocument *document, QObject *parent) : QObject(parent), document_(document)
{
    obstacleModeAction_ = new QAction(tr("&Obstacles"), this);
    obstacleModeAction_->setObjectName(QStringLiteral("actionObstacleMode"));
    obstacleModeAction_->setCheckable(true);
    obstacleModeAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    obstacleModeAction_->setToolTip(tr("Edit the field's obstacles (ponds, pylons, trees) instead of its boundary"));
    obstacleModeAction_->setStatusTip(tr("Obstacle mode: click to place a new obstacle's corners, drag an obstacle's "
                                         "corner, double-click its edge to insert one"));
    connect(obstacleModeAction_, &QAction::toggled, this, &FieldEditing::setObstacleMode);
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        cancelDrawing();
        cancelObstacle();
        selectCorner(-1);
        selectObstacleCorner(-1, -1);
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
    if (draggedObstacleCorner_.isValid()
        && (std::size_t(draggedObstacleCorner_.obstacle) >= field.obstacles.size()
            || std::size_t(draggedObstacleCorner_.corner)
                >= field.obstacles[std::size_t(draggedObstacleCorner_.obstacle)].ring.size()))
        draggedObstacleCorner_ = {};
    if (selectedObstacle_ >= int(field.obstacles.size()))
        selectObstacleCorner(-1, -1);
    else if (selectedObstacle_ >= 0
             && selectedObstacleCorner_ >= int(field.obstacles[std::size_t(selectedObstacle_)].ring.size()))
        selectObstacleCorner(selectedObstacle_, -1);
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
        setObstacleMode(false);
    }
    obstacleModeAction_->setEnabled(enabled_);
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
    if (index >= 0)
        selectObstacleCorner(-1, -1); // one selection at a time
    selected_ = index;
    emit selectedCornerChanged(selected_);
    emit changed();
}

void FieldEditing::setObstacleMode(bool on)
{
    on = on && enabled_;
    if (on == obstacleMode_) {
        obstacleModeAction_->setChecked(on);
        return;
    }
    if (on)
        cancelDrawing();
    else
        cancelObstacle();
    obstacleMode_ = on;
    dragged_ = -1;
    draggedObstacleCorner_ = {};
    selectCorner(-1);
    if (!on)
        selectObstacleCorner(-1, -1);
    obstacleModeAction_->setChecked(on);
    emit obstacleModeChanged(on);
    emit statusMessage(on ? tr("Obstacle mode: click to place a new obstacle's corners; Enter, a double click or a "
                               "click on its first corner closes it, Esc cancels. Drag an obstacle's corner to move "
                               "it, double-click its edge to insert one; Delete removes the selected corner or "
                               "obstacle.")
                          : tr("Obstacle mode off: the boundary's corners can be edited."));
    emit changed();
}

void FieldEditing::selectObstacleCorner(int obstacle, int corner)
{
    const Field &field = document_->field();
    if (obstacle < 0 || std::size_t(obstacle) >= field.obstacles.size()) {
        obstacle = -1;
        corner = -1;
    } else if (corner < -1 || corner >= int(field.obstacles[std::size_t(obstacle)].ring.size())) {
        corner = -1;
    }
    if (obstacle == selectedObstacle_ && corner == selectedObstacleCorner_)
        return;
    if (obstacle >= 0)
        selectCorner(-1);
    selectedObstacle_ = obstacle;
    selectedObstacleCorner_ = corner;
    emit selectedObstacleCornerChanged(obstacle, corner);
    emit changed();
}

bool FieldEditing::finishObstacle()
{
    if (!placingObstacle_)
        return false;
    if (drawn_.size() < std::size_t(ObstacleEdits::kMinimumCorners)) {
        emit statusMessage(
            tr("An obstacle needs at least three corners; %n placed so far.", nullptr, int(drawn_.size())));
        return false;
    }
    Obstacle obstacle;
    obstacle.ring = std::move(drawn_);
    drawn_.clear();
    hover_.reset();
    placingObstacle_ = false;
    const int count = int(obstacle.ring.size());
    // As placed, even where it cannot be planned: it stays editable, drawn red with the reason.
    ObstacleEdits::addObstacle(*document_, std::move(obstacle));
    selectObstacleCorner(int(document_->field().obstacles.size()) - 1, -1);
    emit statusMessage(tr("Obstacle added with %n corner(s).", nullptr, count));
    emit changed();
    return true;
}

void FieldEditing::cancelObstacle()
{
    if (!placingObstacle_)
        return;
    placingObstacle_ = false;
    drawn_.clear();
    hover_.reset();
    emit statusMessage(tr("New obstacle cancelled."));
    emit changed();
}

void FieldEditing::startDrawing()
{
    if (!enabled_)
        return;
    setObstacleMode(false);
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
    if (obstacleMode_)
        return obstacleMousePress(event, view);
    if (drawing_) {
        placeCorner(event, view, 3, &FieldEditing::finishDrawing);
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
    if (drawing_ || placingObstacle_) {
        hover_ = worldPoint(event.position(), view);
        emit changed();
        return false; // the view still pans with the middle button
    }
    if (draggedObstacleCorner_.isValid() && (event.buttons() & Qt::LeftButton)) {
        const Vec2 to = CornerEdits::snapped(toVec2(view.toWorld(event.position())) + dragOffset_, snapStep_);
        const QString name = ObstacleEdits::displayName(document_->field(), draggedObstacleCorner_.obstacle);
        ObstacleEdits::moveCorner(*document_, draggedObstacleCorner_, to,
                                  tr("Move corner %1 of %2").arg(draggedObstacleCorner_.corner + 1).arg(name),
                                  ObstacleEdits::cornerMergeKey(draggedObstacleCorner_));
        return true;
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
    if (dragged_ >= 0 || draggedObstacleCorner_.isValid()) {
        dragged_ = -1;
        draggedObstacleCorner_ = {};
        // The drag was one step; the next edit is another.
        document_->endEditSession();
        return true;
    }
    return drawing_ || obstacleMode_;
}

bool FieldEditing::mouseDoubleClick(const QMouseEvent &event, const ViewTransform &view)
{
    if (!enabled_ || event.button() != Qt::LeftButton)
        return false;
    if (obstacleMode_)
        return obstacleDoubleClick(event, view);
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
    if (obstacleMode_)
        return obstacleKeyPress(event);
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
    if (obstacleMode_) {
        if (placingObstacle_) {
            const bool closes = drawn_.size() >= std::size_t(ObstacleEdits::kMinimumCorners)
                && pixelDistance(view.toScreen(toQPointF(drawn_.front())), pixel) <= kCornerHitRadius;
            return closes ? Qt::PointingHandCursor : Qt::CrossCursor;
        }
        const Field &field = document_->field();
        if (ObstacleEdits::cornerAt(field, view, pixel, kCornerHitRadius).isValid())
            return Qt::SizeAllCursor;
        return ObstacleEdits::obstacleAt(field, toVec2(view.toWorld(pixel))) >= 0 ? Qt::PointingHandCursor
                                                                                  : Qt::CrossCursor;
    }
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
    if (obstacleMode_) {
        populateObstacleMenu(menu, pixel, view);
        return true;
    }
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

void FieldEditing::placeCorner(const QMouseEvent &event, const ViewTransform &view, std::size_t leastToClose,
                               bool (FieldEditing::*finish)())
{
    if (drawn_.size() >= leastToClose
        && pixelDistance(view.toScreen(toQPointF(drawn_.front())), event.position()) <= kCornerHitRadius) {
        (this->*finish)();
        return;
    }
    const Vec2 corner = worldPoint(event.position(), view);
    // A second click on the same place (snapped) adds no repeated corner.
    if (drawn_.empty() || (corner - drawn_.back()).norm() >= kVertexTolerance)
        drawn_.push_back(corner);
    hover_ = corner;
    emit changed();
}

bool FieldEditing::obstacleMousePress(const QMouseEvent &event, const ViewTransform &view)
{
    if (placingObstacle_) {
        placeCorner(event, view, std::size_t(ObstacleEdits::kMinimumCorners), &FieldEditing::finishObstacle);
        return true;
    }
    const Field &field = document_->field();
    const ObstacleCorner corner = ObstacleEdits::cornerAt(field, view, event.position(), kCornerHitRadius);
    if (corner.isValid()) {
        selectObstacleCorner(corner.obstacle, corner.corner);
        draggedObstacleCorner_ = corner;
        dragOffset_ = field.obstacles[std::size_t(corner.obstacle)].ring[std::size_t(corner.corner)]
            - toVec2(view.toWorld(event.position()));
        return true;
    }
    // On an obstacle or its edge (from either side, so that a double click there inserts a
    // corner rather than starting a new obstacle): the obstacle is selected.
    const ObstacleCorner edge = ObstacleEdits::edgeAt(field, view, event.position(), kEdgeHitDistance);
    const int inside = edge.isValid() ? edge.obstacle
                                      : ObstacleEdits::obstacleAt(field, toVec2(view.toWorld(event.position())));
    if (inside >= 0) {
        selectObstacleCorner(inside, -1);
        return true;
    }
    // Open ground: the first corner of a new obstacle.
    selectObstacleCorner(-1, -1);
    placingObstacle_ = true;
    drawn_ = {worldPoint(event.position(), view)};
    hover_ = drawn_.back();
    emit statusMessage(tr("Click to place the obstacle's corners; Enter, a double click or a click on its first "
                          "corner closes it; Esc cancels it."));
    emit changed();
    return true;
}

bool FieldEditing::obstacleDoubleClick(const QMouseEvent &event, const ViewTransform &view)
{
    if (placingObstacle_) {
        const Vec2 corner = worldPoint(event.position(), view);
        const bool onLast = !drawn_.empty()
            && ((corner - drawn_.back()).norm() < kVertexTolerance
                || pixelDistance(view.toScreen(toQPointF(drawn_.back())), event.position()) <= kCornerHitRadius);
        if (drawn_.size() <= 1 && onLast) {
            // A double click on open ground is not an obstacle: the view fits the field.
            placingObstacle_ = false;
            drawn_.clear();
            hover_.reset();
            emit changed();
            return false;
        }
        if (!onLast)
            drawn_.push_back(corner);
        finishObstacle();
        return true;
    }
    const Field &field = document_->field();
    const ObstacleCorner corner = ObstacleEdits::cornerAt(field, view, event.position(), kCornerHitRadius);
    if (corner.isValid()) {
        selectObstacleCorner(corner.obstacle, corner.corner);
        return true;
    }
    Vec2 onEdge;
    const ObstacleCorner edge = ObstacleEdits::edgeAt(field, view, event.position(), kEdgeHitDistance, &onEdge);
    if (!edge.isValid())
        return ObstacleEdits::obstacleAt(field, toVec2(view.toWorld(event.position()))) >= 0;
    // Not snapped: the new corner lies on the edge, so the shape does not change.
    ObstacleEdits::insertCorner(*document_, edge.obstacle, edge.corner + 1, onEdge);
    selectObstacleCorner(edge.obstacle, edge.corner + 1);
    return true;
}

bool FieldEditing::obstacleKeyPress(const QKeyEvent &event)
{
    if (placingObstacle_) {
        switch (event.key()) {
        case Qt::Key_Return:
        case Qt::Key_Enter:
            finishObstacle();
            return true;
        case Qt::Key_Escape:
            cancelObstacle();
            return true;
        case Qt::Key_Backspace:
            drawn_.pop_back();
            if (drawn_.empty())
                cancelObstacle();
            emit changed();
            return true;
        default:
            return false;
        }
    }
    switch (event.key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
        if (selectedObstacle_ < 0)
            return false;
        deleteObstacleSelection(event.modifiers() & Qt::ShiftModifier);
        return true;
    case Qt::Key_Escape:
        // First the selection goes, then the mode.
        if (selectedObstacle_ >= 0)
            selectObstacleCorner(-1, -1);
        else
            setObstacleMode(false);
        return true;
    default:
        return false;
    }
}

void FieldEditing::deleteObstacleSelection(bool whole)
{
    const int obstacle = selectedObstacle_;
    if (obstacle < 0)
        return;
    if (!whole && selectedObstacleCorner_ >= 0) {
        const int corner = selectedObstacleCorner_;
        if (!ObstacleEdits::removeCorners(*document_, obstacle, {corner})) {
            emit statusMessage(tr("An obstacle keeps at least three corners; Shift+Delete deletes the whole "
                                  "obstacle."));
            return;
        }
        selectObstacleCorner(obstacle, -1);
        return;
    }
    selectObstacleCorner(-1, -1);
    ObstacleEdits::removeObstacle(*document_, obstacle);
}

void FieldEditing::askMargin(int obstacle)
{
    const Field &field = document_->field();
    if (obstacle < 0 || std::size_t(obstacle) >= field.obstacles.size())
        return;
    constexpr int kMarginDecimals = 2; // [cm]
    const double current = field.obstacles[std::size_t(obstacle)].margin;
    bool ok = false;
    const double margin = QInputDialog::getDouble(
        qobject_cast<QWidget *>(parent()), tr("Safety Margin"),
        tr("Safety margin of %1 [m]:").arg(ObstacleEdits::displayName(field, obstacle)),
        std::isfinite(current) ? current : 0.0, 0.0, kMaximumObstacleMargin, kMarginDecimals, &ok);
    if (ok)
        ObstacleEdits::setMargin(*document_, obstacle, margin);
}

void FieldEditing::askName(int obstacle)
{
    const Field &field = document_->field();
    if (obstacle < 0 || std::size_t(obstacle) >= field.obstacles.size())
        return;
    bool ok = false;
    const QString name = QInputDialog::getText(
        qobject_cast<QWidget *>(parent()), tr("Rename Obstacle"),
        tr("Name of %1:").arg(ObstacleEdits::displayName(field, obstacle)), QLineEdit::Normal,
        QString::fromStdString(field.obstacles[std::size_t(obstacle)].name), &ok);
    if (ok)
        ObstacleEdits::setName(*document_, obstacle, name);
}

void FieldEditing::populateObstacleMenu(QMenu &menu, QPointF pixel, const ViewTransform &view)
{
    if (placingObstacle_) {
        QAction *close = menu.addAction(tr("Close obstacle"), this, [this] { finishObstacle(); });
        close->setObjectName(QStringLiteral("closeObstacleAction"));
        close->setEnabled(drawn_.size() >= std::size_t(ObstacleEdits::kMinimumCorners));
        QAction *cancel = menu.addAction(tr("Cancel obstacle"), this, [this] { cancelObstacle(); });
        cancel->setObjectName(QStringLiteral("cancelObstacleAction"));
        return;
    }
    const Field &field = document_->field();
    const ObstacleCorner corner = ObstacleEdits::cornerAt(field, view, pixel, kCornerHitRadius);
    Vec2 onEdge;
    const ObstacleCorner edge = ObstacleEdits::edgeAt(field, view, pixel, kEdgeHitDistance, &onEdge);
    int target = corner.isValid() ? corner.obstacle : edge.isValid() ? edge.obstacle : -1;
    if (target < 0)
        target = ObstacleEdits::obstacleAt(field, toVec2(view.toWorld(pixel)));
    if (corner.isValid()) {
        selectObstacleCorner(corner.obstacle, corner.corner);
        const QString name = ObstacleEdits::displayName(field, corner.obstacle);
        QAction *remove = menu.addAction(tr("Delete corner %1 of %2").arg(corner.corner + 1).arg(name), this,
                                         [this, corner] {
                                             selectObstacleCorner(corner.obstacle, corner.corner);
                                             deleteObstacleSelection(false);
                                         });
        remove->setObjectName(QStringLiteral("deleteObstacleCornerAction"));
        remove->setEnabled(field.obstacles[std::size_t(corner.obstacle)].ring.size()
                           > std::size_t(ObstacleEdits::kMinimumCorners));
    } else if (edge.isValid()) {
        QAction *insert = menu.addAction(tr("Insert corner here"), this, [this, edge, onEdge] {
            ObstacleEdits::insertCorner(*document_, edge.obstacle, edge.corner + 1, onEdge);
            selectObstacleCorner(edge.obstacle, edge.corner + 1);
        });
        insert->setObjectName(QStringLiteral("insertObstacleCornerAction"));
    }
    if (target >= 0) {
        if (!corner.isValid())
            selectObstacleCorner(target, -1);
        const QString name = ObstacleEdits::displayName(field, target);
        QAction *margin = menu.addAction(tr("Safety margin of %1…").arg(name), this,
                                         [this, target] { askMargin(target); });
        margin->setObjectName(QStringLiteral("obstacleMarginAction"));
        QAction *rename = menu.addAction(tr("Rename %1…").arg(name), this, [this, target] { askName(target); });
        rename->setObjectName(QStringLiteral("renameObstacleAction"));
        QAction *remove = menu.addAction(tr("Delete %1").arg(name), this, [this, target] {
            selectObstacleCorner(target, -1);
            deleteObstacleSelection(true);
        });
        remove->setObjectName(QStringLiteral("deleteObstacleAction"));
    }
    menu.addSeparator();
    QAction *leave = menu.addAction(tr("Leave obstacle mode"), this, [this] { setObstacleMode(false); });
    leave->setObjectName(QStringLiteral("leaveObstacleModeAction"));
}

void FieldEditing::paint(QPainter &painter, const FieldPainter &fieldPainter, const ViewTransform &view,
                         const QRectF &viewport, FieldPicture &picture) const
{
    const FieldStyle &style = fieldPainter.style();
    const Field &field = document_->field();
    // While corners are placed, the hint takes the banner's place.
    if (!drawing_ && !placingObstacle_ && hasErrors(problems_))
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

    if (!placingObstacle_ && !drawing_ && selectedObstacle_ >= 0
        && std::size_t(selectedObstacle_) < field.obstacles.size()) {
        const std::vector<Vec2> &ring = field.obstacles[std::size_t(selectedObstacle_)].ring;
        QPolygonF outline;
        for (const Vec2 &p : ring)
            if (isFinite(p))
                outline << view.toScreen(toQPointF(p));
        QPen pen(style.selection, kSelectionWidth);
        pen.setJoinStyle(Qt::RoundJoin);
        painter.setPen(pen);
        painter.setBrush(Qt::NoBrush);
        painter.drawPolygon(outline);
        if (selectedObstacleCorner_ >= 0 && std::size_t(selectedObstacleCorner_) < ring.size()
            && isFinite(ring[std::size_t(selectedObstacleCorner_)])) {
            const double radius = style.nodeRadius + kSelectionGap;
            painter.drawEllipse(view.toScreen(toQPointF(ring[std::size_t(selectedObstacleCorner_)])), radius, radius);
        }
    }

    const bool placing = drawing_ || placingObstacle_;
    if (placing) {
        QPolygonF placed;
        for (const Vec2 &p : drawn_)
            placed << view.toScreen(toQPointF(p));
        // An obstacle being placed in its own colour, so that it does not read as a boundary.
        const QColor colour = placingObstacle_ ? style.obstacleMargin : style.boundary;
        QPen line(colour, style.boundaryWidth);
        line.setJoinStyle(Qt::RoundJoin);
        painter.setPen(line);
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(placed);
        if (hover_ && !placed.isEmpty()) {
            // Where the next corner would go, and how the field would close.
            QPen rubber(colour, 1.0, Qt::DashLine);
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
            // A click here closes the field or the obstacle.
            painter.setPen(QPen(style.selection, kSelectionWidth));
            painter.setBrush(Qt::NoBrush);
            const double radius = style.nodeRadius + kSelectionGap;
            painter.drawEllipse(placed.front(), radius, radius);
        }
    }
    painter.restore();

    if (placing) {
        const QLocale locale;
        QString hint = drawing_
            ? tr("Drawing a field: click to place corners; Enter, a double click or a click on the first "
                 "corner closes it; Esc removes the last corner.")
            : tr("Placing an obstacle: click to place its corners; Enter, a double click or a click on its first "
                 "corner closes it; Backspace removes the last corner, Esc cancels.");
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
