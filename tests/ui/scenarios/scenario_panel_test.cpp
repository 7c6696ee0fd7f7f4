// SPDX-License-Identifier: GPL-3.0-or-later
// ScenarioPanel driven as a user drives it: typed values and a grid give rows equal to core's
// planField() of the same inputs; Shieh's Table 1 comes out as the paper counts it; Cancel
// stops the run; selecting a row loads its machine and settings as one undo step; the CSV
// export reads back; bad values are refused with the reason beside them.
#include "csv_reader.h"
#include "io/project_file.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/scenarios.h"
#include "planning/shieh_tables.h"
#include "scenarios/scenario_panel.h"
#include "scenarios/scenario_runner.h"
#include "scenarios/scenario_text.h"
#include "widgets/project_document.h"

#include <QBarSeries>
#include <QBarSet>
#include <QChart>
#include <QComboBox>
#include <QFile>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QSet>
#include <QImage>
#include <QTest>
#include <QThreadPool>
#include <QUndoStack>

using namespace furrow;

namespace {

constexpr int kPlanTimeout = 300'000; // [ms] a slow, shared machine
constexpr double kPaperTolerance = 0.02; // the planner's own Table 1 test allows 2 %

Project bundledProject(const QString &name)
{
    QFile file(QStringLiteral(":/examples/%1").arg(name));
    if (!file.open(QIODevice::ReadOnly))
        qFatal("the example %s is not bundled", qPrintable(name));
    const QByteArray text = file.readAll();
    const Loaded<Project> loaded =
        projectFromJson(std::string_view(text.constData(), std::size_t(text.size())), name.toStdString());
    if (!loaded.ok())
        qFatal("the example %s does not load", qPrintable(name));
    return *loaded.value;
}

double relative(double value, double reference) { return std::abs(value - reference) / reference; }

template <typename T>
T *child(QWidget &panel, const char *name)
{
    T *widget = panel.findChild<T *>(QLatin1String(name));
    if (!widget)
        qFatal("no %s", name);
    return widget;
}

void choose(QComboBox *combo, const QString &text)
{
    const int index = combo->findText(text);
    if (index < 0)
        qFatal("no item %s", qPrintable(text));
    combo->setCurrentIndex(index);
}

void type(QLineEdit *edit, const QString &text)
{
    edit->setFocus();
    edit->selectAll();
    QTest::keyClick(edit, Qt::Key_Delete);
    QTest::keyClicks(edit, text);
}

} // namespace

class ScenarioPanelTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void bundledExamplesAreTheComparisonsBases();
    void scenarioRowsEqualPlanFieldRunDirectly();
    void table1ReproducesThePaper();
    void cancelStopsIt();
    void selectingARowIsOneUndoStep();
    void csvExportReadsBack();
    void badValuesAreRefusedWithTheReason();
    void looksRight();

private:
    /// A panel on a document holding `project`, shown.
    struct Fixture {
        ProjectDocument document;
        ScenarioPanel panel {&document};
    };
    std::unique_ptr<Fixture> make(const Project &project);
    bool runAndWait(ScenarioPanel &panel);
};

void ScenarioPanelTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-scenarios"));
    QSettings().clear();
    qRegisterMetaType<ScenarioResult>();
}

void ScenarioPanelTest::cleanup() { QLocale::setDefault(QLocale::c()); }

std::unique_ptr<ScenarioPanelTest::Fixture> ScenarioPanelTest::make(const Project &project)
{
    auto fixture = std::make_unique<Fixture>();
    fixture->document.setProject(project, QString());
    fixture->panel.resize(1200, 420);
    fixture->panel.show();
    if (!QTest::qWaitForWindowExposed(&fixture->panel))
        qFatal("the panel is not shown");
    return fixture;
}

bool ScenarioPanelTest::runAndWait(ScenarioPanel &panel)
{
    QSignalSpy finished(panel.runner(), &ScenarioRunner::finished);
    QTest::mouseClick(child<QPushButton>(panel, "runButton"), Qt::LeftButton);
    if (!panel.runner()->isRunning())
        return false;
    return finished.wait(kPlanTimeout) && !finished.front().front().toBool();
}

