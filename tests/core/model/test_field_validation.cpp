// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/field.h"
#include "text/problem_text.h"

#include <QTest>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

Field fieldOf(std::vector<Vec2> points)
{
    Field field;
    field.name = "test";
    field.boundary = std::move(points);
    return field;
}

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

// A GPS trace at 10 Hz for 5.5 hours (issue 10).
constexpr int kBigCorners = 200'000;
constexpr double kBigRadius = 5'000.0; // [m]

// A regular polygon of kBigCorners corners, counter-clockwise: convex and valid.
Field bigCircle()
{
    std::vector<Vec2> points;
    points.reserve(kBigCorners);
    for (int i = 0; i < kBigCorners; ++i) {
        const double angle = 2.0 * std::numbers::pi * i / kBigCorners; // [rad]
        points.emplace_back(kBigRadius * std::cos(angle), kBigRadius * std::sin(angle));
    }
    return fieldOf(std::move(points));
}

} // namespace

class TestFieldValidation : public QObject {
    Q_OBJECT

private slots:
    void badFields_data();
    void badFields();
    void goodFields_data();
    void goodFields();
    void orientationIsKnownAndOrderKept();
    void messagesNameTheCorner();
    void bigConvexRingIsValid();
    void bigRingWithCrossingsNamesTheEdges();
    void extentIsTheFarthestPair();
};

void TestFieldValidation::badFields_data()
{
    QTest::addColumn<QVector<double>>("coordinates"); // x0,y0,x1,y1,...
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<int>("index");      // 0-based vertex or edge, -1 none
    QTest::addColumn<int>("otherIndex");

    using C = ProblemCode;
    QTest::newRow("empty") << QVector<double> {} << C::FieldTooFewVertices << -1 << -1;
    QTest::newRow("one vertex") << QVector<double> {0, 0} << C::FieldTooFewVertices << -1 << -1;
    QTest::newRow("two vertices") << QVector<double> {0, 0, 10, 0} << C::FieldTooFewVertices << -1 << -1;
    QTest::newRow("three, two the same") << QVector<double> {0, 0, 10, 0, 10, 0} << C::FieldRepeatedVertex << 2 << 1;
    QTest::newRow("repeated consecutive") << QVector<double> {0, 0, 100, 0, 100, 0, 100, 100, 0, 100}
                                          << C::FieldRepeatedVertex << 2 << 1;
    QTest::newRow("repeated within a millimetre") << QVector<double> {0, 0, 100, 0, 100, 100, 100, 100.0005, 0, 100}
                                                  << C::FieldRepeatedVertex << 3 << 2;
    QTest::newRow("closed ring repeats the first") << QVector<double> {0, 0, 100, 0, 100, 100, 0, 100, 0, 0}
                                                   << C::FieldRepeatedVertex << 4 << 0;
    QTest::newRow("NaN x") << QVector<double> {0, 0, kNaN, 0, 100, 100} << C::FieldCoordinateNotFinite << 1 << -1;
    QTest::newRow("NaN y") << QVector<double> {0, 0, 100, 0, 100, kNaN} << C::FieldCoordinateNotFinite << 2 << -1;
    QTest::newRow("infinite") << QVector<double> {kInf, 0, 100, 0, 100, 100} << C::FieldCoordinateNotFinite << 0 << -1;
    QTest::newRow("bow tie") << QVector<double> {0, 0, 100, 100, 100, 0, 0, 100} << C::FieldSelfIntersection << 0 << 2;
    QTest::newRow("folds back on itself") << QVector<double> {0, 0, 100, 0, 50, 0, 50, 50} << C::FieldSelfIntersection << 0 << 2;
    QTest::newRow("touches itself at a vertex")
        << QVector<double> {0, 0, 100, 0, 100, 100, 50, 0, 0, 100} << C::FieldSelfIntersection << 0 << 2;
    // The closing edge runs back over the others.
    QTest::newRow("collinear") << QVector<double> {0, 0, 50, 0, 100, 0, 150, 0} << C::FieldSelfIntersection << 3 << 0;
    QTest::newRow("tiny") << QVector<double> {0, 0, 0.5, 0, 0.5, 0.5, 0, 0.5} << C::FieldZeroArea << -1 << -1;
    QTest::newRow("sliver") << QVector<double> {0, 0, 50000, 0, 25000, 0.05} << C::FieldZeroArea << -1 << -1;
    QTest::newRow("non-convex L") << QVector<double> {0, 0, 100, 0, 100, 50, 50, 50, 50, 100, 0, 100}
                                  << C::FieldNotConvex << 3 << -1;
    QTest::newRow("non-convex dent, clockwise") << QVector<double> {0, 0, 0, 100, 50, 60, 100, 100, 100, 0}
                                                << C::FieldNotConvex << 2 << -1;
    QTest::newRow("Table 1 as printed (node 5 at 950 m)")
        << QVector<double> {175, 75, 90, 130, 25, 75, 25, 25, 950, 10, 175, 25} << C::FieldNotConvex << 5 << -1; // turns back at node 6
    QTest::newRow("mm typed as m") << QVector<double> {0, 0, 150000, 0, 150000, 100000, 0, 100000}
                                   << C::FieldTooLarge << -1 << -1;
}

