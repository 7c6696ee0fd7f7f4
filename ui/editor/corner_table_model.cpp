// SPDX-License-Identifier: GPL-3.0-or-later
#include "editor/corner_table_model.h"

#include "model/field.h"
#include "text/problem_text.h"
#include "widgets/field_editing.h"
#include "widgets/project_document.h"

#include <QFont>
#include <QLocale>
#include <QStringList>

#include <cmath>

namespace furrow {

CornerTableModel::CornerTableModel(ProjectDocument *document, QObject *parent)
    : QAbstractTableModel(parent), document_(document)
{
    rows_ = int(document_->field().boundary.size());
    problems_ = validate(document_->field());
    connect(document_, &ProjectDocument::fieldChanged, this, &CornerTableModel::onFieldChanged);
    connect(document_, &ProjectDocument::settingsChanged, this, [this] {
        if (rows_ > 0)
            emit headerDataChanged(Qt::Vertical, 0, rows_ - 1);
    });
}

int CornerTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(document_->field().boundary.size());
}

int CornerTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

void CornerTableModel::onFieldChanged()
{
    const int rows = int(document_->field().boundary.size());
    problems_ = rows == 0 ? Problems() : validate(document_->field());
    if (rows != rows_) {
        // Corners came or went: the rows are numbered anew.
        beginResetModel();
        rows_ = rows;
        endResetModel();
        return;
    }
    // Same corners, other values: the views keep their current cell and selection.
    if (rows_ > 0) {
        emit dataChanged(index(0, 0), index(rows_ - 1, ColumnCount - 1));
        emit headerDataChanged(Qt::Vertical, 0, rows_ - 1);
    }
}

QString CornerTableModel::problemsAt(int row) const
{
    QStringList lines;
    for (const Problem &problem : problems_) {
        // An obstacle's problem numbers the obstacle and its own corners, not the boundary's.
        const bool obstacle = problem.subject == "obstacles";
        const bool here = !obstacle
            && (problem.index == row || (problem.otherIndex == row && problem.code == ProblemCode::FieldSelfIntersection));
        if (problem.isError() && here)
            lines << ProblemText::message(problem);
    }
    return lines.join(QLatin1Char('\n'));
}

QVariant CornerTableModel::data(const QModelIndex &index, int role) const
{
    const std::vector<Vec2> &corners = document_->field().boundary;
    if (!index.isValid() || index.row() >= int(corners.size()) || index.column() >= ColumnCount)
        return {};
    const Vec2 &corner = corners[std::size_t(index.row())];
    const double value = index.column() == XColumn ? corner.x() : corner.y();
    switch (role) {
    case Qt::DisplayRole:
        return QLocale().toString(value, 'f', kShownDecimals);
    case Qt::EditRole: {
        // In full, so that editing a cell and leaving it loses nothing.
        QLocale locale;
        locale.setNumberOptions(QLocale::OmitGroupSeparator);
        return locale.toString(value, 'g', 15);
    }
    case Qt::TextAlignmentRole:
        return QVariant::fromValue(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ToolTipRole: {
        const QString problems = problemsAt(index.row());
        return problems.isEmpty() ? QVariant() : QVariant(problems);
    }
    case Qt::AccessibleTextRole:
        return index.column() == XColumn
            ? tr("Corner %1, x %2 m").arg(index.row() + 1).arg(QLocale().toString(value, 'f', kShownDecimals))
            : tr("Corner %1, y %2 m").arg(index.row() + 1).arg(QLocale().toString(value, 'f', kShownDecimals));
    default:
        return {};
    }
}

std::optional<double> CornerTableModel::parseCoordinate(const QString &text)
{
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty())
        return std::nullopt;
    // Group separators are refused: "1,5" must not become 15 where ',' groups thousands.
    QLocale locale;
    locale.setNumberOptions(QLocale::RejectGroupSeparator);
    QLocale c = QLocale::c();
    c.setNumberOptions(QLocale::RejectGroupSeparator);
    for (const QLocale &reading : {locale, c}) {
        bool ok = false;
        const double value = reading.toDouble(trimmed, &ok);
        if (ok && std::isfinite(value))
            return value;
    }
    return std::nullopt;
}

bool CornerTableModel::setData(const QModelIndex &index, const QVariant &value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount)
        return false;
    const QString text = value.toString();
    const std::optional<double> number = parseCoordinate(text);
    if (!number) {
        emit editRefused(tr("“%1” is not a coordinate; type metres, such as %2.")
                             .arg(text.trimmed(), QLocale().toString(12.5)));
        return false;
    }
    Vec2 corner = document_->field().boundary[std::size_t(index.row())];
    if (index.column() == XColumn)
        corner.x() = *number;
    else
        corner.y() = *number;
    CornerEdits::moveCorner(*document_, index.row(), corner, tr("Edit corner %1").arg(index.row() + 1));
    return true;
}

QVariant CornerTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Horizontal) {
        if (role != Qt::DisplayRole)
            return {};
        return section == XColumn ? tr("x [m]") : section == YColumn ? tr("y [m]") : QVariant();
    }
    const bool start = section + 1 == document_->settings().startNode;
    switch (role) {
    case Qt::DisplayRole:
        return QLocale().toString(section + 1);
    case Qt::FontRole: {
        QFont font;
        font.setBold(start);
        return start ? QVariant(font) : QVariant();
    }
    case Qt::ToolTipRole:
        return start ? QVariant(tr("Start node: the plan starts at this corner")) : QVariant();
    default:
        return {};
    }
}

Qt::ItemFlags CornerTableModel::flags(const QModelIndex &index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable;
}

} // namespace furrow
