// SPDX-License-Identifier: GPL-3.0-or-later
// Fields in through GDAL/OGR as a user meets them: the same field written by GDAL itself as
// Shapefile, GeoPackage, KML, GML and GeoJSON imports to the same boundary; a Shapefile in
// UTM 35N to the same area; a file of several layers and polygons lists them and imports the
// one chosen; holes, multipolygons and a 2 m dent are refused with the reason (the dent
// with its place and depth); a GPS boundary of 5 000 noisy corners is simplified and its hull
// planned with the area that adds; missing and corrupt files say so with their name.
#include "io/field_import.h"
#include "io/file_access.h"
#include "io/gdal_support.h"
#include "io/gis_import.h"
#include "io/projection.h"
#include "text/problem_text.h"

#include <QTest>

#include <QFile>
#include <QTemporaryDir>

#include <ogrsf_frmts.h>

#include <cmath>
#include <locale>
#include <random>
#include <sstream>

using namespace furrow;

namespace {

constexpr double kAreaTolerance = 1e-4;   // relative: 0.01 %
constexpr int kUtm35North = 32635;        // EPSG code
constexpr int kGpsCorners = 5000;
constexpr double kGpsNoise = 0.03;        // [m] how far inside the line a recorded corner may lie
constexpr double kGpsDentDepth = 0.3;     // [m] a shallow dent the tractor drove across
constexpr double kGpsDentWidth = 20.0;    // [m]

using Ring = std::vector<Vec2>;

// A convex pentagon of about 11 ha in Bulgaria (UTM zone 35N), counter-clockwise.
Ring pentagonLongitudeLatitude()
{
    return {{25.0000, 42.5000}, {25.0040, 42.5000}, {25.0050, 42.5030}, {25.0020, 42.5050}, {24.9990, 42.5030}};
}

std::string wkt(const std::vector<Ring> &rings)
{
    std::ostringstream out;
    out.imbue(std::locale::classic());
    out.precision(17);
    out << "POLYGON (";
    for (std::size_t r = 0; r < rings.size(); ++r) {
        out << (r ? ",(" : "(");
        for (std::size_t i = 0; i <= rings[r].size(); ++i) {
            const Vec2 &p = rings[r][i % rings[r].size()];
            out << (i ? "," : "") << p.x() << ' ' << p.y();
        }
        out << ')';
    }
    out << ')';
    return out.str();
}

std::string multiWkt(const std::vector<Ring> &parts)
{
    std::string result = "MULTIPOLYGON (";
    for (std::size_t k = 0; k < parts.size(); ++k)
        result += (k ? "," : "") + wkt({parts[k]}).substr(std::string("POLYGON ").size());
    return result + ")";
}

struct FeatureSpec {
    std::string name;
    std::string wkt;
};
struct LayerSpec {
    std::string name;
    int epsg {4326}; ///< 0: no CRS
    std::vector<FeatureSpec> features;
};

OGRSpatialReference reference(int epsg)
{
    OGRSpatialReference srs;
    srs.importFromEPSG(epsg);
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return srs;
}

// Writes the layers with GDAL's own driver, as a GIS would.
bool writeWithGdal(const char *driverName, const QString &path, const std::vector<LayerSpec> &layers)
{
    gdal::ensureRegistered();
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName(driverName);
    if (driver == nullptr)
        return false;
    gdal::DatasetPtr dataset(driver->Create(path.toStdString().c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!dataset)
        return false;
    for (const LayerSpec &spec : layers) {
        OGRSpatialReference srs = reference(spec.epsg == 0 ? 4326 : spec.epsg);
        OGRLayer *layer = dataset->CreateLayer(spec.name.c_str(), spec.epsg == 0 ? nullptr : &srs, wkbUnknown, nullptr);
        if (layer == nullptr)
            return false;
        OGRFieldDefn nameField("name", OFTString);
        if (layer->CreateField(&nameField) != OGRERR_NONE)
            return false;
        for (const FeatureSpec &f : spec.features) {
            OGRFeature feature(layer->GetLayerDefn());
            feature.SetField("name", f.name.c_str());
            OGRGeometry *geometry = nullptr;
            if (OGRGeometryFactory::createFromWkt(f.wkt.c_str(), nullptr, &geometry) != OGRERR_NONE)
                return false;
            feature.SetGeometryDirectly(geometry);
            if (layer->CreateFeature(&feature) != OGRERR_NONE)
                return false;
        }
    }
    return true;
}

Ring transformed(const Ring &ring, int fromEpsg, int toEpsg)
{
    const OGRSpatialReference from = reference(fromEpsg);
    const OGRSpatialReference to = reference(toEpsg);
    gdal::TransformationPtr t(OGRCreateCoordinateTransformation(&from, &to));
    Ring result;
    for (const Vec2 &p : ring) {
        double x = p.x(), y = p.y();
        t->Transform(1, &x, &y);
        result.emplace_back(x, y);
    }
    return result;
}

// The area of a longitude/latitude ring on Furrow's local plane, computed directly. [m2]
double localArea(const Ring &longitudeLatitude)
{
    Field field;
    field.boundary = projectToLocal(longitudeLatitude).value->points;
    return field.area();
}

bool hasCode(const Problems &problems, ProblemCode code)
{
    for (const Problem &p : problems)
        if (p.code == code)
            return true;
    return false;
}

const Problem *find(const Problems &problems, ProblemCode code)
{
    for (const Problem &p : problems)
        if (p.code == code)
            return &p;
    return nullptr;
}

QString lines(const Problems &problems)
{
    QStringList all;
    for (const Problem &p : problems)
        all << ProblemText::line(p);
    return all.join(QLatin1Char('\n'));
}

// A rectangle of 300 × 200 m in UTM 35N recorded by GPS: corners every 0.2 m, each up to
// kGpsNoise inside the line (a fixed seed), and one shallow triangular dent on the south side.
Ring gpsBoundary(const Vec2 &origin, bool withDent)
{
    std::mt19937 random(20261216);
    std::uniform_real_distribution<double> noise(0.0, kGpsNoise);
    const Ring corners = {origin, origin + Vec2(300.0, 0.0), origin + Vec2(300.0, 200.0), origin + Vec2(0.0, 200.0)};
    const double perimeter = 1000.0;
    Ring ring;
    for (int k = 0; k < kGpsCorners; ++k) {
        double along = perimeter * k / kGpsCorners;
        std::size_t side = 0;
        const double lengths[] = {300.0, 200.0, 300.0, 200.0};
        while (along >= lengths[side]) {
            along -= lengths[side];
            ++side;
        }
        const Vec2 a = corners[side];
        const Vec2 b = corners[(side + 1) % 4];
        const Vec2 direction = (b - a).normalized();
        double inward = along == 0.0 ? 0.0 : noise(random);
        const double dentCentre = 150.0;
        if (withDent && side == 0 && std::abs(along - dentCentre) < kGpsDentWidth / 2.0)
            inward += kGpsDentDepth * (1.0 - std::abs(along - dentCentre) / (kGpsDentWidth / 2.0));
        ring.push_back(a + along * direction + inward * leftNormal(direction));
    }
    return ring;
}

} // namespace

class TestGisImport : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void everyFormatSameBoundary_data();
    void everyFormatSameBoundary();
    void utmSameArea();
    void layersAndFeatures();
    void refusedShapes_data();
    void refusedShapes();
    void noReferenceRefused();
    void dentKeptWithPlace();
    void gpsBoundarySimplifiedAndHull();
    void gpsNoiseTolerances();
    void hullKeepsOrientationAndStart();
    void missingAndCorrupt_data();
    void missingAndCorrupt();
    void openFileMakesProject();
    void holesBecomeObstacles_data();
    void holesBecomeObstacles();
    void badHolesRefused_data();
    void badHolesRefused();

private:
    QString path(const QString &name) const { return m_dir.filePath(name); }
    QTemporaryDir m_dir;
    double m_area {0.0};
};

