// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenarios/scenario_table_model.h"

#include "io/report_csv.h"
#include "scenarios/scenario_text.h"
#include "text/problem_text.h"
#include "widgets/statistics_panel.h"

#include <QLocale>
#include <QStringList>

namespace furrow {

namespace {

QString problemsText(const Problems &problems)
{
    QStringList lines;
    for (const Problem &problem : problems)
        lines << ProblemText::message(problem);
    return lines.join(QLatin1Char('\n'));
}

bool planned(const ScenarioResult &result) { return result.statistics.has_value(); }

} // namespace

ScenarioTableModel::ScenarioTableModel(QObject *parent) : QAbstractTableModel(parent) {}

int ScenarioTableModel::rowCount(const QModelIndex &parent) const
{
    return parent.isValid() ? 0 : int(results_.size());
}

int ScenarioTableModel::columnCount(const QModelIndex &parent) const { return parent.isValid() ? 0 : ColumnCount; }

std::optional<double> ScenarioTableModel::value(const ScenarioResult &result, Column column)
{
    if (!result.statistics)
        return std::nullopt;
    const PlanStatistics &s = *result.statistics;
    switch (column) {
    case PassesColumn:
        return double(s.passes);
    case LoopsColumn:
        return double(s.loops);
    case NetLengthColumn:
        return s.netLength;
    case NetTimeColumn:
        return s.netTime;
    case TurningLengthColumn:
        return s.turningLength;
    case TurningTimeColumn:
        return s.turningTime;
    case TotalTimeColumn:
        return s.totalTime;
    case CoverageColumn:
        return s.coverageRatio;
    case EfficiencyColumn:
        return s.efficiency;
    case ScenarioColumn:
    case ColumnCount:
        break;
    }
    return std::nullopt;
}

QVariant ScenarioTableModel::data(const QModelIndex &index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount)
        return {};
    const ScenarioResult &result = results_[std::size_t(index.row())];
    const auto column = Column(index.column());
    const std::optional<double> figure = value(result, column);
    const QLocale locale;
    switch (role) {
    case Qt::DisplayRole:
        switch (column) {
        case ScenarioColumn:
            return ScenarioText::tableName(result.scenario, locale);
        case PassesColumn:
        case LoopsColumn:
            return figure ? locale.toString(qlonglong(*figure)) : tr("—");
        case NetLengthColumn:
        case TurningLengthColumn:
            return figure ? StatisticsPanel::lengthText(*figure, locale) : tr("—");
        case NetTimeColumn:
        case TurningTimeColumn:
        case TotalTimeColumn:
            return figure ? StatisticsPanel::durationText(*figure, locale) : tr("—");
        case CoverageColumn:
        case EfficiencyColumn:
            return figure ? StatisticsPanel::percentText(*figure, locale) : tr("—");
        case ColumnCount:
            break;
        }
        return {};
    case Qt::ToolTipRole:
        if (column == ScenarioColumn) {
            const QString name = ScenarioText::scenarioName(result.scenario, locale);
            if (!planned(result))
                return tr("%1\nNot plannable: %2").arg(name, problemsText(result.problems));
            if (!result.problems.empty())
                return tr("%1\nWarnings: %2").arg(name, problemsText(result.problems));
            return name;
        }
        if (!planned(result))
            return tr("Not plannable: %1").arg(problemsText(result.problems));
        return {};
    case Qt::TextAlignmentRole:
        return column == ScenarioColumn ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                                        : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case SortRole:
        if (column == ScenarioColumn)
            return result.index;
        return figure ? QVariant(*figure) : QVariant();
    case ValueRole:
        return figure ? QVariant(*figure) : QVariant();
    case PlannedRole:
        return planned(result);
    default:
        return {};
    }
}

QVariant ScenarioTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole || section < 0 || section >= ColumnCount)
        return QAbstractTableModel::headerData(section, orientation, role);
    return headerText(Column(section));
}

