// SPDX-License-Identifier: GPL-3.0-or-later
// Obstacles (holes) in a field, issue 11: validate() checks each as it checks the boundary
// and where it lies (inside the boundary, clear of the others by their margins).
#include "model/field.h"
#include "text/problem_text.h"

#include <QTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

constexpr double kSide = 100.0; // [m] of the square test field

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// x0,y0,x1,y1,... as corners.
std::vector<Vec2> ringOf(const QVector<double> &coordinates)
{
    std::vector<Vec2> ring;
    for (qsizetype i = 0; i + 1 < coordinates.size(); i += 2)
        ring.emplace_back(coordinates[i], coordinates[i + 1]);
    return ring;
}

Field squareField()
{
    Field field;
    field.name = "square";
    field.boundary = {{0.0, 0.0}, {kSide, 0.0}, {kSide, kSide}, {0.0, kSide}};
    return field;
}

// An L: the square less its top right quarter (not convex at corner 3, (50, 50)).
Field lField()
{
    Field field;
    field.name = "L";
    field.boundary = {{0.0, 0.0}, {kSide, 0.0}, {kSide, 50.0}, {50.0, 50.0}, {50.0, kSide}, {0.0, kSide}};
    return field;
}

Obstacle square(double x0, double y0, double side, double margin = 0.0)
{
    return Obstacle {"", {{x0, y0}, {x0 + side, y0}, {x0 + side, y0 + side}, {x0, y0 + side}}, margin};
}

Problems obstacleProblems(const Problems &problems)
{
    Problems found;
    std::copy_if(problems.begin(), problems.end(), std::back_inserter(found),
                 [](const Problem &p) { return p.subject == "obstacles"; });
    return found;
}

} // namespace

class TestObstacleValidation : public QObject {
    Q_OBJECT

private slots:
    void badObstacles_data();
    void badObstacles();
    void goodObstacles_data();
    void goodObstacles();
    void nonConvexFieldStillSaysSo();
    void tooManyObstacles();
    void boundaryProblemsComeFirst();
    void netAreaLeavesTheHolesOut();
    void equalityCountsTheObstacles();
    void messagesNameTheObstacle();
    void bigBoundaryWithManyObstacles();
};

