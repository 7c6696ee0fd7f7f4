// SPDX-License-Identifier: GPL-3.0-or-later
#include "exchange/isoxml_partfield_model.h"

#include "widgets/display_units.h"

#include <QLocale>

namespace furrow {

IsoxmlPartfieldModel::IsoxmlPartfieldModel(QObject *parent) : QAbstractTableModel(parent)
{
    // Areas follow the unit chosen in the preferences.
    connect(DisplayUnits::instance(), &DisplayUnits::areaUnitChanged, this, [this] {
        if (!partfields_.empty())
            emit dataChanged(index(0, AreaColumn), index(rowCount() - 1, AreaColumn), {Qt::DisplayRole});
    });
}

void IsoxmlPartfieldModel::setPartfields(std::vector<IsoxmlPartfield> partfields)
{
    beginResetModel();
    partfields_ = std::move(partfields);
    endResetModel();
}

const IsoxmlPartfield *IsoxmlPartfieldModel::partfield(int row) const
{
    return row >= 0 && std::size_t(row) < partfields_.size() ? &partfields_[std::size_t(row)] : nullptr;
}

int IsoxmlPartfieldModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(partfields_.size());
}

int IsoxmlPartfieldModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant IsoxmlPartfieldModel::data(const QModelIndex &index, int role) const
{
    const IsoxmlPartfield *p = partfield(index.row());
    if (p == nullptr)
        return {};
    const bool number = index.column() == AreaColumn || index.column() == HolesColumn
                     || index.column() == ObstaclesColumn;
    if (role == Qt::TextAlignmentRole)
        return QVariant::fromValue(Qt::Alignment((number ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter));
    if (role == Qt::ToolTipRole && !p->hasBoundary)
        return tr("This partfield has no boundary (a polygon of type 1): it cannot be imported.");
    if (role != Qt::DisplayRole)
        return {};
    const QLocale locale;
    switch (Column(index.column())) {
    case NameColumn:
        return QString::fromStdString(p->name);
    case IdColumn:
        return QString::fromStdString(p->id);
    case AreaColumn:
        // The file's own figure (PFD D); a missing or unreadable one reads as 0.
        return p->area > 0.0 ? areaText(p->area, locale) : tr("not stated");
    case BoundaryColumn:
        return p->hasBoundary ? tr("yes") : tr("none");
    case HolesColumn:
        return locale.toString(qulonglong(p->holes));
    case ObstaclesColumn:
        return locale.toString(qulonglong(p->obstacles));
    case ColumnCount:
        break;
    }
    return {};
}

QVariant IsoxmlPartfieldModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (role != Qt::DisplayRole)
        return {};
    if (orientation == Qt::Vertical)
        return QLocale().toString(section + 1);
    switch (Column(section)) {
    case NameColumn:
        return tr("Partfield");
    case IdColumn:
        return tr("Id");
    case AreaColumn:
        return tr("Stated area");
    case BoundaryColumn:
        return tr("Boundary");
    case HolesColumn:
        return tr("Holes");
    case ObstaclesColumn:
        return tr("Obstacles");
    case ColumnCount:
        break;
    }
    return {};
}

} // namespace furrow
