// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "model/problem.h"
#include "widgets/view_transform.h"

#include <QCoreApplication>
#include <QList>
#include <QObject>
#include <QPointF>
#include <QRectF>
#include <QString>

#include <optional>
#include <vector>

class QKeyEvent;
class QMenu;
class QMouseEvent;
class QPainter;

namespace furrow {

class FieldPainter;
struct FieldPicture;
class ProjectDocument;

/// The corner edits that the drawing and the corner table share. Each is one undo step
/// through ProjectDocument; when corners come and go the start node stays on the same
/// corner (field and start node change in one step).
class CornerEdits {
    Q_DECLARE_TR_FUNCTIONS(CornerEdits)

public:
    /// Corner `index` (0-based) moved to `to` [m]. Edits with the same `mergeKey` merge
    /// (a drag: vertexMergeKey(index)) until ProjectDocument::endEditSession().
    static void moveCorner(ProjectDocument &document, int index, Vec2 to, const QString &text,
                           const QString &mergeKey = QString());
    /// A new corner at `at` [m] that becomes corner `index` (0-based; the size appends).
    static void insertCorner(ProjectDocument &document, int index, Vec2 at);
    /// The corners at `indices` (0-based) removed, in one step.
    static void removeCorners(ProjectDocument &document, QList<int> indices);
    /// The whole boundary replaced (a field drawn, corners pasted); the name stays.
    static void replaceCorners(ProjectDocument &document, std::vector<Vec2> boundary, const QString &text);
    /// Corner `index` (0-based) becomes the start node (PlanSettings::startNode, 1-based).
    static void setStartNode(ProjectDocument &document, int index);

    /// "field/vertex/3": the merge key of a drag of corner `index`.
    static QString vertexMergeKey(int index);
    /// `point` on the grid of `step` metres; unchanged when `step` is 0 (snapping off).
    static Vec2 snapped(Vec2 point, double step);
    /// The corner whose marker is nearest `pixel` within `radius` pixels; -1 if none.
    static int cornerAt(const Field &field, const ViewTransform &view, QPointF pixel, double radius);
    /// The edge (from corner i to i + 1) nearest `pixel` within `distance` pixels, and the
    /// point of it nearest `pixel` [m]; -1 if none.
    static int edgeAt(const Field &field, const ViewTransform &view, QPointF pixel, double distance,
                      Vec2 *nearest = nullptr);

private:
    static void commit(ProjectDocument &document, Field field, int startNode, const QString &text,
                       const QString &mergeKey = QString());
};

/// The field view's editing: drawing a new field corner by corner, dragging, inserting and
/// deleting corners, the start node, and the field's problems drawn in the view. The view
/// hands it its mouse and key events first; it edits only through CornerEdits.
class FieldEditing : public QObject {
    Q_OBJECT

public:
    /// A press this close to a corner's marker grabs the corner. [px]
    static constexpr double kCornerHitRadius = 8.0;
    /// A double click this close to an edge inserts a corner on it. [px]
    static constexpr double kEdgeHitDistance = 6.0;
    /// The side of the square shown when there is no field to fit (New). [m]
    static constexpr double kEmptyFieldExtent = 200.0;

    explicit FieldEditing(ProjectDocument *document, QObject *parent = nullptr);

    /// Drawing mode: clicks place corners; they stay here until the field is closed.
    void startDrawing();
    /// Ends drawing without touching the document.
    void cancelDrawing();
    /// Closes the drawn corners into the document's field ("Draw field"); false when fewer
    /// than three were placed.
    bool finishDrawing();
    bool isDrawing() const { return drawing_; }
    /// The corners placed so far while drawing. [m]
    const std::vector<Vec2> &drawnCorners() const { return drawn_; }

    /// Grid that placed and dragged corners snap to [m]; 0 is off.
    void setSnapStep(double metres);
    double snapStep() const { return snapStep_; }

    /// Off: the view only looks (mouse and keys pan and zoom).
    void setEnabled(bool enabled);
    bool isEnabled() const { return enabled_; }

    /// The selected corner (0-based), -1 if none.
    int selectedCorner() const { return selected_; }
    void selectCorner(int index);

    /// The field's problems (core's validate), none for an empty field.
    const Problems &fieldProblems() const { return problems_; }
    /// Why the field cannot be planned, worded; empty when it can.
    const QString &problemText() const { return problemText_; }

    /// Each returns whether it used the event; the view pans and zooms with the others.
    bool mousePress(const QMouseEvent &event, const ViewTransform &view);
    bool mouseMove(const QMouseEvent &event, const ViewTransform &view);
    bool mouseRelease(const QMouseEvent &event);
    bool mouseDoubleClick(const QMouseEvent &event, const ViewTransform &view);
    bool keyPress(const QKeyEvent &event);
    /// The cursor for `pixel`: over a corner that can be grabbed, over the first corner
    /// while a click there closes the drawn field, else the cross.
    Qt::CursorShape cursorAt(QPointF pixel, const ViewTransform &view) const;
    /// Adds the editing actions for `pixel` to `menu`; false when there are none.
    bool populateContextMenu(QMenu &menu, QPointF pixel, const ViewTransform &view);

    /// The field's problems, the selection and the corners being drawn, over the picture.
    void paint(QPainter &painter, const FieldPainter &fieldPainter, const ViewTransform &view,
               const QRectF &viewport, FieldPicture &picture) const;

    /// The box to fit when `world` (the field's bounds) has no size: kEmptyFieldExtent
    /// square around its centre, so that there is a grid to click on. [m]
    static QRectF extentToFit(const QRectF &world);

signals:
    /// Something drawn changed: the view repaints.
    void changed();
    void drawingChanged(bool drawing);
    void selectedCornerChanged(int index);
    /// A message for the window's status bar.
    void statusMessage(const QString &message);
    /// problemText() changed.
    void fieldProblemChanged(const QString &problem);

private:
    void onFieldChanged();
    void removeLastDrawnCorner();
    Vec2 worldPoint(QPointF pixel, const ViewTransform &view) const;

    ProjectDocument *document_;
    bool enabled_ {true};
    bool drawing_ {false};
    std::vector<Vec2> drawn_;   // [m]
    std::optional<Vec2> hover_; // [m] where the next corner would go
    double snapStep_ {0.0};     // [m]
    int selected_ {-1};
    int dragged_ {-1};
    Vec2 dragOffset_ {0.0, 0.0}; // [m] from the cursor to the grabbed corner
    Problems problems_;
    QString problemText_;
};

} // namespace furrow
