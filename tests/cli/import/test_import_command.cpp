// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli import as a user runs it: --list shows the layers and polygon features of a
// GeoPackage made by ogr2ogr; the chosen feature becomes a project that loads, has the area
// core's import gives and plans (furrow-cli plan); several polygons without a choice, a
// polygon with a hole, a missing file, a bad option and an unwritable output exit 2 with the
// reason, the file and the feature. A multipolygon of two parcels is listed part by part;
// --part 2 writes a project of that part alone (its area core's import of the part), without
// --part it exits 2 saying how to choose, and a part it lacks or --part 0 exit 2 naming --part.
#include "io/gis_import.h"
#include "io/project_file.h"
#include "planning/planner.h"

#include <QTest>

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <cmath>

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kOgr2ogr = QStringLiteral(FURROW_OGR2OGR);
const QString kTwoFields = QStringLiteral(FURROW_FIXTURES_DIR "/gis/two_fields.geojson");
const QString kHoled = QStringLiteral(FURROW_FIXTURES_DIR "/gis/holed_field.geojson");
const QString kTwoParts = QStringLiteral(FURROW_FIXTURES_DIR "/gis/two_part_field.geojson");
constexpr int kProcessTimeout = 120000; // [ms]

struct Run {
    int exitCode {-1};
    QString out;
    QString err;
};

Run run(const QString &program, const QStringList &arguments)
{
    QProcess process;
    process.start(program, arguments);
    process.waitForFinished(kProcessTimeout);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAllStandardOutput()), QString::fromUtf8(process.readAllStandardError())};
}

Run cli(const QStringList &arguments) { return run(kCli, QStringList {QStringLiteral("import")} + arguments); }

} // namespace

class TestImportCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void listsLayersAndFeatures();
    void writesProjectThatPlans();
    void holesBecomeObstacles();
    void onlyPolygonByDefault();
    void multipolygonPart();
    void refusals_data();
    void refusals();

private:
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QTemporaryDir m_dir;
    QString m_farm;   ///< GeoPackage: layer "fields" (North, South), layer "holed" (one with a pond)
    QString m_south;  ///< Shapefile of the south field alone
};

void TestImportCommand::initTestCase()
{
    QVERIFY(m_dir.isValid());
    QVERIFY2(!kOgr2ogr.isEmpty(), "ogr2ogr (gdal-bin) is needed to make the test files");
    m_farm = path(QStringLiteral("farm.gpkg"));
    Run made = run(kOgr2ogr, {QStringLiteral("-f"), QStringLiteral("GPKG"), m_farm, kTwoFields, QStringLiteral("-nln"),
                              QStringLiteral("fields")});
    QVERIFY2(made.exitCode == 0, qPrintable(made.err));
    made = run(kOgr2ogr, {QStringLiteral("-update"), QStringLiteral("-f"), QStringLiteral("GPKG"), m_farm, kHoled,
                          QStringLiteral("-nln"), QStringLiteral("holed")});
    QVERIFY2(made.exitCode == 0, qPrintable(made.err));
    m_south = path(QStringLiteral("south.shp"));
    made = run(kOgr2ogr, {QStringLiteral("-f"), QStringLiteral("ESRI Shapefile"), m_south, kTwoFields,
                          QStringLiteral("-where"), QStringLiteral("name = 'South field'")});
    QVERIFY2(made.exitCode == 0, qPrintable(made.err));
}

