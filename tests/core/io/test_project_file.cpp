// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/project_file.h"

#include "io/projection.h"
#include "model/presets.h"

#include <QTest>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <csignal>
#include <sys/resource.h>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::Project)

namespace {

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

#define COMPARE_BITS(a, b) QCOMPARE(bits(a), bits(b))

void compareOptional(const std::optional<double> &a, const std::optional<double> &b)
{
    QCOMPARE(a.has_value(), b.has_value());
    if (a)
        COMPARE_BITS(*a, *b);
}

// Every member of every struct, doubles bit for bit.
void compareProjects(const Project &a, const Project &b)
{
    QCOMPARE(a.name, b.name);
    QCOMPARE(a.field.name, b.field.name);
    QCOMPARE(a.field.boundary.size(), b.field.boundary.size());
    for (std::size_t i = 0; i < a.field.boundary.size(); ++i) {
        COMPARE_BITS(a.field.boundary[i].x(), b.field.boundary[i].x());
        COMPARE_BITS(a.field.boundary[i].y(), b.field.boundary[i].y());
    }
    QCOMPARE(a.field.geo.has_value(), b.field.geo.has_value());
    if (a.field.geo) {
        COMPARE_BITS(a.field.geo->originLongitude, b.field.geo->originLongitude);
        COMPARE_BITS(a.field.geo->originLatitude, b.field.geo->originLatitude);
        QCOMPARE(a.field.geo->projection, b.field.geo->projection);
    }
    const Machine &m = a.machine, &n = b.machine;
    QCOMPARE(m.name, n.name);
    COMPARE_BITS(m.tractorLength, n.tractorLength);
    COMPARE_BITS(m.tractorWidth, n.tractorWidth);
    COMPARE_BITS(m.forwardSpeed, n.forwardSpeed);
    COMPARE_BITS(m.reverseSpeed, n.reverseSpeed);
    COMPARE_BITS(m.turningSpeed, n.turningSpeed);
    COMPARE_BITS(m.gearShiftTime, n.gearShiftTime);
    COMPARE_BITS(m.turningRadius, n.turningRadius);
    COMPARE_BITS(m.implementWidth, n.implementWidth);
    COMPARE_BITS(m.passSpacing, n.passSpacing);
    COMPARE_BITS(m.implementOffset, n.implementOffset);
    QCOMPARE(m.hitch, n.hitch);
    COMPARE_BITS(m.kinematicLength, n.kinematicLength);
    compareOptional(m.curveSpeed, n.curveSpeed);
    compareOptional(m.straightSpeed, n.straightSpeed);
    const PlanSettings &s = a.settings, &t = b.settings;
    QCOMPARE(s.method, t.method);
    compareOptional(s.headlandWidth, t.headlandWidth);
    compareOptional(s.bandWidth, t.bandWidth);
    QCOMPARE(s.zones, t.zones);
    QCOMPARE(s.startNode, t.startNode);
    QCOMPARE(s.continuousTurns, t.continuousTurns);
    QCOMPARE(s.returnTurns, t.returnTurns);
    QCOMPARE(s.policy, t.policy);
    QCOMPARE(s.coverRemainder, t.coverRemainder);
    QCOMPARE(s.boundary, t.boundary);
    COMPARE_BITS(s.boundaryMargin, t.boundaryMargin);
    QCOMPARE(s.cellDirections, t.cellDirections);
    QCOMPARE(s.direction.mode, t.direction.mode);
    if (s.direction.mode == DrivingDirection::Mode::Angle)
        COMPARE_BITS(s.direction.angle, t.direction.angle);
}

Project shiehProject()
{
    const Preset preset = shiehPreset();
    return Project {"Shieh 1993 example", shiehHexagonField(), preset.machine, preset.settings};
}

// A convex field with awkward coordinates: vertices on a circle at jittered angles.
Field randomField(std::mt19937_64 &random)
{
    std::uniform_real_distribution<double> jitter(-0.15, 0.15), offset(-5e4, 5e4), radius(20.0, 400.0);
    const double r = radius(random);
    const Vec2 centre(offset(random), offset(random));
    Field field;
    field.name = "random";
    const int corners = 3 + int(random() % 10);
    for (int i = 0; i < corners; ++i)
        field.boundary.push_back(centre + r * unitVector(kTwoPi * (i + jitter(random)) / corners));
    return field;
}

Machine randomMachine(std::mt19937_64 &random)
{
    std::uniform_real_distribution<double> size(0.1, 20.0), speed(0.05, 15.0), time(0.0, 60.0);
    Machine m;
    m.name = "random machine";
    m.tractorLength = size(random);
    m.tractorWidth = size(random);
    m.forwardSpeed = speed(random);
    m.reverseSpeed = speed(random);
    m.turningSpeed = speed(random);
    m.gearShiftTime = time(random);
    m.turningRadius = size(random);
    m.implementWidth = size(random);
    m.passSpacing = m.implementWidth * std::uniform_real_distribution<double>(0.5, 1.0)(random);
    m.implementOffset = size(random);
    m.hitch = Hitch::Trailed;
    m.kinematicLength = size(random);
    m.curveSpeed = speed(random);
    m.straightSpeed = speed(random);
    return m;
}

Project roundTripped(const Project &project, std::string *text = nullptr)
{
    const std::string json = projectToJson(project);
    if (text)
        *text = json;
    const Loaded<Project> loaded = projectFromJson(json, "memory.furrow");
    for (const Problem &p : loaded.problems)
        qWarning("%s at %s: code %d", p.file.c_str(), p.jsonPath.c_str(), int(p.code));
    if (!loaded.ok() || !loaded.problems.empty())
        return Project {"(failed to load)", {}, {}, {}};
    return *loaded.value;
}

std::string readAll(const std::string &path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> entries(const QString &directory)
{
    std::vector<std::string> names;
    for (const auto &entry : std::filesystem::directory_iterator(directory.toStdString()))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

class TestProjectFile : public QObject {
    Q_OBJECT

private slots:
    void roundTripIsExact_data();
    void roundTripIsExact();
    void directionAnglesRoundTripExactly();
    void writtenTextIsStableAndReadable();
    void missingOptionalKeysTakeTheDefaults();
    void everyProblemIsFound();
    void boundarySettingsAreChecked();
    void cellDirectionsAreChecked();
    void saveAndLoadAFile();
    void saveIntoMissingDirectoryFails();
    void saveOverADirectoryFailsAndLeavesNoTemporaryFile();
    void failedWriteKeepsTheOldFile();
    void saveKeepsPermissionsAndSymbolicLinks();
    void loadReportsUnreadableFiles();
};

void TestProjectFile::roundTripIsExact_data()
{
    QTest::addColumn<Project>("project");

    QTest::newRow("Shieh 1993 preset") << shiehProject();

    const Preset trendafilov = trendafilovPreset();
    Project withGeo {"Trendafilov 2018 near Yambol", shiehHexagonField(), trendafilov.machine, trendafilov.settings};
    withGeo.settings.bandWidth = std::nullopt;
    withGeo.settings.headlandWidth = std::nullopt;
    withGeo.field.geo = GeoReference {26.5, 42.5, localPlaneDefinition(26.5, 42.5)};
    QTest::newRow("geo reference, optional speeds, auto widths") << withGeo;

    // Every value of every enumeration, spread over eight projects.
    const std::vector<Method> methods {Method::Continuous, Method::Return};
    const std::vector<ContinuousTurns> continuous {ContinuousTurns::Any, ContinuousTurns::L, ContinuousTurns::Delta,
                                                   ContinuousTurns::Alpha};
    const std::vector<ReturnTurns> returns {ReturnTurns::Any, ReturnTurns::U, ReturnTurns::Reverse,
                                            ReturnTurns::Figure8, ReturnTurns::Omega, ReturnTurns::OblongPear,
                                            ReturnTurns::ShortenedPear, ReturnTurns::Eight};
    const std::vector<DrivingDirection::Mode> modes {DrivingDirection::Mode::GuidingEdge, DrivingDirection::Mode::Angle,
                                                     DrivingDirection::Mode::Auto};
    for (std::size_t k = 0; k < returns.size(); ++k) {
        Project p = shiehProject();
        p.settings.method = methods[k % 2];
        p.settings.continuousTurns = continuous[k % 4];
        p.settings.returnTurns = returns[k];
        p.settings.policy = (k / 2) % 2 ? TurnPolicy::Fastest : TurnPolicy::Paper;
        p.settings.coverRemainder = k % 5 != 0;
        p.settings.direction.mode = modes[k % 3];
        p.settings.direction.angle = modes[k % 3] == DrivingDirection::Mode::Angle ? radians(12.5 * double(k)) : 0.0;
        p.settings.zones = {ZoneMethod::Gathering, ZoneMethod::Casting, ZoneMethod::Sequencing, ZoneMethod::Casting};
        p.settings.startNode = 1 + int(k % 6);
        p.machine.hitch = k % 2 ? Hitch::Trailed : Hitch::Mounted;
        p.machine.kinematicLength = k % 2 ? 2.75 : 0.0;
        p.settings.boundary = (k / 2) % 2 ? BoundaryKind::Soft : BoundaryKind::Hard;
        p.settings.boundaryMargin = 0.1 * double(k);
        p.settings.cellDirections = (k / 4) % 2 ? CellDirections::PerCell : CellDirections::Field;
        QTest::addRow("enumerations %zu", k) << p;
    }

    std::mt19937_64 random(1993);
    for (int i = 0; i < 20; ++i) {
        Project p;
        p.name = "random " + std::to_string(i);
        p.field = randomField(random);
        p.machine = randomMachine(random);
        std::uniform_real_distribution<double> width(0.5, 500.0), angle(-kPi, kPi), longitude(-180, 180), latitude(-85, 85);
        p.settings.method = Method::Return;
        p.settings.headlandWidth = width(random);
        p.settings.bandWidth = width(random);
        p.settings.direction = DrivingDirection {DrivingDirection::Mode::Angle, angle(random)};
        p.settings.boundaryMargin = std::uniform_real_distribution<double>(0.0, kMaximumBoundaryMargin)(random);
        const double lon = longitude(random), lat = latitude(random);
        p.field.geo = GeoReference {lon, lat, localPlaneDefinition(lon, lat)};
        QTest::addRow("random %d", i) << p;
    }

    Project odd = shiehProject();
    odd.name = "Поле «Север» \"quoted\" \\ / 🚜\ttab";
    odd.field.name = "";
    odd.machine.name = "名前";
    odd.machine.gearShiftTime = 0.0;
    odd.machine.implementOffset = -0.0; // negative zero must come back negative
    odd.field.boundary = {{1e-300, 0.0}, {100.0 + 1e-13, 5e-324}, {100.0, 100.0}, {0.1 + 0.2, 100.0}};
    QTest::newRow("odd text and numbers") << odd;
}

void TestProjectFile::roundTripIsExact()
{
    QFETCH(Project, project);
    compareProjects(roundTripped(project), project);
}

void TestProjectFile::directionAnglesRoundTripExactly()
{
    std::mt19937_64 random(42);
    Project p = shiehProject();
    p.settings.direction.mode = DrivingDirection::Mode::Angle;
    std::uniform_real_distribution<double> angle(-2.0 * kPi, 2.0 * kPi);
    for (int i = 0; i < 2000; ++i) {
        p.settings.direction.angle = i % 2 ? angle(random) : radians(double(i % 360));
        if (i % 7 == 0)
            p.settings.direction.angle = std::nextafter(p.settings.direction.angle, 10.0);
        COMPARE_BITS(roundTripped(p).settings.direction.angle, p.settings.direction.angle);
    }
    // Whole degrees given by people are written as such.
    p.settings.direction.angle = radians(30.0);
    std::string text;
    roundTripped(p, &text);
    QVERIFY(text.find("\"direction\": 30\n") != std::string::npos);
    p.settings.direction.angle = radians(-112.5);
    roundTripped(p, &text);
    QVERIFY(text.find("\"direction\": -112.5\n") != std::string::npos);
}

void TestProjectFile::writtenTextIsStableAndReadable()
{
    std::string first;
    const Project back = roundTripped(shiehProject(), &first);
    QCOMPARE(projectToJson(back), first);
    QVERIFY(first.find("\"schema_version\": 1,") != std::string::npos);
    QVERIFY(first.find("\"turning_radius_m\": 1.4,") != std::string::npos);
    QVERIFY(first.find("\"forward_speed_mps\": 0.9,") != std::string::npos);
    QVERIFY(first.find("      [95, 10],\n") != std::string::npos);
    QVERIFY(first.find("\"zones\": [\"sequencing\"]") != std::string::npos);
    // Optional speeds are only written when set.
    QVERIFY(first.find("curve_speed_mps") == std::string::npos);
}

void TestProjectFile::missingOptionalKeysTakeTheDefaults()
{
    const std::string text = R"({
  "schema_version": 1,
  "name": "minimal",
  "field": {"name": "square", "boundary": [[0, 0], [100, 0], [100, 100], [0, 100]]},
  "machine": {"tractor_length_m": 4, "tractor_width_m": 2, "forward_speed_mps": 2, "reverse_speed_mps": 1,
              "turning_speed_mps": 1.5, "gear_shift_time_s": 3, "turning_radius_m": 5, "implement_width_m": 6,
              "pass_spacing_m": 6, "implement_offset_m": 1, "kinematic_length_m": 0, "hitch": "mounted"}
})";
    const Loaded<Project> loaded = projectFromJson(text, "minimal.furrow");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    const Project &p = *loaded.value;
    QCOMPARE(p.machine.name, std::string());
    QVERIFY(!p.machine.curveSpeed && !p.machine.straightSpeed);
    QCOMPARE(p.machine.effectiveCurveSpeed(), 1.5);
    QCOMPARE(p.machine.turningRadius, 5.0);
    QVERIFY(!p.field.geo);
    Project expected = p;
    expected.settings = PlanSettings {};
    compareProjects(p, expected);
}

void TestProjectFile::everyProblemIsFound()
{
    // Several independent problems in one file are all reported, in file order.
    std::string text = projectToJson(shiehProject());
    auto replace = [&](const std::string &from, const std::string &to) {
        const auto at = text.find(from);
        QVERIFY(at != std::string::npos);
        text.replace(at, from.size(), to);
    };
    replace("\"tractor_width_m\": 1", "\"tractor_width_m\": \"wide\"");
    replace("\"policy\": \"paper\"", "\"policy\": \"cheapest\"");
    replace("\"method\": \"continuous\"", "\"method\": 2");
    const Loaded<Project> loaded = projectFromJson(text, "several.furrow");
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(3));
    QCOMPARE(loaded.problems[0].code, ProblemCode::JsonWrongType);
    QCOMPARE(loaded.problems[0].jsonPath, std::string("/machine/tractor_width_m"));
    QCOMPARE(loaded.problems[1].code, ProblemCode::JsonWrongType);
    QCOMPARE(loaded.problems[1].jsonPath, std::string("/plan/method"));
    QCOMPARE(loaded.problems[2].code, ProblemCode::JsonUnknownValue);
    QCOMPARE(loaded.problems[2].jsonPath, std::string("/plan/policy"));
    QCOMPARE(loaded.problems[2].detail, std::string("cheapest"));
    QCOMPARE(loaded.problems[2].subject, std::string("paper, fastest"));
    for (const Problem &p : loaded.problems)
        QCOMPARE(p.file, std::string("several.furrow"));
}

