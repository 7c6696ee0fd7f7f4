// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "scenarios/scenario_runner.h"

#include <QAbstractTableModel>
#include <QSortFilterProxyModel>

#include <optional>
#include <vector>

namespace furrow {

/// The scenarios' figures, one row per scenario in the order they were planned: Shieh's four
/// figures with the passes, loops, total time, coverage and efficiency. Display text as the
/// StatisticsPanel words it; SortRole and ValueRole give the number (SI units, ratios).
class ScenarioTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column {
        ScenarioColumn,
        PassesColumn,
        LoopsColumn,
        NetLengthColumn,
        NetTimeColumn,
        TurningLengthColumn,
        TurningTimeColumn,
        TotalTimeColumn,
        CoverageColumn,
        EfficiencyColumn,
        ColumnCount
    };
    /// The number to sort by: the figure, or for the scenario column its position in the run.
    static constexpr int SortRole = Qt::UserRole;
    /// The figure in SI units (m, s, ratio); invalid for a scenario that could not be planned.
    static constexpr int ValueRole = Qt::UserRole + 1;
    /// Whether the row's scenario was planned (bool).
    static constexpr int PlannedRole = Qt::UserRole + 2;

    explicit ScenarioTableModel(QObject *parent = nullptr);

    int rowCount(const QModelIndex &parent = QModelIndex()) const override;
    int columnCount(const QModelIndex &parent = QModelIndex()) const override;
    QVariant data(const QModelIndex &index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    void clear();
    void addResult(const ScenarioResult &result);
    const ScenarioResult &result(int row) const { return results_.at(std::size_t(row)); }
    const std::vector<ScenarioResult> &results() const { return results_; }

    /// A column's figure of a result; nothing for the scenario column or a failed plan.
    static std::optional<double> value(const ScenarioResult &result, Column column);
    /// The column's key in the CSV header, as furrow-cli's summary names it: "net_length_m".
    static QString csvKey(Column column);
    /// The column's header: "Total time".
    static QString headerText(Column column);
    /// The column's header with its unit for a chart's axis: "Total time [s]".
    static QString axisTitle(Column column);

    /// The table as core's summary CSV (io/report_csv.h: RFC 4180, CRLF, C locale, the keys
    /// of furrow-cli's summary with turns_<name> columns): a "scenario" column, every
    /// summary key (csvKey()s among them) and "problem"; the rows in `rows` order (model
    /// rows), or all in the model's order.
    QByteArray toCsv(const std::vector<int> &rows = {}) const;

private:
    std::vector<ScenarioResult> results_;
};

/// Sorts by ScenarioTableModel::SortRole; scenarios that could not be planned stay last in
/// either order.
class ScenarioSortModel : public QSortFilterProxyModel {
    Q_OBJECT

public:
    explicit ScenarioSortModel(QObject *parent = nullptr);

protected:
    bool lessThan(const QModelIndex &left, const QModelIndex &right) const override;
};

} // namespace furrow
