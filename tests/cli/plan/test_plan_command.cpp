// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan as a user runs it: the summary parses as JSON with every key, the path CSV
// parses back and is dense enough, the report's CSVs parse back to the plan's figures, and bad
// input (also an output file that cannot be written) exits 2 with a reason. --field with
// --part plans that part of a multipolygon, with --partfield that ISOXML partfield (their
// areas core's import of them); bad values of either exit 2 naming the option.
#include "process_run.h"
#include "csv_reader.h"
#include "io/field_import.h"
#include "io/project_file.h"
#include "planning/planner.h"

#include <QTest>

#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
const QString kTwoParts = QStringLiteral(FURROW_FIXTURES_DIR "/gis/two_part_field.geojson");
const QString kTwoPartfields = QStringLiteral(FURROW_FIXTURES_DIR "/isoxml/two-partfields.xml");

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

} // namespace

class TestPlanCommand : public QObject {
    Q_OBJECT

private slots:
    void summaryHasEveryKey();
    void summaryOfTable1();
    void pathCsv();
    void fieldFileAndOptions();
    void reportCsvFiles();
    void fieldPartAndPartfield_data();
    void fieldPartAndPartfield();
    void badInput_data();
    void badInput();
};

void TestPlanCommand::summaryHasEveryKey()
{
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--summary"), QStringLiteral("json")});
    QCOMPARE(r.exitCode, 0);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(r.out, &error);
    QCOMPARE(error.error, QJsonParseError::NoError);
    const QJsonObject o = doc.object();
    for (const char *key : {"field_area_m2", "passes", "loops", "net_length_m", "turning_length_m", "net_time_s",
                            "turning_time_s", "total_time_s", "reverse_length_m", "gear_shifts", "turns",
                            "worked_area_m2", "coverage_ratio", "double_worked_area_m2", "efficiency",
                            "direction_deg", "headland_m", "boundary", "boundary_margin_m", "boundary_excursion_m"})
        QVERIFY2(o.contains(QLatin1String(key)), key);
    QVERIFY(o.value(QLatin1String("turns")).isObject());
}

void TestPlanCommand::summaryOfTable1()
{
    // Table 1, row 4: band 15 m: 5 loops, 30 passes, 29 U turns; net 4 428 716 mm.
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--headland"), QStringLiteral("15")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    QCOMPARE(o.value(QLatin1String("loops")).toInt(), 5);
    QCOMPARE(o.value(QLatin1String("passes")).toInt(), 30);
    QCOMPARE(o.value(QLatin1String("turns")).toObject().value(QLatin1String("u")).toInt(), 29);
    QVERIFY(std::abs(o.value(QLatin1String("net_length_m")).toDouble() - 4428.716) / 4428.716 < 0.02);
    QCOMPARE(o.value(QLatin1String("field_area_m2")).toDouble(), 12750.0);
    QCOMPARE(o.value(QLatin1String("headland_m")).toDouble(), 15.0);
}

