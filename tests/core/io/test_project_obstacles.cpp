// SPDX-License-Identifier: GPL-3.0-or-later
// Obstacles in .furrow project files (issue 11): written and read back bit for bit, files
// from before obstacles still read, bad obstacle data found where it stands in the file.
#include "io/project_file.h"

#include "model/presets.h"

#include <QTest>

#include <bit>
#include <cmath>
#include <cstdint>
#include <random>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

std::uint64_t bits(double value) { return std::bit_cast<std::uint64_t>(value); }

void compareRings(const std::vector<Vec2> &a, const std::vector<Vec2> &b)
{
    QCOMPARE(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        QCOMPARE(bits(a[i].x()), bits(b[i].x()));
        QCOMPARE(bits(a[i].y()), bits(b[i].y()));
    }
}

// Shieh's hexagon with a pond and a pylon; `random` jitters every number to awkward doubles.
Project projectWithObstacles(std::mt19937_64 *random = nullptr)
{
    const Preset preset = shiehPreset();
    Project project {"obstacles", shiehHexagonField(), preset.machine, preset.settings};
    project.field.obstacles.push_back(
        Obstacle {"pond \"north\" – étang", {{90.0, 60.0}, {110.0, 60.0}, {110.0, 80.0}, {90.0, 80.0}}, 2.5});
    project.field.obstacles.push_back(Obstacle {"", {{50.0, 40.0}, {50.4, 40.0}, {50.4, 40.4}}, 0.1 + 0.2});
    if (random) {
        std::uniform_real_distribution<double> jitter(-0.49, 0.49);
        for (Obstacle &obstacle : project.field.obstacles) {
            for (Vec2 &p : obstacle.ring)
                p += Vec2(jitter(*random) * 1e-3, jitter(*random) * 1e-3);
            obstacle.margin = std::abs(obstacle.margin + jitter(*random));
        }
    }
    return project;
}

// A project around the obstacles given as JSON text.
std::string fileWithObstacles(const std::string &obstacles)
{
    return R"({
  "schema_version": 1,
  "name": "obstacles",
  "field": {"name": "square", "boundary": [[0, 0], [100, 0], [100, 100], [0, 100]],
            "obstacles": )" + obstacles + R"(},
  "machine": {"tractor_length_m": 4, "tractor_width_m": 2, "forward_speed_mps": 2, "reverse_speed_mps": 1,
              "turning_speed_mps": 1.5, "gear_shift_time_s": 3, "turning_radius_m": 5, "implement_width_m": 6,
              "pass_spacing_m": 6, "implement_offset_m": 1, "kinematic_length_m": 0, "hitch": "mounted"}
})";
}

// The text at a problem's line and column (both 1-based).
std::string textAt(const std::string &text, int line, int column)
{
    std::size_t at = 0;
    for (int l = 1; l < line && at != std::string::npos; ++l)
        at = text.find('\n', at) + 1;
    return at == std::string::npos ? std::string() : text.substr(at + std::size_t(column - 1), 12);
}

} // namespace

class TestProjectObstacles : public QObject {
    Q_OBJECT

private slots:
    void roundTripIsExact();
    void randomObstaclesRoundTripExactly();
    void fieldWithoutObstaclesIsWrittenAsBefore();
    void nameAndMarginAreOptional();
    void badObstacleData_data();
    void badObstacleData();
    void unknownKeyIsAWarning();
};

void TestProjectObstacles::roundTripIsExact()
{
    const Project project = projectWithObstacles();
    const std::string text = projectToJson(project);
    QVERIFY(text.find("\"obstacles\"") != std::string::npos);
    QVERIFY(text.find("\"margin_m\": 2.5") != std::string::npos);
    QVERIFY(text.find("\"margin_m\": 0.30000000000000004") != std::string::npos); // shortest exact text
    const Loaded<Project> loaded = projectFromJson(text, "obstacles.furrow");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QVERIFY(*loaded.value == project);
    QCOMPARE(loaded.value->field.obstacles.size(), std::size_t(2));
    QCOMPARE(loaded.value->field.obstacles[0].name, project.field.obstacles[0].name);
    QCOMPARE(projectToJson(*loaded.value), text);
}

