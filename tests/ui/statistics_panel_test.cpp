// SPDX-License-Identifier: GPL-3.0-or-later
// StatisticsPanel in the window's "statisticsDock": opening the example shows exactly the
// figures of core's planField() on the same project, worded with QLocale and units; while
// planning it says so; a project that cannot be planned shows why, keeps the last figures
// greyed, and the window stays usable.
#include "cell_fields.h"
#include "io/cell_table.h"
#include "io/project_file.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "text/problem_text.h"
#include "widgets/field_painter.h"
#include "widgets/field_view.h"
#include "workbench/main_window.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QAction>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QTest>
#include <QTreeWidget>
#include <QHeaderView>

#include <algorithm>
#include <map>

using namespace furrow;

namespace {

bool waitForPlan(const ProjectDocument &document)
{
    return QTest::qWaitFor([&document] { return !document.isPlanning(); }, 60'000);
}

} // namespace

class StatisticsPanelTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();

    void formatsFigures_data();
    void formatsFigures();
    void showsTheExamplesFigures();
    void saysWhilePlanning();
    void failureShowsWhyAndKeepsLastFigures();
    void showPathIsRemembered();
    void longTextsWrapWhole_data();
    void longTextsWrapWhole();
    void cellsAndTheirTransits_data();
    void cellsAndTheirTransits();
};

void StatisticsPanelTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-statistics-panel-test"));
}

void StatisticsPanelTest::init()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    QSettings().clear();
}

void StatisticsPanelTest::formatsFigures_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<double>("value");
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("expected");
    QTest::newRow("short length") << "length" << 812.44 << "en_US" << "812.4 m";
    QTest::newRow("long length") << "length" << 4467.83 << "en_US" << "4,467.8 m (4.47 km)";
    QTest::newRow("long length, German") << "length" << 4467.83 << "de_DE" << "4.467,8 m (4,47 km)";
    QTest::newRow("zero length") << "length" << 0.0 << "en_US" << "0.0 m";
    QTest::newRow("seconds") << "duration" << 42.46 << "en_US" << "42.5 s";
    QTest::newRow("minutes") << "duration" << 806.4 << "en_US" << "0:13:26 (806 s)";
    QTest::newRow("hours") << "duration" << 4964.2 << "en_US" << "1:22:44 (4,964 s)";
    QTest::newRow("an hour, German") << "duration" << 3600.0 << "de_DE" << "1:00:00 (3.600 s)";
    QTest::newRow("rounding up a minute") << "duration" << 119.6 << "en_US" << "0:02:00 (120 s)";
    QTest::newRow("percent") << "percent" << 0.8604 << "en_US" << "86.0 %";
    QTest::newRow("percent, German") << "percent" << 0.99876 << "de_DE" << "99,9 %";
}

void StatisticsPanelTest::formatsFigures()
{
    QFETCH(QString, kind);
    QFETCH(double, value);
    QFETCH(QString, locale);
    QFETCH(QString, expected);
    const QLocale l(locale);
    const QString text = kind == QLatin1String("length")     ? StatisticsPanel::lengthText(value, l)
                         : kind == QLatin1String("duration") ? StatisticsPanel::durationText(value, l)
                                                             : StatisticsPanel::percentText(value, l);
    QCOMPARE(text, expected);
}