void TestProjectFile::boundarySettingsAreChecked()
{
    // Written as words and C-locale numbers; a file without them is soft with no margin, as
    // it was planned (missingOptionalKeysTakeTheDefaults); wrong values are found where they are.
    QCOMPARE(PlanSettings {}.boundary, BoundaryKind::Soft);
    QCOMPARE(PlanSettings {}.boundaryMargin, 0.0);
    Project project = shiehProject();
    project.settings.boundary = BoundaryKind::Soft;
    project.settings.boundaryMargin = 0.75;
    std::string text = projectToJson(project);
    QVERIFY(text.find("\"boundary\": \"soft\"") != std::string::npos);
    QVERIFY(text.find("\"boundary_margin_m\": 0.75") != std::string::npos);
    auto replace = [&](const std::string &from, const std::string &to) {
        const auto at = text.find(from);
        QVERIFY(at != std::string::npos);
        text.replace(at, from.size(), to);
    };
    replace("\"boundary\": \"soft\"", "\"boundary\": \"fence\"");
    replace("\"boundary_margin_m\": 0.75", "\"boundary_margin_m\": \"wide\"");
    const Loaded<Project> loaded = projectFromJson(text, "boundary.furrow");
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(2));
    QCOMPARE(loaded.problems[0].code, ProblemCode::JsonUnknownValue);
    QCOMPARE(loaded.problems[0].jsonPath, std::string("/plan/boundary"));
    QCOMPARE(loaded.problems[0].subject, std::string("hard, soft"));
    QCOMPARE(loaded.problems[1].code, ProblemCode::JsonWrongType);
    QCOMPARE(loaded.problems[1].jsonPath, std::string("/plan/boundary_margin_m"));
    // A negative margin is a number, refused by the settings' validation with its name.
    PlanSettings negative;
    negative.boundaryMargin = -0.5;
    const Problems problems = validate(negative);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems[0].code, ProblemCode::ParameterNegative);
    QCOMPARE(problems[0].subject, std::string("boundary_margin_m"));
    negative.boundaryMargin = 2.0 * kMaximumBoundaryMargin;
    QCOMPARE(validate(negative).at(0).code, ProblemCode::ParameterTooLarge);
    negative.boundaryMargin = std::numeric_limits<double>::quiet_NaN();
    QCOMPARE(validate(negative).at(0).code, ProblemCode::ParameterNotFinite);
}

