// SPDX-License-Identifier: GPL-3.0-or-later
// The plan out to a GIS (io/gis_export.h): every format read back with OGR as a GIS user's
// software reads it. The boundary comes back to the project's within 1 cm (through core's
// projection for a field on the Earth), one pass feature per pass with its number and length,
// one turn feature per turn with its type, the path as long as the plan's; a field in local
// metres carries a local CRS, KML refuses it without a reference point and puts it there with
// one; failed writes name the file and leave what was there.
#include "io/gdal_support.h"
#include "io/gis_export.h"
#include "io/pass_table.h"
#include "io/projection.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "turns/turn.h"

#include <QDir>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <ogrsf_frmts.h>

#include <csignal>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <sys/resource.h>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::GisFormat)

namespace {

constexpr double kBoundaryTolerance = 0.01;  // [m] the round trip the issue asks for
constexpr double kNumberTolerance = 1e-6;    // [m], [s] numbers written and read back
constexpr double kMetresPerDegree = 111'320; // [m] on the ground at the equator, for small differences
constexpr double kChordShortening = 0.005;   // the sampled arcs' chords may be this much shorter
constexpr double kNearReference = 1000.0;    // [m] the test fields are smaller than this

// A field near Plovdiv given in longitude/latitude, as an import gives it: on the Earth.
const std::vector<Vec2> kCorners {{24.7480, 42.1410}, {24.7530, 42.1405}, {24.7538, 42.1440}, {24.7485, 42.1447}};

Field fieldOnEarth()
{
    const Loaded<Projected> projected = projectToLocal(kCorners);
    if (!projected.ok())
        qFatal("the test field cannot be projected");
    Field field;
    field.name = "Plovdiv north";
    field.boundary = projected.value->points;
    field.geo = projected.value->reference;
    return field;
}

Plan planOf(const Field &field, Method method)
{
    const Preset preset = shiehPreset();
    PlanSettings settings = preset.settings;
    settings.method = method;
    auto plan = planField(field, preset.machine, settings);
    if (!plan.ok())
        qFatal("the test plan cannot be made");
    return std::move(plan).value();
}

// A feature as OGR reads it back: its layer, properties and points.
struct ReadFeature {
    std::string layer;
    std::map<std::string, std::string> text;
    std::map<std::string, double> number;
    bool polygon {false};
    std::vector<Vec2> points; ///< the exterior ring without its closing point, or the line
    std::vector<std::vector<Vec2>> holes; ///< a polygon's interior rings without their closing points
};

struct ReadBack {
    bool opened {false};
    std::vector<ReadFeature> features;
    std::set<std::string> layers;
    bool allGeographic {true}; ///< every layer's CRS is longitude/latitude
    bool allLocal {true};      ///< every layer's CRS is a local (engineering) one
};

ReadBack readBack(const std::vector<std::string> &paths)
{
    gdal::ensureRegistered();
    const gdal::ErrorCapture quiet;
    ReadBack result;
    for (const std::string &path : paths) {
        gdal::DatasetPtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
        if (!dataset)
            return result;
        for (OGRLayer *layer : dataset->GetLayers()) {
            result.layers.insert(layer->GetName());
            const OGRSpatialReference *crs = layer->GetSpatialRef();
            result.allGeographic = result.allGeographic && crs != nullptr && crs->IsGeographic();
            result.allLocal = result.allLocal && crs != nullptr && crs->IsLocal();
            for (const auto &feature : *layer) {
                ReadFeature read;
                read.layer = layer->GetName();
                for (int i = 0; i < feature->GetFieldCount(); ++i) {
                    if (!feature->IsFieldSetAndNotNull(i))
                        continue;
                    const std::string key = feature->GetFieldDefnRef(i)->GetNameRef();
                    read.text[key] = feature->GetFieldAsString(i);
                    if (feature->GetFieldDefnRef(i)->GetType() != OFTString)
                        read.number[key] = feature->GetFieldAsDouble(i);
                }
                const OGRGeometry *geometry = feature->GetGeometryRef();
                if (geometry == nullptr)
                    continue;
                const OGRLineString *line = nullptr;
                if (wkbFlatten(geometry->getGeometryType()) == wkbPolygon) {
                    read.polygon = true;
                    line = geometry->toPolygon()->getExteriorRing();
                } else if (wkbFlatten(geometry->getGeometryType()) == wkbLineString) {
                    line = geometry->toLineString();
                }
                if (line != nullptr)
                    for (int k = 0; k < line->getNumPoints(); ++k)
                        read.points.emplace_back(line->getX(k), line->getY(k));
                if (read.polygon && read.points.size() > 1 && read.points.front() == read.points.back())
                    read.points.pop_back();
                if (read.polygon) {
                    const OGRPolygon *polygon = geometry->toPolygon();
                    for (int h = 0; h < polygon->getNumInteriorRings(); ++h) {
                        const OGRLinearRing *ring = polygon->getInteriorRing(h);
                        std::vector<Vec2> hole;
                        for (int k = 0; k + 1 < ring->getNumPoints(); ++k) // the last closes the ring
                            hole.emplace_back(ring->getX(k), ring->getY(k));
                        read.holes.push_back(std::move(hole));
                    }
                }
                result.features.push_back(std::move(read));
            }
        }
    }
    result.opened = true;
    return result;
}

// The features of one kind: by the "kind" property (GeoJSON holds all in one collection).
std::vector<const ReadFeature *> ofKind(const ReadBack &file, const std::string &kind)
{
    std::vector<const ReadFeature *> found;
    for (const ReadFeature &feature : file.features) {
        const auto it = feature.text.find("kind");
        if (it != feature.text.end() && it->second == kind)
            found.push_back(&feature);
    }
    return found;
}

// Every point of `expected` has one of `actual` within `tolerance` and the counts agree (a
// format may turn the ring the other way).
bool sameRing(const std::vector<Vec2> &expected, const std::vector<Vec2> &actual, double tolerance, double *worst)
{
    *worst = 0.0;
    if (expected.size() != actual.size())
        return false;
    for (const Vec2 &e : expected) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Vec2 &a : actual)
            nearest = std::min(nearest, (a - e).norm());
        *worst = std::max(*worst, nearest);
    }
    return *worst <= tolerance;
}