void StatisticsPanelTest::showsTheExamplesFigures()
{
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *dock = window.findChild<QDockWidget *>(QStringLiteral("statisticsDock"));
    QVERIFY(dock);
    QVERIFY(dock->isVisible());
    StatisticsPanel *panel = window.statisticsPanel();
    QCOMPARE(dock->widget(), panel);

    window.openExample();
    QVERIFY(waitForPlan(*window.document()));
    QVERIFY(panel->isShowingCurrentPlan());
    QCOMPARE(panel->statusText(), QString());

    // The same project planned here, directly: the dock must show exactly its figures.
    const Project &project = window.document()->project();
    const Expected<Plan, Problems> direct = planField(project.field, project.machine, project.settings);
    QVERIFY(direct.ok());
    const PlanStatistics &s = direct->statistics;
    const QLocale locale;
    QCOMPARE(panel->valueText(QStringLiteral("netLength")), StatisticsPanel::lengthText(s.netLength, locale));
    QCOMPARE(panel->valueText(QStringLiteral("netTime")), StatisticsPanel::durationText(s.netTime, locale));
    QCOMPARE(panel->valueText(QStringLiteral("turningLength")), StatisticsPanel::lengthText(s.turningLength, locale));
    QCOMPARE(panel->valueText(QStringLiteral("turningTime")), StatisticsPanel::durationText(s.turningTime, locale));
    QCOMPARE(panel->valueText(QStringLiteral("totalTime")), StatisticsPanel::durationText(s.totalTime, locale));
    QCOMPARE(panel->valueText(QStringLiteral("efficiency")), StatisticsPanel::percentText(s.efficiency, locale));
    QCOMPARE(panel->valueText(QStringLiteral("reverseLength")), StatisticsPanel::lengthText(s.reverseLength, locale));
    QCOMPARE(panel->valueText(QStringLiteral("gearShifts")), locale.toString(s.gearShifts));
    QCOMPARE(panel->valueText(QStringLiteral("fieldArea")), FieldPainter::areaText(s.fieldArea, locale));
    QCOMPARE(panel->valueText(QStringLiteral("workedArea")), FieldPainter::areaText(s.workedArea, locale));
    QCOMPARE(panel->valueText(QStringLiteral("coverage")), StatisticsPanel::percentText(s.coverageRatio, locale));
    QCOMPARE(panel->valueText(QStringLiteral("doubleWorkedArea")), FieldPainter::areaText(s.doubleWorkedArea, locale));
    QCOMPARE(panel->valueText(QStringLiteral("unworkedArea")), FieldPainter::areaText(s.unworkedArea, locale));
    // Shieh (1993), Table 1: 7 loops and 25 passes.
    QCOMPARE(panel->valueText(QStringLiteral("loops")), QStringLiteral("7"));
    QCOMPARE(panel->valueText(QStringLiteral("passes")), QStringLiteral("25"));

    // Every turn type the plan uses, with its count and its name for people.
    int turns = 0;
    for (const auto &[type, count] : s.turns) {
        const QString key = QStringLiteral("turns/%1").arg(QString::fromStdString(type));
        QCOMPARE(panel->valueText(key), locale.toString(count));
        QCOMPARE(panel->labelText(key), ProblemText::turnName(type));
        turns += count;
    }
    QVERIFY(turns > 0);
    QCOMPARE(panel->valueText(QStringLiteral("turns")), locale.toString(turns));
    QVERIFY(s.turns.count("alpha") == 1);

    // The unworked parts by reason: their areas add up to what the plan explains.
    std::map<QString, double> byReason;
    for (const UnworkedArea &gap : direct->unworked)
        byReason[StatisticsPanel::unworkedReasonKey(gap.reason)] += gap.area;
    QVERIFY(!byReason.empty());
    for (const auto &[key, area] : byReason) {
        if (area < 0.01)
            continue;
        QCOMPARE(panel->valueText(QStringLiteral("unworked/") + key), FieldPainter::areaText(area, locale));
    }
    // The example leaves the strip of rule 7 (cover_remainder is off, as the paper counts).
    QVERIFY(panel->keys().contains(QStringLiteral("unworked/sequencing_remainder")));
    QVERIFY(panel->labelText(QStringLiteral("unworked/sequencing_remainder")).startsWith(QStringLiteral("Strip")));
}

void StatisticsPanelTest::saysWhilePlanning()
{
    MainWindow window;
    window.openExample();
    StatisticsPanel *panel = window.statisticsPanel();
    // Nothing yet: planning has only been asked for.
    QCOMPARE(panel->statusText(), QStringLiteral("Planning…"));
    QVERIFY(panel->keys().isEmpty());
    QVERIFY(waitForPlan(*window.document()));
    const QString before = panel->valueText(QStringLiteral("turningLength"));
    QVERIFY(!before.isEmpty());

    Machine machine = window.document()->machine();
    machine.turningRadius = 2.4;
    window.document()->setMachine(machine);
    QVERIFY(panel->statusText().startsWith(QStringLiteral("Planning…")));
    QVERIFY(!panel->isShowingCurrentPlan());
    QCOMPARE(panel->valueText(QStringLiteral("turningLength")), before);
    QVERIFY(waitForPlan(*window.document()));
    QVERIFY(panel->isShowingCurrentPlan());
    QCOMPARE(panel->statusText(), QString());
    QCOMPARE(panel->valueText(QStringLiteral("turningLength")),
             StatisticsPanel::lengthText(window.document()->plan()->statistics.turningLength, QLocale()));
    QVERIFY(panel->valueText(QStringLiteral("turningLength")) != before);
}

