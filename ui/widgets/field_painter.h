// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/field.h"
#include "widgets/plan_drawing.h"
#include "widgets/view_transform.h"

#include <QColor>
#include <QCoreApplication>
#include <QList>
#include <QPainterPath>
#include <QPen>
#include <QPointF>
#include <QPolygonF>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <utility>

class QLocale;
class QPainter;

namespace furrow {

/// Colours and sizes of a drawn field. Fixed "paper" colours, so that the screen and
/// exported pictures look the same.
struct FieldStyle {
    QColor background {0xfb, 0xfa, 0xf5};
    QColor grid {0xe4, 0xe2, 0xd8};
    QColor fill {0xdc, 0xe9, 0xc6};
    QColor boundary {0x3d, 0x5a, 0x25};
    QColor guidingEdge {0xd3, 0x5f, 0x16};
    QColor node {0x2b, 0x2b, 0x2b};
    QColor text {0x22, 0x22, 0x22};
    QColor mutedText {0x5c, 0x5c, 0x5c};
    QColor work {0x1d, 0x4e, 0x89};
    QColor turn {0x9b, 0x2f, 0xae};
    QColor transit {0x55, 0x55, 0x55};
    QColor unworked {0xc6, 0x28, 0x28};
    QColor invalid {0xd3, 0x1b, 0x1b};   ///< a field that cannot be planned, and why
    QColor selection {0x1e, 0x6f, 0xd9}; ///< the selected corner, the corners being drawn
    QColor envelope {0xe0, 0x8a, 0x1c, 0x60}; ///< the machine's swept envelope, semi-transparent
    QColor obstacleFill {0xef, 0xea, 0xdc};   ///< inside an obstacle: not field, the paper showing
    QColor obstacleHatch {0x9c, 0x8c, 0x6c};  ///< the hatching and outline of an obstacle
    QColor obstacleMargin {0x8c, 0x5b, 0x1e}; ///< the dashed outline of its safety margin
    double boundaryWidth {2.0};    // [px]
    double guidingEdgeWidth {5.0}; // [px]
    double nodeRadius {4.5};       // [px]
    double obstacleNodeRadius {3.5}; // [px] an obstacle's corners, smaller than the boundary's
    double workWidth {1.6};        // [px] the path is drawn in pixels, whatever the zoom
    double turnWidth {1.4};        // [px]
    double transitWidth {1.0};     // [px]
    double outOfDateOpacity {0.35}; ///< a plan of older inputs is drawn faded
    double margin {12.0};          // [px] between the picture's edge and its annotations
};

/// What one paint drew, in pixels: for hit-testing (later the field editor) and for tests.
struct FieldPicture {
    QPolygonF boundary;            ///< the finite vertices on screen, in input order
    QList<int> nodeNumbers;        ///< the 1-based number drawn at each node
    QList<QPointF> nodes;          ///< where each numbered node was drawn
    QList<QRectF> nodeLabels;      ///< the box of each number
    bool guidingEdgeDrawn {false};
    double scaleBarLength {0.0};   ///< [m] 0 when no scale bar was drawn
    QRectF scaleBar;               ///< the bar itself, without its label
    double gridStep {0.0};         ///< [m] 0 when no grid was drawn
    int pathPieces {0};            ///< pieces of the plan's path drawn
    QList<PlanDrawing::Stroke> strokes; ///< the path's strokes drawn, in drawing order
    QRectF pathBounds;             ///< box of the drawn path; null when none was drawn
    bool unworkedDrawn {false};
    bool envelopeDrawn {false};    ///< the machine's swept envelope was drawn
    bool cellsDrawn {false};       ///< a plan on convex cells, its cells shown (named in the legend)
    bool planOutOfDate {false};    ///< the path drawn is of older inputs (faded)
    QStringList legend;            ///< the legend's entries, top to bottom
    QRectF legendBox;              ///< where the legend covers the picture; null without one
    bool fieldInvalid {false};     ///< the boundary was drawn red: it cannot be planned
    QList<int> problemCorners;     ///< corners (0-based) marked as where a problem is
    QList<int> problemEdges;       ///< edges (from corner i to i + 1) marked
    QString problemText;           ///< the reason shown in the view
    QRectF problemBanner;          ///< where the reason was shown
    QList<QPolygonF> obstacles;    ///< each obstacle's finite corners on screen, in the field's order
    QList<QPainterPath> obstacleMargins; ///< each obstacle's margin outline on screen; empty for margin 0
    QStringList obstacleLabels;    ///< each obstacle's label as drawn (its name, else "Obstacle 2")
    QList<std::pair<int, int>> problemObstacleCorners; ///< (obstacle, corner), 0-based, marked
    QList<std::pair<int, int>> problemObstacleEdges;   ///< (obstacle, edge from corner i to i + 1) marked
    QList<int> problemObstacles;   ///< obstacles outlined as where a problem is (no one corner)
};

/// Draws a field to scale through a ViewTransform: one routine for the screen and for
/// exported pictures (after LabPlot's exportPaint). The layers are separate so that the
/// path view can put the path between the field and its nodes.
class FieldPainter {
    Q_DECLARE_TR_FUNCTIONS(FieldPainter)

public:
    explicit FieldPainter(FieldStyle style = {});

