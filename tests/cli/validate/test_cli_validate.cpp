// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli validate, run as a user runs it: exit codes and what it prints.
#include <QProcess>
#include <QTest>

#include <filesystem>
#include <fstream>
#include <random>

namespace {

const QString kFixtures = QStringLiteral(FURROW_FIXTURES_DIR);
const QString kExample = QStringLiteral(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");

struct Run {
    int exitCode;
    QStringList out;
    QStringList err;
};

Run validate(const QStringList &arguments)
{
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert("LC_ALL", "C"); // numbers with a decimal point, messages in English
    environment.insert("LANGUAGE", "C");
    process.setProcessEnvironment(environment);
    process.start(QStringLiteral(FURROW_CLI_PATH), QStringList {"validate"} + arguments);
    // A guard against a hang, not a measurement: a hung process fails the test.
    if (!process.waitForFinished(120'000)) {
        process.kill();
        process.waitForFinished();
        return Run {-1, {}, {"(hung)"}};
    }
    if (process.exitStatus() != QProcess::NormalExit)
        return Run {-2, {}, {"(crashed)"}};
    auto lines = [](const QByteArray &bytes) {
        return QString::fromUtf8(bytes).split('\n', Qt::SkipEmptyParts);
    };
    return Run {process.exitCode(), lines(process.readAllStandardOutput()), lines(process.readAllStandardError())};
}

QString fixture(const QString &name) { return kFixtures + '/' + name; }

} // namespace

class TestCliValidate : public QObject {
    Q_OBJECT

private slots:
    void validFiles_data();
    void validFiles();
    void invalidFiles_data();
    void invalidFiles();
    void severalFilesAreAllReported();
    void everyBadFixtureAtOnce();
    void hostileInputNeverCrashes_data();
    void hostileInputNeverCrashes();
    void helpAndUsage();

private:
    QTemporaryDir scratch_;
};

void TestCliValidate::validFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("okLine"); // a regular expression for the whole line
    QTest::addColumn<QStringList>("warnings");
    QTest::newRow("CSV") << fixture("good/hexagon.csv")
                         << QRegularExpression::escape(fixture("good/hexagon.csv") + ": OK (field hexagon, 6 corners, 1.27 ha)")
                         << QStringList {};
    QTest::newRow("bundled example") << kExample
                                     << QRegularExpression::escape(kExample + ": OK (field Shieh 1993, Table 1 hexagon, 6 corners, 1.27 ha)")
                                     << QStringList {};
    // Projected from longitude/latitude: 12 750 m² within a few square metres.
    QTest::newRow("GeoJSON") << fixture("good/hexagon-yambol.geojson")
                             << QRegularExpression::escape(fixture("good/hexagon-yambol.geojson") + ": OK (field Shieh 1993 hexagon near Yambol, 6 corners, 1.2")
                                    + "[78]" + QRegularExpression::escape(" ha)")
                             << QStringList {};
    QTest::newRow("warnings only") << fixture("bad/furrow-comment-key.furrow")
                                   << QRegularExpression::escape(fixture("bad/furrow-comment-key.furrow") + ": OK (field Shieh 1993, Table 1 hexagon, 6 corners, 1.27 ha)")
                                   << QStringList {fixture("bad/furrow-comment-key.furrow")
                                                   + ":4:3 at /comment: warning: The key “comment” is not known here and was ignored; check its spelling."};
}

void TestCliValidate::validFiles()
{
    QFETCH(QString, file);
    QFETCH(QString, okLine);
    QFETCH(QStringList, warnings);
    const Run run = validate({file});
    QCOMPARE(run.exitCode, 0);
    QCOMPARE(run.out.size(), 1);
    QVERIFY2(QRegularExpression('^' + okLine + '$').match(run.out[0]).hasMatch(), qPrintable(run.out[0]));
    QCOMPARE(run.err, warnings);
}

void TestCliValidate::invalidFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("errors");
    const QString radius = fixture("bad/furrow-radius-as-text.furrow");
    QTest::newRow("wrong type") << radius << QStringList {radius + ":23:25 at /machine/turning_radius_m: error: Expected a number here."};
    const QString version = fixture("bad/furrow-newer-version.furrow");
    QTest::newRow("newer version") << version
                                   << QStringList {version + ":2:21 at /schema_version: error: The file uses version 2 of the Furrow "
                                                             "format; this Furrow reads up to version 1. Open it with a newer Furrow."};
    const QString csv = fixture("bad/csv-three-columns.csv");
    QTest::newRow("CSV columns") << csv << QStringList {csv + ":2:7: error: Expected 2 values (x,y in metres); found 3."};
    // (A field that is only not convex is planned on cells: a warning, everyBadFixtureAtOnce.)
    const QString crossing = fixture("bad/csv-bow-tie.csv");
    QTest::newRow("crosses itself") << crossing
                                    << QStringList {crossing + ":1:1: error: The field boundary crosses itself: the edge from "
                                                               "corner 1 meets the edge from corner 3."};
    const QString range = fixture("bad/geojson-latitude-out-of-range.geojson");
    QTest::newRow("GeoJSON range") << range
                                   << QStringList {range + ":5:4 at /coordinates/0/2: error: Longitude 26.49908758, latitude 142.500045 "
                                                           "is not a place on Earth; expected WGS 84 degrees, longitude first."};
    const QString missing = scratch_.filePath("missing.csv");
    QTest::newRow("missing file") << missing << QStringList {missing + ": error: The file cannot be read: No such file or directory."};
    QTest::newRow("directory") << scratch_.path() << QStringList {scratch_.path() + ": error: The file cannot be read: Is a directory."};
    const QString empty = fixture("bad/csv-empty.csv");
    QTest::newRow("empty") << empty << QStringList {empty + ": error: The file is empty."};
    const QString unknown = scratch_.filePath("field.dxf");
    QTest::newRow("unknown type") << unknown
                                  << QStringList {unknown + ": error: Furrow does not know files of type “.dxf”; use .furrow, "
                                                            ".csv, .geojson, a GIS file (.shp, .gpkg, .kml, .gml) or ISOXML (.xml)."};
}

