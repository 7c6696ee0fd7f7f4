// SPDX-License-Identifier: GPL-3.0-or-later
// ISOXML as a terminal and a farm management program see it: the TASKDATA.XML Furrow writes
// validates against the ISO 11783-10 TaskFile schema V4-3 (xmllint, as a process), holds one
// guidance line per pass and the headland, and reads back to the same boundary within 1 cm;
// task data written by another program imports, partfield by partfield; broken files are
// refused with the reason, the file and the line.
#include "io/field_import.h"
#include "io/file_access.h"
#include "io/isoxml.h"
#include "geometry/convex_polygon.h"
#include "io/projection.h"
#include "model/presets.h"
#include "planning/planner.h"
#include "text/problem_text.h"

#include <QTest>

#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QXmlStreamReader>

#include <geodesic.h>

#include <cmath>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

const QString kFixtures = QStringLiteral(FURROW_FIXTURES_DIR);
const QString kIsoxmlFixtures = QStringLiteral(FURROW_FIXTURES_DIR "/isoxml");
const QString kSchema = QStringLiteral(FURROW_ISOXML_SCHEMA);
const QString kXmllint = QStringLiteral(FURROW_XMLLINT);

constexpr double kRoundTripTolerance = 0.01; // [m] the issue's 1 cm
const Vec2 kYambol {26.5, 42.5};             // [deg] longitude, latitude: where local fields are laid

std::string fixture(const char *name) { return (kIsoxmlFixtures + QLatin1Char('/') + QLatin1String(name)).toStdString(); }

// Geodesic distance on WGS 84 between two longitude/latitude points. [m]
double metresBetween(const Vec2 &a, const Vec2 &b)
{
    geod_geodesic g;
    geod_init(&g, 6378137.0, 1.0 / 298.257223563);
    double distance = 0.0;
    geod_inverse(&g, a.y(), a.x(), b.y(), b.x(), &distance, nullptr, nullptr);
    return distance;
}

// The boundary in WGS 84, for comparing fields on different local planes.
std::vector<Vec2> onEarth(const Field &field, const GeoReference &reference)
{
    const Loaded<std::vector<Vec2>> wgs84 = projectToWgs84(field.boundary, reference);
    if (!wgs84.ok())
        return {};
    return *wgs84.value;
}

// The largest distance from a corner of `a` to the corner of `b` it matches (same count and
// the same cyclic order, starting at any corner), or infinity. [m]
double largestCornerDistance(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
{
    if (a.size() != b.size() || a.empty())
        return INFINITY;
    double best = INFINITY;
    for (std::size_t shift = 0; shift < b.size(); ++shift) {
        double worst = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i)
            worst = std::max(worst, metresBetween(a[i], b[(i + shift) % b.size()]));
        best = std::min(best, worst);
    }
    return best;
}

struct Xmllint {
    int exitCode {-1};
    QString output;
};

Xmllint validateAgainstSchema(const QString &file)
{
    QProcess process;
    process.setProgram(kXmllint);
    process.setArguments({QStringLiteral("--noout"), QStringLiteral("--schema"), kSchema, file});
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start();
    process.waitForFinished(60000);
    return {process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1,
            QString::fromUtf8(process.readAll())};
}

// What a terminal reads from the TASKDATA.XML, counted independently of Furrow's reader.
struct TaskDataContent {
    int guidanceLines {0};   // LSG type 5 in a GPN
    int guidancePoints {0};  // PNT inside them
    int headlands {0};       // PLN type 10
    int headlandRings {0};   // LSG inside the headland
    double headlandArea {0}; // [m2] PLN type 10's C
    QString partfield;       // PFD C
};

TaskDataContent readContent(const QString &file)
{
    QFile in(file);
    TaskDataContent content;
    if (!in.open(QIODevice::ReadOnly))
        return content;
    QXmlStreamReader xml(&in);
    QStringList open;
    bool inGuidance = false;
    bool inHeadland = false;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement()) {
            const QString name = xml.name().toString();
            const QString type = xml.attributes().value(QLatin1String("A")).toString();
            if (name == QLatin1String("PFD"))
                content.partfield = xml.attributes().value(QLatin1String("C")).toString();
            if (name == QLatin1String("LSG") && type == QLatin1String("5") && open.contains(QLatin1String("GPN"))) {
                ++content.guidanceLines;
                inGuidance = true;
            }
            if (name == QLatin1String("PNT") && inGuidance)
                ++content.guidancePoints;
            if (name == QLatin1String("PLN") && type == QLatin1String("10")) {
                ++content.headlands;
                inHeadland = true;
                content.headlandArea = xml.attributes().value(QLatin1String("C")).toDouble();
            }
            if (name == QLatin1String("LSG") && inHeadland)
                ++content.headlandRings;
            open.push_back(name);
        } else if (xml.isEndElement()) {
            if (xml.name() == QLatin1String("LSG"))
                inGuidance = false;
            if (xml.name() == QLatin1String("PLN"))
                inHeadland = false;
            open.pop_back();
        }
    }
    return xml.hasError() ? TaskDataContent {} : content;
}

