// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <QAbstractTableModel>
#include <QString>

#include <optional>

namespace furrow {

class ProjectDocument;

/// The field's corners as a table: one row a corner in the boundary's order (the vertical
/// header is the corner's number, the start node in bold), columns x and y in metres.
///
/// It only listens to the document; a typed coordinate becomes one undoable edit through
/// CornerEdits, the same as a corner dragged in the view, so table and drawing never differ.
class CornerTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { XColumn, YColumn, ColumnCount };
    /// Coordinates are shown to the millimetre (kVertexTolerance); edited in full.
    static constexpr int kShownDecimals = 3;

    explicit CornerTableModel(ProjectDocument *document, QObject *parent = nullptr);

    ProjectDocument *document() const { return document_; }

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

private:
    void onFieldChanged();
    QString problemsAt(int row) const;

    ProjectDocument *document_;
    int rows_ {0};
    Problems problems_;
};

} // namespace furrow