void TestFieldValidation::badFields()
{
    QFETCH(QVector<double>, coordinates);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(int, index);
    QFETCH(int, otherIndex);
    std::vector<Vec2> points;
    for (int i = 0; i + 1 < coordinates.size(); i += 2)
        points.emplace_back(coordinates[i], coordinates[i + 1]);
    const Problems problems = validate(fieldOf(points));
    QVERIFY2(!problems.empty(), "a bad field was accepted");
    const Problem &first = problems.front();
    QCOMPARE(first.code, code);
    QCOMPARE(first.index, index);
    QCOMPARE(first.otherIndex, otherIndex);
    // A boundary that is not convex is planned on convex cells (issue 11): a warning.
    QCOMPARE(first.isError(), code != furrow::ProblemCode::FieldNotConvex);
    QVERIFY(!ProblemText::message(first).isEmpty());
}

void TestFieldValidation::goodFields_data()
{
    QTest::addColumn<QVector<double>>("coordinates");
    QTest::addColumn<double>("area");
    QTest::newRow("square") << QVector<double> {0, 0, 100, 0, 100, 100, 0, 100} << 10000.0;
    QTest::newRow("clockwise square") << QVector<double> {0, 0, 0, 100, 100, 100, 100, 0} << 10000.0;
    QTest::newRow("triangle") << QVector<double> {0, 0, 30, 0, 0, 40} << 600.0;
    QTest::newRow("collinear middle vertex") << QVector<double> {0, 0, 50, 0, 100, 0, 100, 100, 0, 100} << 10000.0;
    QTest::newRow("Table 2 rectangle") << QVector<double> {25, 25, 205, 25, 205, 145, 25, 145} << 21600.0;
    QTest::newRow("far from the origin") << QVector<double> {500000, 4700000, 500100, 4700000, 500100, 4700100} << 5000.0;
}

void TestFieldValidation::goodFields()
{
    QFETCH(QVector<double>, coordinates);
    QFETCH(double, area);
    std::vector<Vec2> points;
    for (int i = 0; i + 1 < coordinates.size(); i += 2)
        points.emplace_back(coordinates[i], coordinates[i + 1]);
    const Field field = fieldOf(points);
    const Problems problems = validate(field);
    QVERIFY2(problems.empty(), problems.empty() ? "" : qPrintable(ProblemText::message(problems.front())));
    QVERIFY(std::abs(field.area() - area) < 1e-6 * area);
}

void TestFieldValidation::orientationIsKnownAndOrderKept()
{
    const Field hexagon = shiehHexagonField();
    QVERIFY(validate(hexagon).empty());
    QCOMPARE(hexagon.orientation(), Orientation::CounterClockwise);
    QCOMPARE(hexagon.boundary.size(), std::size_t(6));
    QCOMPARE(hexagon.boundary[4], Vec2(95.0, 10.0)); // node 5, corrected
    Field reversed = hexagon;
    std::reverse(reversed.boundary.begin(), reversed.boundary.end());
    QCOMPARE(reversed.orientation(), Orientation::Clockwise);
    QVERIFY(validate(reversed).empty());
    // Shoelace area of the hexagon, computed independently.
    double twice = 0;
    const auto &b = hexagon.boundary;
    for (std::size_t i = 0; i < b.size(); ++i)
        twice += b[i].x() * b[(i + 1) % b.size()].y() - b[(i + 1) % b.size()].x() * b[i].y();
    QCOMPARE(hexagon.area(), 0.5 * twice);
    QCOMPARE(hexagon.area(), 12750.0); // 1.275 ha
}