Plan planOf(const Field &field, const Preset &preset)
{
    const auto plan = planField(field, preset.machine, preset.settings);
    return plan.ok() ? plan.value() : Plan {};
}

Preset presetByKey(const QString &key) { return findPreset(key.toStdString()).value_or(shiehPreset()); }

Field yambolHexagon()
{
    const Loaded<Field> loaded = loadField((kFixtures + QStringLiteral("/good/hexagon-yambol.geojson")).toStdString());
    return loaded.ok() ? *loaded.value : Field {};
}

bool hasProblem(const Problems &problems, ProblemCode code)
{
    return std::any_of(problems.begin(), problems.end(), [code](const Problem &p) { return p.code == code; });
}

} // namespace

class TestIsoxml : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void exportValidatesAndReimports_data();
    void exportValidatesAndReimports();
    void georeferencedFieldKeepsItsPlace();
    void localFieldNeedsReference();
    void badReferencePoint();
    void writeFailureNamesTheFile();
    void namesFitTheSchema();
    void otherProgramsTaskData();
    void choosePartfield();
    void partfieldsListTheirHolesAndObstacles();
    void openFileMakesProject();
    void decimalsAsTheSchemaAllows();
    void refused_data();
    void refused();
    void badFiles_data();
    void badFiles();
    void obstaclesRead();
    void badObstaclePlaced();
    void exportWritesObstacles();
};

void TestIsoxml::initTestCase()
{
    QVERIFY2(!kXmllint.isEmpty(), "xmllint (libxml2-utils) was not found when the build was configured");
    QVERIFY2(QFile::exists(kSchema), qPrintable(kSchema));
    // The hand-written fixture is what another program could write: it must be valid too,
    // or the import test would prove less than it says.
    for (const char *name : {"/two-partfields.xml", "/three-partfields.xml"}) {
        const Xmllint check = validateAgainstSchema(kIsoxmlFixtures + QLatin1String(name));
        QVERIFY2(check.exitCode == 0, qPrintable(check.output));
    }
}

void TestIsoxml::exportValidatesAndReimports_data()
{
    QTest::addColumn<QString>("preset");
    QTest::addColumn<bool>("georeferenced");
    QTest::newRow("Shieh hexagon, continuous with a band, local metres") << QStringLiteral("shieh1993") << false;
    QTest::newRow("Shieh hexagon, return with auto headland, local metres") << QStringLiteral("trendafilov2018") << false;
    QTest::newRow("hexagon near Yambol, return, from GeoJSON") << QStringLiteral("trendafilov2018") << true;
}

void TestIsoxml::exportValidatesAndReimports()
{
    QFETCH(QString, preset);
    QFETCH(bool, georeferenced);
    const Field field = georeferenced ? yambolHexagon() : shiehHexagonField();
    QVERIFY(!field.boundary.empty());
    const Plan plan = planOf(field, presetByKey(preset));
    QVERIFY(!plan.passes.empty());
    QVERIFY(plan.headlandWidth > 0.0);

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString out = dir.filePath(QStringLiteral("task/data")); // made if missing
    IsoxmlExportOptions options;
    if (!georeferenced)
        options.referencePoint = kYambol;
    const Problems written = writeIsoxml(out.toStdString(), plan, options);
    QVERIFY2(written.empty(), written.empty() ? "" : qPrintable(ProblemText::line(written.front())));
    const QString file = out + QStringLiteral("/TASKDATA.XML");
    QVERIFY(QFile::exists(file));

    const Xmllint check = validateAgainstSchema(file);
    QVERIFY2(check.exitCode == 0, qPrintable(check.output));

    // One guidance line per pass, each from where the implement is lowered to where it is lifted.
    const TaskDataContent content = readContent(file);
    QCOMPARE(content.guidanceLines, int(plan.passes.size()));
    QCOMPARE(content.guidancePoints, 2 * int(plan.passes.size()));
    // The headland: the boundary outside, its inner edge (the field shrunk by the headland) inside.
    QCOMPARE(content.headlands, 1);
    QCOMPARE(content.headlandRings, 2);
    const double inner = offsetInward(makeConvexPolygon(field.orientation() == Orientation::Clockwise
                                                            ? std::vector<Vec2>(field.boundary.rbegin(), field.boundary.rend())
                                                            : field.boundary),
                                      plan.headlandWidth)
                             .area();
    QVERIFY2(std::abs(content.headlandArea - (field.area() - inner)) <= 1.0,
             qPrintable(QStringLiteral("%1 vs %2").arg(content.headlandArea).arg(field.area() - inner)));

    // Back in: the same boundary on the Earth within 1 cm, and the same area.
    const Loaded<Field> back = loadField(file.toStdString());
    QVERIFY2(back.ok(), back.problems.empty() ? "" : qPrintable(ProblemText::line(back.problems.front())));
    QVERIFY(back.problems.empty());
    QVERIFY(back.value->geo.has_value());
    GeoReference original;
    if (field.geo) {
        original = *field.geo;
    } else {
        original.originLongitude = kYambol.x();
        original.originLatitude = kYambol.y();
        original.projection = localPlaneDefinition(kYambol.x(), kYambol.y());
    }
    const double distance = largestCornerDistance(onEarth(field, original), onEarth(*back.value, *back.value->geo));
    QVERIFY2(distance <= kRoundTripTolerance, qPrintable(QStringLiteral("%1 m").arg(distance)));
    QVERIFY(std::abs(back.value->area() - field.area()) <= 1e-4 * field.area());
    QCOMPARE(back.value->name, field.name.empty() ? std::string("Field") : field.name);
}

