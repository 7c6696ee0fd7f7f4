// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/isoxml.h"

#include <QAbstractTableModel>

#include <utility>
#include <vector>

namespace furrow {

/// The partfields of an ISOXML TASKDATA.XML, one row each in file order (the row is
/// IsoxmlChoice::index): designator, id, the area the file states, whether it has a boundary
/// to import, and its holes and obstacles as core counts them (io/isoxml.h, isoxmlPartfields).
/// A partfield without a boundary is listed too, its row saying so: it cannot be imported.
class IsoxmlPartfieldModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { NameColumn, IdColumn, AreaColumn, BoundaryColumn, HolesColumn, ObstaclesColumn, ColumnCount };

    explicit IsoxmlPartfieldModel(QObject *parent = nullptr);

    void setPartfields(std::vector<IsoxmlPartfield> partfields);
    /// The partfield of a row; nullptr outside the rows.
    const IsoxmlPartfield *partfield(int row) const;

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    std::vector<IsoxmlPartfield> partfields_;
};

} // namespace furrow