void TestCliValidate::invalidFiles()
{
    QFETCH(QString, file);
    QFETCH(QStringList, errors);
    const Run run = validate({file});
    QCOMPARE(run.exitCode, 2);
    QCOMPARE(run.err, errors);
    QVERIFY(run.out.isEmpty());
}

void TestCliValidate::severalFilesAreAllReported()
{
    const QString good = fixture("good/hexagon.csv");
    const QString bad = fixture("bad/csv-nan.csv");
    const Run run = validate({good, bad, kExample});
    QCOMPARE(run.exitCode, 2);
    QCOMPARE(run.out, (QStringList {good + ": OK (field hexagon, 6 corners, 1.27 ha)",
                                    kExample + ": OK (field Shieh 1993, Table 1 hexagon, 6 corners, 1.27 ha)"}));
    QCOMPARE(run.err, QStringList {bad + ":3:5: error: “nan” is not a number; expected x and y in metres."});
    const Run allGood = validate({good, kExample, fixture("good/hexagon-polygon.json")});
    QCOMPARE(allGood.exitCode, 0);
    QCOMPARE(allGood.out.size(), 3);
}

void TestCliValidate::everyBadFixtureAtOnce()
{
    const QStringList names = QDir(fixture("bad")).entryList(QDir::Files, QDir::Name);
    QVERIFY(names.size() >= 40);
    QStringList files;
    for (const QString &name : names)
        files << fixture("bad/" + name);
    const Run run = validate(files);
    QCOMPARE(run.exitCode, 2);
    // Each file is named by at least one line, with a place or "error"/"warning" after it.
    for (const QString &file : files) {
        bool named = false;
        for (const QString &line : run.err + run.out)
            named = named || line.startsWith(file + ':');
        QVERIFY2(named, qPrintable(file));
    }
    // Exactly the warning-only files are OK: geojson-two-fields, furrow-comment-key, and the two
    // fields that are not convex (planned on convex cells), their warning at the dent's corner.
    QCOMPARE(run.out.size(), 4);
    const QString notConvex = fixture("bad/furrow-not-convex.furrow");
    QVERIFY(run.out.contains(notConvex + ": OK (field Shieh 1993, Table 1 hexagon, 6 corners, 1.04 ha)"));
    QVERIFY(run.err.contains(notConvex + ":10:7 at /field/boundary/3: warning: The field is not convex: the boundary "
                                         "turns the wrong way at corner 4. It is planned on convex cells joined by transits."));
}