void TestPlanCommand::pathCsv()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("path.csv"));
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--path-csv"), file, QStringLiteral("--summary"),
                       QStringLiteral("json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
    QFile in(file);
    QVERIFY(in.open(QIODevice::ReadOnly | QIODevice::Text));
    const QList<QByteArray> lines = in.readAll().split('\n');
    QCOMPARE(lines.front(), QByteArray("x_m,y_m,heading_deg,kind,gear,piece"));
    double length = 0.0, previousX = 0.0, previousY = 0.0;
    int previousPiece = -1, rows = 0;
    bool reverse = false;
    QSet<QByteArray> kinds;
    for (int i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty())
            continue;
        const QList<QByteArray> cells = lines[i].split(',');
        QCOMPARE(cells.size(), 6);
        bool okX = false, okY = false, okH = false, okP = false;
        const double x = cells[0].toDouble(&okX);
        const double y = cells[1].toDouble(&okY);
        const double heading = cells[2].toDouble(&okH);
        const int piece = cells[5].toInt(&okP);
        QVERIFY(okX && okY && okH && okP);
        QVERIFY(heading >= 0.0 && heading < 360.0);
        QVERIFY(cells[3] == "work" || cells[3] == "turn" || cells[3] == "transit");
        QVERIFY(cells[4] == "forward" || cells[4] == "reverse");
        kinds.insert(cells[3]);
        reverse = reverse || cells[4] == "reverse";
        // Inside the hexagon's bounding box.
        QVERIFY(x >= 25.0 - 1e-9 && x <= 175.0 + 1e-9 && y >= 10.0 - 1e-9 && y <= 130.0 + 1e-9);
        if (rows > 0) {
            const double step = std::hypot(x - previousX, y - previousY);
            QVERIFY2(step <= 0.25 + 1e-9, lines[i].constData());
            QVERIFY(piece == previousPiece || piece == previousPiece + 1);
            if (piece == previousPiece)
                length += step;
            else
                QVERIFY2(step < 1e-6, "a piece starts where the last one ended");
        }
        previousX = x;
        previousY = y;
        previousPiece = piece;
        ++rows;
    }
    QVERIFY(rows > 10000);
    QCOMPARE(kinds.size(), 3);
    QVERIFY(reverse); // the Fig. 1 sequence reverses
    const double total = summary.value(QLatin1String("net_length_m")).toDouble()
        + summary.value(QLatin1String("turning_length_m")).toDouble();
    // Chords of arcs are a little shorter than the arcs.
    QVERIFY2(std::abs(length - total) / total < 1e-3, qPrintable(QString::number(length - total)));
}

