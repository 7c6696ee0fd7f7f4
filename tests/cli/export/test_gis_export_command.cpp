// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli plan --kml/--geojson/--shapefile/--gpkg as a user runs it: every file written in
// one run and read back with OGR (one pass feature per pass of the plan, the boundary where
// the reference point puts it), a field in local metres kept in its metres, and exit 2 for
// KML without a reference and for a file that cannot be written, naming the file.
#include "process_run.h"
#include "io/gdal_support.h"
#include "io/gis_export.h"
#include "io/project_file.h"
#include "io/projection.h"
#include "planning/planner.h"

#include <QProcess>
#include <QTemporaryDir>
#include <QTest>

#include <ogrsf_frmts.h>

#include <algorithm>
#include <numeric>

using namespace furrow;

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);
const QString kExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
constexpr double kBoundaryTolerance = 0.01;  // [m]
constexpr double kMetresPerDegree = 111'320; // [m] on the ground, for differences of millimetres
constexpr double kLongitude = 24.75;         // [deg] the reference point given
constexpr double kLatitude = 42.14;          // [deg]

using Run = furrow::testing::ProcessRun;

Run run(const QStringList &arguments) { return furrow::testing::runProcess(kCli, arguments); }

std::string utf8(const QString &text) { return QFile::encodeName(text).toStdString(); }

Plan examplePlan()
{
    const Loaded<Project> project = loadProject(utf8(kExample));
    if (!project.ok())
        qFatal("the example project cannot be read");
    auto plan = planField(project.value->field, project.value->machine, project.value->settings);
    if (!plan.ok())
        qFatal("the example project cannot be planned");
    return std::move(plan).value();
}

// What a file holds, as OGR reads it: the passes' numbers, the boundary's corners, the CRS.
struct Contents {
    bool opened {false};
    std::vector<int> passNumbers;
    std::vector<Vec2> boundary;
    bool geographic {true};
    bool local {true};
};

Contents contentsOf(const std::vector<std::string> &paths)
{
    gdal::ensureRegistered();
    const gdal::ErrorCapture quiet;
    Contents contents;
    for (const std::string &path : paths) {
        gdal::DatasetPtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
        if (!dataset)
            return contents;
        for (OGRLayer *layer : dataset->GetLayers()) {
            const OGRSpatialReference *crs = layer->GetSpatialRef();
            contents.geographic = contents.geographic && crs != nullptr && crs->IsGeographic();
            contents.local = contents.local && crs != nullptr && crs->IsLocal();
            for (const auto &feature : *layer) {
                const std::string kind = feature->GetFieldAsString("kind");
                if (kind == "pass")
                    contents.passNumbers.push_back(feature->GetFieldAsInteger("pass"));
                const OGRGeometry *geometry = feature->GetGeometryRef();
                if (kind == "boundary" && geometry != nullptr && wkbFlatten(geometry->getGeometryType()) == wkbPolygon) {
                    const OGRLinearRing *ring = geometry->toPolygon()->getExteriorRing();
                    for (int i = 0; i + 1 < ring->getNumPoints(); ++i) // without the closing point
                        contents.boundary.emplace_back(ring->getX(i), ring->getY(i));
                }
            }
        }
    }
    contents.opened = true;
    return contents;
}

// The largest distance from a corner of `expected` to the nearest of `actual`.
double worstCorner(const std::vector<Vec2> &expected, const std::vector<Vec2> &actual, double xScale, double yScale)
{
    double worst = 0.0;
    for (const Vec2 &e : expected) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec2 &a : actual)
            nearest = std::min(nearest, std::hypot((a.x() - e.x()) * xScale, (a.y() - e.y()) * yScale));
        worst = std::max(worst, nearest);
    }
    return worst;
}

} // namespace

class TestGisExportCommand : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void everyFormatInOneRun();
    void localFieldInItsMetres();
    void kmlWithoutReferenceRefused();
    void unwritableFile_data();
    void unwritableFile();
};

void TestGisExportCommand::initTestCase()
{
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-gis-export-command"));
    QCoreApplication::setOrganizationName(QStringLiteral("furrow-test"));
}