void TestObstacleValidation::badObstacles_data()
{
    QTest::addColumn<bool>("lShaped");               // the L field, else the square
    QTest::addColumn<QVector<double>>("first");      // the first obstacle's ring
    QTest::addColumn<double>("firstMargin");         // [m]
    QTest::addColumn<QVector<double>>("second");     // a second obstacle's ring, empty for none
    QTest::addColumn<double>("secondMargin");        // [m]
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<int>("index");                  // the obstacle
    QTest::addColumn<int>("otherIndex");             // its corner or edge, or the other obstacle
    QTest::addColumn<QVector<double>>("values");     // the problem's numbers, as far as given

    using C = ProblemCode;
    const QVector<double> fine {10, 10, 20, 10, 20, 20, 10, 20};
    const QVector<double> none;
    QTest::newRow("two corners") << false << QVector<double> {40, 40, 60, 60} << 0.0 << none << 0.0
                                 << C::ObstacleTooFewVertices << 0 << -1 << QVector<double> {2};
    QTest::newRow("no corners") << false << none << 0.0 << none << 0.0 << C::ObstacleTooFewVertices << 0 << -1
                                << QVector<double> {0};
    QTest::newRow("not a number") << false << QVector<double> {40, 40, 60, 40, kNaN, 60} << 0.0 << none << 0.0
                                  << C::ObstacleCoordinateNotFinite << 0 << 2 << QVector<double> {};
    QTest::newRow("repeated corner") << false << QVector<double> {40, 40, 60, 40, 60, 40, 60, 60} << 0.0 << none
                                     << 0.0 << C::ObstacleRepeatedVertex << 0 << 2 << QVector<double> {};
    QTest::newRow("closed ring repeats the first") << false << QVector<double> {40, 40, 60, 40, 60, 60, 40, 40}
                                                   << 0.0 << none << 0.0 << C::ObstacleRepeatedVertex << 0 << 3
                                                   << QVector<double> {};
    // The bow tie's edges 0, (40,40)-(60,60), and 2, (60,40)-(40,60), cross at (50,50).
    QTest::newRow("bow tie") << false << QVector<double> {40, 40, 60, 60, 60, 40, 40, 60} << 0.0 << none << 0.0
                             << C::ObstacleSelfIntersection << 0 << 0 << QVector<double> {2};
    QTest::newRow("folds back") << false << QVector<double> {40, 40, 60, 40, 50, 40} << 0.0 << none << 0.0
                                << C::ObstacleSelfIntersection << 0 << 2 << QVector<double> {0};
    QTest::newRow("no area") << false << QVector<double> {50, 50, 50.05, 50, 50, 50.05} << 0.0 << none << 0.0
                             << C::ObstacleZeroArea << 0 << -1 << QVector<double> {0.00125};
    QTest::newRow("corner outside") << false << QVector<double> {90, 40, 110, 40, 110, 60, 90, 60} << 0.0 << none
                                    << 0.0 << C::ObstacleOutsideField << 0 << 1 << QVector<double> {};
    QTest::newRow("wholly outside") << false << QVector<double> {200, 200, 210, 200, 210, 210} << 0.0 << none
                                    << 0.0 << C::ObstacleOutsideField << 0 << 0 << QVector<double> {};
    QTest::newRow("corner on the boundary") << false << QVector<double> {40, 40, 60, 40, 50, 0} << 0.0 << none
                                            << 0.0 << C::ObstacleOutsideField << 0 << 2 << QVector<double> {};
    // Every corner inside the L, but the edge from (70,40) to (40,70) cuts across the notch.
    QTest::newRow("edge across the notch") << true << QVector<double> {40, 40, 70, 40, 40, 70} << 0.0 << none
                                           << 0.0 << C::ObstacleOutsideField << 0 << -1 << QVector<double> {};
    QTest::newRow("corner in the notch") << true << QVector<double> {40, 40, 70, 40, 70, 70, 40, 70} << 0.0 << none
                                         << 0.0 << C::ObstacleOutsideField << 0 << 2 << QVector<double> {};
    QTest::newRow("negative margin") << false << fine << -1.0 << none << 0.0 << C::ObstacleMarginOutOfRange << 0
                                     << -1 << QVector<double> {-1.0, kMaximumObstacleMargin};
    QTest::newRow("margin not a number") << false << fine << kNaN << none << 0.0 << C::ObstacleMarginOutOfRange
                                         << 0 << -1 << QVector<double> {};
    QTest::newRow("absurd margin") << false << fine << 150.0 << none << 0.0 << C::ObstacleMarginOutOfRange << 0
                                   << -1 << QVector<double> {150.0, kMaximumObstacleMargin};
    QTest::newRow("second is bad") << false << fine << 0.0 << QVector<double> {60, 60, 70, 70} << 0.0
                                   << C::ObstacleTooFewVertices << 1 << -1 << QVector<double> {2};
    QTest::newRow("overlapping") << false << fine << 0.0 << QVector<double> {15, 15, 30, 15, 30, 30, 15, 30} << 0.0
                                 << C::ObstaclesOverlap << 0 << 1 << QVector<double> {0.0, 0.0};
    QTest::newRow("sharing an edge") << false << fine << 0.0 << QVector<double> {20, 10, 30, 10, 30, 20, 20, 20}
                                     << 0.0 << C::ObstaclesOverlap << 0 << 1 << QVector<double> {0.0, 0.0};
    QTest::newRow("one inside the other") << false << fine << 0.0 << QVector<double> {12, 12, 18, 12, 18, 18}
                                          << 0.0 << C::ObstaclesOverlap << 0 << 1 << QVector<double> {0.0, 0.0};
    // 2 m apart, margins 1.5 m and 1 m: 2.5 m needed.
    QTest::newRow("margins overlap") << false << fine << 1.5 << QVector<double> {22, 10, 30, 10, 30, 20, 22, 20}
                                     << 1.0 << C::ObstaclesOverlap << 0 << 1 << QVector<double> {2.0, 2.5};
}