void TestIsoxml::georeferencedFieldKeepsItsPlace()
{
    // A field that came with longitude/latitude goes out at its own place: a reference point
    // given as well does not move it.
    const Field field = yambolHexagon();
    const Plan plan = planOf(field, trendafilovPreset());
    IsoxmlExportOptions options;
    options.referencePoint = Vec2(0.0, 0.0);
    const Expected<std::string, Problems> text = isoxmlTaskData(plan, options);
    QVERIFY(text.ok());
    const Loaded<Field> back = fieldFromIsoxml(text.value(), "TASKDATA.XML");
    QVERIFY(back.ok());
    const double distance = largestCornerDistance(onEarth(field, *field.geo), onEarth(*back.value, *back.value->geo));
    QVERIFY2(distance <= kRoundTripTolerance, qPrintable(QStringLiteral("%1 m").arg(distance)));
}

void TestIsoxml::localFieldNeedsReference()
{
    const Plan plan = planOf(shiehHexagonField(), shiehPreset());
    QVERIFY(!plan.field.geo);
    const Expected<std::string, Problems> text = isoxmlTaskData(plan, IsoxmlExportOptions {});
    QVERIFY(!text.ok());
    QCOMPARE(text.error().size(), std::size_t(1));
    QCOMPARE(text.error().front().code, ProblemCode::ExportNeedsGeoReference);
    QVERIFY(ProblemText::message(text.error().front()).contains(QLatin1String("ISOXML")));

    // Nothing is written without one, not even the directory.
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("never"));
    const Problems problems = writeIsoxml(out.toStdString(), plan, IsoxmlExportOptions {});
    QVERIFY(hasProblem(problems, ProblemCode::ExportNeedsGeoReference));
    QVERIFY(!QFileInfo::exists(out));
}

void TestIsoxml::badReferencePoint()
{
    const Plan plan = planOf(shiehHexagonField(), shiehPreset());
    IsoxmlExportOptions options;
    options.referencePoint = Vec2(42.5, 126.5); // latitude and longitude swapped
    const Expected<std::string, Problems> text = isoxmlTaskData(plan, options);
    QVERIFY(!text.ok());
    QVERIFY(hasProblem(text.error(), ProblemCode::GeoJsonCoordinateOutOfRange));
}

void TestIsoxml::writeFailureNamesTheFile()
{
    const Plan plan = planOf(shiehHexagonField(), shiehPreset());
    IsoxmlExportOptions options;
    options.referencePoint = kYambol;
    QTemporaryDir dir;
    // A file where the directory should be.
    const QString blocker = dir.filePath(QStringLiteral("plan.txt"));
    QFile file(blocker);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.close();
    for (const QString &target : {blocker, blocker + QStringLiteral("/task")}) {
        const Problems problems = writeIsoxml(target.toStdString(), plan, options);
        QCOMPARE(problems.size(), std::size_t(1));
        QCOMPARE(problems.front().code, ProblemCode::FileWriteFailed);
        QCOMPARE(QString::fromStdString(problems.front().file), target);
        QVERIFY(!problems.front().detail.empty()); // the system's reason
    }
    // No directory at all: not the working directory by accident.
    const Problems none = writeIsoxml("", plan, options);
    QCOMPARE(none.size(), std::size_t(1));
    QCOMPARE(none.front().code, ProblemCode::FileWriteFailed);
    QVERIFY(!QFile::exists(QStringLiteral("TASKDATA.XML")));
    // A directory where TASKDATA.XML should be: the file is named, and left as it was.
    const QString taken = dir.filePath(QStringLiteral("taken"));
    QVERIFY(QDir().mkpath(taken + QStringLiteral("/TASKDATA.XML")));
    const Problems problems = writeIsoxml(taken.toStdString(), plan, options);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::FileWriteFailed);
    QCOMPARE(QString::fromStdString(problems.front().file), taken + QStringLiteral("/TASKDATA.XML"));
    QVERIFY(QFileInfo(taken + QStringLiteral("/TASKDATA.XML")).isDir());
}

