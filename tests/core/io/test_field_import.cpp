// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/field_import.h"

#include "io/projection.h"
#include "io/reading.h"

#include <QTest>

#include <charconv>
#include <cmath>
#include <numbers>

using namespace furrow;

namespace {

const QString kFixtures = QStringLiteral(FURROW_FIXTURES_DIR);

std::vector<Vec2> hexagon() { return shiehHexagonField().boundary; }

// A number as it would be written to a file: C locale, shortest text that reads back exactly.
std::string text(double value)
{
    char buffer[32];
    const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
    return std::string(buffer, end);
}

// A regular polygon's corners, counter-clockwise: centre, radii [m or deg] and count.
std::vector<Vec2> circle(Vec2 centre, double radiusX, double radiusY, int corners)
{
    std::vector<Vec2> points;
    points.reserve(std::size_t(corners));
    for (int i = 0; i < corners; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / corners; // [rad]
        points.emplace_back(centre.x() + radiusX * std::cos(angle), centre.y() + radiusY * std::sin(angle));
    }
    return points;
}

std::string csvOf(const std::vector<Vec2> &points)
{
    std::string csv;
    for (const Vec2 &p : points)
        csv += text(p.x()) + "," + text(p.y()) + "\n";
    return csv;
}

// A GPS trace at 10 Hz for 5.5 hours (issue 10).
constexpr int kBigCorners = 200'000;

QVector<double> flat(const std::vector<Vec2> &points)
{
    QVector<double> out;
    for (const Vec2 &p : points)
        out << p.x() << p.y();
    return out;
}

} // namespace

class TestFieldImport : public QObject {
    Q_OBJECT

private slots:
    void csvVariants_data();
    void csvVariants();
    void csvFixtures_data();
    void csvFixtures();
    void csvErrorsNameLineAndColumn();
    void csvReadingStopsAfterManyProblems();
    void csvRefusesTooManyCorners();
    void csvLoadsABigTrace();
    void geoJsonLoadsABigTrace();
    void geoJsonKinds_data();
    void geoJsonKinds();
    void geoJsonHexagonKeepsItsShape();
    void geoJsonAcrossTheAntimeridian();
    void geoJsonHolesRefusedUnlessAsked();
    void geoJsonHolesAsObstacles();
    void geoJsonHoleProblemsPlacedInTheFile();
    void openFileMakesAProjectOfAField();
    void openFileRefusesUnknownTypes();
};

void TestFieldImport::csvVariants_data()
{
    QTest::addColumn<QByteArray>("csv");
    QTest::addColumn<QVector<double>>("expected");
    const QVector<double> square {0, 0, 100, 0, 100, 100, 0, 100};
    QTest::newRow("plain") << QByteArray("0,0\n100,0\n100,100\n0,100\n") << square;
    QTest::newRow("header") << QByteArray("x,y\n0,0\n100,0\n100,100\n0,100") << square;
    QTest::newRow("header with units") << QByteArray("X [m], Y [m]\n0,0\n100,0\n100,100\n0,100") << square;
    QTest::newRow("semicolons") << QByteArray("0;0\n100;0\n100;100\n0;100\n") << square;
    QTest::newRow("decimal comma") << QByteArray("x;y\n0,25;0\n100;0,5\n100;100\n0;100\n")
                                   << QVector<double> {0.25, 0, 100, 0.5, 100, 100, 0, 100};
    QTest::newRow("tabs") << QByteArray("0\t0\n100\t0\n100\t100\n0\t100\n") << square;
    QTest::newRow("white space and blank lines") << QByteArray("\n  0 , 0 \n\n\t100,0\n100,  100\n   \n0,100\n\n") << square;
    QTest::newRow("CRLF") << QByteArray("x,y\r\n0,0\r\n100,0\r\n100,100\r\n0,100\r\n") << square;
    QTest::newRow("old Mac line ends") << QByteArray("0,0\r100,0\r100,100\r0,100\r") << square;
    QTest::newRow("byte order mark") << QByteArray("\xEF\xBB\xBFx,y\n0,0\n100,0\n100,100\n0,100\n") << square;
    QTest::newRow("quoted numbers") << QByteArray("\"x\",\"y\"\n\"0\",\"0\"\n100,0\n100,100\n0,100\n") << square;
    QTest::newRow("closing corner dropped") << QByteArray("0,0\n100,0\n100,100\n0,100\n0,0\n") << square;
    QTest::newRow("signs and exponents") << QByteArray("-1e2,+0\n0,-100\n1E2,0\n0,100\n")
                                         << QVector<double> {-100, 0, 0, -100, 100, 0, 0, 100};
}

