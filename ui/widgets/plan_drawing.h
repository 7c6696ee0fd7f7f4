// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/plan.h"

#include <QLineF>
#include <QList>
#include <QPainterPath>
#include <QRectF>

#include <array>
#include <vector>

namespace furrow {

/// A plan's path as painter paths in the field's plane (metres, y up), built once per plan
/// and drawn through the view's transform at every paint, so that zooming and panning
/// never walk the pieces again.
///
/// Arcs are exact circular arcs (QPainterPath::arcTo) from each piece's start, heading and
/// curvature; every piece starts and ends where core says (PathPiece::end()).
class PlanDrawing {
public:
    /// The strokes, each drawn with its own pen.
    enum class Stroke {
        WorkForward,
        WorkReverse,
        TurnForward,
        TurnReverse,
        Transit,
    };
    static constexpr int kStrokeCount = 5;

    PlanDrawing() = default;
    explicit PlanDrawing(const Plan &plan);

    const QPainterPath &stroke(Stroke stroke) const { return strokes_[std::size_t(stroke)]; }
    /// A solid stroke (work and turns forward) also as straight segments, its arcs as chords
    /// within kChordTolerance: mapped to pixels and drawn with QPainter::drawLines they paint
    /// some 30 times faster than the path, which a corner drag needs. Empty for the dashed
    /// and dotted strokes, whose dashes must run on across pieces.
    const QList<QLineF> &lines(Stroke stroke) const { return lines_[std::size_t(stroke)]; }
    /// How far a chord of lines() strays from its arc at most. [m]
    static constexpr double kChordTolerance = 0.01;
    /// The unworked areas, all reasons together (a hatched fill).
    const QPainterPath &unworked() const { return unworked_; }
    /// A plan on convex cells (Plan::cells): every cell's outline, one closed subpath each in
    /// the order of Plan::cells [m]; empty for a plan without cells. The path view draws them
    /// with their order (PathOverlay); a legend can name them when this is not empty.
    const QPainterPath &cellOutlines() const { return cellOutlines_; }
    /// How many cells the plan has (0 for a field planned whole).
    int cellCount() const { return cellCount_; }
    /// How many pieces the strokes hold.
    int pieceCount() const { return pieceCount_; }
    /// The box of every stroke [m]; null when there are none.
    QRectF pathBounds() const { return pathBounds_; }
    bool isEmpty() const { return pieceCount_ == 0 && unworked_.isEmpty(); }

    /// Which stroke a piece belongs to.
    static Stroke strokeOf(const PathPiece &piece);
    /// Whether a piece can be drawn (finite and longer than zero).
    static bool isDrawable(const PathPiece &piece);
    /// Adds one piece to a path as the strokes hold it (exact arcs), continuing the path's
    /// last subpath when the piece starts where it ended.
    static void addPiece(QPainterPath &path, const PathPiece &piece);
    /// The indices into Plan::pieces of every piece the strokes hold, in order.
    const std::vector<int> &drawnPieces() const { return drawnPieces_; }

    /// The whole machine's swept envelope (core's sweptEnvelope: tractor and implement
    /// outlines along the path) as one winding-filled path in metres, so that a
    /// semi-transparent fill shows the union evenly. Built on demand: it is costlier than
    /// the strokes and shown only when asked for.
    static QPainterPath envelopePath(const Plan &plan);

private:
    std::vector<int> drawnPieces_;
    std::array<QPainterPath, kStrokeCount> strokes_;
    std::array<QList<QLineF>, kStrokeCount> lines_;
    QPainterPath unworked_;
    QPainterPath cellOutlines_;
    int cellCount_ {0};
    int pieceCount_ {0};
    QRectF pathBounds_;
};

} // namespace furrow
