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
    rows_ = int(corners().size());
    remember();
    problems_ = validate(document_->field());
    connect(document_, &ProjectDocument::fieldChanged, this, &CornerTableModel::onFieldChanged);
    connect(document_, &ProjectDocument::settingsChanged, this, [this] {
        if (rows_ > 0)
            emit headerDataChanged(Qt::Vertical, 0, rows_ - 1);
    });
}

int CornerTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(corners().size());
}

const std::vector<Vec2> &CornerTableModel::corners() const
{
    const Field &field = document_->field();
    if (ring_ >= 0 && std::size_t(ring_) < field.obstacles.size())
        return field.obstacles[std::size_t(ring_)].ring;
    return field.boundary;
}

void CornerTableModel::setRing(int obstacle)
{
    if (obstacle < 0 || std::size_t(obstacle) >= document_->field().obstacles.size())
        obstacle = kBoundaryRing;
    if (obstacle == ring_)
        return;
    beginResetModel();
    ring_ = obstacle;
    remember();
    rows_ = int(corners().size());
    endResetModel();
    emit ringChanged(ring_);
}

void CornerTableModel::remember()
{
    const Field &field = document_->field();
    obstacleCount_ = field.obstacles.size();
    shown_.reset();
    if (ring_ != kBoundaryRing && std::size_t(ring_) < field.obstacles.size())
        shown_ = field.obstacles[std::size_t(ring_)];
    else
        ring_ = kBoundaryRing;
}

int CornerTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

void CornerTableModel::onFieldChanged()
{
    const Field &field = document_->field();
    problems_ = field.boundary.empty() ? Problems() : validate(field);
    if (ring_ != kBoundaryRing && field.obstacles.size() != obstacleCount_) {
        // Obstacles came or went: the table follows the one it showed (the others are
        // numbered anew), or shows the boundary again when that one went.
        int found = kBoundaryRing;
        for (std::size_t k = 0; k < field.obstacles.size() && shown_; ++k)
            if (field.obstacles[k] == *shown_)
                found = int(k);
        if (found != ring_) {
            beginResetModel();
            ring_ = found;
            remember();
            rows_ = int(corners().size());
            endResetModel();
            emit ringChanged(ring_);
            return;
        }
    }
    remember();
    const int rows = int(corners().size());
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
        if (!problem.isError())
            continue;
        // An obstacle's problem numbers the obstacle and its own corners, not the boundary's.
        const bool obstacle = problem.subject == "obstacles";
        bool here = false;
        if (ring_ == kBoundaryRing) {
            here = !obstacle
                && (problem.index == row
                    || (problem.otherIndex == row && problem.code == ProblemCode::FieldSelfIntersection));
        } else if (obstacle && (problem.index == ring_ || (problem.code == ProblemCode::ObstaclesOverlap
                                                           && problem.otherIndex == ring_))) {
            switch (problem.code) {
            case ProblemCode::ObstacleCoordinateNotFinite:
            case ProblemCode::ObstacleRepeatedVertex:
                here = problem.otherIndex == row;
                break;
            case ProblemCode::ObstacleOutsideField: // at a corner, or the whole ring when it crosses
                here = problem.otherIndex < 0 || problem.otherIndex == row;
                break;
            case ProblemCode::ObstacleSelfIntersection: // edges otherIndex and values[0] start at their corners
                here = problem.otherIndex == row || (!problem.values.empty() && int(problem.values[0]) == row);
                break;
            default: // of the whole obstacle: every row of it
                here = true;
                break;
            }
        }
        if (here)
            lines << ProblemText::message(problem);
    }
    return lines.join(QLatin1Char('\n'));
}

QVariant CornerTableModel::data(const QModelIndex &index, int role) const
{
    const std::vector<Vec2> &ring = corners();
    if (!index.isValid() || index.row() >= int(ring.size()) || index.column() >= ColumnCount)
        return {};
    const Vec2 &corner = ring[std::size_t(index.row())];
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
        if (ring_ != kBoundaryRing) {
            const QString name = ObstacleEdits::displayName(document_->field(), ring_);
            const QString shown = QLocale().toString(value, 'f', kShownDecimals);
            return index.column() == XColumn ? tr("%1, corner %2, x %3 m").arg(name).arg(index.row() + 1).arg(shown)
                                             : tr("%1, corner %2, y %3 m").arg(name).arg(index.row() + 1).arg(shown);
        }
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
    Vec2 corner = corners()[std::size_t(index.row())];
    if (index.column() == XColumn)
        corner.x() = *number;
    else
        corner.y() = *number;
    if (ring_ == kBoundaryRing) {
        CornerEdits::moveCorner(*document_, index.row(), corner, tr("Edit corner %1").arg(index.row() + 1));
    } else {
        const QString name = ObstacleEdits::displayName(document_->field(), ring_);
        ObstacleEdits::moveCorner(*document_, {ring_, index.row()}, corner,
                                  tr("Edit corner %1 of %2").arg(index.row() + 1).arg(name));
    }
    return true;
}

QVariant CornerTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Horizontal) {
        if (role != Qt::DisplayRole)
            return {};
        return section == XColumn ? tr("x [m]") : section == YColumn ? tr("y [m]") : QVariant();
    }
    const bool start = ring_ == kBoundaryRing && section + 1 == document_->settings().startNode;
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