void TestObstacleValidation::badObstacles()
{
    QFETCH(bool, lShaped);
    QFETCH(QVector<double>, first);
    QFETCH(double, firstMargin);
    QFETCH(QVector<double>, second);
    QFETCH(double, secondMargin);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(int, index);
    QFETCH(int, otherIndex);
    QFETCH(QVector<double>, values);

    Field field = lShaped ? lField() : squareField();
    field.obstacles.push_back(Obstacle {"first", ringOf(first), firstMargin});
    if (!second.isEmpty())
        field.obstacles.push_back(Obstacle {"second", ringOf(second), secondMargin});
    const Problems problems = obstacleProblems(validate(field));
    QVERIFY2(!problems.empty(), "the obstacle is accepted");
    const Problem &p = problems.front();
    QCOMPARE(p.code, code);
    QVERIFY(p.isError());
    QCOMPARE(p.index, index);
    QCOMPARE(p.otherIndex, otherIndex);
    QVERIFY(p.values.size() >= std::size_t(values.size()));
    for (qsizetype i = 0; i < values.size(); ++i)
        QVERIFY2(std::abs(p.values[std::size_t(i)] - values[i]) < 1e-9,
                 qPrintable(QStringLiteral("value %1: %2, expected %3").arg(i).arg(p.values[std::size_t(i)]).arg(values[i])));
    QVERIFY(hasErrors(validate(field)));
}

void TestObstacleValidation::goodObstacles_data()
{
    QTest::addColumn<bool>("lShaped");
    QTest::addColumn<QVector<double>>("first");
    QTest::addColumn<double>("firstMargin");
    QTest::addColumn<QVector<double>>("second");
    QTest::addColumn<double>("secondMargin");

    const QVector<double> fine {10, 10, 20, 10, 20, 20, 10, 20};
    QTest::newRow("one pond") << false << QVector<double> {40, 40, 60, 40, 60, 60, 40, 60} << 0.0 << QVector<double> {}
                              << 0.0;
    QTest::newRow("clockwise") << false << QVector<double> {40, 40, 40, 60, 60, 60, 60, 40} << 2.0
                               << QVector<double> {} << 0.0;
    QTest::newRow("a pylon's foot") << false << QVector<double> {50, 50, 50.2, 50, 50.2, 50.2, 50, 50.2} << 3.0
                                    << QVector<double> {} << 0.0;
    QTest::newRow("non-convex pond") << false
                                     << QVector<double> {30, 30, 70, 30, 70, 70, 50, 40, 30, 70} << 0.0
                                     << QVector<double> {} << 0.0;
    QTest::newRow("close to the boundary") << false << QVector<double> {0.5, 40, 10, 40, 10, 60, 0.5, 60} << 5.0
                                           << QVector<double> {} << 0.0;
    // 3 m apart, margins 1.5 m and 1 m: room to pass.
    QTest::newRow("margins apart") << false << fine << 1.5 << QVector<double> {23, 10, 30, 10, 30, 20, 23, 20} << 1.0;
    QTest::newRow("largest margin") << false << fine << kMaximumObstacleMargin << QVector<double> {} << 0.0;
    QTest::newRow("in the L's arm") << true << QVector<double> {10, 60, 40, 60, 40, 90, 10, 90} << 1.0
                                    << QVector<double> {60, 10, 90, 10, 90, 40, 60, 40} << 1.0;
}

void TestObstacleValidation::goodObstacles()
{
    QFETCH(bool, lShaped);
    QFETCH(QVector<double>, first);
    QFETCH(double, firstMargin);
    QFETCH(QVector<double>, second);
    QFETCH(double, secondMargin);

    Field field = lShaped ? lField() : squareField();
    field.obstacles.push_back(Obstacle {"first", ringOf(first), firstMargin});
    if (!second.isEmpty())
        field.obstacles.push_back(Obstacle {"second", ringOf(second), secondMargin});
    const Problems problems = obstacleProblems(validate(field));
    if (!problems.empty())
        QFAIL(qPrintable(ProblemText::message(problems.front())));
    QVERIFY(!hasErrors(validate(field))); // the L is not convex: a warning (planned on cells, issue 11)
    QCOMPARE(validate(field).empty(), !lShaped);
}

