// SPDX-License-Identifier: GPL-3.0-or-later
// ViewTransform: the field is drawn to scale (one scale for x and y), fits its viewport,
// y points up, and zooming keeps the point under the cursor in place.
#include "widgets/view_transform.h"

#include <QTest>

#include <cmath>

using furrow::ViewTransform;

namespace {

constexpr double kTolerance = 1e-9;

// The pixel lengths of one metre along x and along y, measured through the mapping itself.
std::pair<double, double> measuredScales(const ViewTransform &view, QPointF at)
{
    const QPointF o = view.toScreen(at);
    const QPointF ex = view.toScreen(at + QPointF(1.0, 0.0)) - o;
    const QPointF ey = view.toScreen(at + QPointF(0.0, 1.0)) - o;
    return {std::hypot(ex.x(), ex.y()), std::hypot(ey.x(), ey.y())};
}

} // namespace

class ViewTransformTest : public QObject {
    Q_OBJECT

private slots:
    void fitting_data();
    void fitting();
    void degenerateWorld_data();
    void degenerateWorld();
    void yPointsUp();
    void roundTrip_data();
    void roundTrip();
    void zoomKeepsAnchor_data();
    void zoomKeepsAnchor();
    void zoomIsClamped();
    void panMovesEverythingByTheSameAmount();
};

void ViewTransformTest::fitting_data()
{
    QTest::addColumn<QRectF>("world");
    QTest::addColumn<QRectF>("viewport");
    // Shieh 1993 Table 1 hexagon bounds: 150 m x 120 m.
    QTest::newRow("hexagon in landscape") << QRectF(25, 10, 150, 120) << QRectF(0, 0, 800, 600);
    QTest::newRow("hexagon in portrait") << QRectF(25, 10, 150, 120) << QRectF(0, 0, 300, 900);
    QTest::newRow("long strip") << QRectF(0, 0, 2000, 10) << QRectF(10, 20, 640, 480);
    QTest::newRow("tall strip") << QRectF(-5, -1000, 10, 2000) << QRectF(0, 0, 640, 480);
    QTest::newRow("negative coordinates") << QRectF(-500, -300, 120, 80) << QRectF(5, 5, 400, 400);
    QTest::newRow("projected coordinates") << QRectF(412345.5, 4712345.25, 350, 220) << QRectF(0, 0, 1024, 768);
    QTest::newRow("100 km field") << QRectF(0, 0, 100000, 70000) << QRectF(0, 0, 1600, 1000);
    QTest::newRow("a few metres") << QRectF(1, 1, 3, 2) << QRectF(0, 0, 500, 300);
}

void ViewTransformTest::fitting()
{
    QFETCH(QRectF, world);
    QFETCH(QRectF, viewport);
    const ViewTransform view = ViewTransform::fitting(world, viewport);

    const auto [sx, sy] = measuredScales(view, world.center());
    QVERIFY2(std::abs(sx - sy) <= kTolerance * sx, qPrintable(QStringLiteral("x %1 px/m, y %2 px/m").arg(sx).arg(sy)));

    const QRectF onScreen = view.toScreen(world);
    const double slack = kTolerance * std::max(viewport.width(), viewport.height());
    QVERIFY(onScreen.left() >= viewport.left() - slack);
    QVERIFY(onScreen.right() <= viewport.right() + slack);
    QVERIFY(onScreen.top() >= viewport.top() - slack);
    QVERIFY(onScreen.bottom() <= viewport.bottom() + slack);
    // As large as fits: it fills the viewport along one axis.
    const bool fillsWidth = std::abs(onScreen.width() - viewport.width()) <= 1e-6 * viewport.width();
    const bool fillsHeight = std::abs(onScreen.height() - viewport.height()) <= 1e-6 * viewport.height();
    QVERIFY(fillsWidth || fillsHeight);
    // Centred.
    QVERIFY(std::abs(onScreen.center().x() - viewport.center().x()) <= 1e-6);
    QVERIFY(std::abs(onScreen.center().y() - viewport.center().y()) <= 1e-6);
    // Aspect preserved.
    QVERIFY(std::abs(onScreen.width() / onScreen.height() - world.width() / world.height())
            <= 1e-9 * world.width() / world.height());
}

void ViewTransformTest::degenerateWorld_data()
{
    QTest::addColumn<QRectF>("world");
    QTest::addColumn<double>("expectedScale");
    const QRectF viewport(0, 0, 400, 200);
    QTest::newRow("single point") << QRectF(QPointF(10, 20), QSizeF(0, 0)) << 1.0;
    QTest::newRow("vertical line 100 m") << QRectF(QPointF(10, 0), QSizeF(0, 100)) << 2.0;
    QTest::newRow("horizontal line 100 m") << QRectF(QPointF(0, 5), QSizeF(100, 0)) << 4.0;
    QTest::newRow("nothing") << QRectF() << 1.0;
}