void TestFieldImport::csvVariants()
{
    QFETCH(QByteArray, csv);
    QFETCH(QVector<double>, expected);
    const Loaded<Field> loaded = fieldFromCsv(csv.toStdString(), "/data/square.csv");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(flat(loaded.value->boundary), expected);
    QCOMPARE(loaded.value->name, std::string("square"));
    QVERIFY(!loaded.value->geo);
}

void TestFieldImport::csvFixtures_data()
{
    QTest::addColumn<QString>("file");
    QTest::newRow("hexagon.csv") << "good/hexagon.csv";
    QTest::newRow("semicolons, decimal commas, CRLF, BOM") << "good/hexagon-semicolon-decimal-comma.csv";
}

void TestFieldImport::csvFixtures()
{
    QFETCH(QString, file);
    const Loaded<Field> loaded = loadField((kFixtures + '/' + file).toStdString());
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(flat(loaded.value->boundary), flat(hexagon()));
    QCOMPARE(loaded.value->area(), 12'750.0); // shoelace formula over Table 1's corners
}

void TestFieldImport::csvErrorsNameLineAndColumn()
{
    // Several errors in one file, each with its place; "é" counts as one column.
    const Loaded<Field> loaded = fieldFromCsv("x,y\n0,0\né,1\n2,3,4\n5,x5\n", "f.csv");
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(3));
    const Problem &a = loaded.problems[0];
    QCOMPARE(a.code, ProblemCode::CsvBadNumber);
    QCOMPARE(a.detail, std::string("é"));
    QCOMPARE(std::pair(a.line, a.column), std::pair(3, 1));
    const Problem &b = loaded.problems[1];
    QCOMPARE(b.code, ProblemCode::CsvWrongColumnCount);
    QCOMPARE(b.values, std::vector<double> {3});
    QCOMPARE(std::pair(b.line, b.column), std::pair(4, 5));
    const Problem &c = loaded.problems[2];
    QCOMPARE(c.code, ProblemCode::CsvBadNumber);
    QCOMPARE(c.detail, std::string("x5"));
    QCOMPARE(std::pair(c.line, c.column), std::pair(5, 3));
    QCOMPARE(c.file, std::string("f.csv"));
    const Loaded<Field> unicode = fieldFromCsv("0,0\n1,1\nééé,ab\n", "f.csv");
    QCOMPARE(unicode.problems.at(1).column, 5);
}

void TestFieldImport::csvReadingStopsAfterManyProblems()
{
    std::string garbage = "a,b\n";
    for (int i = 0; i < 100'000; ++i)
        garbage += "zz,1\n";
    const Loaded<Field> loaded = fieldFromCsv(garbage, "g.csv");
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(101));
    QCOMPARE(loaded.problems.back().code, ProblemCode::TooManyProblems);
    QCOMPARE(loaded.problems.back().values, std::vector<double> {100});
    QCOMPARE(loaded.problems[99].line, 101);
}

void TestFieldImport::csvRefusesTooManyCorners()
{
    const int limit = int(kMaximumFieldVertices);
    QVERIFY(limit >= kBigCorners);
    std::string many = csvOf(circle(Vec2(0.0, 0.0), 10'000.0, 10'000.0, limit + 1));
    const Loaded<Field> loaded = fieldFromCsv(many, "many.csv");
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(1));
    QCOMPARE(loaded.problems[0].code, ProblemCode::TooManyVertices);
    QCOMPARE(loaded.problems[0].line, limit + 1);
    QCOMPARE(loaded.problems[0].values, (std::vector<double> {double(limit + 1), double(limit)}));
    // The limit itself is fine (and validated).
    many.erase(many.rfind('\n', many.size() - 2) + 1);
    const Loaded<Field> atLimit = fieldFromCsv(many, "many.csv");
    QVERIFY(atLimit.ok());
    QCOMPARE(atLimit.value->boundary.size(), std::size_t(limit));
}

