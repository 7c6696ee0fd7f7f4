// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/scenarios.h"
#include "scenarios/scenario_table_model.h"

#include <QString>
#include <QWidget>

#include <optional>
#include <vector>

class QBarCategoryAxis;
class QBarSet;
class QChart;
class QChartView;
class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;
class QValueAxis;

namespace furrow {

class ProjectDocument;
class ScenarioRunner;

/// Scenario comparison, the papers' tables as a feature: one parameter of the current setup
/// with a list of values, or two as a grid, or a ready-made comparison (Shieh 1993 Tables 1
/// and 2); every scenario planned off the GUI thread with progress and cancel; a sortable
/// table of the figures with a bar chart of one column; CSV export. Selecting a row loads its
/// machine and settings into the project as one undo step. Meant for a dock.
///
/// Only reads the document, and writes to it through editMachineAndSettings().
class ScenarioPanel : public QWidget {
    Q_OBJECT

public:
    explicit ScenarioPanel(ProjectDocument *document, QWidget *parent = nullptr);

    /// The comparisons offered: 0 is "Parameters of the current setup", then readyMade().
    static constexpr int kCurrentSetup = 0;
    const std::vector<Comparison> &readyMade() const { return readyMade_; }
    /// Chooses a comparison (kCurrentSetup, or 1 + an index into readyMade()).
    void setComparison(int index);

    /// Starts the chosen comparison. False, with the reason beside the values, when the
    /// values cannot be read (nothing starts then).
    bool run();
    /// Stops at the next scenario.
    void cancel();
    /// Writes the table (in its shown order) as CSV to `path`, atomically; false with the
    /// reason in the status line when it cannot.
    bool exportCsv(const QString &path);
    /// Loads the scenario of the table's row `row` (as shown, sorted) into the project:
    /// one undo step, "Load scenario “NAME”".
    void loadRow(int row);

    ScenarioRunner *runner() const { return runner_; }
    ScenarioTableModel *model() const { return model_; }
    ScenarioSortModel *sortModel() const { return sortModel_; }
    QChart *chart() const;
    /// The line under the table: what is shown, planning progress, or why export failed.
    QString statusText() const;
    /// Why the values cannot be read; empty when they can.
    QString valuesProblemText() const;

private:
    void fillParameterCombo(QComboBox *combo, bool withNone);
    void onComparisonChanged();
    void onParameterChanged();
    /// What to type, and whether the parameter matters for the project's method.
    void updateHint();
    void onSecondParameterChanged();
    void onResult(const ScenarioResult &result);
    void onFinished(bool cancelled);
    void onSelectionChanged();
    void updateButtons();
    void updateChart();
    void chooseCsvFile();
    std::optional<std::vector<Scenario>> scenariosToRun();

    ProjectDocument *document_;
    std::vector<Comparison> readyMade_;
    ScenarioRunner *runner_;
    ScenarioTableModel *model_;
    ScenarioSortModel *sortModel_;
    /// The field of the last run and whether it is the project's own (else a paper's).
    Field runField_;
    QString runTitle_;

    QComboBox *comparison_;
    QComboBox *parameter_;
    QLineEdit *values_;
    QComboBox *secondParameter_;
    QLineEdit *secondValues_;
    QLabel *valuesHint_;
    QLabel *valuesProblem_;
    QPushButton *runButton_;
    QPushButton *cancelButton_;
    QProgressBar *progress_;
    QTableView *table_;
    QComboBox *chartColumn_;
    QChartView *chartView_;
    QBarSet *barSet_;
    QBarCategoryAxis *categoryAxis_;
    QValueAxis *valueAxis_;
    QPushButton *exportButton_;
    QLabel *status_;
};

} // namespace furrow
