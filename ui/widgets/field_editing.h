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

class QAction;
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

/// A corner of an obstacle's ring (both 0-based); invalid when either is -1.
struct ObstacleCorner {
    int obstacle {-1};
    int corner {-1};
    bool isValid() const { return obstacle >= 0 && corner >= 0; }
    bool operator==(const ObstacleCorner &) const = default;
};

/// The obstacle edits that the drawing and the corner table share (issue 11), each one undo
/// step through ProjectDocument::editField; the boundary and the start node stay as they are.
/// Obstacles are numbered from 0 here and from 1 for people ("Obstacle 2"), as ProblemText does.
class ObstacleEdits {
    Q_DECLARE_TR_FUNCTIONS(ObstacleEdits)

public:
    /// An obstacle keeps at least this many corners: a corner edit never leaves fewer.
    static constexpr int kMinimumCorners = 3;
    /// The side of the square obstacle added without a drawing (the corner table's button) as a
    /// share of the field's extent, and never smaller than kSmallestNewSide. [1], [m]
    static constexpr double kNewObstacleShare = 0.1;
    static constexpr double kSmallestNewSide = 1.0;

    /// What people call obstacle `index`: its name, else "Obstacle 3".
    static QString displayName(const Field &field, int index);
    /// A new obstacle after the others.
    static void addObstacle(ProjectDocument &document, Obstacle obstacle, const QString &text = QString());
    /// A square obstacle (kNewObstacleShare of the field's extent) at the middle of the
    /// boundary's box, to be moved into place by typing its corners; returns its index.
    static int addSquareObstacle(ProjectDocument &document);
    static void removeObstacle(ProjectDocument &document, int index);
    /// Corner `corner` of obstacle `obstacle` moved to `to` [m]; a drag merges with
    /// cornerMergeKey() until ProjectDocument::endEditSession().
    static void moveCorner(ProjectDocument &document, ObstacleCorner at, Vec2 to, const QString &text,
                           const QString &mergeKey = QString());
    /// A new corner at `at` [m] that becomes corner `index` of obstacle `obstacle`.
    static void insertCorner(ProjectDocument &document, int obstacle, int index, Vec2 at);
    /// The corners at `indices` removed in one step; false (nothing changed) when fewer than
    /// kMinimumCorners would stay: then the whole obstacle is to be deleted instead.
    static bool removeCorners(ProjectDocument &document, int obstacle, QList<int> indices);
    /// The whole ring replaced (corners pasted).
    static void replaceCorners(ProjectDocument &document, int obstacle, std::vector<Vec2> ring, const QString &text);
    /// The safety margin [m]; a spin box being typed into merges with marginMergeKey().
    static void setMargin(ProjectDocument &document, int obstacle, double metres, const QString &mergeKey = QString());
    static void setName(ProjectDocument &document, int obstacle, const QString &name,
                        const QString &mergeKey = QString());

    /// "field/obstacle/2/corner/3": the merge key of a drag of that corner.
    static QString cornerMergeKey(ObstacleCorner at);
    static QString marginMergeKey(int obstacle);
    static QString nameMergeKey(int obstacle);

    /// The obstacle corner whose marker is nearest `pixel` within `radius` pixels; invalid if none.
    static ObstacleCorner cornerAt(const Field &field, const ViewTransform &view, QPointF pixel, double radius);
    /// The obstacle edge (corner = the edge from corner i to i + 1) nearest `pixel` within
    /// `distance` pixels, and its point nearest `pixel` [m]; invalid if none.
    static ObstacleCorner edgeAt(const Field &field, const ViewTransform &view, QPointF pixel, double distance,
                                 Vec2 *nearest = nullptr);
    /// The obstacle whose ring holds `point` [m]; -1 if none (the last drawn wins).
    static int obstacleAt(const Field &field, Vec2 point);

private:
    static bool valid(const Field &field, int obstacle);
};

/// The field view's editing: drawing a new field corner by corner, dragging, inserting and
/// deleting corners, the start node, and the field's problems drawn in the view. The view
/// hands it its mouse and key events first; it edits only through CornerEdits.
///
/// Obstacle mode (obstacleModeAction(), checkable): the boundary holds still and the
/// obstacles are edited instead: clicks on open ground place a new obstacle's corners
/// (Enter, a double click or a click on its first corner closes it; Esc cancels it), an
/// obstacle's corner drags, a double click on its edge inserts a corner, Delete removes the
/// selected corner (never below three) or the selected obstacle, Shift+Delete the obstacle.
/// Every edit goes through ObstacleEdits.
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

    /// The checkable "Obstacles" action (objectName "actionObstacleMode", Ctrl+Shift+O) that
    /// turns obstacle mode on and off, for the window's toolbar and Edit menu.
    QAction *obstacleModeAction() const { return obstacleModeAction_; }
    bool isObstacleMode() const { return obstacleMode_; }
    void setObstacleMode(bool on);
    /// A new obstacle's corners are being placed (obstacle mode).
    bool isPlacingObstacle() const { return placingObstacle_; }
    /// Closes the placed corners into a new obstacle ("Add obstacle"); false with fewer than three.
    bool finishObstacle();
    /// Drops the placed corners without touching the document.
    void cancelObstacle();
    /// The selected obstacle (0-based, -1 if none) and its selected corner (-1 if none).
    int selectedObstacle() const { return selectedObstacle_; }
    ObstacleCorner selectedObstacleCorner() const { return {selectedObstacle_, selectedObstacleCorner_}; }
    /// Selects obstacle `obstacle` (-1: none) and its corner `corner` (-1: the whole obstacle).
    void selectObstacleCorner(int obstacle, int corner);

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
    void obstacleModeChanged(bool on);
    /// The selected obstacle or its corner changed (-1: none; corner -1: the whole obstacle).
    void selectedObstacleCornerChanged(int obstacle, int corner);

private:
    void onFieldChanged();
    void removeLastDrawnCorner();
    /// A click while a ring is drawn (the boundary, or an obstacle being placed): on the first
    /// corner with at least `leastToClose` placed, `finish`; elsewhere the next corner.
    void placeCorner(const QMouseEvent &event, const ViewTransform &view, std::size_t leastToClose,
                     bool (FieldEditing::*finish)());
    bool obstacleMousePress(const QMouseEvent &event, const ViewTransform &view);
    bool obstacleDoubleClick(const QMouseEvent &event, const ViewTransform &view);
    bool obstacleKeyPress(const QKeyEvent &event);
    void populateObstacleMenu(QMenu &menu, QPointF pixel, const ViewTransform &view);
    /// Deletes the selected corner, or the obstacle when `whole` or no corner is selected.
    void deleteObstacleSelection(bool whole);
    void askMargin(int obstacle);
    void askName(int obstacle);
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
    QAction *obstacleModeAction_ {nullptr};
    bool obstacleMode_ {false};
    bool placingObstacle_ {false}; ///< drawn_ and hover_ hold the new obstacle's corners
    int selectedObstacle_ {-1};
    int selectedObstacleCorner_ {-1};
    ObstacleCorner draggedObstacleCorner_;
};

} // namespace furrow