void TestProjectFile::cellDirectionsAreChecked()
{
    // Written always, as a word; a file from before it reads as one direction for the whole
    // field, as it was planned.
    QCOMPARE(PlanSettings {}.cellDirections, CellDirections::Field);
    Project project = shiehProject();
    QVERIFY(projectToJson(project).find("\"cell_directions\": \"field\"") != std::string::npos);
    project.settings.cellDirections = CellDirections::PerCell;
    std::string text = projectToJson(project);
    const std::string written = "\"cell_directions\": \"per_cell\"";
    const std::size_t at = text.find(written);
    QVERIFY(at != std::string::npos);
    QCOMPARE(roundTripped(project).settings.cellDirections, CellDirections::PerCell);

    // Its line removed whole (a member followed by others: it ends in a comma).
    std::string old = text;
    const std::size_t lineStart = old.rfind('\n', at) + 1;
    const std::size_t lineEnd = old.find('\n', at);
    QCOMPARE(old.substr(at + written.size(), lineEnd - at - written.size()), std::string(","));
    old.erase(lineStart, lineEnd + 1 - lineStart);
    QVERIFY(old.find("cell_directions") == std::string::npos);
    const Loaded<Project> withoutIt = projectFromJson(old, "old.furrow");
    QVERIFY2(withoutIt.ok() && withoutIt.problems.empty(), old.c_str());
    QCOMPARE(withoutIt.value->settings.cellDirections, CellDirections::Field);

    // A wrong word and a wrong type, each found where it is: file, line, column, JSON path.
    const int line = int(std::count(text.begin(), text.begin() + std::ptrdiff_t(at), '\n')) + 1;
    const int column = int(at - text.rfind('\n', at)) + int(std::string("\"cell_directions\": ").size());
    std::string bad = text;
    bad.replace(at, written.size(), "\"cell_directions\": \"each\"");
    const Loaded<Project> badWord = projectFromJson(bad, "cells.furrow");
    QVERIFY(!badWord.ok());
    QCOMPARE(badWord.problems.size(), std::size_t(1));
    QCOMPARE(badWord.problems[0].code, ProblemCode::JsonUnknownValue);
    QCOMPARE(badWord.problems[0].file, std::string("cells.furrow"));
    QCOMPARE(badWord.problems[0].line, line);
    QCOMPARE(badWord.problems[0].column, column);
    QCOMPARE(badWord.problems[0].jsonPath, std::string("/plan/cell_directions"));
    QCOMPARE(badWord.problems[0].detail, std::string("each"));
    QCOMPARE(badWord.problems[0].subject, std::string("field, per_cell"));
    bad = text;
    bad.replace(at, written.size(), "\"cell_directions\": 2");
    const Loaded<Project> badType = projectFromJson(bad, "cells.furrow");
    QVERIFY(!badType.ok());
    QCOMPARE(badType.problems.size(), std::size_t(1));
    QCOMPARE(badType.problems[0].code, ProblemCode::JsonWrongType);
    QCOMPARE(badType.problems[0].line, line);
    QCOMPARE(badType.problems[0].column, column);
    QCOMPARE(badType.problems[0].jsonPath, std::string("/plan/cell_directions"));
}

