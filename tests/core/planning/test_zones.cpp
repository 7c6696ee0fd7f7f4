// SPDX-License-Identifier: GPL-3.0-or-later
#include "planning/headland_loops.h"
#include "planning/zones.h"

#include <QTest>

using namespace furrow;

class TestZones : public QObject {
    Q_OBJECT

private slots:
    void order_data();
    void order();
    void zonesAreEqualStrips();
    void bandOffsetsCoverTheBand();
    void shortEdgesMerge();
};

void TestZones::order_data()
{
    QTest::addColumn<int>("method");
    QTest::addColumn<int>("count");
    QTest::addColumn<QVector<int>>("expected");
    QTest::newRow("sequencing") << int(ZoneMethod::Sequencing) << 5 << QVector<int> {0, 1, 2, 3, 4};
    QTest::newRow("casting, odd") << int(ZoneMethod::Casting) << 5 << QVector<int> {0, 4, 1, 3, 2};
    QTest::newRow("casting, even") << int(ZoneMethod::Casting) << 4 << QVector<int> {0, 3, 1, 2};
    QTest::newRow("gathering, odd") << int(ZoneMethod::Gathering) << 5 << QVector<int> {2, 3, 1, 4, 0};
    QTest::newRow("gathering, even") << int(ZoneMethod::Gathering) << 4 << QVector<int> {2, 1, 3, 0};
    QTest::newRow("one pass") << int(ZoneMethod::Gathering) << 1 << QVector<int> {0};
    QTest::newRow("none") << int(ZoneMethod::Casting) << 0 << QVector<int> {};
}

void TestZones::order()
{
    QFETCH(int, method);
    QFETCH(int, count);
    QFETCH(QVector<int>, expected);
    const std::vector<int> order = zonePassOrder(ZoneMethod(method), count);
    QCOMPARE(QVector<int>(order.begin(), order.end()), expected);
}

void TestZones::zonesAreEqualStrips()
{
    const std::vector<double> ys {1.5, 4.5, 7.5, 10.5, 13.5, 16.5};
    const std::vector<int> zones = zoneOfPasses(ys, 0.0, 18.0, 3);
    QCOMPARE(QVector<int>(zones.begin(), zones.end()), (QVector<int> {0, 0, 1, 1, 2, 2}));
}

void TestZones::bandOffsetsCoverTheBand()
{
    // Shieh's Table 1: bands of 15, 21, 27 m at 3 m give 5, 7, 9 loops.
    QCOMPARE(bandOffsets(15.0, 3.0, 3.0).size(), std::size_t(5));
    QCOMPARE(bandOffsets(21.0, 3.0, 3.0).size(), std::size_t(7));
    QCOMPARE(bandOffsets(27.0, 3.0, 3.0).size(), std::size_t(9));
    const auto offsets = bandOffsets(10.0, 3.0, 2.8);
    QCOMPARE(offsets.front(), 1.5); // rule 2
    QVERIFY(offsets.back() + 1.5 >= 10.0);
    QVERIFY(offsets[offsets.size() - 2] + 1.5 < 10.0);
}

void TestZones::shortEdgesMerge()
{
    // A 10 cm edge between two 45-degree corners becomes one right-angled corner.
    const ConvexPolygon cut = makeConvexPolygon({{0, 0}, {99.95, 0}, {100, 0.05}, {100, 100}, {0, 100}});
    const ConvexPolygon merged = withoutShortEdges(cut, 1.0, 0.1);
    QCOMPARE(merged.size(), std::size_t(4));
    QVERIFY((merged.vertex(1) - Vec2(100, 0)).norm() < 1e-9);
    // It would bulge too far: kept.
    QCOMPARE(withoutShortEdges(cut, 1.0, 0.01).size(), std::size_t(5));
}

QTEST_APPLESS_MAIN(TestZones)
#include "test_zones.moc"