void TestPlanCommand::fieldFileAndOptions()
{
    QTemporaryDir dir;
    const QString field = dir.filePath(QStringLiteral("rectangle.csv"));
    QFile out(field);
    QVERIFY(out.open(QIODevice::WriteOnly));
    out.write("x_m;y_m\n25;25\n205;25\n205;145\n25;145\n");
    out.close();
    const Run r = run({QStringLiteral("plan"), QStringLiteral("--field"), field, QStringLiteral("--method"), QStringLiteral("return"),
                       QStringLiteral("--headland"), QStringLiteral("12"), QStringLiteral("--radius"), QStringLiteral("1.6"),
                       QStringLiteral("--return-turns"), QStringLiteral("omega"), QStringLiteral("--direction"), QStringLiteral("90")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.err.isEmpty());
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    const QJsonObject turns = o.value(QLatin1String("turns")).toObject();
    QCOMPARE(turns.value(QLatin1String("omega")).toInt(), o.value(QLatin1String("passes")).toInt() - 1);
    QVERIFY(!turns.contains(QLatin1String("u")));
    QVERIFY(std::abs(o.value(QLatin1String("direction_deg")).toDouble() - 90.0) < 1e-9);
    QCOMPARE(o.value(QLatin1String("headland_m")).toDouble(), 12.0);
    // Casting zones turn across wide gaps, where omega cannot be driven: another turn is used
    // there and the command says so.
    const Run casting = run({QStringLiteral("plan"), QStringLiteral("--field"), field, QStringLiteral("--method"),
                             QStringLiteral("return"), QStringLiteral("--headland"), QStringLiteral("12"),
                             QStringLiteral("--radius"), QStringLiteral("1.6"), QStringLiteral("--return-turns"),
                             QStringLiteral("omega"), QStringLiteral("--zones"), QStringLiteral("casting,gathering,casting")});
    QCOMPARE(casting.exitCode, 0);
    QVERIFY2(casting.err.contains("cannot be driven at some pass ends"), casting.err.constData());
    // The trailed preset, the fastest turns and the least headland that fits.
    const Run trailed = run({QStringLiteral("plan"), QStringLiteral("--field"), field, QStringLiteral("--preset"),
                             QStringLiteral("trendafilov2018"), QStringLiteral("--headland"), QStringLiteral("auto")});
    QCOMPARE(trailed.exitCode, 0);
    const QJsonObject t = QJsonDocument::fromJson(trailed.out).object();
    QCOMPARE(t.value(QLatin1String("reverse_length_m")).toDouble(), 0.0);
    const double k = t.value(QLatin1String("headland_m")).toDouble() / 3.6;
    QVERIFY(std::abs(k - std::round(k)) < 1e-9);
}

void TestPlanCommand::reportCsvFiles()
{
    QTemporaryDir dir;
    const QString summaryFile = dir.filePath(QStringLiteral("summary.csv"));
    const QString passFile = dir.filePath(QStringLiteral("passes.csv"));
    // Only files asked for: nothing on stdout.
    const Run quiet = run({QStringLiteral("plan"), kExample, QStringLiteral("--summary-csv"), summaryFile,
                           QStringLiteral("--pass-csv"), passFile});
    QCOMPARE(quiet.exitCode, 0);
    QVERIFY(quiet.out.isEmpty());
    // Written again over the files, with the JSON to compare against.
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--summary-csv"), summaryFile,
                       QStringLiteral("--pass-csv"), passFile, QStringLiteral("--summary"), QStringLiteral("json")});
    QCOMPARE(r.exitCode, 0);
    const QJsonObject json = QJsonDocument::fromJson(r.out).object();
    QVERIFY(!json.isEmpty());
    const auto readFile = [](const QString &path) {
        QFile file(path);
        return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
    };

    const QByteArray summaryText = readFile(summaryFile);
    QVERIFY(summaryText.endsWith("\r\n"));
    const auto summary = furrow::test::readCsv(QString::fromUtf8(summaryText));
    QVERIFY(summary);
    QCOMPARE(summary->size(), 2);
    const QStringList &header = summary->front();
    const QStringList &row = summary->back();
    QCOMPARE(row.size(), header.size());
    QCOMPARE(header.front(), QStringLiteral("name"));
    QCOMPARE(row.front(), QStringLiteral("Shieh 1993 example"));
    // Every key of the JSON summary is a column with the same value; its turn counts are
    // turns_<name> columns, and there is no other column.
    qsizetype columns = 1;
    for (auto it = json.begin(); it != json.end(); ++it) {
        if (it.key() == QLatin1String("turns")) {
            const QJsonObject turns = it.value().toObject();
            QVERIFY(!turns.isEmpty());
            for (auto turn = turns.begin(); turn != turns.end(); ++turn) {
                const qsizetype at = header.indexOf(QStringLiteral("turns_") + turn.key());
                QVERIFY2(at > 0, qPrintable(turn.key()));
                QCOMPARE(row.at(at).toInt(), turn.value().toInt());
                ++columns;
            }
            continue;
        }
        const qsizetype at = header.indexOf(it.key());
        QVERIFY2(at > 0, qPrintable(it.key()));
        if (it.value().isString()) { // a setting's name: boundary
            QCOMPARE(row.at(at), it.value().toString());
            ++columns;
            continue;
        }
        bool ok = false;
        QCOMPARE(row.at(at).toDouble(&ok), it.value().toDouble());
        QVERIFY(ok);
        ++columns;
    }
    QCOMPARE(header.size(), columns);

    // The pass table against the plan made here from the same project.
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(kExample.toStdString());
    QVERIFY(project.ok());
    const auto plan = furrow::planField(project.value->field, project.value->machine, project.value->settings);
    QVERIFY(plan.ok());
    const auto passes = furrow::test::readCsv(QString::fromUtf8(readFile(passFile)));
    QVERIFY(passes);
    QCOMPARE(passes->size(), qsizetype(plan.value().passes.size()) + 1);
    QCOMPARE(passes->front().size(), 16);
    QCOMPARE(passes->front().at(3), QStringLiteral("length_m"));
    QCOMPARE(json.value(QLatin1String("passes")).toInt(), int(plan.value().passes.size()));
    int turnsInTable = 0;
    for (qsizetype i = 1; i < passes->size(); ++i) {
        const QStringList &record = passes->at(i);
        QCOMPARE(record.size(), 16);
        QCOMPARE(record.front().toInt(), int(i));
        const furrow::PlanPass &pass = plan.value().passes[std::size_t(i - 1)];
        QCOMPARE(record.at(3).toDouble(), (pass.end - pass.start).norm());
        turnsInTable += record.at(passes->front().indexOf(QStringLiteral("end_turn"))).isEmpty() ? 0 : 1;
    }
    int passEndTurns = 0;
    for (const furrow::PlanTurn &turn : plan.value().turns)
        passEndTurns += turn.pass >= 0 ? 1 : 0;
    QCOMPARE(turnsInTable, passEndTurns);
    QCOMPARE(passEndTurns, json.value(QLatin1String("turns")).toObject().value(QLatin1String("u")).toInt());
}