void TestIsoxml::namesFitTheSchema()
{
    // Designators are at most 32 characters; a long UTF-8 name is cut between characters,
    // and what XML cannot hold does not go in.
    Field field = shiehHexagonField();
    field.name = "Поле край Ямбол — северната нива до язовира <&\"> \x01 и още";
    const Plan plan = planOf(field, shiehPreset());
    IsoxmlExportOptions options;
    options.referencePoint = kYambol;
    options.customer = std::string(40, 'c');
    QTemporaryDir dir;
    QVERIFY(writeIsoxml(dir.path().toStdString(), plan, options).empty());
    const QString file = dir.filePath(QStringLiteral("TASKDATA.XML"));
    const Xmllint check = validateAgainstSchema(file);
    QVERIFY2(check.exitCode == 0, qPrintable(check.output));
    const QString name = readContent(file).partfield;
    QCOMPARE(name.size(), 32);
    QVERIFY(QString::fromStdString(field.name).startsWith(name.left(20)));
}

void TestIsoxml::otherProgramsTaskData()
{
    const Expected<std::string, Problem> text = readFileContents(fixture("two-partfields.xml"));
    QVERIFY(text.ok());
    QVERIFY(isIsoxmlTaskData(text.value()));

    const Loaded<std::vector<IsoxmlPartfield>> list = isoxmlPartfields(text.value(), "two-partfields.xml");
    QVERIFY(list.ok());
    QCOMPARE(list.value->size(), std::size_t(2));
    QCOMPARE(list.value->at(0).name, std::string("Gärtnerweg"));
    QCOMPARE(list.value->at(0).id, std::string("PFD-1"));
    QCOMPARE(list.value->at(0).area, 22034.0);
    QCOMPARE(list.value->at(1).name, std::string("Long Acre"));
    QVERIFY(list.value->at(1).hasBoundary);

    // Without a choice: the first, and a warning saying there are two.
    const Loaded<Field> first = loadField(fixture("two-partfields.xml"));
    QVERIFY(first.ok());
    QCOMPARE(first.value->name, std::string("Gärtnerweg"));
    QCOMPARE(first.problems.size(), std::size_t(1));
    const Problem &warning = first.problems.front();
    QCOMPARE(warning.code, ProblemCode::IsoxmlSeveralPartfields);
    QVERIFY(!warning.isError());
    QCOMPARE(warning.values.at(0), 2.0);
    QCOMPARE(warning.file, fixture("two-partfields.xml"));
    QCOMPARE(warning.line, 20); // the second PFD
    QVERIFY(ProblemText::message(warning).contains(QStringLiteral("Gärtnerweg")));

    // The rectangle 0.0024° × 0.001° at 42.15° N: its sides from the ellipsoid's radii of
    // curvature (the closing point dropped, clockwise kept as the file has it).
    QCOMPARE(first.value->boundary.size(), std::size_t(4));
    QCOMPARE(first.value->orientation(), Orientation::Clockwise);
    const double a = 6378137.0, e2 = 0.00669437999014; // WGS 84
    const double phi = radians(42.1505);
    const double w = std::sqrt(1.0 - e2 * std::sin(phi) * std::sin(phi));
    const double meridian = a * (1.0 - e2) / (w * w * w); // [m]
    const double primeVertical = a / w;                    // [m]
    const double expected = meridian * radians(0.001) * primeVertical * std::cos(phi) * radians(0.0024);
    QVERIFY2(std::abs(first.value->area() - expected) < 1e-3 * expected,
             qPrintable(QStringLiteral("%1 vs %2 m²").arg(first.value->area()).arg(expected)));
    QVERIFY(std::abs(first.value->area() - 22034.0) < 1.0); // as the other program states it
    QVERIFY(first.value->geo.has_value());
    QVERIFY(std::abs(first.value->geo->originLatitude - 42.1505) < 1e-9);
    QVERIFY(std::abs(first.value->geo->originLongitude - 24.7512) < 1e-9);
}

void TestIsoxml::choosePartfield()
{
    const Expected<std::string, Problem> text = readFileContents(fixture("two-partfields.xml"));
    QVERIFY(text.ok());
    // The second one: its boundary, not the headland before it; no warning when chosen.
    IsoxmlChoice byName;
    byName.name = "Long Acre";
    const Loaded<Field> named = fieldFromIsoxml(text.value(), "two-partfields.xml", byName);
    QVERIFY(named.ok());
    QVERIFY(named.problems.empty());
    QCOMPARE(named.value->name, std::string("Long Acre"));
    QCOMPARE(named.value->boundary.size(), std::size_t(5));
    QCOMPARE(named.value->orientation(), Orientation::CounterClockwise);
    IsoxmlChoice byIndex;
    byIndex.index = 1;
    const Loaded<Field> indexed = fieldFromIsoxml(text.value(), "two-partfields.xml", byIndex);
    QVERIFY(indexed.ok());
    QCOMPARE(indexed.value->boundary, named.value->boundary);

    IsoxmlChoice missing;
    missing.name = "Back Forty";
    const Loaded<Field> notThere = fieldFromIsoxml(text.value(), "two-partfields.xml", missing);
    QVERIFY(!notThere.ok());
    QCOMPARE(notThere.problems.size(), std::size_t(1));
    QCOMPARE(notThere.problems.front().code, ProblemCode::IsoxmlPartfieldNotFound);
    QCOMPARE(notThere.problems.front().subject, std::string("Back Forty"));
    QCOMPARE(notThere.problems.front().values.at(1), 2.0);
    IsoxmlChoice third;
    third.index = 2;
    const Loaded<Field> beyond = fieldFromIsoxml(text.value(), "two-partfields.xml", third);
    QVERIFY(!beyond.ok());
    QCOMPARE(beyond.problems.front().code, ProblemCode::IsoxmlPartfieldNotFound);
    QCOMPARE(beyond.problems.front().values.at(0), 3.0);
    QVERIFY(ProblemText::message(beyond.problems.front()).contains(QLatin1String("3")));
}