void TestCliValidate::hostileInputNeverCrashes_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("firstError"); // what the first line says after "FILE"
    std::mt19937 random(2018);
    auto write = [&](const QString &name, const std::string &content) {
        const QString path = scratch_.filePath(name);
        std::ofstream(path.toStdString(), std::ios::binary) << content;
        return path;
    };
    std::string noise(100'000, '\0');
    for (char &c : noise)
        c = char(random() % 256);
    QTest::newRow("binary as CSV") << write("noise.csv", noise) << ":";
    QTest::newRow("binary as GeoJSON") << write("noise.geojson", noise) << ":1:1: error: This is not valid JSON";
    QTest::newRow("binary as project") << write("noise.furrow", noise) << ":1:1: error: This is not valid JSON";
    QTest::newRow("deep nesting") << write("deep.geojson", std::string(5'000'000, '['))
                                  << ":1:129 at /0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0/0";
    QTest::newRow("huge number") << write("huge.geojson", "{\"type\": \"Polygon\", \"coordinates\": [[[1" + std::string(400, '0') + ", 42]]]}")
                                 << ":1:39 at /coordinates/0/0/0: error: The number 1" + QString(39, '0') + "… is too large";
    QTest::newRow("long digits in CSV") << write("digits.csv", "0,0\n1" + std::string(1'000'000, '0') + ",0\n")
                                        << ":2:1: error: “1" + QString(39, '0') + "…” is not a number"; // cut to 40 characters
    std::string zeros = "[0";
    for (int i = 1; i < 1'200'000; ++i)
        zeros += ",0";
    QTest::newRow("many values") << write("many.geojson", zeros + "]")
                                 << ":1:2000000 at /999999: error: The file holds more than 1,000,000 values";
    std::string wide = "0;0\n1";
    for (int i = 1; i < 10'000'000; ++i)
        wide += ";1";
    QTest::newRow("one line of ten million cells") << write("wide.csv", wide + "\n")
                                                  << ":2:5: error: Expected 2 values (x,y in metres); found 10000000.";
    QTest::newRow("whitespace only") << write("blank.furrow", " \n\t\r\n") << ": error: The file is empty.";
    const QString large = write("large.csv", "0,0\n");
    std::filesystem::resize_file(large.toStdString(), 50'000'001);
    QTest::newRow("over the size limit") << large << ": error: The file is 50.0 MB, more than the 50 MB";
    QTest::newRow("nul bytes in JSON") << write("nul.furrow", std::string("{\"schema_version\"\0: 1}", 22)) << ":1:18 at /schema_version: error: This is not valid JSON: expected ':' after the key, found a control character.";
}

void TestCliValidate::hostileInputNeverCrashes()
{
    QFETCH(QString, file);
    QFETCH(QString, firstError);
    const Run run = validate({file});
    QCOMPARE(run.exitCode, 2);
    QVERIFY(!run.err.isEmpty());
    QVERIFY2(run.err[0].startsWith(file + firstError), qPrintable(run.err[0].left(300)));
    QVERIFY(run.err.size() <= 101); // reading stops after 100 problems
}

void TestCliValidate::helpAndUsage()
{
    const Run help = validate({"--help"});
    QCOMPARE(help.exitCode, 0);
    QCOMPARE(help.out.value(0), QStringLiteral("Usage: furrow-cli validate FILE..."));
    QVERIFY(help.err.isEmpty());
    const Run none = validate({});
    QCOMPARE(none.exitCode, 2);
    QCOMPARE(none.err, QStringList {"furrow-cli: validate needs at least one file; try furrow-cli validate --help"});
    const Run option = validate({"--strict", fixture("good/hexagon.csv")});
    QCOMPARE(option.exitCode, 2);
    QCOMPARE(option.err, QStringList {"furrow-cli: unknown option --strict"});
}

QTEST_GUILESS_MAIN(TestCliValidate)
#include "test_cli_validate.moc"