// Longitude/latitude differences in metres on the ground (for differences of millimetres).
std::vector<Vec2> degreesToGroundMetres(const std::vector<Vec2> &lonLat, double latitude)
{
    std::vector<Vec2> metres;
    for (const Vec2 &p : lonLat)
        metres.emplace_back(p.x() * kMetresPerDegree * std::cos(radians(latitude)), p.y() * kMetresPerDegree);
    return metres;
}

double lineLength(const std::vector<Vec2> &points)
{
    double length = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        length += (points[i] - points[i - 1]).norm();
    return length;
}

std::string utf8(const QString &text) { return QFile::encodeName(text).toStdString(); }

// The paths an export to `path` writes, for reading back.
std::vector<std::string> writtenFiles(GisFormat format, const std::string &path)
{
    return format == GisFormat::Shapefile ? shapefilePaths(path) : std::vector<std::string> {path};
}

std::string contentsOf(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
}

} // namespace

class TestGisExport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void roundTrip_data();
    void roundTrip();
    void localFieldKeepsItsMetres_data();
    void localFieldKeepsItsMetres();
    void localGeoJsonNamesItsCrs();
    void kmlNeedsReference();
    void kmlLandsAtReference();
    void kmlStyledFolders();
    void arcsSampledDensely();
    void unwritable_data();
    void unwritable();
    void failedWriteKeepsExistingFile();
    void obstaclesAreHoles_data();
    void obstaclesAreHoles();

private:
    QTemporaryDir m_dir;
};

void TestGisExport::initTestCase()
{
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-gis-export"));
    QCoreApplication::setOrganizationName(QStringLiteral("furrow-test"));
    QVERIFY(m_dir.isValid());
}