void TestPlanCommand::fieldPartAndPartfield_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("option");
    QTest::addColumn<QString>("value");
    QTest::addColumn<int>("part");      // 0-based, what core is asked for
    QTest::addColumn<bool>("partfield"); // else a part of a multipolygon
    QTest::newRow("part 1") << kTwoParts << "--part" << "1" << 0 << false;
    QTest::newRow("part 2") << kTwoParts << "--part" << "2" << 1 << false;
    QTest::newRow("partfield 2") << kTwoPartfields << "--partfield" << "2" << 1 << true;
    QTest::newRow("partfield by name") << kTwoPartfields << "--partfield" << "Long Acre" << 1 << true;
    QTest::newRow("partfield 1") << kTwoPartfields << "--partfield" << "1" << 0 << true;
}

void TestPlanCommand::fieldPartAndPartfield()
{
    QFETCH(QString, file);
    QFETCH(QString, option);
    QFETCH(QString, value);
    QFETCH(int, part);
    QFETCH(bool, partfield);
    const Run r = run({QStringLiteral("plan"), QStringLiteral("--field"), file, option, value});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY2(!r.err.contains("partfields; the first"), r.err.constData()); // chosen: no warning of several
    const QJsonObject o = QJsonDocument::fromJson(r.out).object();
    furrow::FieldFileChoice choice;
    if (partfield)
        choice.partfieldIndex = std::size_t(part);
    else
        choice.part = part;
    const furrow::Loaded<furrow::Field> direct = furrow::loadField(file.toStdString(), choice);
    QVERIFY(direct.ok());
    QVERIFY2(std::abs(o.value(QLatin1String("field_area_m2")).toDouble() - direct.value->area()) < 1.0,
             r.out.constData());
    // The other part or partfield is another field, of another size.
    if (partfield)
        choice.partfieldIndex = std::size_t(1 - part);
    else
        choice.part = 1 - part;
    const furrow::Loaded<furrow::Field> other = furrow::loadField(file.toStdString(), choice);
    QVERIFY(other.ok());
    QVERIFY(std::abs(other.value->area() - direct.value->area()) > 1000.0);
}

