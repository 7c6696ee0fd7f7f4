// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan --cells-csv FILE as a user runs it: on a field planned on convex cells (an
// L, a rectangle with a pond, a Fields2Cover parcel) the file parses back as RFC 4180 with
// cellTableColumns() as its header and one row per cell of the plan that planField makes of
// the same inputs, each row's area, passes, order, method and direction that cell's; the
// passes of --pass-csv name the cells of these rows. A convex field writes the header alone
// and says why on stderr, exit 0; a file that cannot be written exits 2.
#include "cell_fields.h"
#include "csv_reader.h"
#include "process_run.h"
#include "io/field_import.h"
#include "io/project_file.h"
#include "io/report_csv.h"
#include "model/names.h"
#include "planning/planner.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <limits>
#include <map>

Q_DECLARE_METATYPE(furrow::Project)

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kConvexExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
const QString kParcel = QStringLiteral(FURROW_FIXTURES_DIR "/fields2cover/test_2_cell_field1.geojson");
// Numbers are written with every digit that reads back the same double; the plan the test
// makes itself is of the same inputs, so only the area (the test's own shoelace) may differ
// in its last bits. [relative]
constexpr double kAreaTolerance = 1e-9;
constexpr double kSumTolerance = 1e-9; // a sum of the rows against the plan's total [relative]

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

QByteArray readFile(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

// The area of a polygon by the shoelace formula, independent of core's. [m2]
double shoelaceArea(const std::vector<furrow::Vec2> &polygon)
{
    double twice = 0.0;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
        const furrow::Vec2 &a = polygon[i];
        const furrow::Vec2 &b = polygon[(i + 1) % polygon.size()];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twice) / 2.0;
}

bool near(double a, double b, double relative) { return std::abs(a - b) <= relative * std::max(1.0, std::abs(b)); }

QStringList header(const std::vector<std::string> &columns)
{
    QStringList out;
    for (const std::string &c : columns)
        out << QString::fromStdString(c);
    return out;
}

// The machine options of test::cellMachine() on top of the shieh1993 preset, as a user types them.
QStringList cellMachineOptions()
{
    return {"--implement-width", "6", "--spacing",       "6", "--radius",        "5", "--tractor-width", "2.5",
            "--tractor-length",  "4.5", "--forward-speed", "8", "--turn-speed",  "5", "--reverse-speed", "4",
            "--method",          "return", "--direction",  "0"};
}

furrow::Project cellProject(const furrow::Field &field)
{
    return furrow::Project {field.name, field, furrow::test::cellMachine(), furrow::test::cellSettings()};
}

} // namespace

class TestPlanCellsCsv : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void rowsAreThePlansCells_data();
    void rowsAreThePlansCells();
    void convexFieldWritesTheHeader();
    void helpNamesTheOption();
    void unwritableFile();

private:
    QTemporaryDir directory_;
};

void TestPlanCellsCsv::initTestCase() { QVERIFY(directory_.isValid()); }

void TestPlanCellsCsv::rowsAreThePlansCells_data()
{
    QTest::addColumn<QStringList>("arguments"); // after "plan", before the output options
    QTest::addColumn<furrow::Project>("expected"); // what planField is given

    for (const furrow::Field &field : {furrow::test::lShapedField(), furrow::test::pondField()}) {
        const furrow::Project project = cellProject(field);
        const QString file = directory_.filePath(QString::fromStdString(field.name) + QStringLiteral(".furrow"));
        QVERIFY(furrow::saveProject(project, file.toStdString()).empty());
        QTest::newRow(field.name.c_str()) << QStringList {file} << project;
    }

    // A real parcel read from its file, the machine given by options (the preset's plan
    // settings, return plowing along the x axis).
    furrow::FieldFileChoice choice;
    choice.holesAsObstacles = true; // as furrow-cli reads it by default
    const furrow::Loaded<furrow::Field> parcel = furrow::loadField(kParcel.toStdString(), choice);
    QVERIFY(parcel.ok());
    furrow::Project project {std::string(), *parcel.value, furrow::test::cellMachine(), furrow::shiehPreset().settings};
    project.settings.method = furrow::Method::Return;
    project.settings.direction.mode = furrow::DrivingDirection::Mode::Angle;
    project.settings.direction.angle = 0.0;
    QTest::newRow("Fields2Cover field1") << (QStringList {"--field", kParcel} << cellMachineOptions()) << project;
}