void TestGisExport::roundTrip_data()
{
    QTest::addColumn<GisFormat>("format");
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("method");
    for (const auto &[method, methodName] : {std::pair {Method::Return, "return"}, std::pair {Method::Continuous, "continuous"}}) {
        const QString m = QLatin1String(methodName);
        QTest::addRow("kml %s", methodName) << GisFormat::Kml << QStringLiteral("plan-%1.kml").arg(m) << int(method);
        QTest::addRow("geojson %s", methodName) << GisFormat::GeoJson << QStringLiteral("plan-%1.geojson").arg(m) << int(method);
        QTest::addRow("shapefile folder %s", methodName) << GisFormat::Shapefile << QStringLiteral("shapes-%1").arg(m) << int(method);
        QTest::addRow("shapefile stem %s", methodName) << GisFormat::Shapefile << QStringLiteral("plan-%1.shp").arg(m) << int(method);
        QTest::addRow("geopackage %s", methodName) << GisFormat::GeoPackage << QStringLiteral("plan-%1.gpkg").arg(m) << int(method);
    }
}

void TestGisExport::roundTrip()
{
    QFETCH(GisFormat, format);
    QFETCH(QString, file);
    QFETCH(int, method);
    const Field field = fieldOnEarth();
    const Plan plan = planOf(field, Method(method));
    const std::string path = utf8(m_dir.filePath(file));

    const Problems problems = writeGisExport(format, path, plan);
    QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().detail.c_str());
    const ReadBack read = readBack(writtenFiles(format, path));
    QVERIFY(read.opened);
    QVERIFY(read.allGeographic);
    if (format != GisFormat::GeoJson) // one layer per kind
        for (const char *layer : {"boundary", "headland", "passes", "turns", "path"})
            QVERIFY2(std::any_of(read.layers.begin(), read.layers.end(),
                                 [&](const std::string &name) { return name.ends_with(layer); }),
                     layer);

    // The boundary, back on the field's plane through core's projection, within 1 cm.
    const auto boundaries = ofKind(read, "boundary");
    QCOMPARE(boundaries.size(), std::size_t(1));
    QVERIFY(boundaries.front()->polygon);
    const Loaded<Projected> local = projectToLocal(boundaries.front()->points);
    QVERIFY(local.ok());
    double worst = 0.0;
    QVERIFY2(sameRing(field.boundary, local.value->points, kBoundaryTolerance, &worst), QByteArray::number(worst));
    // ... and on the Earth where the field was given.
    std::vector<Vec2> differences;
    const std::vector<Vec2> readCorners = boundaries.front()->points;
    for (const Vec2 &corner : kCorners) {
        Vec2 nearest = readCorners.front();
        for (const Vec2 &p : readCorners)
            if ((p - corner).norm() < (nearest - corner).norm())
                nearest = p;
        differences.push_back(nearest - corner);
    }
    for (const Vec2 &d : degreesToGroundMetres(differences, kCorners.front().y()))
        QVERIFY(d.norm() <= kBoundaryTolerance);

    // The headland's inner edge: inside the field, the headland width from it.
    const auto headlands = ofKind(read, "headland");
    QCOMPARE(headlands.size(), std::size_t(plan.headlandWidth > 0.0 ? 1 : 0));
    if (!headlands.empty())
        QCOMPARE(headlands.front()->number.at("width_m"), plan.headlandWidth);

    // One feature per pass, numbered 1..n in driving order, with the plan's lengths.
    const std::vector<PassRow> rows = passTable(plan);
    const auto passes = ofKind(read, "pass");
    QCOMPARE(passes.size(), rows.size());
    QVERIFY(!rows.empty());
    std::set<int> numbers;
    for (const ReadFeature *pass : passes) {
        const int number = int(pass->number.at("pass"));
        QVERIFY(number >= 1 && number <= int(rows.size()));
        numbers.insert(number);
        const PassRow &row = rows[std::size_t(number - 1)];
        QVERIFY(std::abs(pass->number.at("length_m") - row.length) <= kNumberTolerance);
        QCOMPARE(int(pass->number.at("zone")), row.zone);
        QVERIFY(std::abs(pass->number.at("time_s") - row.length / plan.machine.forwardSpeed) <= kNumberTolerance);
        QCOMPARE(pass->points.size(), std::size_t(2));
    }
    QCOMPARE(numbers.size(), rows.size());

    // One feature per turn with its type, side, reason and figures.
    const auto turns = ofKind(read, "turn");
    QCOMPARE(turns.size(), plan.turns.size());
    QVERIFY(!turns.empty());
    for (const ReadFeature *turn : turns) {
        const int number = int(turn->number.at("turn_no"));
        QVERIFY(number >= 1 && number <= int(plan.turns.size()));
        const PlanTurn &planned = plan.turns[std::size_t(number - 1)];
        QCOMPARE(turn->text.at("turn"), std::string(name(planned.type)));
        QCOMPARE(turn->text.at("side"), std::string(name(planned.side)));
        QCOMPARE(turn->text.at("reason"), std::string(reasonKey(planned.reason)));
        QVERIFY(std::abs(turn->number.at("length_m") - planned.length) <= kNumberTolerance);
        QVERIFY(std::abs(turn->number.at("time_s") - planned.time) <= kNumberTolerance);
        QVERIFY(std::abs(turn->number.at("alpha_deg") - degrees(planned.angle)) <= kNumberTolerance);
        QCOMPARE(turn->number.count("pass") == 1, planned.pass >= 0);
        if (planned.pass >= 0)
            QCOMPARE(int(turn->number.at("pass")), planned.pass + 1);
    }

    // The path: as long as the plan's, in runs whose kinds the pieces say.
    const auto runs = ofKind(read, "path");
    QVERIFY(!runs.empty());
    double pathLength = 0.0;
    std::set<std::string> kinds;
    for (const ReadFeature *run : runs) {
        pathLength += run->number.at("length_m");
        kinds.insert(run->text.at("path_kind"));
    }
    QVERIFY(std::abs(pathLength - totalLength(plan.pieces)) <= 1e-6 * totalLength(plan.pieces));
    QVERIFY(kinds.count("work") == 1 && kinds.count("turn") == 1);
    QCOMPARE(kinds.count("headland_loop") == 1, !plan.loops.empty());
}