QString ScenarioTableModel::headerText(Column column)
{
    switch (column) {
    case ScenarioColumn:
        return tr("Scenario");
    case PassesColumn:
        return tr("Passes");
    case LoopsColumn:
        return tr("Loops");
    case NetLengthColumn:
        return tr("Net path");
    case NetTimeColumn:
        return tr("Net time");
    case TurningLengthColumn:
        return tr("Turning path");
    case TurningTimeColumn:
        return tr("Turning time");
    case TotalTimeColumn:
        return tr("Total time");
    case CoverageColumn:
        return tr("Coverage");
    case EfficiencyColumn:
        return tr("Efficiency");
    case ColumnCount:
        break;
    }
    return QString();
}

QString ScenarioTableModel::axisTitle(Column column)
{
    const QString header = headerText(column);
    switch (column) {
    case NetLengthColumn:
    case TurningLengthColumn:
        return tr("%1 [m]").arg(header);
    case NetTimeColumn:
    case TurningTimeColumn:
    case TotalTimeColumn:
        return tr("%1 [s]").arg(header);
    case CoverageColumn:
    case EfficiencyColumn:
        return tr("%1 [%]").arg(header);
    default:
        return header;
    }
}

QString ScenarioTableModel::csvKey(Column column)
{
    switch (column) {
    case ScenarioColumn:
        return QStringLiteral("scenario");
    case PassesColumn:
        return QStringLiteral("passes");
    case LoopsColumn:
        return QStringLiteral("loops");
    case NetLengthColumn:
        return QStringLiteral("net_length_m");
    case NetTimeColumn:
        return QStringLiteral("net_time_s");
    case TurningLengthColumn:
        return QStringLiteral("turning_length_m");
    case TurningTimeColumn:
        return QStringLiteral("turning_time_s");
    case TotalTimeColumn:
        return QStringLiteral("total_time_s");
    case CoverageColumn:
        return QStringLiteral("coverage_ratio");
    case EfficiencyColumn:
        return QStringLiteral("efficiency");
    case ColumnCount:
        break;
    }
    return QString();
}

void ScenarioTableModel::clear()
{
    beginResetModel();
    results_.clear();
    endResetModel();
}

void ScenarioTableModel::addResult(const ScenarioResult &result)
{
    const int row = rowCount();
    beginInsertRows(QModelIndex(), row, row);
    results_.push_back(result);
    endInsertRows();
}

QByteArray ScenarioTableModel::toCsv(const std::vector<int> &rows) const
{
    const QLocale locale;
    std::vector<int> order = rows;
    if (order.empty())
        for (int row = 0; row < rowCount(); ++row)
            order.push_back(row);
    std::vector<SummaryRow> summary;
    for (int row : order) {
        const ScenarioResult &result = results_.at(std::size_t(row));
        SummaryRow line;
        line.name = ScenarioText::scenarioName(result.scenario, locale).toStdString();
        if (planned(result)) {
            line.figures = PlanFigures {*result.statistics, result.direction, result.headlandWidth,
                                       result.scenario.settings.boundary, result.scenario.settings.boundaryMargin};
            line.figures->cellDirections = result.scenario.settings.cellDirections;
            line.figures->cells = result.cells;
            line.figures->cellsPlanned = result.cellsPlanned;
        } else {
            line.problem = problemsText(result.problems).toStdString();
        }
        summary.push_back(std::move(line));
    }
    SummaryCsvOptions options;
    options.nameKey = csvKey(ScenarioColumn).toStdString();
    options.problemColumn = true;
    return QByteArray::fromStdString(summaryCsv(summary, options));
}

ScenarioSortModel::ScenarioSortModel(QObject *parent) : QSortFilterProxyModel(parent)
{
    setSortRole(ScenarioTableModel::SortRole);
}

bool ScenarioSortModel::lessThan(const QModelIndex &left, const QModelIndex &right) const
{
    const bool leftPlanned = left.data(ScenarioTableModel::PlannedRole).toBool();
    const bool rightPlanned = right.data(ScenarioTableModel::PlannedRole).toBool();
    if (left.column() != ScenarioTableModel::ScenarioColumn && leftPlanned != rightPlanned) {
        // The view reverses lessThan for a descending sort; failures stay last either way.
        return sortOrder() == Qt::AscendingOrder ? leftPlanned : rightPlanned;
    }
    const QVariant a = left.data(sortRole());
    const QVariant b = right.data(sortRole());
    if (!a.isValid() || !b.isValid())
        return false;
    return a.toDouble() < b.toDouble();
}

} // namespace furrow
