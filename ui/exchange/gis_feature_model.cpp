// SPDX-License-Identifier: GPL-3.0-or-later
#include "exchange/gis_feature_model.h"

#include "widgets/display_units.h"

#include <QLocale>

namespace furrow {

GisFeatureModel::GisFeatureModel(QObject *parent) : QAbstractTableModel(parent)
{
    // Areas follow the unit chosen in the preferences.
    connect(DisplayUnits::instance(), &DisplayUnits::areaUnitChanged, this, [this] {
        if (!features_.empty())
            emit dataChanged(index(0, AreaColumn), index(rowCount() - 1, AreaColumn), {Qt::DisplayRole});
    });
}

void GisFeatureModel::setContents(const GisContents &contents)
{
    beginResetModel();
    features_.clear();
    for (const GisLayer &layer : contents.layers)
        features_.insert(features_.end(), layer.polygons.begin(), layer.polygons.end());
    endResetModel();
}

const GisFeature *GisFeatureModel::feature(int row) const
{
    return row >= 0 && std::size_t(row) < features_.size() ? &features_[std::size_t(row)] : nullptr;
}

int GisFeatureModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(features_.size());
}

int GisFeatureModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant GisFeatureModel::data(const QModelIndex &index, int role) const
{
    const GisFeature *f = feature(index.row());
    if (f == nullptr)
        return {};
    const bool number = index.column() == FeatureColumn || index.column() == CornersColumn || index.column() == AreaColumn;
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::Alignment((number ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter));
    if (role != Qt::DisplayRole)
        return {};
    const QLocale locale;
    switch (Column(index.column())) {
    case LayerColumn:
        return QString::fromStdString(f->layer);
    case FeatureColumn:
        return locale.toString(f->featureIndex + 1);
    case NameColumn:
        return QString::fromStdString(f->name);
    case CornersColumn:
        return locale.toString(qulonglong(f->corners));
    case AreaColumn:
        return f->area ? areaText(*f->area, locale) : tr("unknown");
    case ColumnCount:
        break;
    }
    return {};
}

QVariant GisFeatureModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return QLocale().toString(section + 1);
    switch (Column(section)) {
    case LayerColumn:
        return tr("Layer");
    case FeatureColumn:
        return tr("Feature");
    case NameColumn:
        return tr("Name");
    case CornersColumn:
        return tr("Corners");
    case AreaColumn:
        return tr("Area");
    case ColumnCount:
        break;
    }
    return {};
}

} // namespace furrow