void TestGisExport::localFieldKeepsItsMetres_data()
{
    QTest::addColumn<GisFormat>("format");
    QTest::addColumn<QString>("file");
    QTest::newRow("geojson") << GisFormat::GeoJson << QStringLiteral("local.geojson");
    QTest::newRow("shapefile") << GisFormat::Shapefile << QStringLiteral("local-shapes");
    QTest::newRow("geopackage") << GisFormat::GeoPackage << QStringLiteral("local.gpkg");
}

void TestGisExport::localFieldKeepsItsMetres()
{
    QFETCH(GisFormat, format);
    QFETCH(QString, file);
    const Field field = shiehHexagonField();
    const Plan plan = planOf(field, Method::Continuous);
    const std::string path = utf8(m_dir.filePath(file));
    QVERIFY(writeGisExport(format, path, plan).empty());

    const ReadBack read = readBack(writtenFiles(format, path));
    QVERIFY(read.opened);
    QVERIFY(read.allLocal);
    QVERIFY(!read.allGeographic);
    const auto boundaries = ofKind(read, "boundary");
    QCOMPARE(boundaries.size(), std::size_t(1));
    double worst = 0.0;
    QVERIFY2(sameRing(field.boundary, boundaries.front()->points, kBoundaryTolerance, &worst), QByteArray::number(worst));
    QCOMPARE(ofKind(read, "pass").size(), plan.passes.size());
    QCOMPARE(ofKind(read, "turn").size(), plan.turns.size());
}

void TestGisExport::localGeoJsonNamesItsCrs()
{
    const Plan plan = planOf(shiehHexagonField(), Method::Continuous);
    const std::string path = utf8(m_dir.filePath(QStringLiteral("named-crs.geojson")));
    QVERIFY(writeGisExport(GisFormat::GeoJson, path, plan).empty());
    const QJsonObject root = QJsonDocument::fromJson(QByteArray::fromStdString(contentsOf(path))).object();
    QCOMPARE(root.value(QLatin1String("type")).toString(), QStringLiteral("FeatureCollection"));
    const QJsonObject crs = root.value(QLatin1String("crs")).toObject();
    QCOMPARE(crs.value(QLatin1String("type")).toString(), QStringLiteral("name"));
    QCOMPARE(crs.value(QLatin1String("properties")).toObject().value(QLatin1String("name")).toString(),
             QString::fromUtf8(kGisLocalCrsWkt));
    // What GDAL makes of it: an engineering CRS in metres, not WGS 84.
    gdal::ensureRegistered();
    gdal::DatasetPtr dataset(GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY));
    QVERIFY(dataset);
    const OGRSpatialReference *reference = dataset->GetLayer(0)->GetSpatialRef();
    QVERIFY(reference != nullptr);
    QVERIFY(reference->IsLocal());
    QCOMPARE(reference->GetLinearUnits(), 1.0);
}