void ScenarioPanelTest::bundledExamplesAreTheComparisonsBases()
{
    const Project hexagon = bundledProject(QStringLiteral("shieh1993-hexagon.furrow"));
    const Comparison table1 = shiehTable1Comparison();
    QVERIFY(hexagon.field.boundary == table1.field.boundary);
    QVERIFY(hexagon.machine == table1.machine);
    QVERIFY(hexagon.settings == table1.settings);
    const Project rectangle = bundledProject(QStringLiteral("shieh1993-rectangle.furrow"));
    const Comparison table2 = shiehTable2Comparison();
    QVERIFY(rectangle.field == table2.field);
    QVERIFY(rectangle.machine == table2.machine);
    QVERIFY(rectangle.settings == table2.settings);
}

void ScenarioPanelTest::scenarioRowsEqualPlanFieldRunDirectly()
{
    const Project project = bundledProject(QStringLiteral("shieh1993-rectangle.furrow"));
    auto f = make(project);
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "parameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::HeadlandWidth));
    // 80 m is wider than the rectangle's half: a row that says why.
    type(child<QLineEdit>(panel, "valuesEdit"), QStringLiteral("12; 80; 15:18:3"));
    choose(child<QComboBox>(panel, "secondParameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::Policy));
    type(child<QLineEdit>(panel, "secondValuesEdit"), QStringLiteral("paper; fastest"));
    QVERIFY(runAndWait(panel));
    ScenarioTableModel *model = panel.model();
    QCOMPARE(model->rowCount(), 8);
    const double headlands[] = {12.0, 80.0, 15.0, 18.0};
    const TurnPolicy policies[] = {TurnPolicy::Paper, TurnPolicy::Fastest};
    int failed = 0;
    for (int row = 0; row < model->rowCount(); ++row) {
        // The inputs built here, not taken from the scenario: the panel must have read the values.
        PlanSettings settings = project.settings;
        settings.headlandWidth = headlands[row / 2];
        settings.policy = policies[row % 2];
        QVERIFY(model->result(row).scenario.settings == settings);
        const auto direct = planField(project.field, project.machine, settings);
        QCOMPARE(model->index(row, 0).data(ScenarioTableModel::PlannedRole).toBool(), direct.ok());
        if (!direct.ok()) {
            ++failed;
            QCOMPARE(model->result(row).problems.front().code, direct.error().front().code);
            continue;
        }
        const PlanStatistics &s = direct.value().statistics;
        const double expected[] = {double(s.passes), double(s.loops), s.netLength, s.netTime, s.turningLength,
                                   s.turningTime, s.totalTime, s.coverageRatio, s.efficiency};
        for (int column = ScenarioTableModel::PassesColumn; column < ScenarioTableModel::ColumnCount; ++column) {
            const double shown = model->index(row, column).data(ScenarioTableModel::ValueRole).toDouble();
            QVERIFY2(shown == expected[column - 1], qPrintable(QStringLiteral("row %1 column %2").arg(row).arg(column)));
        }
    }
    QCOMPARE(failed, 2);
    // The bar chart has a bar per row, in the table's order, of the chosen column.
    QCOMPARE(panel.chart()->series().size(), 1);
    auto *bars = qobject_cast<QBarSeries *>(panel.chart()->series().front());
    QVERIFY(bars);
    auto *table = child<QTableView>(panel, "scenarioTable");
    table->sortByColumn(ScenarioTableModel::EfficiencyColumn, Qt::AscendingOrder);
    choose(child<QComboBox>(panel, "chartColumnCombo"), ScenarioTableModel::headerText(ScenarioTableModel::EfficiencyColumn));
    QBarSet *set = bars->barSets().front();
    QCOMPARE(set->count(), model->rowCount());
    for (int row = 0; row < set->count(); ++row) {
        const QModelIndex index = panel.sortModel()->index(row, ScenarioTableModel::EfficiencyColumn);
        const double expected = index.data(ScenarioTableModel::ValueRole).toDouble() * 100.0; // per cent
        QVERIFY2(std::abs(set->at(row) - expected) < 1e-9, qPrintable(QString::number(row)));
    }
    QVERIFY(set->at(0) > 0.0 && set->at(0) <= set->at(5)); // the two unplannable rows last, with no bar
    QCOMPARE(set->at(6), 0.0);
    QVERIFY(panel.statusText().contains(QStringLiteral("8")));
    QVERIFY(panel.statusText().contains(QStringLiteral("2")));
}

void ScenarioPanelTest::table1ReproducesThePaper()
{
    auto f = make(bundledProject(QStringLiteral("shieh1993-hexagon.furrow")));
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "comparisonCombo"), ScenarioText::comparisonName("shieh1993-table1"));
    QVERIFY(!child<QLineEdit>(panel, "valuesEdit")->isEnabled());
    QVERIFY(runAndWait(panel));
    const auto &rows = shiehTable1();
    QCOMPARE(panel.model()->rowCount(), int(rows.size()));
    for (int i = 0; i < panel.model()->rowCount(); ++i) {
        const ScenarioResult &result = panel.model()->result(i);
        const ShiehTable1Row &row = rows[std::size_t(i)];
        QCOMPARE(result.scenario.paperExample, row.example);
        QVERIFY(result.statistics);
        const PlanStatistics &s = *result.statistics;
        if (row.counts) {
            QCOMPARE(panel.model()->index(i, ScenarioTableModel::LoopsColumn).data(ScenarioTableModel::ValueRole).toInt(),
                     row.counts->loops);
            QCOMPARE(panel.model()->index(i, ScenarioTableModel::PassesColumn).data(ScenarioTableModel::ValueRole).toInt(),
                     row.counts->passes);
            QCOMPARE(s.turns.at("u"), row.counts->uTurns);
        }
        const auto value = [&](int column) { return panel.model()->index(i, column).data(ScenarioTableModel::ValueRole).toDouble(); };
        QVERIFY(relative(value(ScenarioTableModel::NetTimeColumn), row.paper.netTime) < kPaperTolerance);
        QVERIFY(relative(value(ScenarioTableModel::TurningTimeColumn), row.paper.turningTime) < kPaperTolerance);
        QVERIFY(relative(value(ScenarioTableModel::NetLengthColumn), row.paper.netLength) < kPaperTolerance);
        QVERIFY(relative(value(ScenarioTableModel::TurningLengthColumn), row.paper.turningLength) < kPaperTolerance);
    }
}

