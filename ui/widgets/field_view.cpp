// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/field_view.h"

#include "widgets/project_document.h"

#include <QBuffer>
#include <QHelpEvent>
#include <QImage>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QToolTip>

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QResizeEvent>
#include <QWheelEvent>

#include <cmath>

namespace furrow {

namespace {

constexpr double kDegreesPerNotch = 15.0;
constexpr double kEighthsOfDegree = 8.0; // QWheelEvent::angleDelta() is in 1/8 degree
constexpr double kKeyPanFraction = 0.1;  // of the view's size per arrow key
constexpr double kToolTipReach = 6.0;    // [px] a tooltip names the piece this near the cursor

} // namespace

FieldView::FieldView(ProjectDocument *document, QWidget *parent) : QWidget(parent), document_(document)
{
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setCursor(Qt::CrossCursor);
    setAccessibleName(tr("Field view"));
    connect(document_, &ProjectDocument::projectReplaced, this, &FieldView::onProjectReplaced);
    connect(document_, &ProjectDocument::fieldChanged, this, &FieldView::onFieldChanged);
    connect(document_, &ProjectDocument::planStarted, this, &FieldView::onPlanChanged);
    connect(document_, &ProjectDocument::planReady, this, &FieldView::onPlanChanged);
    connect(document_, &ProjectDocument::planFailed, this, &FieldView::onPlanChanged);
    editing_ = new FieldEditing(document_, this);
    connect(editing_, &FieldEditing::changed, this, [this] { update(); });
    connect(editing_, &FieldEditing::statusMessage, this, &FieldView::statusMessage);
    connect(editing_, &FieldEditing::fieldProblemChanged, this, &FieldView::fieldProblemChanged);
    connect(editing_, &FieldEditing::selectedCornerChanged, this, &FieldView::selectedCornerChanged);
    connect(editing_, &FieldEditing::drawingChanged, this, &FieldView::drawingChanged);
    connect(editing_, &FieldEditing::obstacleModeChanged, this, [this](bool on) {
        if (on)
            setFocus(Qt::OtherFocusReason); // Enter and Esc reach the editing
        emit obstacleModeChanged(on);
    });
    connect(editing_, &FieldEditing::selectedObstacleCornerChanged, this, &FieldView::selectedObstacleCornerChanged);
    // Its shortcut works in the view's window even before the window puts it in a menu.
    addAction(editing_->obstacleModeAction());
    view_ = fittedTransform();
    onPlanChanged();
}

QRectF FieldView::fieldArea() const
{
    const QRectF extent = FieldEditing::extentToFit(FieldPainter::bounds(document_->field()));
    return painter_.fieldArea(QRectF(rect()), font(), extent.size());
}

QSize FieldView::sizeHint() const { return {800, 600}; }

QSize FieldView::minimumSizeHint() const { return {240, 180}; }

ViewTransform FieldView::fittedTransform() const
{
    // No field (New) or a single point: a square around it, so that there is a grid to draw on.
    return ViewTransform::fitting(FieldEditing::extentToFit(FieldPainter::bounds(document_->field())), fieldArea());
}

void FieldView::setViewTransform(const ViewTransform &view)
{
    view_ = view;
    update();
    emit viewTransformChanged();
}

void FieldView::fitToField()
{
    fitted_ = true;
    setViewTransform(fittedTransform());
}

void FieldView::zoomIn() { zoomAt(QRectF(rect()).center(), kZoomPerNotch); }

void FieldView::zoomOut() { zoomAt(QRectF(rect()).center(), 1.0 / kZoomPerNotch); }

void FieldView::zoomAt(QPointF pixel, double factor)
{
    if (!std::isfinite(factor) || factor <= 0.0)
        return;
    // Never so far out that the field is lost in the middle of the window.
    const double smallest = fittedTransform().scale() / kMaximumZoomOut;
    if (factor < 1.0 && view_.scale() * factor < smallest)
        factor = std::min(1.0, smallest / view_.scale());
    if (factor == 1.0)
        return;
    fitted_ = false;
    setViewTransform(view_.zoomedAt(pixel, factor));
}

void FieldView::onProjectReplaced() { fitted_ = true; }

void FieldView::onPlanChanged()
{
    // The drawing is rebuilt only for a different plan; a plan going out of date only fades.
    const std::shared_ptr<const Plan> plan = document_->plan();
    if (plan != drawnPlan_) {
        drawnPlan_ = plan;
        drawing_ = plan ? PlanDrawing(*plan) : PlanDrawing();
        envelope_ = plan && envelopeVisible_ ? PlanDrawing::envelopePath(*plan) : QPainterPath();
        overlay_.setPlan(plan);
        emit pathChanged();
    }
    update();
}

void FieldView::setPathVisible(bool visible)
{
    if (visible == pathVisible_)
        return;
    pathVisible_ = visible;
    update();
}

void FieldView::setEnvelopeVisible(bool visible)
{
    if (visible == envelopeVisible_)
        return;
    envelopeVisible_ = visible;
    envelope_ = visible && drawnPlan_ ? PlanDrawing::envelopePath(*drawnPlan_) : QPainterPath();
    update();
}

void FieldView::onFieldChanged()
{
    if (fitted_)
        view_ = fittedTransform();
    update();
    emit viewTransformChanged();
}

void FieldView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    const QRectF viewport(rect());
    const Field &field = document_->field();
    picture_ = paintPicture(painter, viewport, &pathPicture_);
    editing_->paint(painter, painter_, view_, viewport, picture_);
    if (field.boundary.empty() && !editing_->isDrawing()) {
        painter.setPen(painter_.style().mutedText);
        painter.drawText(viewport, Qt::AlignCenter | Qt::TextWordWrap,
                         tr("No field yet.\nOpen a field (.csv, .geojson) or a project (.furrow) with File ▸ Open."));
    }
}