void TestFieldImport::csvLoadsABigTrace()
{
    const std::vector<Vec2> points = circle(Vec2(500'000.0, 4'700'000.0), 5'000.0, 5'000.0, kBigCorners);
    const Loaded<Field> loaded = fieldFromCsv(csvOf(points), "trace.csv");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(loaded.value->boundary.size(), std::size_t(kBigCorners));
    QCOMPARE(loaded.value->boundary[123'456], points[123'456]); // read back exactly

    // One crossing in the trace is named by its two edges and their lines in the file.
    std::vector<Vec2> crossed = points;
    std::swap(crossed[1000], crossed[1001]);
    const Loaded<Field> bad = fieldFromCsv(csvOf(crossed), "trace.csv");
    QVERIFY(!bad.ok());
    QCOMPARE(bad.problems.size(), std::size_t(1));
    QCOMPARE(bad.problems[0].code, ProblemCode::FieldSelfIntersection);
    QCOMPARE(std::pair(bad.problems[0].index, bad.problems[0].otherIndex), std::pair(999, 1001));
    QCOMPARE(bad.problems[0].line, 1000); // corner 999 is on line 1000
}

void TestFieldImport::geoJsonLoadsABigTrace()
{
    // About 2.2 km across near Yambol: 0.02° of latitude, the same distance in longitude.
    const double latitude = 42.5; // [deg]
    const double radius = 0.02;   // [deg] of latitude
    const std::vector<Vec2> lonLat = circle(Vec2(26.5, latitude), radius / std::cos(latitude * std::numbers::pi / 180.0), radius, kBigCorners);
    std::string geojson = R"({"type": "Polygon", "coordinates": [[)";
    for (const Vec2 &p : lonLat)
        geojson += "[" + text(p.x()) + ", " + text(p.y()) + "], ";
    geojson += "[" + text(lonLat.front().x()) + ", " + text(lonLat.front().y()) + "]]]}";
    const Loaded<Field> loaded = fieldFromGeoJson(geojson, "trace.geojson");
    QVERIFY(loaded.ok());
    QVERIFY2(loaded.problems.empty(), loaded.problems.empty() ? "" : qPrintable(QString::number(int(loaded.problems[0].code))));
    QCOMPARE(loaded.value->boundary.size(), std::size_t(kBigCorners)); // the closing corner dropped
    // The widest is east-west: 0.001° of longitude along 42.5° N is 82.199 m (N cos φ, as in
    // geoJsonKinds), and the east-west radius is 0.02° / cos 42.5° of longitude.
    const double acrossEastWest = 2.0 * 82.199 * (radius / std::cos(latitude * std::numbers::pi / 180.0)) / 0.001; // [m]
    QVERIFY2(std::abs(loaded.value->extent() - acrossEastWest) < 1.0, qPrintable(QString::number(loaded.value->extent())));
}

void TestFieldImport::geoJsonKinds_data()
{
    QTest::addColumn<QByteArray>("geojson");
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("corners");
    const QByteArray ring = "[[[26.5, 42.5], [26.501, 42.5], [26.501, 42.501], [26.5, 42.501], [26.5, 42.5]]]";
    QTest::newRow("Polygon") << "{\"type\": \"Polygon\", \"coordinates\": " + ring + "}" << "plot" << 4;
    QTest::newRow("unclosed ring") << QByteArray("{\"type\": \"Polygon\", \"coordinates\": [[[26.5, 42.5], [26.501, 42.5], [26.501, 42.501]]]}")
                                   << "plot" << 3;
    QTest::newRow("with altitude") << QByteArray("{\"type\": \"Polygon\", \"coordinates\": [[[26.5, 42.5, 150], [26.501, 42.5, 151.5], [26.501, 42.501, 149]]]}")
                                   << "plot" << 3;
    QTest::newRow("Feature with a name") << "{\"type\": \"Feature\", \"properties\": {\"name\": \"North\"}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + ring + "}}"
                                         << "North" << 4;
    QTest::newRow("Feature without properties") << "{\"type\": \"Feature\", \"properties\": null, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + ring + "}}"
                                                << "plot" << 4;
    QTest::newRow("FeatureCollection skipping points") << "{\"type\": \"FeatureCollection\", \"features\": [{\"type\": \"Feature\", \"geometry\": {\"type\": \"Point\", \"coordinates\": [26.5, 42.5]}, \"properties\": {}},"
                                                          " {\"type\": \"Feature\", \"geometry\": null, \"properties\": {}},"
                                                          " {\"type\": \"Feature\", \"properties\": {\"name\": \"South\"}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": " + ring + "}}]}"
                                                       << "South" << 4;
    QTest::newRow("MultiPolygon of one") << "{\"type\": \"MultiPolygon\", \"coordinates\": [" + ring + "]}" << "plot" << 4;
    QTest::newRow("GeometryCollection") << "{\"type\": \"GeometryCollection\", \"geometries\": [{\"type\": \"Polygon\", \"coordinates\": " + ring + "}]}" << "plot" << 4;
}