void TestGisExport::kmlNeedsReference()
{
    const Plan plan = planOf(shiehHexagonField(), Method::Continuous);
    const std::string path = utf8(m_dir.filePath(QStringLiteral("refused.kml")));
    const Problems problems = writeGisExport(GisFormat::Kml, path, plan);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::ExportNeedsGeoReference);
    QCOMPARE(problems.front().detail, std::string("KML"));
    QCOMPARE(problems.front().file, path);
    QVERIFY(!QFile::exists(QString::fromStdString(path)));

    // A reference point off the Earth is refused too.
    GisExportOptions offEarth;
    offEarth.referencePoint = Vec2(200.0, 42.0);
    const Problems off = writeGisExport(GisFormat::Kml, path, plan, offEarth);
    QVERIFY(hasErrors(off));
    QVERIFY(!QFile::exists(QString::fromStdString(path)));
}

void TestGisExport::kmlLandsAtReference()
{
    const Field field = shiehHexagonField();
    const Plan plan = planOf(field, Method::Continuous);
    const std::string path = utf8(m_dir.filePath(QStringLiteral("referenced.kml")));
    GisExportOptions options;
    options.referencePoint = Vec2(24.75, 42.14);
    QVERIFY(writeGisExport(GisFormat::Kml, path, plan, options).empty());

    const ReadBack read = readBack({path});
    QVERIFY(read.opened);
    QVERIFY(read.allGeographic);
    const auto boundaries = ofKind(read, "boundary");
    QCOMPARE(boundaries.size(), std::size_t(1));
    // The field's (0,0) at the reference: its corners where core's projection puts them.
    const GeoReference at {24.75, 42.14, localPlaneDefinition(24.75, 42.14)};
    const Loaded<std::vector<Vec2>> expected = projectToWgs84(field.boundary, at);
    QVERIFY(expected.ok());
    const std::vector<Vec2> expectedMetres = degreesToGroundMetres(*expected.value, 42.14);
    const std::vector<Vec2> readMetres = degreesToGroundMetres(boundaries.front()->points, 42.14);
    double worst = 0.0;
    QVERIFY2(sameRing(expectedMetres, readMetres, kBoundaryTolerance, &worst), QByteArray::number(worst));
    for (const Vec2 &corner : degreesToGroundMetres(boundaries.front()->points, 42.14))
        QVERIFY((corner - degreesToGroundMetres({Vec2(24.75, 42.14)}, 42.14).front()).norm() < kNearReference);
    QCOMPARE(ofKind(read, "pass").size(), plan.passes.size());
}

void TestGisExport::kmlStyledFolders()
{
    const Plan plan = planOf(fieldOnEarth(), Method::Return);
    const std::string path = utf8(m_dir.filePath(QStringLiteral("styled.kml")));
    GisExportOptions options;
    options.name = "North field, return plowing";
    QVERIFY(writeGisExport(GisFormat::Kml, path, plan, options).empty());
    const QString kml = QString::fromStdString(contentsOf(path));
    // A folder per kind, the document named, every placemark styled in the screen's colours
    // (KML: aabbggrr).
    for (const char *folder : {"boundary", "headland", "passes", "turns", "path"})
        QVERIFY2(kml.contains(QRegularExpression(QStringLiteral("<Folder>\\s*<name>%1</name>").arg(QLatin1String(folder)))),
                 folder);
    QVERIFY(kml.contains(QStringLiteral("<Document id=\"root_doc\">\n<name>North field, return plowing</name>")));
    QCOMPARE(kml.count(QStringLiteral("<Placemark")), kml.count(QStringLiteral("<Style><LineStyle>")));
    QVERIFY(kml.contains(QStringLiteral("<LineStyle><color>ff894e1d</color><width>2</width>"))); // passes: #1d4e89
    QVERIFY(kml.contains(QStringLiteral("<LineStyle><color>ffae2f9b</color>")));                 // turns: #9b2fae
    QVERIFY(kml.contains(QStringLiteral("<LineStyle><color>ff255a3d</color><width>2</width>"))); // boundary: #3d5a25
    // Numbers in the C locale: no decimal commas in the coordinates.
    QVERIFY(kml.contains(QStringLiteral("24.7")));
}