void FieldView::resizeEvent(QResizeEvent *event)
{
    if (fitted_) {
        view_ = fittedTransform();
    } else if (event->oldSize().isValid()) {
        // Keep what was in the middle in the middle.
        const QSizeF grown = QSizeF(event->size() - event->oldSize()) / 2.0;
        view_ = view_.panned({grown.width(), grown.height()});
    }
    emit viewTransformChanged();
    QWidget::resizeEvent(event);
}

void FieldView::wheelEvent(QWheelEvent *event)
{
    const QPoint angle = event->angleDelta();
    const double eighths = angle.y() != 0 ? angle.y() : angle.x();
    if (eighths == 0.0) {
        event->ignore();
        return;
    }
    const double notches = eighths / kEighthsOfDegree / kDegreesPerNotch;
    zoomAt(event->position(), std::pow(kZoomPerNotch, notches));
    event->accept();
}

void FieldView::mousePressEvent(QMouseEvent *event)
{
    if (editing_->mousePress(*event, view_)) {
        // The view holds still while the user edits, rather than refitting under the cursor.
        fitted_ = false;
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        dragFrom_ = event->position();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QWidget::mousePressEvent(event);
}

void FieldView::mouseMoveEvent(QMouseEvent *event)
{
    if (editing_->mouseMove(*event, view_)) {
        emit cursorMoved(view_.toWorld(event->position()));
        event->accept();
        return;
    }
    if (dragFrom_) {
        const QPointF delta = event->position() - *dragFrom_;
        dragFrom_ = event->position();
        if (!delta.isNull()) {
            fitted_ = false;
            setViewTransform(view_.panned(delta));
        }
    } else {
        // Says what a press here would do: grab a corner, close the drawn field.
        setCursor(editing_->cursorAt(event->position(), view_));
    }
    emit cursorMoved(view_.toWorld(event->position()));
}

void FieldView::mouseReleaseEvent(QMouseEvent *event)
{
    if (editing_->mouseRelease(*event)) {
        event->accept();
        return;
    }
    if (dragFrom_ && (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton)) {
        dragFrom_.reset();
        setCursor(Qt::CrossCursor);
        event->accept();
        return;
    }
    QWidget::mouseReleaseEvent(event);
}

void FieldView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (editing_->mouseDoubleClick(*event, view_)) {
        dragFrom_.reset();
        setCursor(Qt::CrossCursor);
        fitted_ = false;
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton) {
        dragFrom_.reset();
        setCursor(Qt::CrossCursor);
        fitToField();
        event->accept();
        return;
    }
    QWidget::mouseDoubleClickEvent(event);
}

void FieldView::leaveEvent(QEvent *event)
{
    emit cursorLeft();
    QWidget::leaveEvent(event);
}

void FieldView::keyPressEvent(QKeyEvent *event)
{
    if (editing_->keyPress(*event)) {
        event->accept();
        return;
    }
    const QSizeF step = QSizeF(size()) * kKeyPanFraction;
    switch (event->key()) {
    case Qt::Key_Plus:
    case Qt::Key_Equal:
        zoomIn();
        break;
    case Qt::Key_Minus:
        zoomOut();
        break;
    case Qt::Key_Left:
        fitted_ = false;
        setViewTransform(view_.panned({step.width(), 0.0}));
        break;
    case Qt::Key_Right:
        fitted_ = false;
        setViewTransform(view_.panned({-step.width(), 0.0}));
        break;
    case Qt::Key_Up:
        fitted_ = false;
        setViewTransform(view_.panned({0.0, step.height()}));
        break;
    case Qt::Key_Down:
        fitted_ = false;
        setViewTransform(view_.panned({0.0, -step.height()}));
        break;
    default:
        QWidget::keyPressEvent(event);
        return;
    }
    event->accept();
}

