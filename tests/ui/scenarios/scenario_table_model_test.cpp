// SPDX-License-Identifier: GPL-3.0-or-later
// ScenarioTableModel: the figures of each result as the statistics panel words them, numbers
// for sorting, failed scenarios last in either order, and CSV (RFC 4180, C locale, header
// row) that reads back to the same numbers whatever the user's locale.
#include "cell_fields.h"
#include "csv_reader.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "planning/scenarios.h"
#include "planning/shieh_tables.h"
#include "scenarios/scenario_runner.h"
#include "scenarios/scenario_table_model.h"
#include "scenarios/scenario_text.h"
#include "widgets/statistics_panel.h"

#include <QLocale>
#include <QSignalSpy>
#include <QTest>

#include <algorithm>

using namespace furrow;

namespace {

// Results of zone plans (their names hold commas, so the CSV must quote them) and one that
// cannot be planned (a headland wider than the rectangle's half).
std::vector<ScenarioResult> results()
{
    PlanSettings base = shiehTable2Settings(shiehTable2().back());
    // Not the defaults, so the CSV's boundary and cell columns must come from each scenario.
    base.boundary = BoundaryKind::Hard;
    base.boundaryMargin = 0.25; // [m]
    base.cellDirections = CellDirections::PerCell;
    const std::vector<ZoneMethod> three {ZoneMethod::Casting, ZoneMethod::Gathering, ZoneMethod::Casting};
    const auto made = scenarios(shiehPreset().machine, base,
                                {ScenarioParameter::Zones, {std::vector<ZoneMethod> {ZoneMethod::Gathering}, three}},
                                {ScenarioParameter::HeadlandWidth, {80.0, 12.0}});
    if (!made.ok())
        qFatal("the scenarios cannot be made");
    std::vector<ScenarioResult> out;
    for (std::size_t i = 0; i < made->size(); ++i) {
        ScenarioResult result;
        result.index = int(i);
        result.scenario = made->at(i);
        auto plan = planField(shiehRectangleField(), result.scenario.machine, result.scenario.settings);
        if (plan.ok()) {
            result.statistics = plan.value().statistics;
            result.headlandWidth = plan.value().headlandWidth;
            result.direction = plan.value().direction;
        } else
            result.problems = plan.error();
        out.push_back(result);
    }
    return out;
}

} // namespace

class ScenarioTableModelTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void figuresAsThePanelWordsThem();
    void failuresStayLast();
    void csvReadsBack();
    void csvCountsTheCells();

private:
    std::vector<ScenarioResult> results_;
};

void ScenarioTableModelTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-scenario-table"));
    results_ = results();
    QCOMPARE(results_.size(), std::size_t(4));
    QVERIFY(!results_[0].statistics && results_[1].statistics && !results_[2].statistics && results_[3].statistics);
}

void ScenarioTableModelTest::cleanup() { QLocale::setDefault(QLocale::c()); }

void ScenarioTableModelTest::figuresAsThePanelWordsThem()
{
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    const QLocale locale;
    ScenarioTableModel model;
    for (const ScenarioResult &result : results_)
        model.addResult(result);
    QCOMPARE(model.rowCount(), 4);
    QCOMPARE(model.columnCount(), int(ScenarioTableModel::ColumnCount));
    const PlanStatistics &s = *results_[1].statistics;
    const auto text = [&model](int column) { return model.index(1, column).data().toString(); };
    QCOMPARE(text(ScenarioTableModel::PassesColumn), locale.toString(s.passes));
    QCOMPARE(text(ScenarioTableModel::NetLengthColumn), StatisticsPanel::lengthText(s.netLength, locale));
    QCOMPARE(text(ScenarioTableModel::TurningTimeColumn), StatisticsPanel::durationText(s.turningTime, locale));
    QCOMPARE(text(ScenarioTableModel::TotalTimeColumn), StatisticsPanel::durationText(s.totalTime, locale));
    QCOMPARE(text(ScenarioTableModel::EfficiencyColumn), StatisticsPanel::percentText(s.efficiency, locale));
    QCOMPARE(model.index(1, ScenarioTableModel::TotalTimeColumn).data(ScenarioTableModel::SortRole).toDouble(), s.totalTime);
    QCOMPARE(text(ScenarioTableModel::ScenarioColumn), ScenarioText::tableName(results_[1].scenario, locale));
    QVERIFY(model.index(1, 0).data(Qt::ToolTipRole).toString().contains(ScenarioText::scenarioName(results_[1].scenario, locale)));
    // A failed scenario says why.
    QVERIFY(!model.index(0, ScenarioTableModel::TotalTimeColumn).data(ScenarioTableModel::ValueRole).isValid());
    QVERIFY(model.index(0, ScenarioTableModel::ScenarioColumn).data(Qt::ToolTipRole).toString().contains(QStringLiteral("80")));
}