void TestFieldImport::geoJsonKinds()
{
    QFETCH(QByteArray, geojson);
    QFETCH(QString, name);
    QFETCH(int, corners);
    const Loaded<Field> loaded = fieldFromGeoJson(geojson.toStdString(), "dir/plot.geojson");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(QString::fromStdString(loaded.value->name), name);
    QCOMPARE(int(loaded.value->boundary.size()), corners);
    QVERIFY(loaded.value->geo);
    // WGS 84 radii of curvature: 0.001° of longitude along 42.5° N is N cos φ · 0.001 rad/°
    // = 82.199 m; 0.001° of latitude from 42.5° N is M · 0.001 rad/° = 111.083 m.
    const std::vector<Vec2> &b = loaded.value->boundary;
    QVERIFY(std::abs((b[1] - b[0]).norm() - 82.199) < 0.01);
    QVERIFY(std::abs((b[2] - b[1]).norm() - 111.083) < 0.01);
}

void TestFieldImport::geoJsonHexagonKeepsItsShape()
{
    // The fixture is Shieh's hexagon laid near Yambol: its sides and area come back in metres.
    const std::pair<const char *, const char *> files[] = {{"good/hexagon-yambol.geojson", "Shieh 1993 hexagon near Yambol"},
                                                           {"good/hexagon-polygon.json", "hexagon-polygon"}};
    for (const auto &[file, name] : files) {
        const Loaded<Field> loaded = loadField((kFixtures + '/' + file).toStdString());
        QVERIFY2(loaded.ok(), file);
        QVERIFY(loaded.problems.empty());
        const std::vector<Vec2> &b = loaded.value->boundary;
        const std::vector<Vec2> h = hexagon();
        QCOMPARE(b.size(), h.size());
        for (std::size_t i = 0; i < h.size(); ++i) {
            const double side = (h[(i + 1) % h.size()] - h[i]).norm();
            const double got = (b[(i + 1) % b.size()] - b[i]).norm();
            QVERIFY2(std::abs(got - side) < 0.05, qPrintable(QStringLiteral("side %1: %2 m, expected %3 m").arg(i).arg(got).arg(side)));
        }
        QVERIFY(std::abs(loaded.value->area() - 12'750.0) < 5.0);
        QCOMPARE(loaded.value->orientation(), Orientation::CounterClockwise);
        QCOMPARE(loaded.value->name, std::string(name));
    }
}

void TestFieldImport::geoJsonAcrossTheAntimeridian()
{
    const Loaded<Field> loaded = fieldFromGeoJson(
        R"({"type": "Polygon", "coordinates": [[[179.9995, -16.5], [-179.9995, -16.5], [-179.9995, -16.499], [179.9995, -16.499]]]})",
        "fiji.geojson");
    QVERIFY(loaded.ok());
    const std::vector<Vec2> &b = loaded.value->boundary;
    // 0.001° of longitude along 16.5° S is N cos φ · 0.001 rad/° = 106.764 m, not 40 000 km
    // the other way round.
    QVERIFY(std::abs((b[1] - b[0]).norm() - 106.764) < 0.01);
    QVERIFY(std::abs(std::abs(loaded.value->geo->originLongitude) - 180.0) < 1e-9);
}

// A 0.004° x 0.003° field near 42.5° N with a 0.001° square hole (issue 11).
const std::string kHoled = R"({"type": "Polygon", "coordinates": [
  [[25.01, 42.5], [25.014, 42.5], [25.014, 42.503], [25.01, 42.503], [25.01, 42.5]],
  [[25.011, 42.501], [25.011, 42.502], [25.012, 42.502], [25.012, 42.501], [25.011, 42.501]]]})";

void TestFieldImport::geoJsonHolesRefusedUnlessAsked()
{
    const Loaded<Field> refused = fieldFromGeoJson(kHoled, "holed.geojson");
    QVERIFY(!refused.ok());
    QCOMPARE(refused.problems.at(0).code, ProblemCode::GeoJsonHoles);
    QCOMPARE(refused.problems.at(0).jsonPath, std::string("/coordinates/1"));
    const Loaded<Field> fixture = loadField((kFixtures + "/gis/holed_field.geojson").toStdString());
    QVERIFY(!fixture.ok());
    QCOMPARE(fixture.problems.at(0).code, ProblemCode::GeoJsonHoles);
}