void TestIsoxml::partfieldsListTheirHolesAndObstacles()
{
    // What the import dialog shows of each partfield before one is read (issue 11).
    const Expected<std::string, Problem> text = readFileContents(fixture("three-partfields.xml"));
    QVERIFY(text.ok());
    const Loaded<std::vector<IsoxmlPartfield>> list = isoxmlPartfields(text.value(), "three-partfields.xml");
    QVERIFY(list.ok());
    QVERIFY(list.problems.empty());
    QCOMPARE(list.value->size(), std::size_t(3));
    const IsoxmlPartfield &plain = list.value->at(0);
    const IsoxmlPartfield &pond = list.value->at(1);
    const IsoxmlPartfield &orchard = list.value->at(2);
    QCOMPARE(plain.name, std::string("Upper Terrace"));
    QVERIFY(plain.hasBoundary);
    QCOMPARE(plain.holes, std::size_t(0));
    QCOMPARE(plain.obstacles, std::size_t(0));
    QCOMPARE(pond.id, std::string("PFD-12"));
    QCOMPARE(pond.area, 17986.0);
    QVERIFY(pond.hasBoundary);
    QCOMPARE(pond.holes, std::size_t(1));
    QCOMPARE(pond.obstacles, std::size_t(1));
    QCOMPARE(orchard.name, std::string("Orchard Corner"));
    QVERIFY(!orchard.hasBoundary); // a headland polygon is no boundary
    QCOMPARE(orchard.holes, std::size_t(0));

    // The counts are what the reader makes obstacles of: the pond and the pylon.
    IsoxmlChoice second;
    second.index = 1;
    second.obstacles = true;
    const Loaded<Field> read = fieldFromIsoxml(text.value(), "three-partfields.xml", second);
    QVERIFY(read.ok());
    QCOMPARE(read.value->obstacles.size(), pond.holes + pond.obstacles);
    IsoxmlChoice third;
    third.index = 2;
    const Loaded<Field> none = fieldFromIsoxml(text.value(), "three-partfields.xml", third);
    QVERIFY(!none.ok());
    QCOMPARE(none.problems.front().code, ProblemCode::IsoxmlNoBoundary);

    // obstacles.xml: one hole of the boundary and two PLNs of type 6.
    const Expected<std::string, Problem> obstacles = readFileContents(fixture("obstacles.xml"));
    QVERIFY(obstacles.ok());
    const Loaded<std::vector<IsoxmlPartfield>> one = isoxmlPartfields(obstacles.value(), "obstacles.xml");
    QVERIFY(one.ok());
    QCOMPARE(one.value->size(), std::size_t(1));
    QCOMPARE(one.value->front().holes, std::size_t(1));
    QCOMPARE(one.value->front().obstacles, std::size_t(2));
}

void TestIsoxml::openFileMakesProject()
{
    const Loaded<Project> project = openFile(fixture("two-partfields.xml"));
    QVERIFY(project.ok());
    QCOMPARE(project.value->name, std::string("Gärtnerweg"));
    QCOMPARE(project.value->field.boundary.size(), std::size_t(4));
    QVERIFY(validate(project.value->field).empty());
}