void TestGisExport::arcsSampledDensely()
{
    // In local metres: every turn's line is its pieces, the arcs' chords within the chord
    // error, so the line is hardly shorter than the turn and never longer.
    const Plan plan = planOf(shiehHexagonField(), Method::Return);
    const std::string path = utf8(m_dir.filePath(QStringLiteral("arcs.geojson")));
    QVERIFY(writeGisExport(GisFormat::GeoJson, path, plan).empty());
    const ReadBack read = readBack({path});
    const auto turns = ofKind(read, "turn");
    QCOMPARE(turns.size(), plan.turns.size());
    for (const ReadFeature *turn : turns) {
        const PlanTurn &planned = plan.turns[std::size_t(turn->number.at("turn_no") - 1)];
        const std::vector<PathPiece> pieces(plan.pieces.begin() + planned.firstPiece,
                                            plan.pieces.begin() + planned.firstPiece + planned.pieceCount);
        const double length = totalLength(pieces);
        const double drawn = lineLength(turn->points);
        QVERIFY2(drawn <= length + 1e-3 && drawn >= (1.0 - kChordShortening) * length,
                 QByteArray::number(drawn) + " of " + QByteArray::number(length));
        QVERIFY((turn->points.front() - pieces.front().start).norm() <= kBoundaryTolerance);
        QVERIFY((turn->points.back() - pieces.back().end()).norm() <= kBoundaryTolerance);
    }
}

void TestGisExport::unwritable_data()
{
    QTest::addColumn<GisFormat>("format");
    QTest::addColumn<QString>("path");
    QTest::newRow("kml") << GisFormat::Kml << QStringLiteral("/nonexistent-furrow/plan.kml");
    QTest::newRow("geojson") << GisFormat::GeoJson << QStringLiteral("/nonexistent-furrow/plan.geojson");
    QTest::newRow("shapefile folder") << GisFormat::Shapefile << QStringLiteral("/nonexistent-furrow/shapes");
    QTest::newRow("shapefile stem") << GisFormat::Shapefile << QStringLiteral("/nonexistent-furrow/plan.shp");
    QTest::newRow("geopackage") << GisFormat::GeoPackage << QStringLiteral("/nonexistent-furrow/plan.gpkg");
}

void TestGisExport::unwritable()
{
    QFETCH(GisFormat, format);
    QFETCH(QString, path);
    const Plan plan = planOf(fieldOnEarth(), Method::Return);
    const Problems problems = writeGisExport(format, utf8(path), plan);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::FileWriteFailed);
    // The file named is the one asked for, or for a Shapefile stem the first of its files.
    const std::string named = problems.front().file;
    QVERIFY2(named == utf8(path) || named == shapefilePaths(utf8(path)).front(), named.c_str());
    QVERIFY(!problems.front().detail.empty());
}

void TestGisExport::failedWriteKeepsExistingFile()
{
    // A disk that fills while writing, for any user (also root, whom permissions do not
    // stop): a file size limit makes the temporary file's write fail.
    const Plan plan = planOf(fieldOnEarth(), Method::Return);
    const std::string kept = "an earlier export\n";
    for (GisFormat format : {GisFormat::Kml, GisFormat::GeoJson, GisFormat::GeoPackage}) {
        const std::string path = utf8(m_dir.filePath(QStringLiteral("kept%1").arg(QLatin1String(gisExtension(format)))));
        {
            std::ofstream(path, std::ios::binary) << kept;
        }
        constexpr rlim_t kSmallFile = 4096; // [bytes] larger than `kept`, smaller than any export
        rlimit previous {};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &previous), 0);
        const auto previousSignal = std::signal(SIGXFSZ, SIG_IGN);
        rlimit small {kSmallFile, previous.rlim_max};
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const Problems problems = writeGisExport(format, path, plan);
        setrlimit(RLIMIT_FSIZE, &previous);
        std::signal(SIGXFSZ, previousSignal);

        QCOMPARE(problems.size(), std::size_t(1));
        QCOMPARE(problems.front().code, ProblemCode::FileWriteFailed);
        QCOMPARE(problems.front().file, path);
        QCOMPARE(contentsOf(path), kept);
        // No temporary file is left beside it.
        QCOMPARE(QDir(m_dir.path()).entryList(QStringList {QStringLiteral(".kept*")}, QDir::Hidden | QDir::Files).size(), 0);
    }
}