void ScenarioTableModelTest::failuresStayLast()
{
    ScenarioTableModel model;
    for (const ScenarioResult &result : results_)
        model.addResult(result);
    ScenarioSortModel sorted;
    sorted.setSourceModel(&model);
    for (Qt::SortOrder order : {Qt::AscendingOrder, Qt::DescendingOrder}) {
        sorted.sort(ScenarioTableModel::TotalTimeColumn, order);
        QVERIFY(sorted.index(0, 0).data(ScenarioTableModel::PlannedRole).toBool());
        QVERIFY(sorted.index(1, 0).data(ScenarioTableModel::PlannedRole).toBool());
        QVERIFY(!sorted.index(2, 0).data(ScenarioTableModel::PlannedRole).toBool());
        QVERIFY(!sorted.index(3, 0).data(ScenarioTableModel::PlannedRole).toBool());
        const double first = sorted.index(0, ScenarioTableModel::TotalTimeColumn).data(ScenarioTableModel::ValueRole).toDouble();
        const double second = sorted.index(1, ScenarioTableModel::TotalTimeColumn).data(ScenarioTableModel::ValueRole).toDouble();
        QVERIFY(first != second);
        QCOMPARE(first < second, order == Qt::AscendingOrder);
    }
    // The scenario column sorts by the order planned.
    sorted.sort(ScenarioTableModel::ScenarioColumn, Qt::DescendingOrder);
    QCOMPARE(sorted.index(0, 0).data(ScenarioTableModel::SortRole).toInt(), 3);
}

void ScenarioTableModelTest::csvReadsBack()
{
    // A locale with a decimal comma: the file must not follow it.
    QLocale::setDefault(QLocale(QLocale::German, QLocale::Germany));
    ScenarioTableModel model;
    for (const ScenarioResult &result : results_)
        model.addResult(result);
    const QByteArray csv = model.toCsv();
    QVERIFY(csv.endsWith("\r\n"));
    const auto records = test::readCsv(QString::fromUtf8(csv));
    QVERIFY(records);
    QCOMPARE(records->size(), 5);
    // The summary's keys as furrow-cli writes them (core's summaryCsv), among them every
    // column of the table, with the scenario first and the problem last.
    const QStringList &header = records->front();
    QCOMPARE(header.front(), QStringLiteral("scenario"));
    QCOMPARE(header.back(), QStringLiteral("problem"));
    for (const char *key : {"field_area_m2", "reverse_length_m", "gear_shifts", "turns_u", "worked_area_m2",
                            "direction_deg", "headland_m"})
        QVERIFY2(header.contains(QLatin1String(key)), key);
    for (int row = 0; row < 4; ++row) {
        const QStringList &record = records->at(row + 1);
        QCOMPARE(record.size(), header.size());
        QCOMPARE(record.front(), ScenarioText::scenarioName(results_[std::size_t(row)].scenario, QLocale()));
        for (int column = 1; column < ScenarioTableModel::ColumnCount; ++column) {
            const qsizetype at = header.indexOf(ScenarioTableModel::csvKey(ScenarioTableModel::Column(column)));
            QVERIFY(at > 0);
            const QVariant value = model.index(row, column).data(ScenarioTableModel::ValueRole);
            if (!value.isValid()) {
                QVERIFY(record.at(at).isEmpty());
                continue;
            }
            bool ok = false;
            const double read = QLocale::c().toDouble(record.at(at), &ok);
            QVERIFY2(ok, qPrintable(record.at(at)));
            QVERIFY2(read == value.toDouble(), qPrintable(record.at(at))); // every digit: the same double
        }
        QCOMPARE(record.back().isEmpty(), bool(results_[std::size_t(row)].statistics));
        // The figures the table does not show are in the file too.
        if (const ScenarioResult &result = results_[std::size_t(row)]; result.statistics) {
            QCOMPARE(record.at(header.indexOf(QLatin1String("headland_m"))).toDouble(), result.headlandWidth);
            QCOMPARE(record.at(header.indexOf(QLatin1String("direction_deg"))).toDouble(), degrees(result.direction));
            QCOMPARE(record.at(header.indexOf(QLatin1String("turns_u"))).toInt(), result.statistics->turns.at("u"));
            const PlanSettings &settings = result.scenario.settings;
            QCOMPARE(record.at(header.indexOf(QLatin1String("boundary"))),
                     QLatin1String(settings.boundary == BoundaryKind::Hard ? "hard" : "soft"));
            QCOMPARE(record.at(header.indexOf(QLatin1String("boundary_margin_m"))).toDouble(), settings.boundaryMargin);
            QCOMPARE(record.at(header.indexOf(QLatin1String("boundary_excursion_m"))).toDouble(),
                     result.statistics->boundaryExcursion);
            QVERIFY(settings.cellDirections == CellDirections::PerCell);
            QCOMPARE(record.at(header.indexOf(QLatin1String("cell_directions"))), QLatin1String("per_cell"));
        }
    }
    // The zone plans' names hold commas: quoted, and read back whole.
    QVERIFY(records->at(3).front().contains(QLatin1Char(',')));
    // Rows in a given order.
    const auto reordered = test::readCsv(QString::fromUtf8(model.toCsv({3, 1})));
    QVERIFY(reordered);
    QCOMPARE(reordered->size(), 3);
    QCOMPARE(reordered->at(1).front(), ScenarioText::scenarioName(results_[3].scenario, QLocale()));
}