void TestProjectFile::saveAndLoadAFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("field.furrow").toStdString();
    QVERIFY(saveProject(shiehProject(), path).empty());
    const Loaded<Project> loaded = loadProject(path);
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    compareProjects(*loaded.value, shiehProject());
    QCOMPARE(readAll(path), projectToJson(shiehProject()));
    QCOMPARE(entries(dir.path()), std::vector<std::string> {"field.furrow"});
}

void TestProjectFile::saveIntoMissingDirectoryFails()
{
    QTemporaryDir dir;
    const std::string path = dir.filePath("no/such/dir/field.furrow").toStdString();
    const Problems problems = saveProject(shiehProject(), path);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems[0].code, ProblemCode::FileWriteFailed);
    QCOMPARE(problems[0].file, path);
    QCOMPARE(problems[0].detail, std::string("No such file or directory"));
    QVERIFY(entries(dir.path()).empty());
}

void TestProjectFile::saveOverADirectoryFailsAndLeavesNoTemporaryFile()
{
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkdir("taken.furrow"));
    const Problems problems = saveProject(shiehProject(), dir.filePath("taken.furrow").toStdString());
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems[0].code, ProblemCode::FileWriteFailed);
    QCOMPARE(problems[0].detail, std::string("Is a directory"));
    QCOMPARE(entries(dir.path()), std::vector<std::string> {"taken.furrow"});
    QVERIFY(QFileInfo(dir.filePath("taken.furrow")).isDir());
}

