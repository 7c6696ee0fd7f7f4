// SPDX-License-Identifier: GPL-3.0-or-later
// Every bad example file in tests/fixtures/bad, opened as Furrow opens files, with the exact
// problem it must give and where.
#include "io/field_import.h"
#include "io/project_file.h"
#include "model/presets.h"
#include "text/problem_text.h"

#include <QTest>

#include <fstream>
#include <random>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)
Q_DECLARE_METATYPE(furrow::Severity)

namespace {

const QString kFixtures = QStringLiteral(FURROW_FIXTURES_DIR);

std::string readAll(const QString &path)
{
    std::ifstream in(path.toStdString(), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace

class TestFileProblems : public QObject {
    Q_OBJECT

private slots:
    void badFiles_data();
    void badFiles();
    void goodFilesOpenWithoutProblems_data();
    void goodFilesOpenWithoutProblems();
    void bundledExampleIsWrittenBySaveProject();
    void linesAsTheCommandLinePrintsThem();
    void mutatedFilesNeverCrash();
};

void TestFileProblems::badFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<furrow::Severity>("severity");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("column");
    QTest::addColumn<QString>("path");
    QTest::addColumn<int>("index");   // vertex, -1 when the problem concerns none
    QTest::addColumn<bool>("opens");  // warnings only: the file still opens
    QTest::addColumn<int>("count");   // problems reported

    using C = ProblemCode;
    QString deepPath;
    for (int i = 0; i < 128; ++i)
        deepPath += "/0";
    auto row = [](const char *file, ProblemCode code, Severity severity, int line, int column, const QString &path,
                  int index, bool opens, int count) {
        QTest::newRow(file) << QString::fromLatin1(file) << code << severity << line << column << path << index << opens << count;
    };
    row("csv-letter-in-number.csv", C::CsvBadNumber, Severity::Error, 4, 5, "", -1, false, 1);
    row("csv-three-columns.csv", C::CsvWrongColumnCount, Severity::Error, 2, 7, "", -1, false, 1);
    row("csv-one-column.csv", C::CsvWrongColumnCount, Severity::Error, 2, 1, "", -1, false, 1);
    row("csv-empty.csv", C::FileEmpty, Severity::Error, 0, 0, "", -1, false, 1);
    row("csv-header-only.csv", C::CsvNoVertices, Severity::Error, 0, 0, "", -1, false, 1);
    // Not convex: no longer refused (planned on convex cells, issue 11), opened with the warning.
    row("csv-not-convex.csv", C::FieldNotConvex, Severity::Warning, 3, 1, "", 2, true, 1);
    row("csv-bow-tie.csv", C::FieldSelfIntersection, Severity::Error, 1, 1, "", 0, false, 1);
    row("csv-repeated-corner.csv", C::FieldRepeatedVertex, Severity::Error, 3, 1, "", 2, false, 1);
    row("csv-nan.csv", C::CsvBadNumber, Severity::Error, 3, 5, "", -1, false, 1);
    row("csv-mixed-decimal-marks.csv", C::CsvBadNumber, Severity::Error, 4, 5, "", -1, false, 1);
    row("csv-millimetres.csv", C::FieldTooLarge, Severity::Error, 0, 0, "", -1, false, 1);
    row("csv-decimal-comma-with-commas.csv", C::CsvWrongColumnCount, Severity::Error, 1, 5, "", -1, false, 1);
    row("geojson-point.geojson", C::GeoJsonUnsupportedType, Severity::Error, 1, 10, "/type", -1, false, 1);
    row("geojson-latitude-out-of-range.geojson", C::GeoJsonCoordinateOutOfRange, Severity::Error, 5, 4, "/coordinates/0/2", -1, false, 1);
    row("geojson-missing-coordinates.geojson", C::JsonMissingKey, Severity::Error, 1, 1, "", -1, false, 1);
    row("geojson-trailing-comma.geojson", C::JsonSyntax, Severity::Error, 1, 85, "/coordinates/0", -1, false, 1);
    row("geojson-quoted-longitude.geojson", C::JsonWrongType, Severity::Error, 1, 52, "/coordinates/0/1", -1, false, 1);
    row("geojson-no-polygon.geojson", C::GeoJsonNoPolygon, Severity::Error, 1, 1, "", -1, false, 1);
    row("geojson-line-string.geojson", C::GeoJsonUnsupportedType, Severity::Error, 2, 62, "/features/0/geometry/type", -1, false, 1);
    row("geojson-utm-metres.geojson", C::GeoJsonCoordinateOutOfRange, Severity::Error, 2, 3, "/coordinates/0/0", -1, false, 7);
    row("geojson-hole.geojson", C::GeoJsonHoles, Severity::Error, 19, 11, "/features/0/geometry/coordinates/1", -1, false, 1);
    row("geojson-multipolygon.geojson", C::GeoJsonMultiPolygon, Severity::Error, 4, 5, "/coordinates/1", -1, false, 1);
    row("geojson-two-fields.geojson", C::GeoJsonSeveralPolygons, Severity::Warning, 25, 54, "/features/1/geometry/coordinates", -1, true, 1);
    row("geojson-binary.geojson", C::JsonSyntax, Severity::Error, 1, 1, "", -1, false, 1);
    row("furrow-newer-version.furrow", C::SchemaVersionUnsupported, Severity::Error, 2, 21, "/schema_version", -1, false, 1);
    row("furrow-no-version.furrow", C::SchemaVersionMissing, Severity::Error, 1, 1, "", -1, false, 1);
    row("furrow-version-zero.furrow", C::SchemaVersionUnknown, Severity::Error, 2, 21, "/schema_version", -1, false, 1);
    row("furrow-radius-as-text.furrow", C::JsonWrongType, Severity::Error, 23, 25, "/machine/turning_radius_m", -1, false, 1);
    row("furrow-unknown-hitch.furrow", C::JsonUnknownValue, Severity::Error, 27, 14, "/machine/hitch", -1, false, 1);
    row("furrow-missing-radius.furrow", C::JsonMissingKey, Severity::Error, 15, 14, "/machine", -1, false, 1);
    row("furrow-spacing-wider.furrow", C::SpacingWiderThanImplement, Severity::Error, 25, 23, "/machine/pass_spacing_m", -1, false, 1);
    row("furrow-not-convex.furrow", C::FieldNotConvex, Severity::Warning, 10, 7, "/field/boundary/3", 3, true, 1);
    row("furrow-start-node.furrow", C::StartNodeOutOfRange, Severity::Error, 35, 19, "/plan/start_node", -1, false, 1);
    row("furrow-missing-comma.furrow", C::JsonSyntax, Severity::Error, 19, 5, "/machine", -1, false, 1);
    row("furrow-duplicate-key.furrow", C::JsonDuplicateKey, Severity::Error, 19, 5, "/machine/tractor_length_m", -1, false, 1);
    row("furrow-huge-number.furrow", C::JsonNumberOutOfRange, Severity::Error, 24, 26, "/machine/implement_width_m", -1, false, 1);
    row("furrow-unknown-zone.furrow", C::JsonUnknownValue, Severity::Error, 34, 28, "/plan/zones/1", -1, false, 1);
    row("furrow-comment-key.furrow", C::JsonUnknownKey, Severity::Warning, 4, 3, "/comment", -1, true, 1);
    row("furrow-negative-width.furrow", C::ParameterNotPositive, Severity::Error, 24, 26, "/machine/implement_width_m", -1, false, 1);
    row("furrow-deep.furrow", C::JsonTooDeep, Severity::Error, 1, 129, deepPath, -1, false, 1);
    row("furrow-bad-direction.furrow", C::JsonUnknownValue, Severity::Error, 39, 18, "/plan/direction", -1, false, 1);
    row("furrow-bad-projection.furrow", C::ProjectionFailed, Severity::Error, 17, 21, "/field/geo_reference/projection", -1, false, 1);
    row("furrow-corner-with-three-numbers.furrow", C::JsonWrongType, Severity::Error, 8, 7, "/field/boundary/1", -1, false, 1);
    row("furrow-array-at-top.furrow", C::JsonWrongType, Severity::Error, 1, 1, "", -1, false, 1);
    row("furrow-truncated.furrow", C::JsonSyntax, Severity::Error, 15, 15, "/machine", -1, false, 1);
    row("furrow-invalid-utf8.furrow", C::JsonSyntax, Severity::Error, 3, 18, "/name", -1, false, 1);
}

void TestFileProblems::badFiles()
{
    QFETCH(QString, file);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(furrow::Severity, severity);
    QFETCH(int, line);
    QFETCH(int, column);
    QFETCH(QString, path);
    QFETCH(int, index);
    QFETCH(bool, opens);
    QFETCH(int, count);
    const std::string fullPath = (kFixtures + "/bad/" + file).toStdString();
    const Loaded<Project> loaded = openFile(fullPath);
    for (const Problem &p : loaded.problems)
        qDebug("%s", qPrintable(ProblemText::line(p)));
    QCOMPARE(loaded.ok(), opens);
    QCOMPARE(int(loaded.problems.size()), count);
    const Problem &p = loaded.problems.front();
    QCOMPARE(p.code, code);
    QCOMPARE(p.severity, severity);
    QCOMPARE(p.file, fullPath);
    QCOMPARE(p.line, line);
    QCOMPARE(p.column, column);
    QCOMPARE(QString::fromStdString(p.jsonPath), path);
    if (index >= 0)
        QCOMPARE(p.index, index);
    QVERIFY(!ProblemText::message(p).contains(QStringLiteral("Unknown problem")));
}

void TestFileProblems::goodFilesOpenWithoutProblems_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("corners");
    QTest::newRow("CSV") << "good/hexagon.csv" << 6;
    QTest::newRow("CSV with semicolons") << "good/hexagon-semicolon-decimal-comma.csv" << 6;
    QTest::newRow("closed CSV square") << "good/square-closed.csv" << 4;
    QTest::newRow("GeoJSON FeatureCollection") << "good/hexagon-yambol.geojson" << 6;
    QTest::newRow("GeoJSON Polygon as .json") << "good/hexagon-polygon.json" << 6;
}

void TestFileProblems::goodFilesOpenWithoutProblems()
{
    QFETCH(QString, file);
    QFETCH(int, corners);
    const Loaded<Project> loaded = openFile((kFixtures + '/' + file).toStdString());
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(int(loaded.value->field.boundary.size()), corners);
    QVERIFY(validate(loaded.value->field).empty());
}

void TestFileProblems::bundledExampleIsWrittenBySaveProject()
{
    const QString path = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
    const Loaded<Project> loaded = openFile(path.toStdString());
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    const Preset preset = shiehPreset();
    const Project expected {"Shieh 1993 example", shiehHexagonField(), preset.machine, preset.settings};
    // Byte for byte what saveProject writes for the preset and the hexagon.
    QCOMPARE(QString::fromStdString(readAll(path)), QString::fromStdString(projectToJson(expected)));
    QCOMPARE(loaded.value->field.boundary, shiehHexagonField().boundary);
    QCOMPARE(loaded.value->machine.name, preset.machine.name);
    QCOMPARE(loaded.value->settings.bandWidth, preset.settings.bandWidth);
}

void TestFileProblems::linesAsTheCommandLinePrintsThem()
{
    QLocale::setDefault(QLocale::c());
    const std::string file = (kFixtures + "/bad/furrow-radius-as-text.furrow").toStdString();
    const Loaded<Project> loaded = openFile(file);
    QCOMPARE(ProblemText::line(loaded.problems.at(0)),
             QString::fromStdString(file) + ":23:25 at /machine/turning_radius_m: error: Expected a number here.");
    const std::string hitch = (kFixtures + "/bad/furrow-unknown-hitch.furrow").toStdString();
    QCOMPARE(ProblemText::line(openFile(hitch).problems.at(0)),
             QString::fromStdString(hitch)
                 + ":27:14 at /machine/hitch: error: “towed” is not allowed here; use one of: mounted, trailed.");
    const std::string csv = (kFixtures + "/bad/csv-letter-in-number.csv").toStdString();
    QCOMPARE(ProblemText::line(openFile(csv).problems.at(0)),
             QString::fromStdString(csv) + ":4:5: error: “1O0” is not a number; expected x and y in metres.");
}

void TestFileProblems::mutatedFilesNeverCrash()
{
    // Good files with random bytes changed, inserted or cut off, and pure noise: every
    // result is either a field or at least one error, each naming the file.
    std::mt19937 random(7);
    QTemporaryDir dir;
    const QStringList sources {kFixtures + "/good/hexagon.csv", kFixtures + "/good/hexagon-yambol.geojson",
                               QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow")};
    int opened = 0, refused = 0;
    for (int round = 0; round < 300; ++round) {
        const QString source = sources[round % sources.size()];
        std::string text = readAll(source);
        const int kind = int(random() % 4);
        if (kind == 0) {
            for (int k = 0; k < 1 + int(random() % 5); ++k)
                text[random() % text.size()] = char(random() % 256);
        } else if (kind == 1) {
            text.insert(random() % text.size(), std::string(1 + random() % 3, "[]{}\",:0-e."[random() % 11]));
        } else if (kind == 2) {
            text.resize(random() % text.size());
        } else {
            text.resize(random() % 2000);
            for (char &c : text)
                c = char(random() % 256);
        }
        const QString path = dir.filePath(QStringLiteral("mutated%1.%2").arg(round).arg(QFileInfo(source).suffix()));
        { std::ofstream(path.toStdString(), std::ios::binary) << text; }
        const Loaded<Project> loaded = openFile(path.toStdString());
        if (loaded.ok()) {
            ++opened;
            QVERIFY(!hasErrors(loaded.problems));
        } else {
            ++refused;
            QVERIFY(hasErrors(loaded.problems));
        }
        for (const Problem &p : loaded.problems)
            QCOMPARE(p.file, path.toStdString());
    }
    QVERIFY(opened > 0 && refused > 0);
}

QTEST_GUILESS_MAIN(TestFileProblems)
#include "test_file_problems.moc"