void TestProjectObstacles::randomObstaclesRoundTripExactly()
{
    std::mt19937_64 random(11);
    for (int trial = 0; trial < 50; ++trial) {
        const Project project = projectWithObstacles(&random);
        const Loaded<Project> loaded = projectFromJson(projectToJson(project), "random.furrow");
        QVERIFY(loaded.ok());
        QCOMPARE(loaded.value->field.obstacles.size(), project.field.obstacles.size());
        for (std::size_t i = 0; i < project.field.obstacles.size(); ++i) {
            compareRings(loaded.value->field.obstacles[i].ring, project.field.obstacles[i].ring);
            QCOMPARE(bits(loaded.value->field.obstacles[i].margin), bits(project.field.obstacles[i].margin));
        }
        QVERIFY(*loaded.value == project);
    }
}

void TestProjectObstacles::fieldWithoutObstaclesIsWrittenAsBefore()
{
    const Preset preset = shiehPreset();
    const Project plain {"plain", shiehHexagonField(), preset.machine, preset.settings};
    const std::string text = projectToJson(plain);
    QVERIFY(text.find("obstacles") == std::string::npos);
    QVERIFY(text.find("\"schema_version\": 1,") != std::string::npos);
    const Loaded<Project> loaded = projectFromJson(text, "plain.furrow");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.value->field.obstacles.empty());
    QVERIFY(*loaded.value == plain);

    // An empty list reads as no obstacles.
    const Loaded<Project> empty = projectFromJson(fileWithObstacles("[]"), "empty.furrow");
    QVERIFY(empty.ok());
    QVERIFY(empty.problems.empty());
    QVERIFY(empty.value->field.obstacles.empty());
}

void TestProjectObstacles::nameAndMarginAreOptional()
{
    const Loaded<Project> loaded = projectFromJson(fileWithObstacles(R"([{"ring": [[40, 40], [60, 40], [50, 60]]}])"),
                                                   "minimal.furrow");
    QVERIFY(loaded.ok());
    QVERIFY(loaded.problems.empty());
    QCOMPARE(loaded.value->field.obstacles.size(), std::size_t(1));
    const Obstacle &obstacle = loaded.value->field.obstacles.front();
    QCOMPARE(obstacle.name, std::string());
    QCOMPARE(obstacle.margin, 0.0);
    QCOMPARE(obstacle.ring.size(), std::size_t(3));
    QCOMPARE(obstacle.ring[2], Vec2(50.0, 60.0));
}