void TestIsoxml::decimalsAsTheSchemaAllows()
{
    // xs:decimal: a leading "+", white space around, no exponent needed; a comma is no decimal mark.
    const std::string points = R"(<PNT A="2" C="+42.150" D="24.750"/><PNT A="2" C=" 42.150 " D="24.7520"/>)"
                               R"(<PNT A="2" C="42.151" D="+24.752"/><PNT A="2" C="42.151" D="24.75"/>)";
    auto taskData = [](const std::string &pnts) {
        return R"(<?xml version="1.0"?><ISO11783_TaskData VersionMajor="4" VersionMinor="3" )"
               R"(ManagementSoftwareManufacturer="x" ManagementSoftwareVersion="1" DataTransferOrigin="1">)"
               R"(<PFD A="PFD1" C="Decimals" D="16000"><PLN A="1"><LSG A="1">)"
               + pnts + "</LSG></PLN></PFD></ISO11783_TaskData>";
    };
    const Loaded<Field> field = fieldFromIsoxml(taskData(points), "decimals.xml");
    QVERIFY(field.ok());
    QCOMPARE(field.value->boundary.size(), std::size_t(4));
    const std::string comma = R"(<PNT A="2" C="42,150" D="24.750"/><PNT A="2" C="42.150" D="24.752"/>)"
                              R"(<PNT A="2" C="42.151" D="24.752"/>)";
    const Loaded<Field> bad = fieldFromIsoxml(taskData(comma), "comma.xml");
    QVERIFY(!bad.ok());
    QCOMPARE(bad.problems.front().code, ProblemCode::IsoxmlBadAttribute);
    QCOMPARE(bad.problems.front().subject, std::string("PNT C"));
    QCOMPARE(bad.problems.front().detail, std::string("42,150"));
    QCOMPARE(bad.problems.front().line, 1);
}

void TestIsoxml::refused_data()
{
    const std::string head = "<?xml version=\"1.0\"?>\n<ISO11783_TaskData VersionMajor=\"4\" VersionMinor=\"3\" "
                             "ManagementSoftwareManufacturer=\"x\" ManagementSoftwareVersion=\"1\" DataTransferOrigin=\"1\">\n";
    const std::string ring = "<LSG A=\"1\"><PNT A=\"2\" C=\"42.150\" D=\"24.750\"/><PNT A=\"2\" C=\"42.150\" D=\"24.752\"/>"
                             "<PNT A=\"2\" C=\"42.151\" D=\"24.752\"/></LSG>\n";
    const std::string tail = "</ISO11783_TaskData>\n";
    QTest::addColumn<QByteArray>("text");
    QTest::addColumn<ProblemCode>("code");
    QTest::addColumn<int>("line");
    auto row = [](const char *name, const std::string &text, ProblemCode code, int line) {
        QTest::newRow(name) << QByteArray::fromStdString(text) << code << line;
    };
    row("no partfield", head + "<CTR A=\"CTR1\" B=\"c\"/>\n" + tail, ProblemCode::IsoxmlNoPartfield, 2);
    row("two boundaries", head + "<PFD A=\"PFD1\" C=\"f\" D=\"1\">\n<PLN A=\"1\">\n" + ring + "</PLN>\n<PLN A=\"1\">\n" + ring
            + "</PLN>\n</PFD>\n" + tail, ProblemCode::IsoxmlSeveralBoundaries, 8);
    row("a boundary without its line", head + "<PFD A=\"PFD1\" C=\"f\" D=\"1\">\n<PLN A=\"1\">\n</PLN>\n</PFD>\n" + tail,
        ProblemCode::IsoxmlNoBoundary, 4);
    row("a point without its longitude", head + "<PFD A=\"PFD1\" C=\"f\" D=\"1\">\n<PLN A=\"1\">\n<LSG A=\"1\">\n"
            + "<PNT A=\"2\" C=\"42.150\"/>\n</LSG>\n</PLN>\n</PFD>\n" + tail, ProblemCode::IsoxmlBadAttribute, 6);
    // A PNG's first 16 bytes end lines with CR LF, LF and a lone CR: the parser, finding no
    // element, reports the end, on line 4.
    row("not XML at all", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16), ProblemCode::XmlSyntax, 4);
    // Lone CRs end lines too: the declaration, an empty line, an empty line, then <PFD>.
    row("old Mac line ends", head.substr(0, 22) + "\r\r<PFD>" + tail, ProblemCode::XmlSyntax, 4);
    row("only white space", " \n\t\n", ProblemCode::FileEmpty, 0);
}

void TestIsoxml::refused()
{
    QFETCH(QByteArray, text);
    QFETCH(ProblemCode, code);
    QFETCH(int, line);
    const Loaded<Field> loaded = fieldFromIsoxml(text.toStdString(), "task.xml");
    QVERIFY(!loaded.ok());
    QVERIFY(!loaded.problems.empty());
    const Problem &p = loaded.problems.front();
    QVERIFY2(p.code == code, qPrintable(ProblemText::line(p)));
    QCOMPARE(p.file, std::string("task.xml"));
    QCOMPARE(p.line, line);
    QVERIFY(ProblemText::message(p) != ProblemText::tr("Unknown problem."));
}