void ScenarioPanelTest::cancelStopsIt()
{
    auto f = make(bundledProject(QStringLiteral("shieh1993-hexagon.furrow")));
    ScenarioPanel &panel = f->panel;
    // A grid long enough (222 plans) that it cannot be over before Cancel is clicked.
    choose(child<QComboBox>(panel, "parameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::BandWidth));
    type(child<QLineEdit>(panel, "valuesEdit"), QStringLiteral("9:45:1"));
    choose(child<QComboBox>(panel, "secondParameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::StartNode));
    type(child<QLineEdit>(panel, "secondValuesEdit"), QStringLiteral("1:6"));
    QSignalSpy finished(panel.runner(), &ScenarioRunner::finished);
    QSignalSpy results(panel.runner(), &ScenarioRunner::resultReady);
    auto *cancel = child<QPushButton>(panel, "cancelButton");
    auto *run = child<QPushButton>(panel, "runButton");
    QVERIFY(!cancel->isEnabled());
    QTest::mouseClick(run, Qt::LeftButton);
    QVERIFY(cancel->isEnabled());
    QVERIFY(!run->isEnabled());
    QVERIFY(results.wait(kPlanTimeout));
    QTest::mouseClick(cancel, Qt::LeftButton);
    const int rowsAtCancel = panel.model()->rowCount();
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(finished.front().front().toBool(), true);
    QVERIFY(!panel.runner()->isRunning());
    QVERIFY(QThreadPool::globalInstance()->waitForDone(kPlanTimeout));
    QCoreApplication::processEvents();
    QCOMPARE(panel.model()->rowCount(), rowsAtCancel);
    QCOMPARE(panel.runner()->total(), 222);
    QVERIFY(rowsAtCancel < panel.runner()->total());
    QVERIFY(run->isEnabled());
    QVERIFY(!cancel->isEnabled());
    QCOMPARE(child<QProgressBar>(panel, "scenarioProgress")->value(), rowsAtCancel);
}

void ScenarioPanelTest::selectingARowIsOneUndoStep()
{
    const Project project = bundledProject(QStringLiteral("shieh1993-rectangle.furrow"));
    auto f = make(project);
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "parameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::TurningRadius));
    type(child<QLineEdit>(panel, "valuesEdit"), QStringLiteral("1.4; 1.6"));
    choose(child<QComboBox>(panel, "secondParameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::Policy));
    type(child<QLineEdit>(panel, "secondValuesEdit"), QStringLiteral("fastest"));
    QVERIFY(runAndWait(panel));
    QUndoStack *undo = f->document.undoStack();
    const int steps = undo->count();
    auto *table = child<QTableView>(panel, "scenarioTable");
    // Sorted by total time, descending, then the first row shown clicked.
    table->sortByColumn(ScenarioTableModel::TotalTimeColumn, Qt::DescendingOrder);
    const QModelIndex shown = table->model()->index(0, ScenarioTableModel::ScenarioColumn);
    const int sourceRow = panel.sortModel()->mapToSource(shown).row();
    const ScenarioResult &result = panel.model()->result(sourceRow);
    QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(shown).center());
    QCOMPARE(undo->count(), steps + 1);
    const QString name = ScenarioText::scenarioName(result.scenario, QLocale());
    QCOMPARE(undo->text(undo->count() - 1), QStringLiteral("Load scenario “%1”").arg(name));
    QCOMPARE(f->document.machine().turningRadius, result.scenario.machine.turningRadius);
    QCOMPARE(f->document.settings().policy, TurnPolicy::Fastest);
    QVERIFY(f->document.machine() == result.scenario.machine);
    QVERIFY(f->document.settings() == result.scenario.settings);
    QVERIFY(f->document.field() == project.field);
    // One undo puts back both.
    undo->undo();
    QVERIFY(f->document.machine() == project.machine);
    QVERIFY(f->document.settings() == project.settings);
}

void ScenarioPanelTest::csvExportReadsBack()
{
    QLocale::setDefault(QLocale(QLocale::French, QLocale::France));
    const Project project = bundledProject(QStringLiteral("shieh1993-rectangle.furrow"));
    auto f = make(project);
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "parameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::Zones));
    type(child<QLineEdit>(panel, "valuesEdit"),
         QStringLiteral("%1; %2, %1").arg(ScenarioText::zoneMethodName(ZoneMethod::Gathering),
                                          ScenarioText::zoneMethodName(ZoneMethod::Casting)));
    QVERIFY(runAndWait(panel));
    QCOMPARE(panel.model()->rowCount(), 2);
    QTemporaryDir folder;
    QVERIFY(folder.isValid());
    const QString path = folder.filePath(QStringLiteral("scenarios.csv"));
    QVERIFY(panel.exportCsv(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const auto records = test::readCsv(QString::fromUtf8(file.readAll()));
    QVERIFY(records);
    QCOMPARE(records->size(), 3);
    QCOMPARE(records->front().front(), QStringLiteral("scenario"));
    QVERIFY(records->front().contains(QStringLiteral("total_time_s")));
    for (int row = 0; row < 2; ++row) {
        const QStringList &record = records->at(row + 1);
        const int source = panel.sortModel()->mapToSource(panel.sortModel()->index(row, 0)).row();
        QCOMPARE(record.front(), ScenarioText::scenarioName(panel.model()->result(source).scenario, QLocale()));
        const QStringList keys = records->front();
        for (int column = 1; column < ScenarioTableModel::ColumnCount; ++column) {
            const qsizetype at = keys.indexOf(ScenarioTableModel::csvKey(ScenarioTableModel::Column(column)));
            QVERIFY(at > 0);
            bool ok = false;
            const double read = record.at(at).toDouble(&ok); // C locale
            QVERIFY2(ok, qPrintable(record.at(at)));
            QVERIFY(read == panel.sortModel()->index(row, column).data(ScenarioTableModel::ValueRole).toDouble());
        }
    }
    // The second zone plan's name has a comma: read back whole.
    QVERIFY(records->at(2).front().contains(ScenarioText::zoneMethodName(ZoneMethod::Casting) + QStringLiteral(", ")));
    // A folder that does not exist: refused, with the reason shown.
    QVERIFY(!panel.exportCsv(folder.filePath(QStringLiteral("missing/scenarios.csv"))));
    QVERIFY(panel.statusText().contains(QStringLiteral("missing")));
}

void ScenarioPanelTest::badValuesAreRefusedWithTheReason()
{
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    auto f = make(bundledProject(QStringLiteral("shieh1993-rectangle.furrow")));
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "parameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::HeadlandWidth));
    auto *values = child<QLineEdit>(panel, "valuesEdit");
    type(values, QStringLiteral("12; zwei"));
    QTest::mouseClick(child<QPushButton>(panel, "runButton"), Qt::LeftButton);
    QVERIFY(!panel.runner()->isRunning());
    QVERIFY(panel.valuesProblemText().contains(QStringLiteral("zwei")));
    QCOMPARE(panel.model()->rowCount(), 0);
    // The decimal comma of the user's locale is read.
    const auto parsed = ScenarioText::parseValues(ScenarioParameter::TurningRadius, QStringLiteral("1,4; 1,6:2:0,2"), QLocale());
    QVERIFY(parsed.ok());
    QCOMPARE(parsed->size(), std::size_t(4));
    QCOMPARE(std::get<double>(parsed->at(0)), 1.4);
    QCOMPARE(std::get<double>(parsed->at(3)), 2.0);
    // Start nodes are whole; a range too long is refused.
    QVERIFY(!ScenarioText::parseValues(ScenarioParameter::StartNode, QStringLiteral("1,5"), QLocale()).ok());
    QVERIFY(!ScenarioText::parseValues(ScenarioParameter::HeadlandWidth, QStringLiteral("1:10000:1"), QLocale()).ok());
    QVERIFY(!ScenarioText::parseValues(ScenarioParameter::Zones, QStringLiteral("gathering, ploughing"), QLocale()).ok());
    // The same parameter twice is no grid.
    choose(child<QComboBox>(panel, "secondParameterCombo"), ScenarioText::parameterLabel(ScenarioParameter::HeadlandWidth));
    type(values, QStringLiteral("12"));
    QVERIFY(!panel.run());
    QVERIFY(!panel.valuesProblemText().isEmpty());
    // Every control is named for assistive technology.
    for (const char *name : {"comparisonCombo", "parameterCombo", "valuesEdit", "secondParameterCombo",
                             "secondValuesEdit", "runButton", "cancelButton", "exportCsvButton", "scenarioTable",
                             "chartColumnCombo", "scenarioChart", "scenarioProgress"})
        QVERIFY2(!child<QWidget>(panel, name)->accessibleName().isEmpty(), name);
}

void ScenarioPanelTest::looksRight()
{
    // The panel after Table 2 is drawn whole; FURROW_SCENARIO_GRAB=path.png keeps the picture
    // for a person to look at.
    QTemporaryDir dir;
    const QString grab = qEnvironmentVariable("FURROW_SCENARIO_GRAB", dir.filePath(QStringLiteral("panel.png")));
    auto f = make(bundledProject(QStringLiteral("shieh1993-rectangle.furrow")));
    ScenarioPanel &panel = f->panel;
    choose(child<QComboBox>(panel, "comparisonCombo"), ScenarioText::comparisonName("shieh1993-table2"));
    QVERIFY(runAndWait(panel));
    // The chart lays itself out on the next turns of the event loop.
    QCoreApplication::processEvents();
    QCoreApplication::processEvents();
    QVERIFY(panel.grab().save(grab));
    // Table 2's seven examples (6-13 but 7), each a row and a bar.
    QCOMPARE(panel.model()->rowCount(), 7);
    const QImage picture(grab);
    QCOMPARE(picture.size(), panel.size() * panel.devicePixelRatio());
    // Not blank: the table and the bars put more than the background's colour on it.
    QSet<QRgb> colours;
    for (int y = 0; y < picture.height(); y += 4)
        for (int x = 0; x < picture.width(); x += 4)
            colours.insert(picture.pixel(x, y));
    QVERIFY(colours.size() > 20);
}

QTEST_MAIN(ScenarioPanelTest)
#include "scenario_panel_test.moc"