void TestGisExport::obstaclesAreHoles_data()
{
    QTest::addColumn<GisFormat>("format");
    QTest::addColumn<QString>("file");
    QTest::addColumn<bool>("onEarth");
    QTest::newRow("geojson") << GisFormat::GeoJson << QStringLiteral("holes.geojson") << true;
    QTest::newRow("geopackage") << GisFormat::GeoPackage << QStringLiteral("holes.gpkg") << true;
    QTest::newRow("shapefile") << GisFormat::Shapefile << QStringLiteral("holes-shapes") << true;
    QTest::newRow("kml") << GisFormat::Kml << QStringLiteral("holes.kml") << true;
    QTest::newRow("geojson in local metres") << GisFormat::GeoJson << QStringLiteral("holes-local.geojson") << false;
}

void TestGisExport::obstaclesAreHoles()
{
    // The planner refuses obstacles for now (issue 11), so the plan's field gets them by hand.
    QFETCH(GisFormat, format);
    QFETCH(QString, file);
    QFETCH(bool, onEarth);
    const Field field = onEarth ? fieldOnEarth() : shiehHexagonField();
    Plan plan = planOf(field, Method::Continuous);
    const Vec2 centre = onEarth ? Vec2(0.0, 0.0) : Vec2(100.0, 70.0); // [m] inside either field
    plan.field.obstacles.push_back(Obstacle {"pond", {centre + Vec2(-20, -15), centre + Vec2(20, -15), centre + Vec2(20, 15),
                                                       centre + Vec2(-20, 15)}, 2.0});
    plan.field.obstacles.push_back(Obstacle {"", {centre + Vec2(30, 20), centre + Vec2(31, 20), centre + Vec2(30, 21)}, 0.0});
    QVERIFY(validate(plan.field).empty());
    const std::string path = utf8(m_dir.filePath(file));
    const Problems problems = writeGisExport(format, path, plan);
    QVERIFY2(problems.empty(), problems.empty() ? "" : problems.front().detail.c_str());

    const ReadBack read = readBack(writtenFiles(format, path));
    QVERIFY(read.opened);
    const auto boundaries = ofKind(read, "boundary");
    QCOMPARE(boundaries.size(), std::size_t(1));
    const ReadFeature &boundary = *boundaries.front();
    QCOMPARE(boundary.holes.size(), std::size_t(2));
    for (std::size_t i = 0; i < 2; ++i) {
        // Back on the field's own plane, each hole within 1 cm of the obstacle (a format may turn it round).
        std::vector<Vec2> hole = boundary.holes[i];
        if (onEarth) {
            const Loaded<std::vector<Vec2>> local = projectToPlane(hole, *field.geo);
            QVERIFY(local.ok());
            hole = *local.value;
        }
        double worst = 0.0;
        QVERIFY2(sameRing(plan.field.obstacles[i].ring, hole, kBoundaryTolerance, &worst), QByteArray::number(worst));
    }
    // The polygon's area is the land inside it: the field less its holes.
    if (format != GisFormat::Kml) { // KML's ExtendedData is text
        QVERIFY(boundary.number.count("area_m2"));
        QVERIFY(std::abs(boundary.number.at("area_m2") - plan.field.netArea()) < kNumberTolerance * plan.field.area());
        QVERIFY(plan.field.netArea() < plan.field.area() - 1200.0);
    }
    // No other layer has holes.
    for (const ReadFeature &feature : read.features)
        QVERIFY(&feature == &boundary || feature.holes.empty());
}

QTEST_GUILESS_MAIN(TestGisExport)
#include "test_gis_export.moc"