    const FieldStyle &style() const { return style_; }
    /// Whether the path's overlay shows a plan's cells (PathOverlay::setCellsVisible): the
    /// legend names them then.
    void setCellsShown(bool shown) { cellsShown_ = shown; }

    /// Every layer in order; `viewport` is the whole picture in pixels.
    FieldPicture paint(QPainter &painter, const Field &field, const ViewTransform &view, const QRectF &viewport) const;
    /// The same with the plan's path between the field and the nodes; `plan` may be null.
    /// `outOfDate`: the plan is of older inputs, drawn faded. `envelope` (may be null): the
    /// machine's swept envelope in metres, tinted under the path and named in the legend.
    FieldPicture paint(QPainter &painter, const Field &field, const PlanDrawing *plan, bool outOfDate,
                       const ViewTransform &view, const QRectF &viewport,
                       const QPainterPath *envelope = nullptr) const;

    void paintBackground(QPainter &painter, const ViewTransform &view, const QRectF &viewport, FieldPicture &picture) const;
    void paintField(QPainter &painter, const Field &field, const ViewTransform &view, const QRectF &viewport,
                    FieldPicture &picture) const;
    /// The obstacles over the field's fill: each ring filled and hatched (not field); part of
    /// paintField().
    void paintObstacles(QPainter &painter, const Field &field, const ViewTransform &view, const QRectF &viewport,
                        FieldPicture &picture) const;
    /// Over the path: each obstacle's outline, its safety margin as a dashed outline grown by
    /// the margin, its label and its corners; part of paintNodes(), after paintObstacles().
    void paintObstacleMarks(QPainter &painter, const Field &field, const ViewTransform &view,
                            const QRectF &viewport, FieldPicture &picture) const;
    /// The unworked areas (hatched) and the path, in pixels of constant width.
    void paintPlan(QPainter &painter, const PlanDrawing &plan, bool outOfDate, const ViewTransform &view,
                   const QRectF &viewport, FieldPicture &picture) const;
    void paintNodes(QPainter &painter, const Field &field, const ViewTransform &view, const QRectF &viewport,
                    FieldPicture &picture) const;
    /// The whole machine's swept envelope (PlanDrawing::envelopePath, metres) filled
    /// semi-transparent with a thin outline, over the path.
    void paintEnvelope(QPainter &painter, const QPainterPath &envelope, bool outOfDate, const ViewTransform &view,
                       const QRectF &viewport, FieldPicture &picture) const;
    /// Title (name and area), scale bar and legend, in pixels on top of everything.
    void paintAnnotations(QPainter &painter, const Field &field, const ViewTransform &view, const QRectF &viewport,
                          FieldPicture &picture) const;
    /// A field that cannot be planned: its boundary red, the corners and edges the
    /// `problems` name marked, and their reason in a banner (on top of everything).
    void paintProblems(QPainter &painter, const Field &field, const Problems &problems, const ViewTransform &view,
                       const QRectF &viewport, FieldPicture &picture) const;
    /// The errors among `problems` worded, one a line: the reason paintProblems() shows.
    static QString problemText(const Problems &problems);
    /// `text` in a box at the top right of `viewport`, edged in `accent`; returns the box.
    QRectF paintMessage(QPainter &painter, const QString &text, const QColor &accent, const QRectF &viewport) const;

    /// The legend's entries, top to bottom (only those drawn are shown).
    enum class LegendEntry { GuidingEdge, Work, Turn, Reversing, Transit, Unworked, Envelope, Obstacle, ObstacleMargin, Cell };
    static constexpr int kLegendEntryCount = 10;
    static QString legendText(LegendEntry entry);
    /// How wide the legend is with every entry. [px]
    double legendWidth(const QFont &font) const;

    /// The part of `viewport` the field itself should be fitted into: without the title band,
    /// the scale bar band and room for the node numbers.
    /// `fieldSize` [m], when known, chooses where the legend goes (beside or below the field).
    QRectF fieldArea(const QRectF &viewport, const QFont &font, const QSizeF &fieldSize = QSizeF()) const;

    /// Bounding box of the finite vertices [m]; null when there are none.
    static QRectF bounds(const Field &field);
    /// The longest 1, 2 or 5 × 10^k metres not longer than `maximum` [m].
    static double niceLength(double maximum);
    /// "1.33 ha" or "13,300 m²": in the unit of the preferences (widgets/display_units.h).
    static QString areaText(double squareMetres, const QLocale &locale);
    /// The field's area as the GUI shows it: "3.42 ha", or with obstacles the net area
    /// (Field::netArea) and how many: "3.42 ha net, 2 obstacles".
    static QString areaSummary(const Field &field, const QLocale &locale);
    /// What an obstacle's label says: its name, else "Obstacle 2" (`index` 0-based).
    static QString obstacleLabel(const Field &field, int index);
    /// The obstacle's ring grown by its margin, on the local plane [m]: the outline the
    /// machine keeps out of, core's (geometry/decomposition.h grownObstacle, mitred corners).
    /// Empty when the margin is 0 or not a number, or a corner is not.
    static QPainterPath marginOutline(const Obstacle &obstacle);
    /// "50 m" or "2 km".
    static QString lengthText(double metres, const QLocale &locale);
    /// The pen a stroke of the path is drawn with (cosmetic: its width is in pixels).
    QPen strokePen(PlanDrawing::Stroke stroke) const;

private:
    FieldStyle style_;
    bool cellsShown_ {true};
};

} // namespace furrow
