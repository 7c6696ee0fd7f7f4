// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "model/field.h"
#include "model/problem.h"

#include <QAbstractTableModel>
#include <QString>

#include <optional>
#include <vector>

namespace furrow {

class ProjectDocument;

/// The corners of one of the field's rings as a table: the boundary's (the vertical header
/// is the corner's number, the start node in bold) or one obstacle's (setRing()), one row a
/// corner in the ring's order, columns x and y in metres.
///
/// It only listens to the document; a typed coordinate becomes one undoable edit through
/// CornerEdits (ObstacleEdits for an obstacle), the same as a corner dragged in the view, so
/// table and drawing never differ. An obstacle's problems (subject "obstacles") show on its
/// own rows, never on the boundary's.
class CornerTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { XColumn, YColumn, ColumnCount };
    /// Coordinates are shown to the millimetre (kVertexTolerance); edited in full.
    static constexpr int kShownDecimals = 3;

    explicit CornerTableModel(ProjectDocument *document, QObject *parent = nullptr);

    /// The ring of the boundary, for setRing() and ring().
    static constexpr int kBoundaryRing = -1;

    ProjectDocument *document() const { return document_; }

    /// Which ring the rows are: kBoundaryRing or an obstacle (0-based). An obstacle that goes
    /// (deleted, undone) gives the boundary back.
    int ring() const { return ring_; }
    void setRing(int obstacle);
    /// The corners of ring(). [m]
    const std::vector<Vec2> &corners() const;
    /// Why row `row`'s corner is at fault (core's validate, worded); empty when it is not.
    QString problemsAt(int row) const;

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex &index, const QVariant &value, int role = Qt::EditRole) override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;
    Qt::ItemFlags flags(const QModelIndex &index) const override;

    /// A coordinate as a person types it: in their locale ("12,5" in German), else in the
    /// C locale ("12.5" anywhere); nothing for text that is not a finite number.
    static std::optional<double> parseCoordinate(const QString &text);

signals:
    /// A typed value was not taken, and why (shown beside the table).
    void editRefused(const QString &reason);
    /// ring() changed (by setRing() or because its obstacle went).
    void ringChanged(int obstacle);

private:
    void onFieldChanged();
    /// Keeps what the ring shown is, to follow it when obstacles come and go; the boundary
    /// when ring_ names no obstacle.
    void remember();

    ProjectDocument *document_;
    int ring_ {kBoundaryRing};
    std::optional<Obstacle> shown_; ///< the obstacle shown, as it was at the last change
    std::size_t obstacleCount_ {0};
    int rows_ {0};
    Problems problems_;
};

} // namespace furrow