void TestGisExportCommand::everyFormatInOneRun()
{
    QTemporaryDir dir;
    const QString kml = dir.filePath(QStringLiteral("plan.kml"));
    const QString geojson = dir.filePath(QStringLiteral("plan.geojson"));
    const QString shapes = dir.filePath(QStringLiteral("shapes"));
    const QString gpkg = dir.filePath(QStringLiteral("plan.gpkg"));
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--reference"),
                       QStringLiteral("%1,%2").arg(kLongitude).arg(kLatitude), QStringLiteral("--kml"), kml,
                       QStringLiteral("--geojson"), geojson, QStringLiteral("--shapefile"), shapes, QStringLiteral("--gpkg"),
                       gpkg});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    QVERIFY(r.out.isEmpty()); // files only, as with the other file options

    const Plan plan = examplePlan();
    const GeoReference reference {kLongitude, kLatitude, localPlaneDefinition(kLongitude, kLatitude)};
    const Loaded<std::vector<Vec2>> corners = projectToWgs84(plan.field.boundary, reference);
    QVERIFY(corners.ok());
    const double xScale = kMetresPerDegree * std::cos(radians(kLatitude));
    std::vector<int> expectedNumbers(plan.passes.size());
    std::iota(expectedNumbers.begin(), expectedNumbers.end(), 1);
    for (const std::vector<std::string> &files :
         {std::vector<std::string> {utf8(kml)}, std::vector<std::string> {utf8(geojson)}, shapefilePaths(utf8(shapes)),
          std::vector<std::string> {utf8(gpkg)}}) {
        const Contents contents = contentsOf(files);
        QVERIFY2(contents.opened, files.front().c_str());
        QVERIFY(contents.geographic);
        std::vector<int> numbers = contents.passNumbers;
        std::sort(numbers.begin(), numbers.end());
        QCOMPARE(numbers, expectedNumbers);
        QCOMPARE(contents.boundary.size(), plan.field.boundary.size());
        const double worst = worstCorner(*corners.value, contents.boundary, xScale, kMetresPerDegree);
        QVERIFY2(worst <= kBoundaryTolerance, QByteArray::number(worst));
    }
}

void TestGisExportCommand::localFieldInItsMetres()
{
    QTemporaryDir dir;
    const QString geojson = dir.filePath(QStringLiteral("local.geojson"));
    const QString stem = dir.filePath(QStringLiteral("local.shp"));
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--geojson"), geojson, QStringLiteral("--shapefile"),
                       stem});
    QVERIFY2(r.exitCode == 0, r.err.constData());
    const Plan plan = examplePlan();
    for (const std::vector<std::string> &files : {std::vector<std::string> {utf8(geojson)}, shapefilePaths(utf8(stem))}) {
        const Contents contents = contentsOf(files);
        QVERIFY(contents.opened);
        QVERIFY(contents.local);
        QCOMPARE(contents.passNumbers.size(), plan.passes.size());
        QVERIFY(worstCorner(plan.field.boundary, contents.boundary, 1.0, 1.0) <= kBoundaryTolerance);
    }
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("local_boundary.shp"))));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("local_path.prj"))));
}

void TestGisExportCommand::kmlWithoutReferenceRefused()
{
    QTemporaryDir dir;
    const QString kml = dir.filePath(QStringLiteral("plan.kml"));
    const Run r = run({QStringLiteral("plan"), kExample, QStringLiteral("--kml"), kml});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(QFile::encodeName(kml) + ": error: KML needs longitude and latitude"), r.err.constData());
    QVERIFY(!QFile::exists(kml));
}

void TestGisExportCommand::unwritableFile_data()
{
    QTest::addColumn<QStringList>("arguments");
    QTest::addColumn<QString>("file");
    const QString reference = QStringLiteral("--reference=24.75,42.14");
    QTest::newRow("kml") << QStringList {reference, QStringLiteral("--kml")} << QStringLiteral("/nonexistent-furrow/plan.kml");
    QTest::newRow("geojson") << QStringList {QStringLiteral("--geojson")} << QStringLiteral("/nonexistent-furrow/plan.geojson");
    QTest::newRow("shapefile") << QStringList {QStringLiteral("--shapefile")} << QStringLiteral("/nonexistent-furrow/shapes");
    QTest::newRow("gpkg") << QStringList {QStringLiteral("--gpkg")} << QStringLiteral("/nonexistent-furrow/plan.gpkg");
}

void TestGisExportCommand::unwritableFile()
{
    QFETCH(QStringList, arguments);
    QFETCH(QString, file);
    const Run r = run(QStringList {QStringLiteral("plan"), kExample} + arguments + QStringList {file});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(r.err.contains(QFile::encodeName(file) + ": error: The file cannot be written"), r.err.constData());
}

QTEST_GUILESS_MAIN(TestGisExportCommand)
#include "test_gis_export_command.moc"