void TestImportCommand::listsLayersAndFeatures()
{
    const Run r = cli({m_farm, QStringLiteral("--list")});
    QCOMPARE(r.exitCode, 0);
    const QStringList lines = r.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 5); // two layer headings, three features
    QVERIFY2(lines[0].startsWith(QStringLiteral("layer “fields” (WGS 84): 2 polygons")), qPrintable(lines[0]));
    QVERIFY2(lines[1].contains(QStringLiteral("feature 1: “North field”")), qPrintable(lines[1]));
    QVERIFY(lines[1].contains(QStringLiteral("5 corners")));
    QVERIFY2(lines[2].contains(QStringLiteral("feature 2: “South field”")), qPrintable(lines[2]));
    QVERIFY(lines[3].startsWith(QStringLiteral("layer “holed”")));
    // The area listed is core's.
    const furrow::Loaded<furrow::GisContents> contents = furrow::listGisFile(m_farm.toStdString());
    QVERIFY(contents.ok());
    const double south = *contents.value->layers.at(0).polygons.at(1).area;
    QVERIFY2(lines[2].contains(QLocale().toString(south / 10'000.0, 'f', 2) + QStringLiteral(" ha")), qPrintable(lines[2]));
    QVERIFY(r.err.isEmpty());
}

void TestImportCommand::writesProjectThatPlans()
{
    const QString out = path(QStringLiteral("south.furrow"));
    const Run r = cli({m_farm, QStringLiteral("--layer"), QStringLiteral("fields"), QStringLiteral("--feature"),
                       QStringLiteral("2"), QStringLiteral("-o"), out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("“South field”")), qPrintable(r.out));
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(out.toStdString());
    QVERIFY(project.ok());
    QCOMPARE(project.value->name, std::string("South field"));
    const furrow::GisImport direct = furrow::importGisField(m_farm.toStdString(), {"fields", 1, {}});
    QVERIFY(direct.ok());
    QCOMPARE(project.value->field.boundary, direct.field->boundary);
    QVERIFY(project.value->field.geo.has_value());
    const auto plan = furrow::planField(project.value->field, project.value->machine, project.value->settings);
    QVERIFY(plan.ok());
    // And as the user would go on: furrow-cli plan on the project.
    const Run planned = run(kCli, {QStringLiteral("plan"), out, QStringLiteral("--summary"), QStringLiteral("json")});
    QVERIFY2(planned.exitCode == 0, qPrintable(planned.err));
    QVERIFY(planned.out.contains(QStringLiteral("\"passes\"")));
}

// Issue 11: by default the pond is the field's obstacle, and the project plans on cells.
void TestImportCommand::holesBecomeObstacles()
{
    const QString out = path(QStringLiteral("pond.furrow"));
    const Run r = cli({m_farm, QStringLiteral("--layer"), QStringLiteral("holed"), QStringLiteral("-o"), out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(out.toStdString());
    QVERIFY(project.ok());
    QCOMPARE(project.value->field.obstacles.size(), std::size_t(1));
    const auto plan = furrow::planField(project.value->field, project.value->machine, project.value->settings);
    QVERIFY(plan.ok());
    QVERIFY(plan.value().cells.size() >= 2);
    const Run planned = run(kCli, {QStringLiteral("plan"), out, QStringLiteral("--summary"), QStringLiteral("json")});
    QVERIFY2(planned.exitCode == 0, qPrintable(planned.err));
    const QJsonObject summary = QJsonDocument::fromJson(planned.out.toUtf8()).object();
    QCOMPARE(summary.value(QStringLiteral("cells")).toInt(), int(plan.value().cells.size()));
    QVERIFY(summary.value(QStringLiteral("cells_planned")).toInt() >= 2);
    const double transit = plan.value().statistics.cellTransitLength;
    QVERIFY(transit > 0.0);
    QVERIFY(std::abs(summary.value(QStringLiteral("cell_transit_length_m")).toDouble() - transit) <= 1e-9 * transit);
    QVERIFY(std::abs(summary.value(QStringLiteral("field_area_m2")).toDouble() - project.value->field.netArea()) < 1e-6);
}

void TestImportCommand::onlyPolygonByDefault()
{
    const QString out = path(QStringLiteral("only.furrow"));
    const Run r = cli({m_south, QStringLiteral("--output"), out, QStringLiteral("--simplify"), QStringLiteral("0")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(out.toStdString());
    QVERIFY(project.ok());
    QCOMPARE(project.value->field.boundary.size(), std::size_t(4));
}

void TestImportCommand::multipolygonPart()
{
    // Listed: the feature, then each of its parts with its own area.
    const Run listed = cli({kTwoParts, QStringLiteral("--list")});
    QCOMPARE(listed.exitCode, 0);
    const QStringList lines = listed.out.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    QCOMPARE(lines.size(), 4); // the layer, the feature, its two parts
    QVERIFY2(lines[1].contains(QStringLiteral("feature 1: “Polder plots”")), qPrintable(lines[1]));
    const furrow::Loaded<furrow::GisContents> contents = furrow::listGisFile(kTwoParts.toStdString());
    QVERIFY(contents.ok());
    const furrow::GisFeature &feature = contents.value->layers.at(0).polygons.at(0);
    for (int k = 0; k < 2; ++k) {
        const QString line = lines[2 + k];
        QVERIFY2(line.contains(QStringLiteral("part %1 of 2: %2 corners").arg(k + 1).arg(k == 0 ? 4 : 5)), qPrintable(line));
        const double area = *feature.partList.at(std::size_t(k)).area;
        QVERIFY2(line.contains(QLocale().toString(area / 10'000.0, 'f', 2) + QStringLiteral(" ha")), qPrintable(line));
    }

    // --part 2: the second parcel alone.
    const QString out = path(QStringLiteral("part2.furrow"));
    const Run r = cli({kTwoParts, QStringLiteral("--part"), QStringLiteral("2"), QStringLiteral("-o"), out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(r.out.contains(QStringLiteral("feature 1, part 2 of 2 (“Polder plots”)")), qPrintable(r.out));
    const furrow::Loaded<furrow::Project> project = furrow::loadProject(out.toStdString());
    QVERIFY(project.ok());
    furrow::GisChoice second;
    second.part = 1;
    const furrow::GisImport direct = furrow::importGisField(kTwoParts.toStdString(), second);
    QVERIFY(direct.ok());
    QCOMPARE(project.value->field.boundary, direct.field->boundary);
    const double expected = *feature.partList.at(1).area;
    QVERIFY2(std::abs(project.value->field.area() - expected) < 0.005 * expected,
             qPrintable(QString::number(project.value->field.area())));
    QVERIFY(std::abs(project.value->field.area() - *feature.partList.at(0).area) > 1000.0); // not the first

    // No part: refused, saying how many and how to choose; nothing written.
    const QString none = path(QStringLiteral("none.furrow"));
    const Run refused = cli({kTwoParts, QStringLiteral("-o"), none});
    QCOMPARE(refused.exitCode, 2);
    QVERIFY2(refused.err.contains(QStringLiteral("multipolygon of 2 separate parts")), qPrintable(refused.err));
    QVERIFY2(refused.err.contains(QStringLiteral("--part N, from 1 to 2")), qPrintable(refused.err));
    QVERIFY(!QFile::exists(none));

    // A part it lacks, and a part counted from 0.
    const Run third = cli({kTwoParts, QStringLiteral("--part"), QStringLiteral("3"), QStringLiteral("-o"), none});
    QCOMPARE(third.exitCode, 2);
    QVERIFY2(third.err.contains(QStringLiteral("There is no part 3: the feature has 2 parts.")), qPrintable(third.err));
    QVERIFY2(third.err.contains(QStringLiteral("--part expects a part from 1 to 2")), qPrintable(third.err));
    const Run zero = cli({kTwoParts, QStringLiteral("--part"), QStringLiteral("0"), QStringLiteral("-o"), none});
    QCOMPARE(zero.exitCode, 2);
    QVERIFY2(zero.err.contains(QStringLiteral("--part counts from 1, not 0")), qPrintable(zero.err));
    QVERIFY(!QFile::exists(none));
}

void TestImportCommand::refusals_data()
{
    QTest::addColumn<QStringList>("arguments"); // FARM and OUT stand for the files
    QTest::addColumn<QStringList>("expected");  // in standard error
    QTest::newRow("several polygons") << QStringList {QStringLiteral("FARM"), QStringLiteral("-o"), QStringLiteral("OUT")}
                                      << QStringList {QStringLiteral("farm.gpkg"), QStringLiteral("3 polygons")};
    QTest::newRow("hole") << QStringList {QStringLiteral("FARM"), QStringLiteral("--layer"), QStringLiteral("holed"),
                                          QStringLiteral("--holes"), QStringLiteral("refuse"), QStringLiteral("-o"),
                                          QStringLiteral("OUT")}
                          << QStringList {QStringLiteral("farm.gpkg"), QStringLiteral("layer “holed”, feature 1"),
                                          QStringLiteral("Field with a pond"), QStringLiteral("hole")};
    QTest::newRow("no such feature") << QStringList {QStringLiteral("FARM"), QStringLiteral("--layer"),
                                                     QStringLiteral("fields"), QStringLiteral("--feature"),
                                                     QStringLiteral("3"), QStringLiteral("-o"), QStringLiteral("OUT")}
                                     << QStringList {QStringLiteral("farm.gpkg"), QStringLiteral("no feature 3")};
    QTest::newRow("missing file") << QStringList {QStringLiteral("nowhere.shp"), QStringLiteral("-o"), QStringLiteral("OUT")}
                                  << QStringList {QStringLiteral("nowhere.shp"), QStringLiteral("cannot be read")};
    QTest::newRow("negative tolerance") << QStringList {QStringLiteral("FARM"), QStringLiteral("--simplify"),
                                                        QStringLiteral("-1"), QStringLiteral("-o"), QStringLiteral("OUT")}
                                        << QStringList {QStringLiteral("--simplify")};
    QTest::newRow("no output") << QStringList {QStringLiteral("FARM")} << QStringList {QStringLiteral("-o")};
    QTest::newRow("holes neither") << QStringList {QStringLiteral("FARM"), QStringLiteral("--holes"), QStringLiteral("keep"),
                                                   QStringLiteral("-o"), QStringLiteral("OUT")}
                                   << QStringList {QStringLiteral("--holes"), QStringLiteral("keep")};
    QTest::newRow("unwritable output") << QStringList {QStringLiteral("SOUTH"), QStringLiteral("-o"),
                                                       QStringLiteral("/nonexistent-dir/x.furrow")}
                                       << QStringList {QStringLiteral("/nonexistent-dir/x.furrow"),
                                                       QStringLiteral("cannot be written")};
}

void TestImportCommand::refusals()
{
    QFETCH(QStringList, arguments);
    QFETCH(QStringList, expected);
    const QString out = path(QStringLiteral("refused.furrow"));
    for (QString &argument : arguments) {
        if (argument == QLatin1String("FARM"))
            argument = m_farm;
        else if (argument == QLatin1String("SOUTH"))
            argument = m_south;
        else if (argument == QLatin1String("OUT"))
            argument = out;
    }
    const Run r = cli(arguments);
    QCOMPARE(r.exitCode, 2);
    for (const QString &text : expected)
        QVERIFY2(r.err.contains(text), qPrintable(QStringLiteral("“%1” not in: %2").arg(text, r.err)));
    QVERIFY(!QFile::exists(out));
}

QTEST_GUILESS_MAIN(TestImportCommand)
#include "test_import_command.moc"