void ScenarioTableModelTest::csvCountsTheCells()
{
    // Scenarios of an L-shaped field, planned on convex cells, as the panel runs them: each
    // row's cells and cells_planned are its plan's; the rectangle's rows (planned whole) 0.
    const Field field = test::lShapedField();
    const auto made = scenarios(test::cellMachine(), test::cellSettings(),
                                ScenarioAxis {ScenarioParameter::Direction, {0.0, 30.0}});
    QVERIFY(made.ok());
    ScenarioRunner runner;
    QSignalSpy results(&runner, &ScenarioRunner::resultReady);
    QSignalSpy finished(&runner, &ScenarioRunner::finished);
    runner.run(field, made.value());
    constexpr int kPlanTimeout = 120'000; // [ms] a slow, shared machine
    QVERIFY(finished.wait(kPlanTimeout));
    QCOMPARE(results.size(), qsizetype(made.value().size()));
    ScenarioTableModel model;
    for (const QList<QVariant> &announced : results)
        model.addResult(announced.front().value<ScenarioResult>());
    model.addResult(results_[1]); // the rectangle, planned whole
    const auto records = test::readCsv(QString::fromUtf8(model.toCsv()));
    QVERIFY(records);
    QCOMPARE(records->size(), qsizetype(made.value().size()) + 2);
    const QStringList &header = records->front();
    const qsizetype cellsColumn = header.indexOf(QLatin1String("cells"));
    const qsizetype plannedColumn = header.indexOf(QLatin1String("cells_planned"));
    QVERIFY(cellsColumn > 0 && plannedColumn > 0);
    for (std::size_t i = 0; i < made.value().size(); ++i) {
        const Scenario &scenario = made.value()[i];
        const auto plan = planField(field, scenario.machine, scenario.settings);
        QVERIFY(plan.ok());
        const std::vector<PlanCell> &cells = plan.value().cells;
        QVERIFY(cells.size() >= 2);
        const QStringList &record = records->at(qsizetype(i) + 1);
        QCOMPARE(record.front(), ScenarioText::scenarioName(scenario, QLocale()));
        QCOMPARE(record.at(cellsColumn).toInt(), int(cells.size()));
        QCOMPARE(record.at(plannedColumn).toInt(),
                 int(std::count_if(cells.begin(), cells.end(), [](const PlanCell &cell) { return cell.order >= 0; })));
    }
    QCOMPARE(records->back().at(cellsColumn), QStringLiteral("0"));
    QCOMPARE(records->back().at(plannedColumn), QStringLiteral("0"));
}

QTEST_MAIN(ScenarioTableModelTest)
#include "scenario_table_model_test.moc"
