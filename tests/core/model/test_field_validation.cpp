// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/field.h"
#include "text/problem_text.h"

#include <QtTest>

#include <limits>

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
    QVERIFY(first.isError());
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

QTEST_APPLESS_MAIN(TestFieldValidation)
#include "test_field_validation.moc"
