// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "widgets/field_editing.h"
#include "widgets/field_painter.h"
#include "widgets/view_transform.h"

#include "widgets/path_overlay.h"
#include "widgets/plan_drawing.h"

#include <QPointF>
#include <QWidget>

#include <memory>
#include <optional>

class QMenu;

namespace furrow {

class ProjectDocument;

/// The field drawn to scale: numbered corners, the guiding edge, a scale bar, name and area,
/// and the document's plan between the field and the nodes (faded while it is out of date).
///
/// Wheel zooms around the cursor, dragging pans, a double click fits the field again. The
/// view only listens to the document. Its own paintEvent with a ViewTransform (rather than
/// QGraphicsView) keeps one exact mapping that the path view, playback and the field editor
/// will share, and one paint routine (FieldPainter) for the screen and for exports.
class FieldView : public QWidget {
    Q_OBJECT

public:
    /// Each wheel notch (15°) zooms by this factor.
    static constexpr double kZoomPerNotch = 1.25;
    /// Zooming out stops when the field is this many times smaller than fitted.
    static constexpr double kMaximumZoomOut = 20.0;

    explicit FieldView(ProjectDocument *document, QWidget *parent = nullptr);

    const ViewTransform &viewTransform() const { return view_; }
    /// Whether the view follows the window (fitted) or the user's zoom and pan.
    bool isFitted() const { return fitted_; }
    /// What the last paint drew (positions in widget pixels).
    const FieldPicture &picture() const { return picture_; }
    /// The part of the widget the field is fitted into.
    QRectF fieldArea() const;
    /// The plan's path as drawn, built once per plan (in metres).
    const PlanDrawing &planDrawing() const { return drawing_; }
    bool isPathVisible() const { return pathVisible_; }
    /// Whether the whole machine's swept envelope is drawn over the path (off by default).
    bool isEnvelopeVisible() const { return envelopeVisible_; }
    /// The envelope as drawn (PlanDrawing::envelopePath of the drawn plan, metres); empty
    /// while it is hidden.
    const QPainterPath &envelopeDrawing() const { return envelope_; }

    /// The path's marks (PathOverlay): pass numbers, arrows, highlight, the machine at the
    /// playback time; what the last paint drew of them, in widget pixels.
    const PathOverlay &pathOverlay() const { return overlay_; }
    const PathPicture &pathPicture() const { return pathPicture_; }
    /// What the tooltip says at a pixel; empty when no piece of the path is near it.
    QString pathToolTip(QPointF pixel) const;
    /// The view as shown (field, path and its marks; not the editing marks) into any paint
    /// device: the one routine for the screen's path and for the exports.
    FieldPicture paintPicture(QPainter &painter, const QRectF &viewport, PathPicture *path = nullptr) const;
    /// The view as a PNG of the widget's size times `scale`; false (and the file untouched)
    /// when it cannot be written.
    bool exportPng(const QString &fileName, double scale = 2.0) const;
    /// The view as an SVG drawing; false (and the file untouched) when it cannot be written.
    bool exportSvg(const QString &fileName) const;

    /// Editing (FieldEditing): a press on a corner drags it, a double click on an edge
    /// inserts one, Delete removes the selected one, the context menu does both and sets
    /// the start node. Drawing mode places a new field's corners with clicks; obstacle mode
    /// (obstacleModeAction()) does the same for the obstacles, the boundary held still.
    bool isDrawing() const { return editing_->isDrawing(); }
    /// Grid that placed and dragged corners snap to (0.1, 1, 10 m); 0 is off. [m]
    void setSnapStep(double metres) { editing_->setSnapStep(metres); }
    double snapStep() const { return editing_->snapStep(); }
    /// The selected corner (0-based), -1 if none.
    int selectedCorner() const { return editing_->selectedCorner(); }
    /// Why the field cannot be planned, as shown in the view; empty when it can.
    const QString &fieldProblem() const { return editing_->problemText(); }
    FieldEditing *editing() const { return editing_; }
    /// The checkable "Obstacles" action (objectName "actionObstacleMode") of the obstacle
    /// mode (FieldEditing), for the window's toolbar and Edit menu.
    QAction *obstacleModeAction() const { return editing_->obstacleModeAction(); }
    bool isObstacleMode() const { return editing_->isObstacleMode(); }
    /// The selected obstacle (-1 if none) and its corner (-1: the whole obstacle).
    ObstacleCorner selectedObstacleCorner() const { return editing_->selectedObstacleCorner(); }
    /// The context menu for `pixel`; null when there is nothing to offer.
    std::unique_ptr<QMenu> createContextMenu(QPointF pixel);