void TestPlanCommand::badInput_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("message");
    const QString example = kExample;
    QTest::newRow("no field") << QStringList {"plan"} << "needs a field";
    QTest::newRow("missing file") << QStringList {"plan", "--field", "/nonexistent/field.csv"} << "cannot be read";
    QTest::newRow("bad method") << QStringList {"plan", example, "--method", "spiral"} << "--method expects one of continuous, return";
    QTest::newRow("bad headland") << QStringList {"plan", example, "--headland", "wide"} << "--headland expects metres or";
    QTest::newRow("negative headland") << QStringList {"plan", example, "--method", "return", "--headland", "-3"}
                                       << "headland width must be greater than zero";
    QTest::newRow("bad zone") << QStringList {"plan", example, "--zones", "gathering,ploughing"} << "--zones expects one of";
    QTest::newRow("bad policy") << QStringList {"plan", example, "--policy", "slowest"} << "--policy expects one of paper, fastest";
    QTest::newRow("bad turn") << QStringList {"plan", example, "--return-turns", "zigzag"} << "--return-turns expects one of";
    QTest::newRow("bad direction") << QStringList {"plan", example, "--direction", "north"} << "--direction expects edge, auto";
    QTest::newRow("start node too big") << QStringList {"plan", example, "--start-node", "9"} << "only 6 corners";
    QTest::newRow("start node not a number") << QStringList {"plan", example, "--start-node", "two"} << "whole number";
    QTest::newRow("radius NaN") << QStringList {"plan", example, "--radius", "nan"} << "turning radius is not a number";
    QTest::newRow("radius comma") << QStringList {"plan", example, "--radius", "1,4"} << "expects a number";
    QTest::newRow("spacing too wide") << QStringList {"plan", example, "--spacing", "3.5"} << "wider than the implement";
    QTest::newRow("unknown option") << QStringList {"plan", example, "--colour", "red"} << "unknown option --colour";
    QTest::newRow("headland too wide") << QStringList {"plan", example, "--method", "return", "--headland", "70"}
                                       << "leaves nothing of the field";
    QTest::newRow("bad summary") << QStringList {"plan", example, "--summary", "xml"} << "--summary expects json";
    QTest::newRow("two projects") << QStringList {"plan", example, example} << "one project file";
    const QString parts = kTwoParts;
    const QString partfields = kTwoPartfields;
    QTest::newRow("multipolygon without --part") << QStringList {"plan", "--field", parts}
                                                 << "choose the part to plan with --part N, from 1 to 2";
    QTest::newRow("part 3 of 2") << QStringList {"plan", "--field", parts, "--part", "3"}
                                 << "--part expects a part from 1 to 2";
    QTest::newRow("part 0") << QStringList {"plan", "--field", parts, "--part", "0"} << "--part counts from 1, not 0";
    QTest::newRow("part not a number") << QStringList {"plan", "--field", parts, "--part", "second"}
                                       << "--part expects a whole number";
    QTest::newRow("part without field") << QStringList {"plan", example, "--part", "1"}
                                        << "--part chooses within the --field file";
    QTest::newRow("partfield 3 of 2") << QStringList {"plan", "--field", partfields, "--partfield", "3"}
                                      << "--partfield expects a position from 1 to 2";
    QTest::newRow("partfield 0") << QStringList {"plan", "--field", partfields, "--partfield", "0"}
                                 << "--partfield counts from 1, not 0";
    QTest::newRow("partfield unknown name") << QStringList {"plan", "--field", partfields, "--partfield", "Far Acre"}
                                            << "No partfield is called “Far Acre”";
    QTest::newRow("part of an ISOXML file") << QStringList {"plan", "--field", partfields, "--part", "2"}
                                            << "--part chooses a part of a multipolygon in a GeoJSON or GIS file";
    QTest::newRow("partfield of a GeoJSON file") << QStringList {"plan", "--field", parts, "--partfield", "2"}
                                                 << "--partfield chooses a partfield of an ISOXML file";
    QTest::newRow("partfield empty") << QStringList {"plan", "--field", partfields, "--partfield="}
                                     << "--partfield expects a position from 1 or a partfield's designator";
    // Output files that cannot be written: the file named, exit 2.
    QTest::newRow("summary csv in a missing folder")
        << QStringList {"plan", example, "--summary-csv", "/nonexistent/folder/summary.csv"}
        << "/nonexistent/folder/summary.csv: error: The file cannot be written";
    QTest::newRow("pass csv in a missing folder") << QStringList {"plan", example, "--pass-csv", "/nonexistent/passes.csv"}
                                                  << "/nonexistent/passes.csv: error: The file cannot be written";
    QTest::newRow("path csv in a missing folder") << QStringList {"plan", example, "--path-csv", "/nonexistent/path.csv"}
                                                  << "/nonexistent/path.csv: error: The file cannot be written";
    QTest::newRow("pass csv is a folder") << QStringList {"plan", example, "--pass-csv", QDir::tempPath()}
                                          << QDir::tempPath() + ": error:";
}

void TestPlanCommand::badInput()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, message);
    const Run r = run(arguments);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(QString::fromUtf8(r.err).contains(message), r.err.constData());
    QVERIFY(r.out.isEmpty());
}

QTEST_GUILESS_MAIN(TestPlanCommand)
#include "test_plan_command.moc"