void TestFieldImport::geoJsonHolesAsObstacles()
{
    FieldFileChoice choice;
    choice.holesAsObstacles = true;
    const Loaded<Field> loaded = fieldFromGeoJson(kHoled, "holed.geojson", choice);
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    const Field &field = *loaded.value;
    QCOMPARE(field.boundary.size(), std::size_t(4));
    QCOMPARE(field.obstacles.size(), std::size_t(1));
    const Obstacle &hole = field.obstacles.front();
    QCOMPARE(hole.ring.size(), std::size_t(4)); // the closing corner dropped
    QCOMPARE(hole.margin, 0.0);
    QVERIFY(hole.name.empty());
    // On the boundary's plane: 0.001° of longitude at 42.501° N is about 82.2 m, of latitude
    // about 111.1 m (as geoJsonKinds measures), and it lies 0.001° in from the corner.
    QVERIFY(std::abs((hole.ring[1] - hole.ring[0]).norm() - 111.08) < 0.05);
    QVERIFY(std::abs((hole.ring[3] - hole.ring[0]).norm() - 82.20) < 0.05);
    QVERIFY(std::abs((hole.ring[0] - field.boundary[0]).x() - 82.20) < 0.05);
    QVERIFY(validate(field).empty());
    QVERIFY(field.netArea() < field.area() - 9000.0);
    // The same through loadField and openFile, for the fixture the GIS import reads too.
    const Loaded<Project> opened = openFile((kFixtures + "/gis/holed_field.geojson").toStdString(), choice);
    QVERIFY(opened.ok());
    QCOMPARE(opened.value->field.obstacles.size(), std::size_t(1));
    QCOMPARE(opened.value->field.name, std::string("Field with a pond"));
}

void TestFieldImport::geoJsonHoleProblemsPlacedInTheFile()
{
    // The second hole's third corner lies outside the field: the problem names that corner
    // of that ring in the file.
    const std::string text = R"({"type": "Polygon", "coordinates": [
  [[25.01, 42.5], [25.014, 42.5], [25.014, 42.503], [25.01, 42.503]],
  [[25.011, 42.501], [25.011, 42.502], [25.012, 42.502], [25.012, 42.501]],
  [[25.0125, 42.501], [25.0135, 42.501],
   [25.0135, 42.504], [25.0125, 42.502]]]})";
    FieldFileChoice choice;
    choice.holesAsObstacles = true;
    const Loaded<Field> loaded = fieldFromGeoJson(text, "outside.geojson", choice);
    QVERIFY(!loaded.ok());
    const Problem *outside = nullptr;
    for (const Problem &p : loaded.problems)
        if (p.code == ProblemCode::ObstacleOutsideField)
            outside = &p;
    QVERIFY(outside);
    QCOMPARE(outside->index, 1);
    if (outside->otherIndex >= 0) {
        QCOMPARE(outside->otherIndex, 2);
        QCOMPARE(outside->jsonPath, std::string("/coordinates/2/2"));
        QCOMPARE(outside->line, 5);
    } else {
        QCOMPARE(outside->jsonPath, std::string("/coordinates/2"));
        QCOMPARE(outside->line, 4);
    }
    QCOMPARE(outside->file, std::string("outside.geojson"));
}

void TestFieldImport::openFileMakesAProjectOfAField()
{
    const Loaded<Project> opened = openFile((kFixtures + "/good/hexagon.csv").toStdString());
    QVERIFY(opened.ok());
    QCOMPARE(opened.value->name, std::string("hexagon"));
    QCOMPARE(opened.value->field.boundary.size(), std::size_t(6));
    QCOMPARE(opened.value->machine.turningRadius, 1.4); // the Shieh 1993 preset
    QCOMPARE(opened.value->settings.bandWidth, std::optional<double>(21.0));

    const Loaded<Project> example = openFile(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
    QVERIFY(example.ok());
    QVERIFY(example.problems.empty());
    QCOMPARE(example.value->field.boundary, shiehHexagonField().boundary);
}

void TestFieldImport::openFileRefusesUnknownTypes()
{
    const Loaded<Project> text = openFile((kFixtures + "/good/hexagon.csv.txt").toStdString());
    QVERIFY(!text.ok());
    QCOMPARE(text.problems.at(0).code, ProblemCode::FileFormatUnknown);
    QCOMPARE(text.problems.at(0).detail, std::string(".txt"));
    // Extensions are matched whatever their case; a missing upper-case file is unreadable.
    const Loaded<Project> upper = openFile((kFixtures + "/good/HEXAGON.CSV").toStdString());
    QCOMPARE(upper.problems.at(0).code, ProblemCode::FileUnreadable);
    const Loaded<Project> directory = openFile(kFixtures.toStdString());
    QCOMPARE(directory.problems.at(0).code, ProblemCode::FileUnreadable);
    QCOMPARE(directory.problems.at(0).detail, std::string("Is a directory"));
}

QTEST_GUILESS_MAIN(TestFieldImport)
#include "test_field_import.moc"
