// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan --cell-directions field|per_cell as a user runs it: on a field planned on
// convex cells the value given reaches the plan (the JSON summary names it, and its figures
// are the planner's for it, which differ between the two), on a convex field it changes
// nothing, and a bad value exits 2 with a message naming the option.
#include "cell_fields.h"
#include "process_run.h"
#include "io/project_file.h"
#include "planning/planner.h"

#include <QTemporaryDir>
#include <QTest>

#include <QJsonDocument>
#include <QJsonObject>

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kConvexExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
// Away from the L's sides, so that each cell's own best direction is not the field's.
constexpr double kFieldDirection = 30.0; // [deg]

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

furrow::Project lProject(furrow::CellDirections directions)
{
    furrow::Project project {"L parcel", furrow::test::lShapedField(), furrow::test::cellMachine(),
                             furrow::test::cellSettings()};
    project.settings.direction.angle = furrow::radians(kFieldDirection);
    project.settings.cellDirections = directions;
    return project;
}

QJsonObject summaryOf(const Run &r)
{
    QJsonParseError error;
    const QJsonObject summary = QJsonDocument::fromJson(r.out, &error).object();
    if (error.error != QJsonParseError::NoError)
        qWarning("the summary is not JSON: %s", r.out.constData());
    return summary;
}

} // namespace

class TestPlanCellDirections : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void valuesReachThePlan_data();
    void valuesReachThePlan();
    void convexFieldIsUnchanged();
    void helpNamesTheOption();
    void badValues_data();
    void badValues();

private:
    QTemporaryDir directory_;
    QString fieldProject_;   // saved with one direction for the whole field
    QString perCellProject_; // saved with one per cell
};

void TestPlanCellDirections::initTestCase()
{
    QVERIFY(directory_.isValid());
    fieldProject_ = directory_.filePath(QStringLiteral("field.furrow"));
    perCellProject_ = directory_.filePath(QStringLiteral("per_cell.furrow"));
    QVERIFY(furrow::saveProject(lProject(furrow::CellDirections::Field), fieldProject_.toStdString()).empty());
    QVERIFY(furrow::saveProject(lProject(furrow::CellDirections::PerCell), perCellProject_.toStdString()).empty());

    // The two settings plan the L differently, so the figures below tell which one was used.
    const furrow::Project field = lProject(furrow::CellDirections::Field);
    const furrow::Project perCell = lProject(furrow::CellDirections::PerCell);
    const auto a = furrow::planField(field.field, field.machine, field.settings);
    const auto b = furrow::planField(perCell.field, perCell.machine, perCell.settings);
    QVERIFY(a.ok() && b.ok());
    QVERIFY(a.value().cells.size() >= 2);
    QVERIFY(a.value().statistics.totalTime != b.value().statistics.totalTime);
}

void TestPlanCellDirections::valuesReachThePlan_data()
{
    QTest::addColumn<bool>("savedPerCell");
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("directions");
    // The file's own setting, then the option over it either way.
    QTest::newRow("file: field") << false << QStringList {} << "field";
    QTest::newRow("file: per cell") << true << QStringList {} << "per_cell";
    QTest::newRow("per_cell over field") << false << QStringList {"--cell-directions", "per_cell"} << "per_cell";
    QTest::newRow("field over per cell") << true << QStringList {"--cell-directions", "field"} << "field";
}

void TestPlanCellDirections::valuesReachThePlan()
{
    QFETCH(bool, savedPerCell);
    QFETCH(QStringList, options);
    QFETCH(QString, directions);
    const Run r = run(QStringList {QStringLiteral("plan"), savedPerCell ? perCellProject_ : fieldProject_}
                      << options << QStringList {"--summary", "json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const QJsonObject summary = summaryOf(r);
    QCOMPARE(summary.value(QLatin1String("cell_directions")).toString(), directions);

    // The figures are the planner's for that setting.
    const furrow::Project project = lProject(directions == QLatin1String("per_cell") ? furrow::CellDirections::PerCell
                                                                                     : furrow::CellDirections::Field);
    const auto plan = furrow::planField(project.field, project.machine, project.settings);
    QVERIFY(plan.ok());
    QCOMPARE(summary.value(QLatin1String("cells")).toInt(), int(plan.value().cells.size()));
    QCOMPARE(summary.value(QLatin1String("total_time_s")).toDouble(), plan.value().statistics.totalTime);
    QCOMPARE(summary.value(QLatin1String("objective_s")).toDouble(), plan.value().statistics.objective);
}

void TestPlanCellDirections::convexFieldIsUnchanged()
{
    // A convex field without obstacles is planned whole: the setting is named, nothing else moves.
    const Run field = run({QStringLiteral("plan"), kConvexExample, QStringLiteral("--cell-directions"),
                           QStringLiteral("field")});
    const Run perCell = run({QStringLiteral("plan"), kConvexExample, QStringLiteral("--cell-directions"),
                             QStringLiteral("per_cell")});
    QVERIFY2(field.exitCode == 0, field.err.constData());
    QVERIFY2(perCell.exitCode == 0, perCell.err.constData());
    QJsonObject a = summaryOf(field);
    QJsonObject b = summaryOf(perCell);
    QCOMPARE(a.value(QLatin1String("cell_directions")).toString(), QStringLiteral("field"));
    QCOMPARE(b.value(QLatin1String("cell_directions")).toString(), QStringLiteral("per_cell"));
    QCOMPARE(a.value(QLatin1String("cells")).toInt(-1), 0);
    a.remove(QLatin1String("cell_directions"));
    b.remove(QLatin1String("cell_directions"));
    QVERIFY(!a.isEmpty());
    QCOMPARE(a, b);
}

void TestPlanCellDirections::helpNamesTheOption()
{
    const Run r = run({QStringLiteral("plan"), QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(QString::fromUtf8(r.out).contains(QLatin1String("--cell-directions field|per_cell")));
}

void TestPlanCellDirections::badValues_data()
{
    QTest::addColumn<QStringList>("options");
    QTest::addColumn<QString>("message");
    QTest::newRow("unknown word") << QStringList {"--cell-directions", "each"}
                                  << "--cell-directions expects one of field, per_cell, not “each”";
    QTest::newRow("in capitals") << QStringList {"--cell-directions", "PER_CELL"}
                                 << "--cell-directions expects one of field, per_cell";
    QTest::newRow("empty") << QStringList {"--cell-directions", ""} << "--cell-directions expects one of field, per_cell";
    QTest::newRow("without a value") << QStringList {"--cell-directions"} << "--cell-directions";
}

void TestPlanCellDirections::badValues()
{
    QFETCH(QStringList, options);
    QFETCH(QString, message);
    const Run r = run(QStringList {QStringLiteral("plan"), fieldProject_} << options);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestPlanCellDirections)
#include "test_plan_cell_directions.moc"
