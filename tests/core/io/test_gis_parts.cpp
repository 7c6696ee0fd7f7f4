// SPDX-License-Identifier: GPL-3.0-or-later
// Multipolygons as a user meets them: a feature of two parcels is listed part by part with
// each part's area; each part chosen imports as a field of its own size (through GDAL, as
// GeoJSON and as a GeoPackage GDAL made of it, and through Furrow's GeoJSON reader); no part
// chosen is refused naming the count of parts, a part the feature lacks naming the count.
// The areas are checked against the rings' areas on the WGS 84 ellipsoid, computed here.
#include "io/field_import.h"
#include "io/gdal_support.h"
#include "io/gis_import.h"
#include "text/problem_text.h"

#include <QTest>

#include <QTemporaryDir>

#include <gdal_utils.h>

#include <cmath>
#include <numbers>

using namespace furrow;

namespace {

const std::string kTwoParts = FURROW_FIXTURES_DIR "/gis/two_part_field.geojson";
constexpr int kParts = 2;
constexpr double kAreaTolerance = 0.005; // relative: 0.5 %
constexpr double kSemiMajorAxis = 6'378'137.0;           // [m] WGS 84
constexpr double kFlattening = 1.0 / 298.257223563;      // WGS 84

using Ring = std::vector<Vec2>;

// The fixture's parts as written in it (longitude, latitude), without the closing corner.
const std::vector<Ring> &partsLonLat()
{
    static const std::vector<Ring> parts = {
        {{5.0000, 52.0000}, {5.0022, 52.0000}, {5.0022, 52.0009}, {5.0000, 52.0009}},
        {{5.0040, 52.0000}, {5.0068, 52.0000}, {5.0068, 52.0010}, {5.0054, 52.0013}, {5.0040, 52.0010}},
    };
    return parts;
}

// The area of a ring of a few hundred metres on the ellipsoid: degrees become metres by the
// radii of curvature in the meridian and the prime vertical at the ring's mean latitude
// (any geodesy text; the error is far below 0.01 % at this size). [m2]
double ellipsoidArea(const Ring &ring)
{
    double meanLatitude = 0.0;
    for (const Vec2 &p : ring)
        meanLatitude += p.y() / double(ring.size());
    const double phi = meanLatitude * std::numbers::pi / 180.0;
    const double e2 = kFlattening * (2.0 - kFlattening);
    const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
    const double meridian = kSemiMajorAxis * (1.0 - e2) / (w * w * w); // [m/rad]
    const double primeVertical = kSemiMajorAxis / w;                    // [m/rad]
    const double toRadians = std::numbers::pi / 180.0;
    double twice = 0.0;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const Vec2 &a = ring[i];
        const Vec2 &b = ring[(i + 1) % ring.size()];
        const double ax = a.x() * toRadians * primeVertical * std::cos(phi);
        const double ay = a.y() * toRadians * meridian;
        const double bx = b.x() * toRadians * primeVertical * std::cos(phi);
        const double by = b.y() * toRadians * meridian;
        twice += ax * by - bx * ay;
    }
    return std::abs(0.5 * twice);
}

bool near(double value, double expected) { return std::abs(value - expected) <= kAreaTolerance * expected; }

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

} // namespace

class TestGisParts : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void listsEachPart();
    void partImported_data();
    void partImported();
    void noPartRefusedWithCount_data();
    void noPartRefusedWithCount();
    void partOutOfRange_data();
    void partOutOfRange();
    void polygonIsItsOwnPart();

private:
    QTemporaryDir m_dir;
    std::string m_gpkg;
};