void FieldView::startDrawing()
{
    setFocus(Qt::OtherFocusReason);
    editing_->startDrawing();
}

void FieldView::selectCorner(int index) { editing_->selectCorner(index); }

void FieldView::selectObstacleCorner(int obstacle, int corner)
{
    editing_->selectObstacleCorner(obstacle, corner);
}

std::unique_ptr<QMenu> FieldView::createContextMenu(QPointF pixel)
{
    auto menu = std::make_unique<QMenu>(this);
    if (!editing_->populateContextMenu(*menu, pixel, view_))
        return nullptr;
    return menu;
}

void FieldView::contextMenuEvent(QContextMenuEvent *event)
{
    const std::unique_ptr<QMenu> menu = createContextMenu(QPointF(event->pos()));
    if (!menu) {
        QWidget::contextMenuEvent(event);
        return;
    }
    menu->exec(event->globalPos());
    event->accept();
}

FieldPicture FieldView::paintPicture(QPainter &painter, const QRectF &viewport, PathPicture *path) const
{
    const bool showPlan = pathVisible_ && drawnPlan_;
    const bool outOfDate = !document_->isPlanCurrent();
    FieldPicture picture = painter_.paint(painter, document_->field(), showPlan ? &drawing_ : nullptr, outOfDate,
                                          view_, viewport, showPlan && envelopeVisible_ ? &envelope_ : nullptr);
    PathPicture marks;
    if (showPlan)
        marks = overlay_.paint(painter, painter_.style(), outOfDate, view_, viewport);
    if (path)
        *path = marks;
    return picture;
}

void FieldView::setPassNumbersVisible(bool visible)
{
    overlay_.setPassNumbersVisible(visible);
    update();
}

void FieldView::setCellsVisible(bool visible)
{
    overlay_.setCellsVisible(visible);
    painter_.setCellsShown(visible);
    update();
}

void FieldView::setDirectionArrowsVisible(bool visible)
{
    overlay_.setDirectionArrowsVisible(visible);
    update();
}

void FieldView::setHighlight(PlanHighlight highlight)
{
    overlay_.setHighlight(highlight);
    update();
}

void FieldView::setPlaybackTime(double seconds)
{
    overlay_.setPlaybackTime(seconds);
    update();
}

void FieldView::clearPlaybackTime()
{
    overlay_.setPlaybackTime(std::nullopt);
    update();
}

QString FieldView::pathToolTip(QPointF pixel) const
{
    if (!pathVisible_ || !drawnPlan_ || !(view_.scale() > 0.0))
        return QString();
    const QPointF metres = view_.toWorld(pixel);
    // A piece under the cursor, else the cell it is in (an unplanned cell says why).
    return overlay_.toolTipAt(Vec2(metres.x(), metres.y()), kToolTipReach / view_.scale());
}

bool FieldView::event(QEvent *event)
{
    // Tooltips through QEvent::ToolTip, so that hovering never competes with the mouse
    // handling of panning and editing.
    if (event->type() == QEvent::ToolTip) {
        const auto *help = static_cast<QHelpEvent *>(event);
        const QString text = pathToolTip(QPointF(help->pos()));
        if (text.isEmpty()) {
            QToolTip::hideText();
            event->ignore();
        } else {
            QToolTip::showText(help->globalPos(), text, this);
        }
        return true;
    }
    return QWidget::event(event);
}

bool FieldView::exportPng(const QString &fileName, double scale) const
{
    if (!(scale > 0.0) || !std::isfinite(scale))
        return false;
    QImage image(QSize(int(std::ceil(width() * scale)), int(std::ceil(height() * scale))),
                 QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return false;
    image.setDevicePixelRatio(scale);
    {
        QPainter painter(&image);
        painter.setFont(font());
        paintPicture(painter, QRectF(rect()));
    }
    // Written whole or not at all: a failed export never leaves half a file behind.
    QSaveFile file(fileName);
    return file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit();
}

bool FieldView::exportSvg(const QString &fileName) const
{
    QBuffer buffer;
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(size());
    generator.setViewBox(rect());
    generator.setTitle(document_->field().name.empty() ? tr("Field") : QString::fromStdString(document_->field().name));
    generator.setDescription(tr("Furrow: the field and the plan's path"));
    {
        QPainter painter;
        if (!painter.begin(&generator))
            return false;
        painter.setFont(font());
        paintPicture(painter, QRectF(rect()));
    }
    QSaveFile file(fileName);
    return file.open(QIODevice::WriteOnly) && file.write(buffer.data()) == buffer.size() && file.commit();
}

} // namespace furrow