void ViewTransformTest::degenerateWorld()
{
    QFETCH(QRectF, world);
    QFETCH(double, expectedScale);
    const QRectF viewport(0, 0, 400, 200);
    const ViewTransform view = ViewTransform::fitting(world, viewport);
    QCOMPARE(view.scale(), expectedScale);
    const QPointF centre = view.toScreen(world.center());
    QVERIFY(std::abs(centre.x() - 200.0) <= kTolerance && std::abs(centre.y() - 100.0) <= kTolerance);
}

void ViewTransformTest::yPointsUp()
{
    const ViewTransform view(2.0, QPointF(100, 100));
    QCOMPARE(view.toScreen({0, 10}), QPointF(100, 80));
    QCOMPARE(view.toScreen({10, 0}), QPointF(120, 100));
    const QTransform t = view.toQTransform();
    QCOMPARE(t.map(QPointF(3, 4)), view.toScreen({3, 4}));
}

void ViewTransformTest::roundTrip_data()
{
    QTest::addColumn<double>("scale");
    QTest::addColumn<QPointF>("origin");
    QTest::addColumn<QPointF>("point");
    QTest::newRow("plain") << 3.0 << QPointF(10, 500) << QPointF(12.5, -7.25);
    QTest::newRow("far away") << 0.01 << QPointF(-4e3, 5e4) << QPointF(412345.5, 4712345.25);
    QTest::newRow("deep zoom") << 900.0 << QPointF(-1e5, 1e5) << QPointF(111.111, 99.999);
}

void ViewTransformTest::roundTrip()
{
    QFETCH(double, scale);
    QFETCH(QPointF, origin);
    QFETCH(QPointF, point);
    const ViewTransform view(scale, origin);
    const QPointF back = view.toWorld(view.toScreen(point));
    const double size = std::max({1.0, std::abs(point.x()), std::abs(point.y())});
    QVERIFY(std::abs(back.x() - point.x()) <= kTolerance * size);
    QVERIFY(std::abs(back.y() - point.y()) <= kTolerance * size);
}

void ViewTransformTest::zoomKeepsAnchor_data()
{
    QTest::addColumn<QPointF>("pixel");
    QTest::addColumn<double>("factor");
    QTest::newRow("in at a corner") << QPointF(0, 0) << 1.25;
    QTest::newRow("out off centre") << QPointF(613.5, 17.25) << 0.8;
    QTest::newRow("far in") << QPointF(320, 240) << 1000.0;
    QTest::newRow("outside the widget") << QPointF(-50, 2000) << 2.0;
}

void ViewTransformTest::zoomKeepsAnchor()
{
    QFETCH(QPointF, pixel);
    QFETCH(double, factor);
    const ViewTransform before(0.5, QPointF(30, 700));
    const QPointF anchor = before.toWorld(pixel);
    const ViewTransform after = before.zoomedAt(pixel, factor);
    QVERIFY(std::abs(after.scale() - before.scale() * factor) <= kTolerance * after.scale());
    const QPointF moved = after.toScreen(anchor) - pixel;
    QVERIFY2(std::hypot(moved.x(), moved.y()) <= 1e-6, qPrintable(QStringLiteral("moved %1 px").arg(std::hypot(moved.x(), moved.y()))));
}

void ViewTransformTest::zoomIsClamped()
{
    const ViewTransform view(1.0, QPointF());
    QCOMPARE(view.zoomedAt({10, 10}, 1e12).scale(), ViewTransform::kMaximumScale);
    QCOMPARE(view.zoomedAt({10, 10}, 1e-12).scale(), ViewTransform::kMinimumScale);
    QCOMPARE(ViewTransform(std::nan(""), QPointF()).scale(), 1.0);
}

void ViewTransformTest::panMovesEverythingByTheSameAmount()
{
    const ViewTransform view(1.5, QPointF(10, 20));
    const ViewTransform panned = view.panned({7, -3});
    for (const QPointF p : {QPointF(0, 0), QPointF(100, -40), QPointF(-3.5, 8)})
        QCOMPARE(panned.toScreen(p) - view.toScreen(p), QPointF(7, -3));
    QCOMPARE(panned.scale(), view.scale());
}

QTEST_GUILESS_MAIN(ViewTransformTest)
#include "view_transform_test.moc"