void TestPlanCellsCsv::rowsAreThePlansCells()
{
    QFETCH(QStringList, arguments);
    QFETCH(furrow::Project, expected);
    const auto planned = furrow::planField(expected.field, expected.machine, expected.settings);
    QVERIFY(planned.ok());
    const furrow::Plan &plan = planned.value();
    QVERIFY(plan.cells.size() >= 2); // else the rows below would check little

    const QString cellsFile = directory_.filePath(QStringLiteral("cells.csv"));
    const QString passesFile = directory_.filePath(QStringLiteral("passes.csv"));
    QFile::remove(cellsFile);
    const Run r = run(QStringList {QStringLiteral("plan")}
                      << arguments
                      << QStringList {"--cells-csv", cellsFile, "--pass-csv", passesFile, "--summary", "json"});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(!r.err.contains("header only"), r.err.constData());
    // The command planned what the test planned.
    const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(summary.value(QLatin1String("cells")).toInt(-1), int(plan.cells.size()));
    QCOMPARE(summary.value(QLatin1String("passes")).toInt(-1), int(plan.passes.size()));

    const QByteArray text = readFile(cellsFile);
    QVERIFY(text.endsWith("\r\n"));
    const auto records = furrow::test::readCsv(QString::fromUtf8(text));
    QVERIFY(records);
    QCOMPARE(records->size(), qsizetype(plan.cells.size()) + 1);
    const QStringList columns = records->front();
    QCOMPARE(columns, header(furrow::cellTableColumns()));
    const auto at = [&columns](const QStringList &row, const char *key) { return row.at(columns.indexOf(QLatin1String(key))); };
    // A number of the row, NaN where the field is no number (so every comparison with it fails).
    const auto number = [&at](const QStringList &row, const char *key) {
        bool parsed = false;
        const double value = at(row, key).toDouble(&parsed);
        return parsed ? value : std::numeric_limits<double>::quiet_NaN();
    };

    std::vector<int> seen(plan.cells.size(), 0);
    int lastOrder = 0;
    double transitLength = 0.0;
    double transitTime = 0.0;
    std::map<int, int> passesOfCell; // 1-based cell -> its passes, as the rows say
    for (qsizetype i = 1; i < records->size(); ++i) {
        const QStringList &row = records->at(i);
        QCOMPARE(row.size(), columns.size());
        bool ok = false;
        const int cellNumber = at(row, "cell").toInt(&ok);
        QVERIFY(ok && cellNumber >= 1 && cellNumber <= int(plan.cells.size()));
        ++seen[std::size_t(cellNumber - 1)];
        const furrow::PlanCell &cell = plan.cells[std::size_t(cellNumber - 1)];
        const QString context = QStringLiteral("cell %1").arg(cellNumber);
        // Driving order: the planned cells first, 1, 2, 3 …; a cell not planned has none.
        if (cell.order >= 0) {
            QCOMPARE(at(row, "order").toInt(), cell.order + 1);
            QCOMPARE(cell.order + 1, ++lastOrder);
        } else {
            QVERIFY2(at(row, "order").isEmpty(), qPrintable(context));
        }
        QCOMPARE(at(row, "method"), QString::fromStdString(furrow::name(cell.method)));
        QCOMPARE(number(row, "headland_m"), cell.headlandWidth);
        const double area = number(row, "area_m2");
        QVERIFY2(near(area, shoelaceArea(cell.polygon), kAreaTolerance),
                 qPrintable(context + QStringLiteral(": %1 m2").arg(area)));
        QCOMPARE(number(row, "passes"), double(cell.passCount));
        QCOMPARE(number(row, "turns"), double(cell.turnCount));
        QCOMPARE(number(row, "loops"), double(cell.loopCount));
        const double direction = number(row, "direction_deg");
        QVERIFY(direction >= 0.0 && direction < 180.0);
        QCOMPARE(direction, furrow::degrees(cell.direction));
        const double rowTransitLength = number(row, "transit_length_m");
        const double rowTransitTime = number(row, "transit_time_s");
        QVERIFY2(rowTransitLength >= 0.0 && rowTransitTime >= 0.0, qPrintable(context));
        if (cell.order == 0) { // the first cell is not reached by a transit
            QCOMPARE(rowTransitLength, 0.0);
            QCOMPARE(rowTransitTime, 0.0);
        }
        transitLength += rowTransitLength;
        transitTime += rowTransitTime;
        passesOfCell[cellNumber] = cell.passCount; // as the row says, compared above
    }
    for (std::size_t c = 0; c < seen.size(); ++c)
        QVERIFY2(seen[c] == 1, qPrintable(QStringLiteral("cell %1 is in %2 rows").arg(c + 1).arg(seen[c])));
    QVERIFY(near(transitLength, plan.statistics.cellTransitLength, kSumTolerance));
    QVERIFY(near(transitTime, plan.statistics.cellTransitTime, kSumTolerance));

    // The passes table names the same cells: as many passes in each as its row says.
    const auto passes = furrow::test::readCsv(QString::fromUtf8(readFile(passesFile)));
    QVERIFY(passes);
    const qsizetype cellColumn = passes->front().indexOf(QLatin1String("cell"));
    QVERIFY(cellColumn >= 0);
    std::map<int, int> counted;
    for (qsizetype i = 1; i < passes->size(); ++i)
        ++counted[passes->at(i).at(cellColumn).toInt()];
    for (const auto &entry : passesOfCell) {
        const int cell = entry.first;
        const int count = entry.second;
        QCOMPARE(counted[cell], count);
    }
}