    QSize sizeHint() const override;
    QSize minimumSizeHint() const override;

public slots:
    void fitToField();
    void zoomIn();
    void zoomOut();
    /// Zooms by `factor` keeping the world point under `pixel` in place.
    void zoomAt(QPointF pixel, double factor);
    void setPathVisible(bool visible);
    /// Shows or hides the machine's swept envelope (a checkable "Machine envelope" action).
    void setEnvelopeVisible(bool visible);
    /// Drawing mode: clicks place corners; Enter, a double click or a click on the first
    /// corner closes the field (one "Draw field" step); Esc removes the last corner, then
    /// cancels.
    void startDrawing();
    void selectCorner(int index);
    /// Selects obstacle `obstacle`'s corner `corner` (-1: the whole obstacle; obstacle -1:
    /// none), e.g. from the corner table.
    void selectObstacleCorner(int obstacle, int corner);
    /// Off: mouse and keys only pan and zoom (playback).
    void setEditingEnabled(bool enabled) { editing_->setEnabled(enabled); }
    void setPassNumbersVisible(bool visible);
    /// A plan on convex cells: each cell's outline and driving order, the transits' arrows.
    void setCellsVisible(bool visible);
    void setDirectionArrowsVisible(bool visible);
    /// Marks a turn or a pass of the plan (PlanHighlight::turn(i), ::pass(i), {} for none).
    void setHighlight(furrow::PlanHighlight highlight);
    /// Shows the tractor and its implement at this time of the plan. [s]
    void setPlaybackTime(double seconds);
    void clearPlaybackTime();

signals:
    /// The cursor is over the view at this point of the local plane. [m]
    void cursorMoved(QPointF metres);
    void cursorLeft();
    void viewTransformChanged();
    /// For the window's status bar: how to draw, what was drawn.
    void statusMessage(const QString &message);
    /// fieldProblem() changed (empty: the field can be planned again).
    void fieldProblemChanged(const QString &problem);
    void selectedCornerChanged(int index);
    void drawingChanged(bool drawing);
    void obstacleModeChanged(bool on);
    /// The selected obstacle or its corner changed (-1: none; corner -1: the whole obstacle).
    void selectedObstacleCornerChanged(int obstacle, int corner);
    /// A different plan is drawn (its timeline, passes and turns may differ).
    void pathChanged();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void contextMenuEvent(QContextMenuEvent *event) override;
    bool event(QEvent *event) override;

private:
    void onProjectReplaced();
    void onFieldChanged();
    void onPlanChanged();
    void setViewTransform(const ViewTransform &view);
    ViewTransform fittedTransform() const;

    ProjectDocument *document_;
    FieldPainter painter_;
    ViewTransform view_;
    bool fitted_ {true};
    std::optional<QPointF> dragFrom_;
    FieldPicture picture_;
    std::shared_ptr<const Plan> drawnPlan_; ///< the plan drawing_ was built from
    PlanDrawing drawing_;
    bool pathVisible_ {true};
    bool envelopeVisible_ {false};
    QPainterPath envelope_; ///< of drawnPlan_, built while the envelope is shown
    FieldEditing *editing_ {nullptr};
    PathOverlay overlay_;
    PathPicture pathPicture_;
};

} // namespace furrow