void TestIsoxml::badFiles_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<ProblemCode>("code");
    QTest::addColumn<int>("line");
    QTest::newRow("end tags crossed") << QStringLiteral("bad-broken.xml") << ProblemCode::XmlSyntax << 8;
    QTest::newRow("no PLN of type 1") << QStringLiteral("bad-no-boundary.xml") << ProblemCode::IsoxmlNoBoundary << 5;
    QTest::newRow("a hole") << QStringLiteral("bad-hole.xml") << ProblemCode::IsoxmlHoles << 12;
    QTest::newRow("two distinct points") << QStringLiteral("bad-two-points.xml") << ProblemCode::FieldTooFewVertices << 6;
    QTest::newRow("latitude beyond 90") << QStringLiteral("bad-latitude.xml") << ProblemCode::IsoxmlBadAttribute << 8;
    QTest::newRow("KML, not task data") << QStringLiteral("bad-root.xml") << ProblemCode::IsoxmlNotTaskData << 2;
}

void TestIsoxml::badFiles()
{
    QFETCH(QString, file);
    QFETCH(ProblemCode, code);
    QFETCH(int, line);
    const std::string path = fixture(qPrintable(file));
    const Loaded<Field> loaded = loadField(path);
    QVERIFY(!loaded.ok());
    QVERIFY(!loaded.problems.empty());
    const Problem &p = loaded.problems.front();
    QVERIFY2(p.code == code, qPrintable(ProblemText::line(p)));
    QCOMPARE(p.file, path);
    QCOMPARE(p.line, line);
    QVERIFY(p.column > 0);
    const QString message = ProblemText::message(p);
    QVERIFY(!message.isEmpty());
    QVERIFY(message != ProblemText::tr("Unknown problem."));
    QVERIFY(ProblemText::line(p).contains(QStringLiteral("%1:%2:").arg(QString::fromStdString(path)).arg(line)));
}

void TestIsoxml::obstaclesRead()
{
    const std::string path = fixture("obstacles.xml");
    const Xmllint check = validateAgainstSchema(QString::fromStdString(path));
    QVERIFY2(check.exitCode == 0, qPrintable(check.output));
    QFile in(QString::fromStdString(path));
    QVERIFY(in.open(QIODevice::ReadOnly));
    const std::string text = in.readAll().toStdString();

    // Not asked for: the hole refused as before, at its line string.
    const Loaded<Field> plain = fieldFromIsoxml(text, path);
    QVERIFY(!plain.ok());
    QCOMPARE(plain.problems.size(), std::size_t(1));
    QCOMPARE(plain.problems.front().code, ProblemCode::IsoxmlHoles);
    QCOMPARE(plain.problems.front().line, 13);

    IsoxmlChoice choice;
    choice.obstacles = true;
    const Loaded<Field> loaded = fieldFromIsoxml(text, path, choice);
    QVERIFY2(loaded.ok(), loaded.problems.empty() ? "" : qPrintable(ProblemText::line(loaded.problems.front())));
    QVERIFY(loaded.problems.empty());
    const Field &field = *loaded.value;
    QCOMPARE(field.boundary.size(), std::size_t(4));
    QCOMPARE(field.obstacles.size(), std::size_t(3));
    QCOMPARE(field.obstacles[0].name, std::string());
    QCOMPARE(field.obstacles[1].name, std::string("Pylon 12"));
    QCOMPARE(field.obstacles[2].name, std::string("Old oak"));
    const std::size_t corners[] = {3, 4, 3}; // closing points dropped
    const std::vector<std::vector<Vec2>> written = {
        {{24.7508, 42.1504}, {24.7512, 42.1504}, {24.7510, 42.1506}},
        {{24.75020, 42.15020}, {24.75023, 42.15020}, {24.75023, 42.15023}, {24.75020, 42.15023}},
        {{24.7515, 42.1507}, {24.7516, 42.1507}, {24.7515, 42.1508}}};
    for (std::size_t i = 0; i < 3; ++i) {
        const Obstacle &obstacle = field.obstacles[i];
        QCOMPARE(obstacle.ring.size(), corners[i]);
        QCOMPARE(obstacle.margin, 0.0);
        // On the boundary's plane: back on the Earth where the file put them, within 1 mm.
        const Loaded<std::vector<Vec2>> back = projectToWgs84(obstacle.ring, *field.geo);
        QVERIFY(back.ok());
        for (std::size_t k = 0; k < corners[i]; ++k)
            QVERIFY(metresBetween((*back.value)[k], written[i][k]) < 1e-3);
    }
    // The pylon is about 2.5 m x 3.3 m (0.00003 deg each way at 42.15 deg N).
    Field pylon;
    pylon.boundary = field.obstacles[1].ring;
    const double expected = metresBetween(written[1][0], written[1][1]) * metresBetween(written[1][1], written[1][2]);
    QVERIFY2(std::abs(pylon.area() - expected) < 1e-3 * expected, qPrintable(QString::number(pylon.area())));
    QVERIFY(validate(field).empty());
}