void TestGisParts::initTestCase()
{
    QVERIFY(m_dir.isValid());
    // The parcels are small, as the fixture says: 1 to 3 ha each.
    for (const Ring &part : partsLonLat())
        QVERIFY(ellipsoidArea(part) > 10'000.0 && ellipsoidArea(part) < 30'000.0);
    // The same feature as GDAL writes it into a GeoPackage.
    gdal::ensureRegistered();
    m_gpkg = m_dir.filePath(QStringLiteral("two_parts.gpkg")).toStdString();
    GDALDatasetH source = GDALOpenEx(kTwoParts.c_str(), GDAL_OF_VECTOR, nullptr, nullptr, nullptr);
    QVERIFY(source != nullptr);
    char *arguments[] = {const_cast<char *>("-f"), const_cast<char *>("GPKG"), nullptr};
    GDALVectorTranslateOptions *options = GDALVectorTranslateOptionsNew(arguments, nullptr);
    int failed = 0;
    GDALDatasetH written = GDALVectorTranslate(m_gpkg.c_str(), nullptr, 1, &source, options, &failed);
    GDALVectorTranslateOptionsFree(options);
    GDALClose(source);
    QVERIFY(written != nullptr && failed == 0);
    GDALClose(written);
}

void TestGisParts::listsEachPart()
{
    const Loaded<GisContents> listed = listGisFile(kTwoParts);
    QVERIFY2(listed.ok(), qPrintable(lines(listed.problems)));
    QCOMPARE(listed.value->polygonCount(), std::size_t(1)); // one feature, two parts
    const GisFeature &feature = listed.value->layers.at(0).polygons.at(0);
    QCOMPARE(feature.parts, kParts);
    QCOMPARE(feature.name, std::string("Polder plots"));
    QCOMPARE(feature.partList.size(), std::size_t(kParts));
    for (int k = 0; k < kParts; ++k) {
        const GisPart &part = feature.partList[std::size_t(k)];
        const Ring &ring = partsLonLat()[std::size_t(k)];
        QCOMPARE(part.partIndex, k);
        QCOMPARE(part.corners, ring.size());
        QCOMPARE(part.holes, 0);
        QVERIFY(part.area.has_value());
        QVERIFY2(near(*part.area, ellipsoidArea(ring)),
                 qPrintable(QStringLiteral("part %1: %2 m2, expected %3").arg(k + 1).arg(*part.area).arg(ellipsoidArea(ring))));
    }
    QVERIFY(near(*feature.area, ellipsoidArea(partsLonLat()[0]) + ellipsoidArea(partsLonLat()[1])));
}

void TestGisParts::partImported_data()
{
    QTest::addColumn<QString>("reader");
    QTest::addColumn<int>("part");
    for (const char *reader : {"gdal-geojson", "gdal-gpkg", "geojson-reader"})
        for (int k = 0; k < kParts; ++k)
            QTest::addRow("%s part %d", reader, k + 1) << QString::fromLatin1(reader) << k;
}

void TestGisParts::partImported()
{
    QFETCH(QString, reader);
    QFETCH(int, part);
    std::optional<Field> field;
    Problems problems;
    if (reader == QLatin1String("geojson-reader")) {
        FieldFileChoice choice;
        choice.part = part;
        Loaded<Field> loaded = loadField(kTwoParts, choice);
        field = loaded.value;
        problems = loaded.problems;
    } else {
        GisChoice choice;
        choice.part = part;
        const GisImport imported = importGisField(reader == QLatin1String("gdal-gpkg") ? m_gpkg : kTwoParts, choice);
        field = imported.field;
        problems = imported.problems;
        QCOMPARE(imported.part, std::optional<int>(part));
    }
    QVERIFY2(field.has_value(), qPrintable(lines(problems)));
    const Ring &ring = partsLonLat()[std::size_t(part)];
    QCOMPARE(field->boundary.size(), ring.size());
    QVERIFY2(near(field->area(), ellipsoidArea(ring)),
             qPrintable(QStringLiteral("%1 m2, expected %2").arg(field->area()).arg(ellipsoidArea(ring))));
    QCOMPARE(field->name, std::string("Polder plots"));
    QVERIFY(field->geo.has_value());
}