void StatisticsPanelTest::failureShowsWhyAndKeepsLastFigures()
{
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.openExample();
    QVERIFY(waitForPlan(*window.document()));
    StatisticsPanel *panel = window.statisticsPanel();
    const QString netLength = panel->valueText(QStringLiteral("netLength"));

    // A headland wider than the field (150 m by 120 m).
    const PlanSettings good = window.document()->settings();
    PlanSettings settings = good;
    settings.method = Method::Return;
    settings.headlandWidth = 300.0;
    window.document()->setSettings(settings);
    QVERIFY(waitForPlan(*window.document()));
    const Problems &problems = window.document()->planProblems();
    QVERIFY(!problems.empty());
    QCOMPARE(problems.front().code, ProblemCode::PlanHeadlandTooWide);
    QVERIFY2(panel->statusText().contains(ProblemText::message(problems.front())), qPrintable(panel->statusText()));
    QVERIFY(panel->statusText().contains(QStringLiteral("last plan")));
    QVERIFY(!panel->isShowingCurrentPlan());
    QCOMPARE(panel->valueText(QStringLiteral("netLength")), netLength);
    // The path stays drawn, faded.
    window.fieldView()->repaint();
    QVERIFY(window.fieldView()->picture().pathPieces > 0);
    QVERIFY(window.fieldView()->picture().planOutOfDate);

    // The window still works: zoom, and a plannable project again.
    const double scale = window.fieldView()->viewTransform().scale();
    window.findChild<QAction *>(QStringLiteral("actionZoomIn"))->trigger();
    QVERIFY(window.fieldView()->viewTransform().scale() > scale);
    window.document()->setSettings(good);
    QVERIFY(waitForPlan(*window.document()));
    QVERIFY(panel->isShowingCurrentPlan());
    QCOMPARE(panel->statusText(), QString());
    QCOMPARE(panel->valueText(QStringLiteral("netLength")), netLength);
}

void StatisticsPanelTest::showPathIsRemembered()
{
    {
        MainWindow window;
        QAction *showPath = window.findChild<QAction *>(QStringLiteral("actionShowPath"));
        QVERIFY(showPath);
        QVERIFY(showPath->isCheckable());
        QVERIFY(showPath->isChecked());
        QVERIFY(window.fieldView()->isPathVisible());
        // In the View menu, with the dock's own toggle.
        QMenu *view = window.menuBar()->findChild<QMenu *>(QStringLiteral("menuView"));
        QVERIFY(view->actions().contains(showPath));
        QVERIFY(view->actions().contains(window.findChild<QDockWidget *>(QStringLiteral("statisticsDock"))->toggleViewAction()));
        showPath->trigger();
        QVERIFY(!window.fieldView()->isPathVisible());
        window.close();
    }
    MainWindow again;
    QVERIFY(!again.findChild<QAction *>(QStringLiteral("actionShowPath"))->isChecked());
    QVERIFY(!again.fieldView()->isPathVisible());
}

void StatisticsPanelTest::longTextsWrapWhole_data()
{
    QTest::addColumn<int>("width"); // [px] of the panel
    QTest::newRow("dock's default width") << 400;
    QTest::newRow("narrow") << 240;
}

void StatisticsPanelTest::longTextsWrapWhole()
{
    QFETCH(int, width);
    // A fixed headland too narrow for any turn: the plan warns, in a long sentence.
    ProjectDocument document;
    Project project;
    const Preset preset = shiehPreset();
    project.machine = preset.machine;
    project.settings = preset.settings;
    project.settings.method = Method::Return;
    project.settings.headlandWidth = 2.0;
    project.field.boundary = {{25, 25}, {205, 25}, {205, 145}, {25, 145}};
    document.setProject(project, QString());
    StatisticsPanel panel(&document);
    panel.resize(width, 900);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(waitForPlan(document));
    QVERIFY(document.plan());
    QVERIFY(!document.plan()->warnings.empty());
    QVERIFY(panel.keys().contains(QStringLiteral("warnings/0")));
    // Every label and every warning is shown whole: its row is as high as the text needs
    // wrapped at its column's width, and no value is cut.
    auto *tree = panel.findChild<QTreeWidget *>(QStringLiteral("statisticsTree"));
    QVERIFY(tree);
    QTRY_VERIFY(tree->header()->sectionSize(0) > 0);
    const QFontMetrics metrics(tree->font());
    int wrapped = 0;
    for (QTreeWidgetItemIterator it(tree); *it; ++it) {
        QTreeWidgetItem *item = *it;
        const QRect row = tree->visualItemRect(item);
        const bool spanned = item->isFirstColumnSpanned();
        const int column = spanned ? tree->viewport()->width() - row.left() : tree->header()->sectionSize(0) - row.left();
        // The item views' text margin, as QCommonStyle lays a cell's text out.
        const int margins = 2 * (tree->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, tree) + 1);
        const QRect needed = metrics.boundingRect(QRect(0, 0, column - margins, 10'000), Qt::TextWordWrap,
                                                  item->text(0));
        QVERIFY2(needed.height() <= row.height(),
                 qPrintable(QStringLiteral("%1: %2 px needed, %3 px shown").arg(item->text(0)).arg(needed.height())
                                .arg(row.height())));
        wrapped += row.height() > metrics.height() + 6 ? 1 : 0;
        QVERIFY(metrics.horizontalAdvance(item->text(1)) <= tree->header()->sectionSize(1));
    }
    QVERIFY(wrapped > 0); // the warning at least takes more than a line
}