void TestIsoxml::badObstaclePlaced()
{
    // An obstacle of type 6 reaching past the boundary's east side (24.752): refused at that point.
    const std::string text =
        "<?xml version=\"1.0\"?>\n<ISO11783_TaskData VersionMajor=\"4\" VersionMinor=\"3\" "
        "ManagementSoftwareManufacturer=\"x\" ManagementSoftwareVersion=\"1\" DataTransferOrigin=\"1\">\n"
        "<PFD A=\"PFD1\" C=\"f\" D=\"1\">\n<PLN A=\"1\">\n<LSG A=\"1\"><PNT A=\"2\" C=\"42.150\" D=\"24.750\"/>"
        "<PNT A=\"2\" C=\"42.150\" D=\"24.752\"/><PNT A=\"2\" C=\"42.151\" D=\"24.752\"/></LSG>\n</PLN>\n"
        "<PLN A=\"6\" B=\"Shed\">\n<LSG A=\"1\">\n<PNT A=\"2\" C=\"42.1502\" D=\"24.7515\"/>\n"
        "<PNT A=\"2\" C=\"42.1502\" D=\"24.7530\"/>\n<PNT A=\"2\" C=\"42.1503\" D=\"24.7515\"/>\n</LSG>\n</PLN>\n"
        "<PLN A=\"6\"/>\n</PFD>\n</ISO11783_TaskData>\n";
    IsoxmlChoice choice;
    choice.obstacles = true;
    const Loaded<Field> loaded = fieldFromIsoxml(text, "task.xml", choice);
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(2));
    const Problem &outside = loaded.problems[0];
    QCOMPARE(outside.code, ProblemCode::ObstacleOutsideField);
    QCOMPARE(outside.index, 0);
    QCOMPARE(outside.otherIndex, 1);
    QCOMPARE(outside.file, std::string("task.xml"));
    QCOMPARE(outside.line, 10); // the PNT at 24.7530
    // A PLN of type 6 without a line string: an obstacle of no corners, at the PLN.
    const Problem &empty = loaded.problems[1];
    QCOMPARE(empty.code, ProblemCode::ObstacleTooFewVertices);
    QCOMPARE(empty.index, 1);
    QCOMPARE(empty.line, 14);
    for (const Problem &p : loaded.problems)
        QVERIFY(ProblemText::message(p) != ProblemText::tr("Unknown problem."));
}

void TestIsoxml::exportWritesObstacles()
{
    // The planner refuses obstacles for now, so the plan of the hexagon gets them by hand.
    Plan plan = planOf(shiehHexagonField(), shiehPreset());
    QVERIFY(!plan.passes.empty());
    plan.field.obstacles.push_back(Obstacle {"Pond", {{90.0, 60.0}, {110.0, 60.0}, {110.0, 80.0}, {90.0, 80.0}}, 2.0});
    plan.field.obstacles.push_back(Obstacle {"", {{50.0, 40.0}, {50.4, 40.0}, {50.4, 40.4}}, 0.0});
    QVERIFY(validate(plan.field).empty());

    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    IsoxmlExportOptions options;
    options.referencePoint = kYambol;
    const Problems written = writeIsoxml(dir.path().toStdString(), plan, options);
    QVERIFY2(written.empty(), written.empty() ? "" : qPrintable(ProblemText::line(written.front())));
    const QString file = dir.filePath(QStringLiteral("TASKDATA.XML"));
    const Xmllint check = validateAgainstSchema(file);
    QVERIFY2(check.exitCode == 0, qPrintable(check.output));

    QFile in(file);
    QVERIFY(in.open(QIODevice::ReadOnly));
    const std::string text = in.readAll().toStdString();
    QVERIFY(text.find("<PLN A=\"6\" B=\"Pond\" C=\"400\"") != std::string::npos);
    // The partfield's area is the land to work: the hexagon less the pond and the pylon.
    QVERIFY(text.find(QStringLiteral("D=\"%1\"").arg(std::round(plan.field.netArea())).toStdString()) != std::string::npos);

    IsoxmlChoice choice;
    choice.obstacles = true;
    const Loaded<Field> back = fieldFromIsoxml(text, file.toStdString(), choice);
    QVERIFY2(back.ok(), back.problems.empty() ? "" : qPrintable(ProblemText::line(back.problems.front())));
    QCOMPARE(back.value->obstacles.size(), std::size_t(2));
    const GeoReference original {kYambol.x(), kYambol.y(), localPlaneDefinition(kYambol.x(), kYambol.y())};
    for (std::size_t i = 0; i < 2; ++i) {
        const Obstacle &was = plan.field.obstacles[i];
        const Obstacle &is = back.value->obstacles[i];
        QCOMPARE(is.name, was.name);
        Field a, b;
        a.boundary = was.ring;
        b.boundary = is.ring;
        QVERIFY(largestCornerDistance(onEarth(a, original), onEarth(b, *back.value->geo)) < kRoundTripTolerance);
    }
    // Without asking, the obstacles of type 6 are not read and the boundary comes in alone.
    const Loaded<Field> plain = fieldFromIsoxml(text, file.toStdString());
    QVERIFY(plain.ok());
    QVERIFY(plain.value->obstacles.empty());
}

QTEST_GUILESS_MAIN(TestIsoxml)
#include "test_isoxml.moc"