void TestGisImport::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_area = localArea(pentagonLongitudeLatitude());
    QVERIFY(m_area > 100'000.0 && m_area < 200'000.0);
}

void TestGisImport::everyFormatSameBoundary_data()
{
    QTest::addColumn<QString>("driver");
    QTest::addColumn<QString>("file");
    QTest::newRow("Shapefile") << "ESRI Shapefile" << "pentagon.shp";
    QTest::newRow("GeoPackage") << "GPKG" << "pentagon.gpkg";
    QTest::newRow("KML") << "KML" << "pentagon.kml";
    QTest::newRow("GML") << "GML" << "pentagon.gml";
    QTest::newRow("GeoJSON") << "GeoJSON" << "pentagon.geojson";
}

void TestGisImport::everyFormatSameBoundary()
{
    QFETCH(QString, driver);
    QFETCH(QString, file);
    QVERIFY(writeWithGdal(driver.toUtf8().constData(), path(file),
                          {{"fields", 4326, {{"Pentagon", wkt({pentagonLongitudeLatitude()})}}}}));
    const GisImport imported = importGisField(path(file).toStdString());
    QVERIFY2(imported.ok(), qPrintable(lines(imported.problems)));
    QVERIFY2(!hasErrors(imported.problems), qPrintable(lines(imported.problems)));
    const Field &field = *imported.field;
    QCOMPARE(field.boundary.size(), std::size_t(5));
    QVERIFY2(std::abs(field.area() - m_area) / m_area < kAreaTolerance,
             qPrintable(QStringLiteral("%1 m2 against %2 m2").arg(field.area()).arg(m_area)));
    // The corners in the file's order: a Shapefile's outer rings are clockwise by its
    // specification, so GDAL wrote the counter-clockwise pentagon the other way round.
    QCOMPARE(field.orientation(), driver == QLatin1String("ESRI Shapefile") ? Orientation::Clockwise
                                                                             : Orientation::CounterClockwise);
    QCOMPARE(field.name, std::string("Pentagon"));
    QVERIFY(field.geo.has_value());
    // The way back to WGS 84 gives the corners written, the first one first.
    const auto back = projectToWgs84(field.boundary, *field.geo);
    QVERIFY(back.ok());
    QVERIFY((back.value->front() - pentagonLongitudeLatitude().front()).norm() < 1e-7);

    // The formats Furrow opens by their extension go through the same import.
    if (isGisExtension(fileExtension(file.toStdString()))) {
        const Loaded<Field> loaded = loadField(path(file).toStdString());
        QVERIFY(loaded.ok());
        QCOMPARE(loaded.value->boundary, field.boundary);
    }
}