void TestFieldValidation::messagesNameTheCorner()
{
    const Field lShape = fieldOf({{0, 0}, {100, 0}, {100, 50}, {50, 50}, {50, 100}, {0, 100}});
    const Problems problems = validate(lShape);
    QCOMPARE(problems.size(), std::size_t(1));
    const QString text = ProblemText::message(problems.front());
    QVERIFY2(text.contains(QLatin1String("corner 4")), qPrintable(text)); // people count from 1
    QVERIFY(text.contains(QLatin1String("not convex")));

    const Field bowTie = fieldOf({{0, 0}, {100, 100}, {100, 0}, {0, 100}});
    const QString crossing = ProblemText::message(validate(bowTie).front());
    QVERIFY2(crossing.contains(QLatin1String("corner 1")) && crossing.contains(QLatin1String("corner 3")), qPrintable(crossing));
}

void TestFieldValidation::bigConvexRingIsValid()
{
    const Field field = bigCircle();
    const Problems problems = validate(field);
    QVERIFY2(problems.empty(), problems.empty() ? "" : qPrintable(ProblemText::message(problems.front())));
    // Opposite corners of an even regular polygon are a diameter apart.
    QVERIFY(std::abs(field.extent() - 2.0 * kBigRadius) < 1e-6);
    const double expectedArea = 0.5 * kBigCorners * kBigRadius * kBigRadius * std::sin(2.0 * std::numbers::pi / kBigCorners);
    QVERIFY(std::abs(field.area() - expectedArea) < 1e-6 * expectedArea);
}

void TestFieldValidation::bigRingWithCrossingsNamesTheEdges()
{
    // Swapping corners 1000 and 1001 makes edge 999 (999 to 1001) cross edge 1001 (1000 to 1002);
    // edge 1000 between them shares a corner with each and crosses neither.
    Field field = bigCircle();
    std::swap(field.boundary[1000], field.boundary[1001]);
    Problems problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems[0].code, ProblemCode::FieldSelfIntersection);
    QCOMPARE(std::pair(problems[0].index, problems[0].otherIndex), std::pair(999, 1001));

    // Two crossings far apart come in edge order, each once.
    std::swap(field.boundary[150'000], field.boundary[150'001]);
    problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(2));
    QCOMPARE(std::pair(problems[0].index, problems[0].otherIndex), std::pair(999, 1001));
    QCOMPARE(problems[1].code, ProblemCode::FieldSelfIntersection);
    QCOMPARE(std::pair(problems[1].index, problems[1].otherIndex), std::pair(149'999, 150'001));

    // A spike across the whole field: corner 50 000 pulled through the opposite side crosses
    // the edges there; its two edges are named with every edge they cross.
    Field spiked = bigCircle();
    spiked.boundary[50'000] = Vec2(0.0, -1.5 * kBigRadius);
    const Problems crossings = validate(spiked);
    QVERIFY(crossings.size() >= 2);
    for (const Problem &p : crossings) {
        QCOMPARE(p.code, ProblemCode::FieldSelfIntersection);
        QVERIFY2(p.index == 49'999 || p.index == 50'000 || p.otherIndex == 49'999 || p.otherIndex == 50'000,
                 qPrintable(QString("%1 %2").arg(p.index).arg(p.otherIndex)));
    }
    for (std::size_t k = 1; k < crossings.size(); ++k)
        QVERIFY(std::pair(crossings[k - 1].index, crossings[k - 1].otherIndex) < std::pair(crossings[k].index, crossings[k].otherIndex));
}

void TestFieldValidation::extentIsTheFarthestPair()
{
    std::mt19937 random(10); // fixed seed
    std::uniform_real_distribution<double> coordinate(-500.0, 500.0);
    for (int round = 0; round < 20; ++round) {
        std::vector<Vec2> points;
        for (int i = 0; i < 300; ++i)
            points.emplace_back(coordinate(random), 0.1 * round * coordinate(random)); // some nearly flat
        double farthest = 0.0;
        for (const Vec2 &a : points)
            for (const Vec2 &b : points)
                farthest = std::max(farthest, (a - b).norm());
        QCOMPARE(fieldOf(points).extent(), farthest);
    }
}

QTEST_APPLESS_MAIN(TestFieldValidation)
#include "test_field_validation.moc"