void TestProjectFile::failedWriteKeepsTheOldFile()
{
    // The write itself fails half-way (a file size limit, which binds root too): the old
    // project must stay whole and no temporary file may remain.
    QTemporaryDir dir;
    const std::string path = dir.filePath("field.furrow").toStdString();
    Project old = shiehProject();
    old.name = "old";
    QVERIFY(saveProject(old, path).empty());
    const std::string before = readAll(path);

    Project big = shiehProject();
    big.name = std::string(4096, 'x');
    rlimit saved {};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &saved), 0);
    rlimit small = saved;
    small.rlim_cur = 512; // bytes: less than the new file, more than nothing
    const auto previousHandler = std::signal(SIGXFSZ, SIG_IGN);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const Problems problems = saveProject(big, path);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &saved), 0);
    std::signal(SIGXFSZ, previousHandler);

    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems[0].code, ProblemCode::FileWriteFailed);
    QCOMPARE(problems[0].detail, std::string("File too large"));
    QCOMPARE(readAll(path), before);
    QCOMPARE(entries(dir.path()), std::vector<std::string> {"field.furrow"});
    QCOMPARE(loadProject(path).value->name, std::string("old"));
}

void TestProjectFile::saveKeepsPermissionsAndSymbolicLinks()
{
    QTemporaryDir dir;
    const std::string real = dir.filePath("real.furrow").toStdString();
    const std::string link = dir.filePath("link.furrow").toStdString();
    QVERIFY(saveProject(shiehProject(), real).empty());
    namespace fs = std::filesystem;
    fs::permissions(real, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    fs::create_symlink("real.furrow", link);

    Project changed = shiehProject();
    changed.name = "changed";
    QVERIFY(saveProject(changed, link).empty());
    QVERIFY(fs::is_symlink(link));
    QCOMPARE(loadProject(real).value->name, std::string("changed"));
    QCOMPARE(fs::status(real).permissions() & fs::perms::all,
             fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    QCOMPARE(entries(dir.path()), (std::vector<std::string> {"link.furrow", "real.furrow"}));
}

void TestProjectFile::loadReportsUnreadableFiles()
{
    QTemporaryDir dir;
    const std::string missing = dir.filePath("missing.furrow").toStdString();
    Loaded<Project> loaded = loadProject(missing);
    QVERIFY(!loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(1));
    QCOMPARE(loaded.problems[0].code, ProblemCode::FileUnreadable);
    QCOMPARE(loaded.problems[0].detail, std::string("No such file or directory"));
    QCOMPARE(loaded.problems[0].file, missing);

    loaded = loadProject(dir.path().toStdString());
    QCOMPARE(loaded.problems.at(0).code, ProblemCode::FileUnreadable);
    QCOMPARE(loaded.problems.at(0).detail, std::string("Is a directory"));

    // A file just over the size limit is refused without being read.
    const std::string large = dir.filePath("large.furrow").toStdString();
    { std::ofstream(large) << "{}"; }
    std::filesystem::resize_file(large, 50'000'001);
    loaded = loadProject(large);
    QCOMPARE(loaded.problems.at(0).code, ProblemCode::FileTooLarge);
    QCOMPARE(loaded.problems.at(0).values, (std::vector<double> {50'000'001.0, 50'000'000.0}));
}

QTEST_GUILESS_MAIN(TestProjectFile)
#include "test_project_file.moc"
