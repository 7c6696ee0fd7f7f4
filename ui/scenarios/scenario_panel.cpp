// SPDX-License-Identifier: GPL-3.0-or-later
#include "scenarios/scenario_panel.h"

#include "scenarios/scenario_runner.h"
#include "scenarios/scenario_text.h"
#include "widgets/project_document.h"

#include <QBarCategoryAxis>
#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QChartView>
#include <QComboBox>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QSaveFile>
#include <QSplitter>
#include <QStandardPaths>
#include <QTableView>
#include <QVBoxLayout>
#include <QValueAxis>

namespace furrow {

namespace {

const QColor kProblemColour(0xb0, 0x00, 0x20);
constexpr int kNone = -1;            // the grid combo's "none"
constexpr double kPercent = 100.0;   // ratios are charted in per cent
constexpr int kChartMinimumWidth = 380;   // [px] room for a readable bar chart
constexpr int kTableMinimumWidth = 360;   // [px]
constexpr int kControlsMaximumWidth = 320; // [px] the form stays compact beside the table
constexpr int kNameColumnWidth = 220;      // [px] the scenario column, before the user widens it
constexpr int kUprightLabelsUpTo = 4;      // bars whose names fit upright; more are slanted
constexpr int kUprightLabelCharacters = 3; // names this short fit upright however many bars
constexpr int kSlantedLabelAngle = -90;    // [deg] upright text is cut to the bar's width
constexpr double kAxisLabelScale = 0.85;   // bar names a little smaller than the text, to fit
constexpr int kChartMargin = 4;            // [px] around the plot: the dock is small

QLabel *buddyLabel(const QString &text, QWidget *control, QWidget *parent)
{
    auto *label = new QLabel(text, parent);
    label->setObjectName(control->objectName() + QStringLiteral("Label"));
    label->setBuddy(control);
    control->setAccessibleName(text);
    return label;
}

QString csvDefaultPath()
{
    QString folder = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
    if (folder.isEmpty())
        folder = QDir::homePath();
    return QDir(folder).filePath(QStringLiteral("scenarios.csv"));
}

} // namespace

ScenarioPanel::ScenarioPanel(ProjectDocument *document, QWidget *parent)
    : QWidget(parent),
      document_(document),
      readyMade_(readyMadeComparisons()),
      runner_(new ScenarioRunner(this)),
      model_(new ScenarioTableModel(this)),
      sortModel_(new ScenarioSortModel(this)),
      comparison_(new QComboBox(this)),
      parameter_(new QComboBox(this)),
      values_(new QLineEdit(this)),
      secondParameter_(new QComboBox(this)),
      secondValues_(new QLineEdit(this)),
      valuesHint_(new QLabel(this)),
      valuesProblem_(new QLabel(this)),
      runButton_(new QPushButton(tr("Run"), this)),
      cancelButton_(new QPushButton(tr("Cancel"), this)),
      progress_(new QProgressBar(this)),
      table_(new QTableView(this)),
      chartColumn_(new QComboBox(this)),
      chartView_(new QChartView(new QChart, this)),
      barSet_(new QBarSet(QString(), chartView_->chart())),
      categoryAxis_(new QBarCategoryAxis(chartView_->chart())),
      valueAxis_(new QValueAxis(chartView_->chart())),
      exportButton_(new QPushButton(tr("Export CSV…"), this)),
      status_(new QLabel(this))
{
    comparison_->setObjectName(QStringLiteral("comparisonCombo"));
    parameter_->setObjectName(QStringLiteral("parameterCombo"));
    values_->setObjectName(QStringLiteral("valuesEdit"));
    secondParameter_->setObjectName(QStringLiteral("secondParameterCombo"));
    secondValues_->setObjectName(QStringLiteral("secondValuesEdit"));
    valuesHint_->setObjectName(QStringLiteral("valuesHint"));
    valuesProblem_->setObjectName(QStringLiteral("valuesProblem"));
    runButton_->setObjectName(QStringLiteral("runButton"));
    cancelButton_->setObjectName(QStringLiteral("cancelButton"));
    progress_->setObjectName(QStringLiteral("scenarioProgress"));
    table_->setObjectName(QStringLiteral("scenarioTable"));
    chartColumn_->setObjectName(QStringLiteral("chartColumnCombo"));
    chartView_->setObjectName(QStringLiteral("scenarioChart"));
    exportButton_->setObjectName(QStringLiteral("exportCsvButton"));
    status_->setObjectName(QStringLiteral("scenarioStatus"));

    comparison_->addItem(tr("Parameters of the current setup"));
    for (const Comparison &comparison : readyMade_)
        comparison_->addItem(ScenarioText::comparisonName(comparison.key));
    fillParameterCombo(parameter_, false);
    fillParameterCombo(secondParameter_, true);
    // Start from the parameter that matters for the project's method.
    const ScenarioParameter first = document_->settings().method == Method::Return ? ScenarioParameter::HeadlandWidth
                                                                                   : ScenarioParameter::BandWidth;
    parameter_->setCurrentIndex(parameter_->findData(int(first)));
    const QLocale locale;
    values_->setText(ScenarioText::defaultValues(first, locale));
    secondValues_->setEnabled(false);
    valuesHint_->setWordWrap(true);
    valuesProblem_->setWordWrap(true);
    QPalette palette = valuesProblem_->palette();
    palette.setColor(QPalette::WindowText, kProblemColour);
    valuesProblem_->setPalette(palette);
    valuesProblem_->hide();
    runButton_->setAccessibleName(runButton_->text());
    cancelButton_->setAccessibleName(cancelButton_->text());
    exportButton_->setAccessibleName(exportButton_->text());
    progress_->setAccessibleName(tr("Scenarios planned"));
    progress_->setFormat(tr("%v of %m"));
    progress_->setValue(0);
    progress_->setTextVisible(false); // "0 of 100" means nothing before the first run

    sortModel_->setSourceModel(model_);
    table_->setModel(sortModel_);
    table_->setAccessibleName(tr("Scenario figures"));
    table_->setSortingEnabled(true);
    table_->sortByColumn(ScenarioTableModel::ScenarioColumn, Qt::AscendingOrder);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setSelectionMode(QAbstractItemView::SingleSelection);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->setWordWrap(false);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    // A long zone plan must not push the figures out of sight; the whole name is the tooltip.
    table_->horizontalHeader()->setSectionResizeMode(ScenarioTableModel::ScenarioColumn, QHeaderView::Interactive);
    table_->horizontalHeader()->setDefaultSectionSize(kNameColumnWidth);
    table_->setTextElideMode(Qt::ElideMiddle);
    table_->setMinimumWidth(kTableMinimumWidth);

    for (int column = ScenarioTableModel::ScenarioColumn + 1; column < ScenarioTableModel::ColumnCount; ++column)
        chartColumn_->addItem(ScenarioTableModel::headerText(ScenarioTableModel::Column(column)), column);
    chartColumn_->setCurrentIndex(chartColumn_->findData(int(ScenarioTableModel::TotalTimeColumn)));
    chartView_->setAccessibleName(tr("Scenario chart"));
    chartView_->setRenderHint(QPainter::Antialiasing);
    chartView_->setMinimumWidth(kChartMinimumWidth);
    chart()->legend()->hide();
    auto *series = new QBarSeries(chart());
    series->append(barSet_);
    chart()->addSeries(series);
    QFont small = categoryAxis_->labelsFont();
    small.setPointSizeF(small.pointSizeF() * kAxisLabelScale);
    categoryAxis_->setLabelsFont(small);
    chart()->addAxis(categoryAxis_, Qt::AlignBottom);
    chart()->addAxis(valueAxis_, Qt::AlignLeft);
    series->attachAxis(categoryAxis_);
    series->attachAxis(valueAxis_);
    chart()->setLocalizeNumbers(true);
    chart()->setMargins(QMargins(kChartMargin, kChartMargin, kChartMargin, kChartMargin));
    status_->setWordWrap(true);
    status_->setTextFormat(Qt::PlainText);

    // Left: what to compare; middle: the table; right: the chart.
    auto *controls = new QWidget(this);
    controls->setMaximumWidth(kControlsMaximumWidth);
    auto *form = new QFormLayout;
    form->addRow(buddyLabel(tr("Comparison"), comparison_, controls), comparison_);
    form->addRow(buddyLabel(tr("Parameter"), parameter_, controls), parameter_);
    form->addRow(buddyLabel(tr("Values"), values_, controls), values_);
    form->addRow(buddyLabel(tr("Grid with"), secondParameter_, controls), secondParameter_);
    form->addRow(buddyLabel(tr("Grid values"), secondValues_, controls), secondValues_);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(runButton_);
    buttons->addWidget(cancelButton_);
    buttons->addWidget(progress_, 1);
    auto *controlsLayout = new QVBoxLayout(controls);
    controlsLayout->setContentsMargins(0, 0, 0, 0);
    controlsLayout->addLayout(form);
    controlsLayout->addWidget(valuesProblem_);
    controlsLayout->addWidget(valuesHint_);
    controlsLayout->addLayout(buttons);
    controlsLayout->addWidget(status_);
    controlsLayout->addStretch(1);
    controlsLayout->addWidget(exportButton_, 0, Qt::AlignLeft);

    auto *chartSide = new QWidget(this);
    auto *chartLayout = new QVBoxLayout(chartSide);
    chartLayout->setContentsMargins(0, 0, 0, 0);
    auto *chartForm = new QFormLayout;
    chartForm->addRow(buddyLabel(tr("Chart"), chartColumn_, chartSide), chartColumn_);
    chartLayout->addLayout(chartForm);
    chartLayout->addWidget(chartView_, 1);

    auto *splitter = new QSplitter(Qt::Horizontal, this);
    splitter->addWidget(controls);
    splitter->addWidget(table_);
    splitter->addWidget(chartSide);
    splitter->setStretchFactor(1, 3);
    splitter->setStretchFactor(2, 2);
    splitter->setSizes({kControlsMaximumWidth, 2 * kChartMinimumWidth, kChartMinimumWidth});
    auto *layout = new QHBoxLayout(this);
    layout->addWidget(splitter);

    setTabOrder(comparison_, parameter_);
    setTabOrder(parameter_, values_);
    setTabOrder(values_, secondParameter_);
    setTabOrder(secondParameter_, secondValues_);
    setTabOrder(secondValues_, runButton_);
    setTabOrder(runButton_, cancelButton_);
    setTabOrder(cancelButton_, exportButton_);
    setTabOrder(exportButton_, table_);
    setTabOrder(table_, chartColumn_);

    connect(comparison_, &QComboBox::currentIndexChanged, this, &ScenarioPanel::onComparisonChanged);
    connect(parameter_, &QComboBox::currentIndexChanged, this, &ScenarioPanel::onParameterChanged);
    connect(secondParameter_, &QComboBox::currentIndexChanged, this, &ScenarioPanel::onSecondParameterChanged);
    connect(values_, &QLineEdit::returnPressed, this, &ScenarioPanel::run);
    connect(secondValues_, &QLineEdit::returnPressed, this, &ScenarioPanel::run);
    connect(values_, &QLineEdit::textEdited, valuesProblem_, &QLabel::hide);
    connect(secondValues_, &QLineEdit::textEdited, valuesProblem_, &QLabel::hide);
    connect(runButton_, &QPushButton::clicked, this, &ScenarioPanel::run);
    connect(cancelButton_, &QPushButton::clicked, this, &ScenarioPanel::cancel);
    connect(exportButton_, &QPushButton::clicked, this, &ScenarioPanel::chooseCsvFile);
    connect(chartColumn_, &QComboBox::currentIndexChanged, this, &ScenarioPanel::updateChart);
    connect(runner_, &ScenarioRunner::resultReady, this, &ScenarioPanel::onResult);
    connect(runner_, &ScenarioRunner::finished, this, &ScenarioPanel::onFinished);
    connect(runner_, &ScenarioRunner::progressChanged, this, [this](int done, int total) {
        progress_->setTextVisible(true);
        progress_->setMaximum(std::max(total, 1));
        progress_->setValue(done);
    });
    // The chart follows the table: its rows, in the order shown.
    connect(sortModel_, &QAbstractItemModel::rowsInserted, this, &ScenarioPanel::updateChart);
    connect(sortModel_, &QAbstractItemModel::modelReset, this, &ScenarioPanel::updateChart);
    connect(sortModel_, &QAbstractItemModel::layoutChanged, this, &ScenarioPanel::updateChart);
    connect(table_->selectionModel(), &QItemSelectionModel::selectionChanged, this, &ScenarioPanel::onSelectionChanged);
    connect(document_, &ProjectDocument::settingsChanged, this, &ScenarioPanel::updateHint);

    updateHint();
    updateButtons();
    updateChart();
}

QChart *ScenarioPanel::chart() const { return chartView_->chart(); }

QString ScenarioPanel::statusText() const { return status_->text(); }

QString ScenarioPanel::valuesProblemText() const { return valuesProblem_->isHidden() ? QString() : valuesProblem_->text(); }

void ScenarioPanel::fillParameterCombo(QComboBox *combo, bool withNone)
{
    if (withNone)
        combo->addItem(tr("None"), kNone);
    for (ScenarioParameter parameter : scenarioParameters())
        combo->addItem(ScenarioText::parameterLabel(parameter), int(parameter));
}

void ScenarioPanel::setComparison(int index) { comparison_->setCurrentIndex(index); }

void ScenarioPanel::onComparisonChanged()
{
    const bool own = comparison_->currentIndex() == kCurrentSetup;
    parameter_->setEnabled(own);
    values_->setEnabled(own);
    secondParameter_->setEnabled(own);
    secondValues_->setEnabled(own && secondParameter_->currentData().toInt() != kNone);
    valuesProblem_->hide();
    updateHint();
}

void ScenarioPanel::onParameterChanged()
{
    // A fresh parameter starts from a sensible list the user can edit.
    const auto parameter = ScenarioParameter(parameter_->currentData().toInt());
    values_->setText(ScenarioText::defaultValues(parameter, QLocale()));
    valuesProblem_->hide();
    updateHint();
}

void ScenarioPanel::updateHint()
{
    const QLocale locale;
    const int index = comparison_->currentIndex();
    if (index != kCurrentSetup) {
        const Comparison &comparison = readyMade_.at(std::size_t(index - 1));
        valuesHint_->setText(tr("The paper's examples, planned on “%1”. Selecting a row loads its machine and "
                                "settings onto your field.")
                                 .arg(QString::fromStdString(comparison.field.name)));
        return;
    }
    const auto parameter = ScenarioParameter(parameter_->currentData().toInt());
    QString hint = ScenarioText::valuesHint(parameter, locale);
    const int second = secondParameter_->currentData().toInt();
    const bool methodVaried = second == int(ScenarioParameter::Method) || parameter == ScenarioParameter::Method;
    if (!methodVaried && !affects(parameter, document_->settings()))
        hint += QLatin1Char(' ')
            + tr("With the current method (%1) this changes nothing.").arg(ScenarioText::methodName(document_->settings().method));
    valuesHint_->setText(hint);
}

void ScenarioPanel::onSecondParameterChanged()
{
    const int second = secondParameter_->currentData().toInt();
    secondValues_->setEnabled(comparison_->currentIndex() == kCurrentSetup && second != kNone);
    secondValues_->setText(second == kNone ? QString()
                                           : ScenarioText::defaultValues(ScenarioParameter(second), QLocale()));
    valuesProblem_->hide();
    updateHint();
}

std::optional<std::vector<Scenario>> ScenarioPanel::scenariosToRun()
{
    const QLocale locale;
    const auto fail = [this](const QString &reason) {
        valuesProblem_->setText(reason);
        valuesProblem_->show();
        return std::nullopt;
    };
    const auto parameter = ScenarioParameter(parameter_->currentData().toInt());
    const auto firstValues = ScenarioText::parseValues(parameter, values_->text(), locale);
    if (!firstValues.ok())
        return fail(tr("Values: %1").arg(firstValues.error()));
    const ScenarioAxis first {parameter, firstValues.value()};
    Expected<std::vector<Scenario>, ScenarioError> made = ScenarioError::NoValues;
    const int second = secondParameter_->currentData().toInt();
    if (second == kNone) {
        made = scenarios(document_->machine(), document_->settings(), first);
    } else {
        const auto secondParameter = ScenarioParameter(second);
        const auto secondValues = ScenarioText::parseValues(secondParameter, secondValues_->text(), locale);
        if (!secondValues.ok())
            return fail(tr("Grid values: %1").arg(secondValues.error()));
        made = scenarios(document_->machine(), document_->settings(), first, {secondParameter, secondValues.value()});
    }
    if (!made.ok()) {
        switch (made.error()) {
        case ScenarioError::SameParameterTwice:
            return fail(tr("A grid needs two different parameters."));
        case ScenarioError::TooMany:
            return fail(tr("More than %1 scenarios: use fewer values.").arg(locale.toString(qulonglong(kMaximumScenarios))));
        case ScenarioError::NoValues:
        case ScenarioError::ValueNotAccepted:
            return fail(tr("These values do not fit the parameter."));
        }
    }
    valuesProblem_->hide();
    return made.value();
}

bool ScenarioPanel::run()
{
    if (runner_->isRunning())
        return false;
    const int index = comparison_->currentIndex();
    std::vector<Scenario> list;
    if (index == kCurrentSetup) {
        auto made = scenariosToRun();
        if (!made)
            return false;
        list = std::move(*made);
        runField_ = document_->field();
        QString varied = ScenarioText::parameterLabel(ScenarioParameter(parameter_->currentData().toInt()));
        const int second = secondParameter_->currentData().toInt();
        if (second != kNone)
            varied = tr("%1 × %2").arg(varied, ScenarioText::parameterLabel(ScenarioParameter(second)));
        runTitle_ = tr("%1 on “%2”").arg(varied, document_->displayName());
    } else {
        const Comparison &comparison = readyMade_.at(std::size_t(index - 1));
        list = comparison.scenarios;
        runField_ = comparison.field;
        runTitle_ = tr("%1 on “%2”").arg(ScenarioText::comparisonName(comparison.key),
                                         QString::fromStdString(comparison.field.name));
    }
    model_->clear();
    status_->setText(tr("Planning %1…").arg(runTitle_));
    runner_->run(runField_, std::move(list));
    updateButtons();
    return true;
}

void ScenarioPanel::cancel() { runner_->cancel(); }

void ScenarioPanel::onResult(const ScenarioResult &result) { model_->addResult(result); }

void ScenarioPanel::onFinished(bool cancelled)
{
    const QLocale locale;
    int failed = 0;
    for (const ScenarioResult &result : model_->results())
        failed += result.statistics ? 0 : 1;
    QString text = cancelled ? tr("%1: cancelled after %2 of %3 scenarios.")
                                   .arg(runTitle_, locale.toString(runner_->done()), locale.toString(runner_->total()))
                             : tr("%1: scenarios planned: %2.").arg(runTitle_, locale.toString(runner_->done()));
    if (failed > 0)
        text += QLatin1Char(' ') + tr("Not plannable: %1 (see the row's tooltip).").arg(locale.toString(failed));
    status_->setText(text);
    updateButtons();
}

void ScenarioPanel::updateButtons()
{
    const bool running = runner_->isRunning();
    runButton_->setEnabled(!running);
    cancelButton_->setEnabled(running);
    exportButton_->setEnabled(model_->rowCount() > 0);
    comparison_->setEnabled(!running);
}

void ScenarioPanel::onSelectionChanged()
{
    const QModelIndexList rows = table_->selectionModel()->selectedRows();
    if (rows.size() == 1)
        loadRow(rows.front().row());
    exportButton_->setEnabled(model_->rowCount() > 0);
}

void ScenarioPanel::loadRow(int row)
{
    const QModelIndex source = sortModel_->mapToSource(sortModel_->index(row, ScenarioTableModel::ScenarioColumn));
    if (!source.isValid())
        return;
    const ScenarioResult &result = model_->result(source.row());
    const QString name = ScenarioText::scenarioName(result.scenario, QLocale());
    document_->editMachineAndSettings(result.scenario.machine, result.scenario.settings,
                                      tr("Load scenario “%1”").arg(name));
    if (!(runField_ == document_->field()))
        status_->setText(tr("Loaded “%1”. It was planned on “%2”; your field is kept.")
                             .arg(name, QString::fromStdString(runField_.name)));
    else
        status_->setText(tr("Loaded “%1”.").arg(name));
}

void ScenarioPanel::updateChart()
{
    const auto column = ScenarioTableModel::Column(chartColumn_->currentData().toInt());
    const bool ratio = column == ScenarioTableModel::CoverageColumn || column == ScenarioTableModel::EfficiencyColumn;
    const QLocale locale;
    QList<qreal> values;
    QStringList categories;
    double largest = 0.0;
    for (int row = 0; row < sortModel_->rowCount(); ++row) {
        const QModelIndex source = sortModel_->mapToSource(sortModel_->index(row, column));
        const ScenarioResult &result = model_->result(source.row());
        const std::optional<double> figure = ScenarioTableModel::value(result, column);
        // A scenario that could not be planned keeps its place, with no bar.
        const double shown = figure ? *figure * (ratio ? kPercent : 1.0) : 0.0;
        values << shown;
        largest = std::max(largest, shown);
        const QString name = ScenarioText::shortName(result.scenario, locale);
        categories << (figure ? name : tr("%1 (not plannable)").arg(name));
    }
    // The same series and axes, refilled: the chart never holds a removed axis.
    barSet_->remove(0, barSet_->count());
    barSet_->setLabel(ScenarioTableModel::headerText(column));
    barSet_->append(values);
    categoryAxis_->clear();
    categoryAxis_->append(categories);
    categoryAxis_->setTitleText(model_->rowCount() > 0 ? ScenarioText::axisTitle(model_->result(0).scenario) : QString());
    qsizetype longest = 0;
    for (const QString &category : categories)
        longest = std::max(longest, category.size());
    const bool crowded = categories.size() > kUprightLabelsUpTo && longest > kUprightLabelCharacters;
    categoryAxis_->setLabelsAngle(crowded ? kSlantedLabelAngle : 0);
    valueAxis_->setTitleText(ScenarioTableModel::axisTitle(column));
    valueAxis_->setLabelFormat(ratio ? QStringLiteral("%.1f") : QStringLiteral("%.0f"));
    valueAxis_->setRange(0.0, largest > 0.0 ? largest : 1.0);
    valueAxis_->applyNiceNumbers();
    // No axes without bars: an empty 0–1 scale rounded to whole numbers reads "0 0 0 1 1 1".
    valueAxis_->setVisible(!categories.isEmpty());
    categoryAxis_->setVisible(!categories.isEmpty());
    chart()->setTitle(categories.isEmpty() ? tr("No scenarios yet") : ScenarioTableModel::headerText(column));
}

void ScenarioPanel::chooseCsvFile()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Export scenarios as CSV"), csvDefaultPath(),
                                                tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".csv");
    exportCsv(path);
}

bool ScenarioPanel::exportCsv(const QString &path)
{
    std::vector<int> order;
    for (int row = 0; row < sortModel_->rowCount(); ++row)
        order.push_back(sortModel_->mapToSource(sortModel_->index(row, 0)).row());
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        status_->setText(tr("Could not write “%1”: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
        return false;
    }
    file.write(model_->toCsv(order));
    if (!file.commit()) {
        status_->setText(tr("Could not write “%1”: %2").arg(QDir::toNativeSeparators(path), file.errorString()));
        return false;
    }
    status_->setText(tr("Exported to “%1”.").arg(QDir::toNativeSeparators(path)));
    return true;
}

} // namespace furrow