void TestProjectObstacles::badObstacleData_data()
{
    QTest::addColumn<QString>("obstacles");  // the JSON of field/obstacles
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<QString>("jsonPath");
    QTest::addColumn<QString>("textThere"); // what the file holds at the problem's line and column

    using C = ProblemCode;
    const QString ring = QStringLiteral(R"("ring": [[40, 40], [60, 40], [50, 60]])");
    QTest::newRow("not a list") << QStringLiteral("5") << C::JsonWrongType << QStringLiteral("/field/obstacles")
                                << QStringLiteral("5}");
    QTest::newRow("not an object") << QStringLiteral("[[1, 2]]") << C::JsonWrongType
                                   << QStringLiteral("/field/obstacles/0") << QStringLiteral("[1, 2]");
    QTest::newRow("no ring") << QStringLiteral(R"([{"margin_m": 1}])") << C::JsonMissingKey
                             << QStringLiteral("/field/obstacles/0") << QStringLiteral("{\"margin_m\"");
    QTest::newRow("ring not a list") << QStringLiteral(R"([{"ring": {"x": 1}}])") << C::JsonWrongType
                                     << QStringLiteral("/field/obstacles/0/ring") << QStringLiteral("{\"x\": 1}");
    QTest::newRow("corner not a pair") << QStringLiteral(R"([{"ring": [[40, 40], [60], [50, 60]]}])")
                                       << C::JsonWrongType << QStringLiteral("/field/obstacles/0/ring/1")
                                       << QStringLiteral("[60]");
    QTest::newRow("y not a number") << QStringLiteral(R"([{"ring": [[40, 40], [60, "x"], [50, 60]]}])")
                                    << C::JsonWrongType << QStringLiteral("/field/obstacles/0/ring/1/1")
                                    << QStringLiteral("\"x\"]");
    QTest::newRow("margin not a number") << QStringLiteral(R"([{"margin_m": "wide", )") + ring + "}]"
                                         << C::JsonWrongType << QStringLiteral("/field/obstacles/0/margin_m")
                                         << QStringLiteral("\"wide\"");
    QTest::newRow("name not text") << QStringLiteral(R"([{"name": 3, )") + ring + "}]" << C::JsonWrongType
                                   << QStringLiteral("/field/obstacles/0/name") << QStringLiteral("3, \"ring\"");
    QTest::newRow("negative margin") << QStringLiteral(R"([{"margin_m": -1, )") + ring + "}]"
                                     << C::ObstacleMarginOutOfRange << QStringLiteral("/field/obstacles/0/margin_m")
                                     << QStringLiteral("-1, \"ring\"");
    QTest::newRow("too few corners") << QStringLiteral(R"([{"ring": [[40, 40], [60, 40]]}])")
                                     << C::ObstacleTooFewVertices << QStringLiteral("/field/obstacles/0")
                                     << QStringLiteral("{\"ring\": [[");
    QTest::newRow("crosses itself") << QStringLiteral(R"([{"ring": [[40, 40], [60, 60], [60, 40], [40, 60]]}])")
                                    << C::ObstacleSelfIntersection << QStringLiteral("/field/obstacles/0/ring/0")
                                    << QStringLiteral("[40, 40], [6");
    QTest::newRow("outside") << QStringLiteral(R"([{"ring": [[40, 40], [160, 40], [50, 60]]}])")
                             << C::ObstacleOutsideField << QStringLiteral("/field/obstacles/0/ring/1")
                             << QStringLiteral("[160, 40], [");
    QTest::newRow("second overlaps the first") << QStringLiteral("[{") + ring + R"(}, {"ring": [[45, 45], [55, 45], [50, 50]]}])"
                                               << C::ObstaclesOverlap << QStringLiteral("/field/obstacles/0")
                                               << QStringLiteral("{\"ring\": [[");
}

void TestProjectObstacles::badObstacleData()
{
    QFETCH(QString, obstacles);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(QString, jsonPath);
    QFETCH(QString, textThere);

    const std::string text = fileWithObstacles(obstacles.toStdString());
    const Loaded<Project> loaded = projectFromJson(text, "bad.furrow");
    QVERIFY(!loaded.ok());
    QVERIFY(!loaded.problems.empty());
    const Problem &p = loaded.problems.front();
    QCOMPARE(p.code, code);
    QCOMPARE(p.file, std::string("bad.furrow"));
    QCOMPARE(QString::fromStdString(p.jsonPath), jsonPath);
    QCOMPARE(p.line, 5); // the obstacles' line of the file
    const std::string there = textAt(text, p.line, p.column);
    QVERIFY2(QString::fromStdString(there).startsWith(textThere), there.c_str());
}

void TestProjectObstacles::unknownKeyIsAWarning()
{
    const Loaded<Project> loaded = projectFromJson(
        fileWithObstacles(R"([{"depth_m": 2, "ring": [[40, 40], [60, 40], [50, 60]]}])"), "newer.furrow");
    QVERIFY(loaded.ok());
    QCOMPARE(loaded.problems.size(), std::size_t(1));
    QCOMPARE(loaded.problems.front().code, ProblemCode::JsonUnknownKey);
    QVERIFY(!loaded.problems.front().isError());
    QCOMPARE(loaded.problems.front().jsonPath, std::string("/field/obstacles/0/depth_m"));
    QCOMPARE(loaded.value->field.obstacles.size(), std::size_t(1));
}

QTEST_APPLESS_MAIN(TestProjectObstacles)
#include "test_project_obstacles.moc"