void StatisticsPanelTest::cellsAndTheirTransits_data()
{
    QTest::addColumn<QString>("shape");
    QTest::newRow("L") << "L";
    QTest::newRow("pond") << "pond";
    QTest::newRow("convex") << "convex";
}

void StatisticsPanelTest::cellsAndTheirTransits()
{
    QFETCH(QString, shape);
    Project project;
    project.machine = test::cellMachine();
    project.settings = test::cellSettings();
    if (shape == QLatin1String("L")) {
        project.field = test::lShapedField();
    } else if (shape == QLatin1String("pond")) {
        project.field = test::pondField();
    } else {
        project.field = test::pondField();
        project.field.obstacles.clear();
    }
    ProjectDocument document;
    StatisticsPanel panel(&document);
    document.setProject(project, QString());
    QVERIFY(waitForPlan(document));
    QVERIFY(panel.isShowingCurrentPlan());

    // The figures of core's plan of the same project, made here.
    const auto direct = planField(project.field, project.machine, project.settings);
    QVERIFY(direct.ok());
    const Plan &plan = direct.value();
    const QLocale locale;
    const QStringList keys = panel.keys();
    if (plan.cells.empty()) {
        // A convex field: no rows of cells, as before.
        QCOMPARE(shape, QStringLiteral("convex"));
        for (const char *key : {"cells", "cellTransitLength", "cellTransitTime"})
            QVERIFY2(!keys.contains(QLatin1String(key)), key);
        return;
    }
    const int planned = int(std::count_if(plan.cells.begin(), plan.cells.end(),
                                          [](const PlanCell &cell) { return cell.order >= 0; }));
    QCOMPARE(panel.valueText(QStringLiteral("cells")),
             QStringLiteral("%1 of %2").arg(locale.toString(planned), locale.toString(int(plan.cells.size()))));
    QCOMPARE(panel.labelText(QStringLiteral("cells")), QStringLiteral("Cells planned"));
    QVERIFY(plan.statistics.cellTransitLength > 0.0);
    QCOMPARE(panel.valueText(QStringLiteral("cellTransitLength")),
             StatisticsPanel::lengthText(plan.statistics.cellTransitLength, locale));
    QCOMPARE(panel.valueText(QStringLiteral("cellTransitTime")),
             StatisticsPanel::durationText(plan.statistics.cellTransitTime, locale));
    // The rows of cells come before the areas.
    QVERIFY(keys.indexOf(QStringLiteral("cellTransitTime")) < keys.indexOf(QStringLiteral("fieldArea")));
    // A row for each cell, in core's cellTable order (driving order, then those not planned),
    // with the cell's own driving time.
    const std::vector<CellRow> rows = cellTable(plan);
    QCOMPARE(rows.size(), plan.cells.size());
    qsizetype previous = -1;
    double time = 0.0;
    for (const CellRow &row : rows) {
        const QString key = QStringLiteral("cells/%1").arg(row.cell + 1);
        QVERIFY2(keys.contains(key), qPrintable(key));
        QVERIFY2(keys.indexOf(key) > previous, qPrintable(key));
        previous = keys.indexOf(key);
        QCOMPARE(panel.labelText(key), QStringLiteral("Cell %1").arg(row.cell + 1));
        QCOMPARE(panel.valueText(key),
                 row.order >= 0 ? StatisticsPanel::durationText(row.time, locale) : QStringLiteral("not planned"));
        time += row.time;
    }
    // Not vacuous: the cells' times are a real share of the plan's.
    QVERIFY(time > 0.5 * (plan.statistics.totalTime - plan.statistics.cellTransitTime));
    QVERIFY(time <= plan.statistics.totalTime + 1e-6);
}

QTEST_MAIN(StatisticsPanelTest)
#include "statistics_panel_test.moc"