void TestObstacleValidation::nonConvexFieldStillSaysSo()
{
    // A field that is not convex still says so, as a warning: it is planned on convex cells (issue 11).
    Field field = lField();
    field.obstacles.push_back(square(10.0, 10.0, 10.0));
    const Problems problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::FieldNotConvex);
    QCOMPARE(problems.front().index, 3);
    QCOMPARE(problems.front().subject, std::string("boundary"));
    QCOMPARE(problems.front().severity, Severity::Warning);
}

void TestObstacleValidation::tooManyObstacles()
{
    Field field = squareField();
    for (std::size_t i = 0; i <= kMaximumObstacles; ++i)
        field.obstacles.push_back(square(1.0 + double(i % 32) * 3.0, 1.0 + double(i / 32) * 3.0, 1.0));
    const Problems problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::TooManyObstacles);
    QCOMPARE(problems.front().values, (std::vector<double> {double(kMaximumObstacles) + 1.0, double(kMaximumObstacles)}));

    // As many as allowed, 1 m squares 2 m apart: all accepted (and checked pairwise in time).
    field.obstacles.pop_back();
    QVERIFY(validate(field).empty());
}

void TestObstacleValidation::boundaryProblemsComeFirst()
{
    Field field = squareField();
    field.boundary.push_back(field.boundary.front()); // repeats the first corner
    field.obstacles.push_back(Obstacle {"", {{40, 40}, {60, 60}}, 0.0});
    const Problems problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(2));
    QCOMPARE(problems[0].code, ProblemCode::FieldRepeatedVertex);
    QCOMPARE(problems[0].subject, std::string("boundary"));
    QCOMPARE(problems[1].code, ProblemCode::ObstacleTooFewVertices);
    QCOMPARE(problems[1].subject, std::string("obstacles"));

    // A boundary that crosses itself has no inside to be outside of: only the obstacle's own shape is checked.
    Field crossing = squareField();
    std::swap(crossing.boundary[1], crossing.boundary[2]);
    crossing.obstacles.push_back(square(200.0, 200.0, 10.0));
    const Problems crossed = obstacleProblems(validate(crossing));
    QVERIFY(crossed.empty());
    QVERIFY(hasErrors(validate(crossing)));
}

void TestObstacleValidation::netAreaLeavesTheHolesOut()
{
    Field field = squareField();
    field.obstacles.push_back(square(10.0, 10.0, 10.0, 5.0));
    field.obstacles.push_back(Obstacle {"", {{50, 50}, {50, 70}, {80, 50}}, 0.0}); // clockwise, 300 m2
    QCOMPARE(field.area(), kSide * kSide);
    QCOMPARE(field.netArea(), kSide * kSide - 100.0 - 300.0);
}

void TestObstacleValidation::equalityCountsTheObstacles()
{
    Field a = squareField();
    Field b = a;
    QVERIFY(a == b);
    b.obstacles.push_back(square(10.0, 10.0, 10.0));
    QVERIFY(!(a == b));
    a.obstacles.push_back(square(10.0, 10.0, 10.0));
    QVERIFY(a == b);
    b.obstacles.front().margin = 1.0;
    QVERIFY(!(a == b));
}

