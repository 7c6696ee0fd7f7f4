// SPDX-License-Identifier: GPL-3.0-or-later
#include "exchange/gis_feature_model.h"

#include "widgets/display_units.h"

#include <QLocale>

namespace furrow {

GisFeatureModel::GisFeatureModel(QObject *parent) : QAbstractTableModel(parent)
{
    // Areas follow the unit chosen in the preferences.
    connect(DisplayUnits::instance(), &DisplayUnits::areaUnitChanged, this, [this] {
        if (!rows_.empty())
            emit dataChanged(index(0, AreaColumn), index(rowCount() - 1, AreaColumn), {Qt::DisplayRole});
    });
}

void GisFeatureModel::setContents(const GisContents &contents)
{
    beginResetModel();
    features_.clear();
    rows_.clear();
    for (const GisLayer &layer : contents.layers)
        features_.insert(features_.end(), layer.polygons.begin(), layer.polygons.end());
    for (std::size_t f = 0; f < features_.size(); ++f) {
        if (features_[f].partList.empty())
            rows_.push_back(Row {f, std::nullopt});
        for (const GisPart &part : features_[f].partList)
            rows_.push_back(Row {f, part.partIndex});
    }
    endResetModel();
}

const GisFeature *GisFeatureModel::feature(int row) const
{
    return row >= 0 && std::size_t(row) < rows_.size() ? &features_[rows_[std::size_t(row)].feature] : nullptr;
}

std::optional<int> GisFeatureModel::part(int row) const
{
    return row >= 0 && std::size_t(row) < rows_.size() ? rows_[std::size_t(row)].part : std::nullopt;
}

const GisPart *GisFeatureModel::partOf(int row) const
{
    const GisFeature *f = feature(row);
    const std::optional<int> k = part(row);
    return f != nullptr && k ? &f->partList.at(std::size_t(*k)) : nullptr;
}

int GisFeatureModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(rows_.size());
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
    const GisPart *part = partOf(index.row());
    const std::optional<double> &area = part != nullptr ? part->area : f->area;
    switch (Column(index.column())) {
    case LayerColumn:
        return QString::fromStdString(f->layer);
    case FeatureColumn:
        if (part != nullptr)
            return tr("%1, part %2 of %3")
                .arg(locale.toString(f->featureIndex + 1), locale.toString(part->partIndex + 1),
                     locale.toString(f->parts));
        return locale.toString(f->featureIndex + 1);
    case NameColumn:
        return QString::fromStdString(f->name);
    case CornersColumn:
        return locale.toString(qulonglong(part != nullptr ? part->corners : f->corners));
    case AreaColumn:
        return area ? areaText(*area, locale) : tr("unknown");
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