void TestPlanCellsCsv::convexFieldWritesTheHeader()
{
    // The paper's hexagon is planned whole: the file holds the header alone, the user is told
    // why, and it is not an error.
    const QString file = directory_.filePath(QStringLiteral("hexagon-cells.csv"));
    const Run r = run({QStringLiteral("plan"), kConvexExample, QStringLiteral("--cells-csv"), file});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.isEmpty()); // only files asked for
    QVERIFY2(r.err.contains("convex and has no obstacles") && r.err.contains(file.toUtf8()), r.err.constData());
    QCOMPARE(readFile(file), QByteArray::fromStdString(furrow::csvRecord(furrow::cellTableColumns())));
}

void TestPlanCellsCsv::helpNamesTheOption()
{
    const Run r = run({QStringLiteral("plan"), QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    const QString help = QString::fromUtf8(r.out);
    const qsizetype pass = help.indexOf(QLatin1String("--pass-csv FILE"));
    const qsizetype cells = help.indexOf(QLatin1String("--cells-csv FILE"));
    QVERIFY(pass >= 0);
    QVERIFY(cells > pass); // beside the other tables
}

void TestPlanCellsCsv::unwritableFile()
{
    const furrow::Project project = cellProject(furrow::test::lShapedField());
    const QString file = directory_.filePath(QStringLiteral("unwritable.furrow"));
    QVERIFY(furrow::saveProject(project, file.toStdString()).empty());
    const Run r = run({QStringLiteral("plan"), file, QStringLiteral("--cells-csv"), QStringLiteral("/nonexistent/cells.csv")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains("/nonexistent/cells.csv: error: The file cannot be written"), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestPlanCellsCsv)
#include "test_plan_cells_csv.moc"