void TestObstacleValidation::messagesNameTheObstacle()
{
    Field field = squareField();
    field.obstacles.push_back(square(10.0, 10.0, 10.0));
    field.obstacles.push_back(Obstacle {"pond", {{40, 40}, {60, 60}, {60, 40}, {40, 60}}, -2.0});
    field.obstacles.push_back(square(90.0, 40.0, 20.0));
    const Problems problems = validate(field);
    QCOMPARE(problems.size(), std::size_t(3));
    QCOMPARE(problems[0].code, ProblemCode::ObstacleMarginOutOfRange);
    QCOMPARE(problems[1].code, ProblemCode::ObstacleSelfIntersection);
    QCOMPARE(problems[2].code, ProblemCode::ObstacleOutsideField);
    const QString margin = ProblemText::message(problems[0]);
    QVERIFY2(margin.contains(QStringLiteral("obstacle 2")) && margin.contains(QStringLiteral("negative")),
             qPrintable(margin));
    const QString crossing = ProblemText::message(problems[1]);
    QVERIFY2(crossing.contains(QStringLiteral("Obstacle 2")) && crossing.contains(QStringLiteral("corner 1"))
                 && crossing.contains(QStringLiteral("corner 3")),
             qPrintable(crossing));
    const QString outside = ProblemText::message(problems[2]);
    QVERIFY2(outside.contains(QStringLiteral("Corner 2 of obstacle 3")), qPrintable(outside));

    // Every obstacle code has words.
    for (const ProblemCode code : {ProblemCode::ObstacleTooFewVertices, ProblemCode::ObstacleCoordinateNotFinite,
                                   ProblemCode::ObstacleRepeatedVertex, ProblemCode::ObstacleSelfIntersection,
                                   ProblemCode::ObstacleZeroArea, ProblemCode::ObstacleOutsideField,
                                   ProblemCode::ObstaclesOverlap, ProblemCode::ObstacleMarginOutOfRange,
                                   ProblemCode::TooManyObstacles, ProblemCode::PlanObstaclesNotPlanned}) {
        Problem p {code};
        p.index = 0;
        p.otherIndex = 1;
        p.values = {2.0, 3.0};
        QVERIFY(ProblemText::message(p) != ProblemText::tr("Unknown problem."));
    }
}

void TestObstacleValidation::bigBoundaryWithManyObstacles()
{
    // A GPS trace of 200 000 corners round a circle of 5 km (as test_field_validation's) with
    // 400 pylons' feet on a grid: every one checked against the boundary and its neighbours.
    constexpr int kCorners = 200'000;
    constexpr double kRadius = 5'000.0; // [m]
    constexpr int kGrid = 20;           // pylons a side
    constexpr double kPitch = 200.0;    // [m] between pylons
    Field field;
    for (int i = 0; i < kCorners; ++i) {
        const double angle = 2.0 * M_PI * i / kCorners; // [rad]
        field.boundary.emplace_back(kRadius * std::cos(angle), kRadius * std::sin(angle));
    }
    for (int i = 0; i < kGrid * kGrid; ++i)
        field.obstacles.push_back(square(-2000.0 + kPitch * (i % kGrid), -2000.0 + kPitch * (i / kGrid), 1.0, 5.0));
    // Its speed is bench_validation's BM_ValidateCircleWithObstacles (README: Speed).
    const Problems problems = validate(field);
    QVERIFY2(problems.empty(), problems.empty() ? "" : qPrintable(ProblemText::message(problems.front())));

    // One pylon moved out past the boundary, one onto its neighbour's margin.
    field.obstacles[7] = square(kRadius - 0.5, 0.0, 1.0);
    field.obstacles[12].ring = square(-2000.0 + kPitch * 11 + 4.0, -2000.0, 1.0).ring;
    const Problems found = validate(field);
    QCOMPARE(found.size(), std::size_t(2));
    QCOMPARE(found[0].code, ProblemCode::ObstacleOutsideField);
    QCOMPARE(found[0].index, 7);
    QCOMPARE(found[0].otherIndex, 1); // (5000.5, 0) is the first corner out
    QCOMPARE(found[1].code, ProblemCode::ObstaclesOverlap);
    QCOMPARE(found[1].index, 11);
    QCOMPARE(found[1].otherIndex, 12);
    QCOMPARE(found[1].values.at(1), 10.0);
}

QTEST_GUILESS_MAIN(TestObstacleValidation)
#include "test_obstacle_validation.moc"
