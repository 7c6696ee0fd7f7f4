// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "io/gis_import.h"

#include <QAbstractTableModel>

#include <optional>
#include <vector>

namespace furrow {

/// The polygon features of a GIS file, one row each over all its layers: layer, feature
/// (counted from 1, as furrow-cli import --feature takes it), name, corners, area. A
/// multipolygon of several parts has a row per part ("3, part 2 of 4", that part's corners
/// and area): each part is a field of its own.
class GisFeatureModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { LayerColumn, FeatureColumn, NameColumn, CornersColumn, AreaColumn, ColumnCount };

    explicit GisFeatureModel(QObject *parent = nullptr);

    void setContents(const GisContents &contents);
    /// The feature of a row; nullptr outside the rows.
    const GisFeature *feature(int row) const;
    /// The part of a multipolygon a row holds (0-based, GisChoice::part); none for a polygon.
    std::optional<int> part(int row) const;

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    struct Row {
        std::size_t feature;      ///< in features_
        std::optional<int> part;  ///< in its partList
    };
    const GisPart *partOf(int row) const;

    std::vector<GisFeature> features_;
    std::vector<Row> rows_;
};

} // namespace furrow