void TestGisImport::utmSameArea()
{
    const Ring utm = transformed(pentagonLongitudeLatitude(), 4326, kUtm35North);
    QVERIFY(utm.front().x() > 100'000.0); // eastings, not degrees
    QVERIFY(writeWithGdal("ESRI Shapefile", path("utm.shp"), {{"utm", kUtm35North, {{"Pentagon", wkt({utm})}}}}));
    const GisImport imported = importGisField(path("utm.shp").toStdString());
    QVERIFY2(imported.ok(), qPrintable(lines(imported.problems)));
    QVERIFY(std::abs(imported.field->area() - m_area) / m_area < kAreaTolerance);
    const Loaded<GisContents> listed = listGisFile(path("utm.shp").toStdString());
    QVERIFY(listed.ok());
    QCOMPARE(QString::fromStdString(listed.value->layers.at(0).crs), QStringLiteral("WGS 84 / UTM zone 35N"));
}

void TestGisImport::layersAndFeatures()
{
    const Ring a = pentagonLongitudeLatitude();
    Ring b = a, c = a;
    for (Vec2 &p : b)
        p += Vec2(0.01, 0.0);
    for (Vec2 &p : c) // half the size, further south
        p = Vec2(25.0, 42.49) + 0.5 * (p - Vec2(25.0, 42.5));
    QVERIFY(writeWithGdal("GPKG", path("farm.gpkg"),
                          {{"north", 4326, {{"A", wkt({a})}, {"B", wkt({b})}}}, {"south", 4326, {{"C", wkt({c})}}}}));
    const std::string file = path("farm.gpkg").toStdString();

    const Loaded<GisContents> listed = listGisFile(file);
    QVERIFY2(listed.ok(), qPrintable(lines(listed.problems)));
    QCOMPARE(listed.value->layers.size(), std::size_t(2));
    QCOMPARE(listed.value->polygonCount(), std::size_t(3));
    const GisLayer &north = listed.value->layers[0];
    QCOMPARE(north.name, std::string("north"));
    QCOMPARE(north.polygons.size(), std::size_t(2));
    QCOMPARE(north.polygons[1].name, std::string("B"));
    QCOMPARE(north.polygons[1].featureIndex, 1);
    QCOMPARE(north.polygons[1].corners, std::size_t(5));
    QVERIFY(std::abs(*north.polygons[1].area - localArea(b)) / localArea(b) < kAreaTolerance);
    QCOMPARE(listed.value->layers[1].polygons.at(0).name, std::string("C"));
    QVERIFY(std::abs(*listed.value->layers[1].polygons[0].area - localArea(c)) / localArea(c) < kAreaTolerance);

    // Three polygons and none chosen: refused, saying how many.
    const GisImport none = importGisField(file);
    QVERIFY(!none.ok());
    const Problem *several = find(none.problems, ProblemCode::GisSeveralPolygons);
    QVERIFY(several);
    QCOMPARE(several->values.at(0), 3.0);
    QVERIFY(ProblemText::line(*several).contains(QStringLiteral("farm.gpkg")));

    // The only polygon of a layer, and a feature chosen by its index.
    const GisImport south = importGisField(file, GisChoice {"south", std::nullopt, {}});
    QVERIFY2(south.ok(), qPrintable(lines(south.problems)));
    QCOMPARE(south.field->name, std::string("C"));
    const GisImport second = importGisField(file, GisChoice {"north", 1, {}});
    QVERIFY2(second.ok(), qPrintable(lines(second.problems)));
    QCOMPARE(second.field->name, std::string("B"));
    QVERIFY(std::abs(second.field->area() - localArea(b)) / localArea(b) < kAreaTolerance);
    QCOMPARE(second.feature->layer, std::string("north"));

    // Wrong choices say what there is.
    const GisImport noLayer = importGisField(file, GisChoice {"east", std::nullopt, {}});
    const Problem *notFound = find(noLayer.problems, ProblemCode::GisLayerNotFound);
    QVERIFY(notFound);
    QCOMPARE(notFound->detail, std::string("north, south"));
    const GisImport noFeature = importGisField(file, GisChoice {"north", 5, {}});
    const Problem *missing = find(noFeature.problems, ProblemCode::GisFeatureNotFound);
    QVERIFY(missing);
    QCOMPARE(missing->values.at(0), 2.0);
    QVERIFY(hasCode(importGisField(file, GisChoice {"", 0, {}}).problems, ProblemCode::GisLayerNeeded));
}

void TestGisImport::refusedShapes_data()
{
    const Ring outer = pentagonLongitudeLatitude();
    Ring hole;
    for (const Vec2 &p : outer) // a smaller pentagon inside, clockwise
        hole.insert(hole.begin(), Vec2(25.002, 42.5025) + 0.3 * (p - Vec2(25.002, 42.5025)));
    Ring other = outer;
    for (Vec2 &p : other)
        p += Vec2(0.02, 0.0);
    QTest::addColumn<QString>("wkt");
    QTest::addColumn<int>("code");
    QTest::addColumn<double>("count");
    QTest::newRow("hole") << QString::fromStdString(wkt({outer, hole})) << int(ProblemCode::GisPolygonHoles) << 1.0;
    QTest::newRow("multipolygon") << QString::fromStdString(multiWkt({outer, other}))
                                  << int(ProblemCode::GisMultiPolygon) << 2.0;
}

void TestGisImport::refusedShapes()
{
    QFETCH(QString, wkt);
    QFETCH(int, code);
    QFETCH(double, count);
    const QString file = path(QStringLiteral("%1.gpkg").arg(QTest::currentDataTag()));
    QVERIFY(writeWithGdal("GPKG", file, {{"shapes", 4326, {{"odd", wkt.toStdString()}}}}));
    const GisImport imported = importGisField(file.toStdString());
    QVERIFY(!imported.ok());
    const Problem *refused = find(imported.problems, ProblemCode(code));
    QVERIFY2(refused, qPrintable(lines(imported.problems)));
    QCOMPARE(refused->values.at(0), count);
    QCOMPARE(refused->file, file.toStdString());
    QVERIFY(imported.feature.has_value()); // the caller can say which feature
    QCOMPARE(imported.feature->name, std::string("odd"));
}

void TestGisImport::noReferenceRefused()
{
    QVERIFY(writeWithGdal("ESRI Shapefile", path("bare.shp"), {{"bare", 0, {{"x", wkt({{{0, 0}, {100, 0}, {100, 100}}})}}}}));
    const GisImport imported = importGisField(path("bare.shp").toStdString());
    QVERIFY(!imported.ok());
    const Problem *refused = find(imported.problems, ProblemCode::GisNoReference);
    QVERIFY2(refused, qPrintable(lines(imported.problems)));
    QCOMPARE(refused->subject, std::string("bare"));
    // Listed, but without an area.
    const Loaded<GisContents> listed = listGisFile(path("bare.shp").toStdString());
    QVERIFY(listed.ok());
    QVERIFY(!listed.value->layers.at(0).polygons.at(0).area.has_value());
}

void TestGisImport::dentKeptWithPlace()
{
    // 200 × 100 m in UTM 35N, clockwise as Shapefiles are, the middle of the north side
    // pushed 2 m in (corner 3, index 2).
    const Vec2 o(330'000.0, 4'707'000.0);
    const Ring utm = {o, o + Vec2(0, 100), o + Vec2(100, 98), o + Vec2(200, 100), o + Vec2(200, 0)};
    QVERIFY(writeWithGdal("ESRI Shapefile", path("dent.shp"), {{"dent", kUtm35North, {{"Dented", wkt({utm})}}}}));
    // Deeper than the tolerance: the field's shape, kept as it is (planned on convex cells).
    const GisImport imported = importGisField(path("dent.shp").toStdString());
    QVERIFY2(imported.ok(), qPrintable(lines(imported.problems)));
    QCOMPARE(imported.field->boundary.size(), std::size_t(5));
    QVERIFY(!find(imported.problems, ProblemCode::ConvexHullPlanned));
    QVERIFY(std::abs(imported.field->area() - (20'000.0 - 200.0)) < 3.0); // less the dent's triangle
    const Problem *dent = find(imported.problems, ProblemCode::DentTooDeep);
    QVERIFY2(dent, qPrintable(lines(imported.problems)));
    QCOMPARE(dent->severity, Severity::Warning);
    QCOMPARE(dent->index, 2);
    QVERIFY2(std::abs(dent->values.at(0) - 2.0) < 0.01, qPrintable(QString::number(dent->values.at(0))));
    QCOMPARE(dent->values.at(1), kDefaultConvexTolerance);
    // The place is that corner on the local plane, as projectToLocal puts it.
    const auto local = projectToLocal(transformed(utm, kUtm35North, 4326));
    QVERIFY(local.ok());
    QVERIFY(std::abs(dent->values.at(2) - local.value->points[2].x()) < 1e-6);
    QVERIFY(std::abs(dent->values.at(3) - local.value->points[2].y()) < 1e-6);
    const QString message = ProblemText::message(*dent);
    QVERIFY2(message.contains(QStringLiteral("corner 3")), qPrintable(message));

    // A tolerance above the dent plans the hull instead.
    const GisImport hull = importGisField(path("dent.shp").toStdString(), GisChoice {"", std::nullopt, {0.1, 2.5}});
    QVERIFY2(hull.ok(), qPrintable(lines(hull.problems)));
    QCOMPARE(hull.field->boundary.size(), std::size_t(4));
    const Problem *added = find(hull.problems, ProblemCode::ConvexHullPlanned);
    QVERIFY(added);
    // The triangle the dent cuts off, 200 m × 2 m / 2 (UTM 35N shrinks distances by 0.004 % here).
    QVERIFY2(std::abs(added->values.at(0) - 200.0) < 0.1, qPrintable(QString::number(added->values.at(0))));
}

void TestGisImport::gpsBoundarySimplifiedAndHull()
{
    const Vec2 o(330'000.0, 4'707'000.0);
    const Ring utm = gpsBoundary(o, true);
    QCOMPARE(int(utm.size()), kGpsCorners);
    QVERIFY(writeWithGdal("ESRI Shapefile", path("gps.shp"), {{"gps", kUtm35North, {{"Recorded", wkt({utm})}}}}));
    const GisImport imported = importGisField(path("gps.shp").toStdString());
    QVERIFY2(imported.ok(), qPrintable(lines(imported.problems)));
    QVERIFY(imported.field->boundary.size() <= 12);
    QVERIFY(validate(*imported.field).empty());
    const Problem *simplified = find(imported.problems, ProblemCode::BoundarySimplified);
    QVERIFY(simplified);
    QCOMPARE(simplified->values.at(0), double(kGpsCorners));
    QCOMPARE(simplified->values.at(1), double(imported.cleaned->simplifiedCorners));
    const Problem *hull = find(imported.problems, ProblemCode::ConvexHullPlanned);
    QVERIFY2(hull, qPrintable(lines(imported.problems)));
    QCOMPARE(hull->severity, Severity::Warning);
    // The hull spans the dent: about its triangle, 20 m × 0.3 m / 2.
    const double dentArea = 0.5 * kGpsDentWidth * kGpsDentDepth;
    QVERIFY2(std::abs(hull->values.at(0) - dentArea) < 1.0, qPrintable(QString::number(hull->values.at(0))));
    QCOMPARE(hull->values.at(0), imported.cleaned->addedArea);
    QVERIFY(hull->values.at(1) > 0.2 && hull->values.at(1) < kDefaultConvexTolerance);
    // The field is the rectangle, near enough: 60 000 m² less the noise along 1 000 m.
    QVERIFY2(std::abs(imported.field->area() - 60'000.0) < 1000.0 * kGpsNoise,
             qPrintable(QString::number(imported.field->area())));
    const QString message = ProblemText::message(*hull);
    QVERIFY2(message.contains(QStringLiteral("convex hull")), qPrintable(message));
}

void TestGisImport::gpsNoiseTolerances()
{
    // Every recorded corner kept: the 3 cm dents are within the tolerance and the hull
    // plans over them; with a tolerance of 1 cm they are the field's, kept and said.
    const Ring ring = gpsBoundary(Vec2(0.0, 0.0), false);
    const Loaded<CleanedBoundary> kept = cleanRecordedBoundary(ring, BoundaryCleanup {0.0, kDefaultConvexTolerance});
    QVERIFY(kept.ok());
    QVERIFY(kept.value->hullPlanned());
    QVERIFY(kept.value->deepestDent <= kGpsNoise && kept.value->deepestDent > 0.02);
    QVERIFY(kept.value->addedArea > 0.0 && kept.value->addedArea < 1000.0 * kGpsNoise);
    const Loaded<CleanedBoundary> strict = cleanRecordedBoundary(ring, BoundaryCleanup {0.0, 0.01});
    QVERIFY(strict.ok());
    QVERIFY(!strict.value->hullPlanned());
    QCOMPARE(strict.value->boundary.size(), ring.size());
    const Problem *dent = find(strict.problems, ProblemCode::DentTooDeep);
    QVERIFY(dent);
    QVERIFY(dent->index > 0 && dent->index < kGpsCorners);
    QVERIFY((ring[std::size_t(dent->index)] - Vec2(dent->values.at(2), dent->values.at(3))).norm() < 1e-9);

    // Simplified by default: the noise goes and only the corners stay, already convex.
    const Loaded<CleanedBoundary> simplified = cleanRecordedBoundary(ring);
    QVERIFY(simplified.ok());
    QCOMPARE(simplified.value->boundary.size(), std::size_t(4));
    QVERIFY(!hasCode(simplified.problems, ProblemCode::ConvexHullPlanned));
}

void TestGisImport::hullKeepsOrientationAndStart()
{
    // Clockwise, starting at the top left, a 0.2 m dent in the bottom side.
    const Ring ring = {{0, 100}, {100, 100}, {100, 0}, {50, 0.2}, {0, 0}};
    const Loaded<CleanedBoundary> cleaned = cleanRecordedBoundary(ring, BoundaryCleanup {0.0, 0.5});
    QVERIFY(cleaned.ok());
    const Ring expected = {{0, 100}, {100, 100}, {100, 0}, {0, 0}};
    QCOMPARE(cleaned.value->boundary, expected);
    QCOMPARE(cleaned.value->deepestDentCorner, 3);
    QVERIFY(std::abs(cleaned.value->addedArea - 10.0) < 1e-9);

    // A start on the dent moves to the nearest hull corner.
    const Ring fromDent = {{40, 0.2}, {0, 0}, {0, 100}, {100, 100}, {100, 0}};
    const Loaded<CleanedBoundary> moved = cleanRecordedBoundary(fromDent, BoundaryCleanup {0.0, 0.5});
    QVERIFY(moved.ok());
    QCOMPARE(moved.value->boundary.front(), Vec2(0, 0));
    QCOMPARE(moved.value->boundary[1], Vec2(0, 100));

    // A boundary crossing itself is not "fixed" by its hull.
    const Loaded<CleanedBoundary> crossing = cleanRecordedBoundary({{0, 0}, {100, 100}, {100, 0}, {0, 100}});
    QVERIFY(!crossing.ok());
    QVERIFY(hasCode(crossing.problems, ProblemCode::FieldSelfIntersection));
}

void TestGisImport::missingAndCorrupt_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QByteArray>("content"); // empty: no file at all
    QTest::addColumn<int>("code");
    QTest::newRow("missing") << "nowhere.shp" << QByteArray() << int(ProblemCode::FileUnreadable);
    QTest::newRow("corrupt Shapefile") << "broken.shp" << QByteArray("not a shapefile at all\n")
                                       << int(ProblemCode::GisUnreadable);
    QTest::newRow("corrupt GeoPackage") << "broken.gpkg" << QByteArray(4096, '\x17') << int(ProblemCode::GisUnreadable);
    QTest::newRow("no polygon") << "points.geojson"
                                << QByteArray(R"({"type":"Feature","properties":{},"geometry":{"type":"Point","coordinates":[25,42]}})")
                                << int(ProblemCode::GisNoPolygon);
}

void TestGisImport::missingAndCorrupt()
{
    QFETCH(QString, file);
    QFETCH(QByteArray, content);
    QFETCH(int, code);
    const QString where = path(file);
    if (!content.isEmpty()) {
        QFile out(where);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(content);
    }
    for (const Problems &problems : {importGisField(where.toStdString()).problems, listGisFile(where.toStdString()).problems}) {
        if (code == int(ProblemCode::GisNoPolygon) && problems.empty())
            continue; // listing a file without polygons is no error
        const Problem *problem = find(problems, ProblemCode(code));
        QVERIFY2(problem, qPrintable(lines(problems)));
        QVERIFY(problem->isError());
        QVERIFY2(ProblemText::line(*problem).contains(file), qPrintable(ProblemText::line(*problem)));
    }
}

void TestGisImport::openFileMakesProject()
{
    QVERIFY(writeWithGdal("KML", path("open.kml"), {{"fields", 4326, {{"Pentagon", wkt({pentagonLongitudeLatitude()})}}}}));
    const Loaded<Project> project = openFile(path("open.kml").toStdString());
    QVERIFY2(project.ok(), qPrintable(lines(project.problems)));
    QCOMPARE(project.value->name, std::string("Pentagon"));
    QVERIFY(std::abs(project.value->field.area() - m_area) / m_area < kAreaTolerance);
    QVERIFY(project.value->field.geo.has_value());
}

// The pentagon scaled by `scale` about `centre` (longitude, latitude), clockwise: a hole.
Ring scaledHole(const Vec2 &centre, double scale)
{
    Ring hole;
    for (const Vec2 &p : pentagonLongitudeLatitude())
        hole.insert(hole.begin(), centre + scale * (p - centre));
    return hole;
}

void TestGisImport::holesBecomeObstacles_data()
{
    QTest::addColumn<QString>("driver");
    QTest::addColumn<QString>("file");
    QTest::newRow("GeoJSON") << "GeoJSON" << "holes.geojson";
    QTest::newRow("GeoPackage") << "GPKG" << "holes.gpkg";
    QTest::newRow("Shapefile") << "ESRI Shapefile" << "holes.shp";
    QTest::newRow("KML") << "KML" << "holes.kml";
}

void TestGisImport::holesBecomeObstacles()
{
    // Two ponds, 0.2 and 0.1 of the pentagon's size (4 % and 1 % of its area), in file order.
    QFETCH(QString, driver);
    QFETCH(QString, file);
    const Ring outer = pentagonLongitudeLatitude();
    const Ring big = scaledHole({25.0020, 42.5025}, 0.2);
    const Ring small = scaledHole({25.0035, 42.5010}, 0.1);
    QVERIFY(writeWithGdal(driver.toUtf8().constData(), path(file), {{"fields", 4326, {{"Ponds", wkt({outer, big, small})}}}}));
    const QString plainFile = QStringLiteral("plain-") + file;
    QVERIFY(writeWithGdal(driver.toUtf8().constData(), path(plainFile), {{"fields", 4326, {{"Ponds", wkt({outer})}}}}));

    // As before unless asked: refused with the reason.
    const GisImport refused = importGisField(path(file).toStdString());
    QVERIFY(!refused.ok());
    QVERIFY(hasCode(refused.problems, ProblemCode::GisPolygonHoles));

    GisChoice choice;
    choice.holesAsObstacles = true;
    const GisImport imported = importGisField(path(file).toStdString(), choice);
    QVERIFY2(imported.ok(), qPrintable(lines(imported.problems)));
    QVERIFY2(!hasErrors(imported.problems), qPrintable(lines(imported.problems)));
    const Field &field = *imported.field;
    QCOMPARE(field.obstacles.size(), std::size_t(2));
    QCOMPARE(imported.feature->holes, 2);
    // The boundary on the same plane as without the holes, corner for corner.
    const GisImport plain = importGisField(path(plainFile).toStdString(), choice);
    QVERIFY(plain.ok());
    QVERIFY(plain.field->obstacles.empty());
    QCOMPARE(field.boundary, plain.field->boundary);
    QCOMPARE(field.geo, plain.field->geo);
    // Each hole its corners as written, with their areas on that plane.
    const double expected[] = {0.2 * 0.2, 0.1 * 0.1};
    for (std::size_t i = 0; i < 2; ++i) {
        const Obstacle &obstacle = field.obstacles[i];
        QCOMPARE(obstacle.ring.size(), std::size_t(5));
        QCOMPARE(obstacle.margin, 0.0);
        Field hole;
        hole.boundary = obstacle.ring;
        QVERIFY2(std::abs(hole.area() / m_area - expected[i]) < kAreaTolerance,
                 qPrintable(QStringLiteral("hole %1: %2 of the field").arg(i).arg(hole.area() / m_area)));
    }
    // Back on the Earth, every corner one of the small pond's; a Shapefile may turn its rings round.
    const auto back = projectToWgs84(field.obstacles[1].ring, *field.geo);
    QVERIFY(back.ok());
    for (const Vec2 &p : *back.value)
        QVERIFY(std::any_of(small.begin(), small.end(), [&](const Vec2 &q) { return (p - q).norm() < 1e-7; }));
    if (driver != QLatin1String("ESRI Shapefile"))
        QVERIFY((back.value->front() - small.front()).norm() < 1e-7);
    QVERIFY(std::abs(field.netArea() - field.area() * (1.0 - 0.04 - 0.01)) < kAreaTolerance * m_area);
    QVERIFY(validate(field).empty());
}

void TestGisImport::badHolesRefused_data()
{
    QTest::addColumn<QString>("wkt");
    QTest::addColumn<int>("code");
    QTest::addColumn<int>("index");
    const Ring outer = pentagonLongitudeLatitude();
    Ring other = outer;
    for (Vec2 &p : other)
        p += Vec2(0.02, 0.0);
    // A hole whose corners reach out past the boundary's east side.
    const Ring outside = {{25.0030, 42.5010}, {25.0030, 42.5020}, {25.0070, 42.5020}};
    QTest::newRow("hole past the boundary") << QString::fromStdString(wkt({outer, outside}))
                                            << int(ProblemCode::ObstacleOutsideField) << 0;
    // Two holes over each other.
    QTest::newRow("holes overlap") << QString::fromStdString(
        wkt({outer, scaledHole({25.0020, 42.5025}, 0.2), scaledHole({25.0021, 42.5025}, 0.2)}))
                                   << int(ProblemCode::ObstaclesOverlap) << 0;
    // Several parts without a part chosen are refused (test_gis_parts chooses them).
    QTest::newRow("multipolygon") << QString::fromStdString(multiWkt({outer, other}))
                                  << int(ProblemCode::GisMultiPolygon) << -1;
}

void TestGisImport::badHolesRefused()
{
    QFETCH(QString, wkt);
    QFETCH(int, code);
    QFETCH(int, index);
    const QString file = path(QStringLiteral("bad-hole-%1.gpkg").arg(QTest::currentDataTag()).replace(' ', '-'));
    QVERIFY(writeWithGdal("GPKG", file, {{"shapes", 4326, {{"odd", wkt.toStdString()}}}}));
    GisChoice choice;
    choice.holesAsObstacles = true;
    const GisImport imported = importGisField(file.toStdString(), choice);
    QVERIFY(!imported.ok());
    const Problem *refused = find(imported.problems, ProblemCode(code));
    QVERIFY2(refused, qPrintable(lines(imported.problems)));
    QVERIFY(refused->isError());
    QCOMPARE(refused->index, index);
    QCOMPARE(refused->file, file.toStdString());
    QVERIFY(!ProblemText::message(*refused).contains(QStringLiteral("Unknown")));
}

QTEST_GUILESS_MAIN(TestGisImport)
#include "test_gis_import.moc"