void TestGisParts::noPartRefusedWithCount_data()
{
    QTest::addColumn<QString>("reader");
    QTest::newRow("gdal") << "gdal";
    QTest::newRow("geojson-reader") << "geojson-reader";
}

void TestGisParts::noPartRefusedWithCount()
{
    QFETCH(QString, reader);
    const bool gdal = reader == QLatin1String("gdal");
    const Problems problems = gdal ? importGisField(kTwoParts).problems : loadField(kTwoParts).problems;
    const Problem *refused = find(problems, gdal ? ProblemCode::GisMultiPolygon : ProblemCode::GeoJsonMultiPolygon);
    QVERIFY2(refused, qPrintable(lines(problems)));
    QVERIFY(refused->isError());
    QCOMPARE(refused->values.at(0), double(kParts));
    QCOMPARE(refused->file, kTwoParts);
    if (!gdal) // Furrow's reader places it at the second part in the file
        QCOMPARE(refused->line, 11);
    const QString message = ProblemText::message(*refused);
    QVERIFY2(message.contains(QStringLiteral("2 separate parts")) && message.contains(QStringLiteral("(1 to 2)")),
             qPrintable(message));
}

void TestGisParts::partOutOfRange_data()
{
    QTest::addColumn<QString>("reader");
    QTest::addColumn<int>("part");
    for (const char *reader : {"gdal", "geojson-reader"}) {
        QTest::addRow("%s part 3", reader) << QString::fromLatin1(reader) << 2;
        QTest::addRow("%s part 0", reader) << QString::fromLatin1(reader) << -1;
    }
}

void TestGisParts::partOutOfRange()
{
    QFETCH(QString, reader);
    QFETCH(int, part);
    Problems problems;
    bool ok = true;
    if (reader == QLatin1String("gdal")) {
        GisChoice choice;
        choice.part = part;
        const GisImport imported = importGisField(kTwoParts, choice);
        problems = imported.problems;
        ok = imported.ok();
    } else {
        FieldFileChoice choice;
        choice.part = part;
        const Loaded<Field> loaded = loadField(kTwoParts, choice);
        problems = loaded.problems;
        ok = loaded.ok();
    }
    QVERIFY(!ok);
    const Problem *missing = find(problems, ProblemCode::MultiPolygonPartNotFound);
    QVERIFY2(missing, qPrintable(lines(problems)));
    QVERIFY(missing->isError());
    QCOMPARE(missing->index, part);
    QCOMPARE(missing->values.at(0), double(kParts));
    QCOMPARE(missing->file, kTwoParts);
    const QString message = ProblemText::message(*missing);
    QVERIFY2(message.contains(QStringLiteral("part %1").arg(part + 1)) && message.contains(QStringLiteral("2 parts")),
             qPrintable(message));
}

void TestGisParts::polygonIsItsOwnPart()
{
    // A file of polygons: part 1 is the polygon itself, part 2 is not there.
    const std::string twoFields = FURROW_FIXTURES_DIR "/gis/two_fields.geojson";
    GisChoice choice;
    choice.featureIndex = 1;
    choice.part = 0;
    const GisImport first = importGisField(twoFields, choice);
    QVERIFY2(first.ok(), qPrintable(lines(first.problems)));
    const GisImport whole = importGisField(twoFields, GisChoice {"", 1});
    QVERIFY(whole.ok());
    QCOMPARE(first.field->area(), whole.field->area());
    choice.part = 1;
    const GisImport second = importGisField(twoFields, choice);
    QVERIFY(!second.ok());
    const Problem *missing = find(second.problems, ProblemCode::MultiPolygonPartNotFound);
    QVERIFY2(missing, qPrintable(lines(second.problems)));
    QCOMPARE(missing->values.at(0), 1.0);
}

QTEST_GUILESS_MAIN(TestGisParts)
#include "test_gis_parts.moc"
