// SPDX-License-Identifier: GPL-3.0-or-later
// FieldView: the field to scale and whole in the window, its corners numbered in input
// order, the guiding edge marked; wheel zoom around the cursor, drag to pan, double click
// to fit; bad fields drawn without crashing; the plan's path drawn where core put it,
// faded while out of date, hidden on request; the machine's swept envelope on request; the
// obstacles drawn as holes (hatched, their margin grown around them, named), their problems
// marked at their corners and edges, and the net area in the title.
#include "geometry/decomposition.h"
#include "model/field.h"
#include "model/presets.h"
#include "stats/envelope.h"
#include "widgets/display_units.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"

#include <QImage>

#include <QSignalSpy>
#include <QTest>
#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

Q_DECLARE_METATYPE(std::vector<furrow::Vec2>)

using Marks = QList<std::pair<int, int>>; // (obstacle, corner or edge)
Q_DECLARE_METATYPE(Marks)

using namespace furrow;

namespace {

constexpr double kScaleTolerance = 1e-9;
constexpr double kAnchorTolerance = 0.5; // [px]

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// x and y pixel lengths of one metre, measured through the view's own mapping.
std::pair<double, double> measuredScales(const ViewTransform &view)
{
    const QPointF o = view.toScreen({0.0, 0.0});
    return {distance(view.toScreen({1.0, 0.0}), o), distance(view.toScreen({0.0, 1.0}), o)};
}

void sendWheel(QWidget *widget, QPointF at, int angleDelta)
{
    QWheelEvent event(at, widget->mapToGlobal(at), QPoint(), QPoint(0, angleDelta), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

// 200 m x 100 m with a square pond (margin 5 m) and an unnamed triangle.
Field fieldWithObstacles()
{
    Field f;
    f.name = "holed";
    f.boundary = {{0.0, 0.0}, {200.0, 0.0}, {200.0, 100.0}, {0.0, 100.0}};
    f.obstacles.push_back({"pond", {{40.0, 30.0}, {80.0, 30.0}, {80.0, 70.0}, {40.0, 70.0}}, 5.0});
    f.obstacles.push_back({"", {{130.0, 20.0}, {170.0, 20.0}, {150.0, 60.0}}, 0.0});
    return f;
}

Field field(std::vector<Vec2> boundary)
{
    Field f;
    f.name = "test field";
    f.boundary = std::move(boundary);
    return f;
}

} // namespace

class FieldViewTest : public QObject {
    Q_OBJECT

private slots:
    void init();
    void cleanup();

    void drawsHexagonToScaleAndWhole();
    void keepsFittingWhenResized();
    void wheelZoomsAroundCursor_data();
    void wheelZoomsAroundCursor();
    void dragPans();
    void doubleClickFits();
    void reportsCursorInMetres();
    void editedFieldStaysZoomed();
    void drawsBadFieldsWithoutCrashing_data();
    void drawsBadFieldsWithoutCrashing();
    void drawsThePlansPath();
    void drawsTheMachineEnvelopeOnDemand();
    void drawsObstaclesAsHoles();
    void marksTheObstaclesProblems_data();
    void marksTheObstaclesProblems();

private:
    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<FieldView> view_;
};

void FieldViewTest::init()
{
    document_ = std::make_unique<ProjectDocument>();
    Project project;
    project.field = shiehHexagonField();
    document_->setProject(project, QString());
    view_ = std::make_unique<FieldView>(document_.get());
    view_->resize(900, 640);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->repaint();
}

void FieldViewTest::cleanup()
{
    view_.reset();
    document_.reset();
}

void FieldViewTest::drawsHexagonToScaleAndWhole()
{
    const FieldPicture &picture = view_->picture();
    const auto [sx, sy] = measuredScales(view_->viewTransform());
    QVERIFY2(std::abs(sx - sy) <= kScaleTolerance * sx, qPrintable(QStringLiteral("%1 vs %2 px/m").arg(sx).arg(sy)));

    // All six corners numbered 1..6 in input order, drawn where the mapping puts them.
    QCOMPARE(picture.nodeNumbers, (QList<int> {1, 2, 3, 4, 5, 6}));
    const Field &hexagon = document_->field();
    for (int i = 0; i < 6; ++i) {
        const QPointF expected = view_->viewTransform().toScreen({hexagon.boundary[i].x(), hexagon.boundary[i].y()});
        QVERIFY(distance(picture.nodes[i], expected) <= 1e-9);
        QVERIFY(QRectF(view_->rect()).contains(picture.nodes[i]));
        QVERIFY2(QRectF(view_->rect()).contains(picture.nodeLabels[i]), qPrintable(QString::number(i + 1)));
    }
    QCOMPARE(picture.boundary.size(), 6);
    QVERIFY(QRectF(view_->rect()).contains(picture.boundary.boundingRect()));
    // Fitted: the field fills the field area along one axis.
    const QRectF area = view_->fieldArea();
    const QRectF drawn = picture.boundary.boundingRect();
    QVERIFY(std::abs(drawn.width() - area.width()) < 1e-6 || std::abs(drawn.height() - area.height()) < 1e-6);
    // y up: node 2 (90,130) is the highest corner, node 5 (95,10) the lowest.
    QVERIFY(picture.nodes[1].y() < picture.nodes[0].y());
    QVERIFY(picture.nodes[4].y() > picture.nodes[3].y());

    QVERIFY(picture.guidingEdgeDrawn);
    // The scale bar is 1, 2 or 5 x 10^k metres long and as long on screen as the mapping says.
    QVERIFY(picture.scaleBarLength > 0.0);
    const double mantissa = picture.scaleBarLength / std::pow(10.0, std::floor(std::log10(picture.scaleBarLength)));
    QVERIFY(std::abs(mantissa - 1.0) < 1e-9 || std::abs(mantissa - 2.0) < 1e-9 || std::abs(mantissa - 5.0) < 1e-9);
    QVERIFY(std::abs(picture.scaleBar.width() - picture.scaleBarLength * sx) < 1e-9);
}

void FieldViewTest::keepsFittingWhenResized()
{
    for (const QSize size : {QSize(400, 900), QSize(1500, 300), QSize(300, 240)}) {
        view_->resize(size);
        view_->repaint();
        const FieldPicture &picture = view_->picture();
        const auto [sx, sy] = measuredScales(view_->viewTransform());
        QVERIFY(std::abs(sx - sy) <= kScaleTolerance * sx);
        QVERIFY2(QRectF(view_->rect()).contains(picture.boundary.boundingRect()),
                 qPrintable(QStringLiteral("%1x%2").arg(size.width()).arg(size.height())));
        QCOMPARE(picture.nodeNumbers.size(), 6);
    }
}

void FieldViewTest::wheelZoomsAroundCursor_data()
{
    QTest::addColumn<QPointF>("cursor");
    QTest::addColumn<int>("angleDelta");
    QTest::newRow("in at node 1") << QPointF(-1, -1) << 120;
    QTest::newRow("in twice off the field") << QPointF(40.5, 600.25) << 240;
    QTest::newRow("out at the centre") << QPointF(450, 320) << -120;
    QTest::newRow("half a notch (touchpad)") << QPointF(700, 100) << 60;
}

void FieldViewTest::wheelZoomsAroundCursor()
{
    QFETCH(QPointF, cursor);
    QFETCH(int, angleDelta);
    if (cursor == QPointF(-1, -1)) // at node 1
        cursor = view_->picture().nodes.first();
    const ViewTransform before = view_->viewTransform();
    const QPointF anchor = before.toWorld(cursor);

    QSignalSpy changed(view_.get(), &FieldView::viewTransformChanged);
    sendWheel(view_.get(), cursor, angleDelta);
    QCOMPARE(changed.count(), 1);

    const ViewTransform after = view_->viewTransform();
    const double expectedFactor = std::pow(FieldView::kZoomPerNotch, angleDelta / 120.0);
    QVERIFY(std::abs(after.scale() / before.scale() - expectedFactor) < 1e-9);
    QVERIFY2(distance(after.toScreen(anchor), cursor) <= kAnchorTolerance,
             qPrintable(QStringLiteral("moved %1 px").arg(distance(after.toScreen(anchor), cursor))));
    QVERIFY(!view_->isFitted());

    // What is drawn follows: the corners are where the new mapping puts them.
    view_->repaint();
    const Field &hexagon = document_->field();
    const FieldPicture &picture = view_->picture();
    for (qsizetype i = 0; i < picture.nodes.size(); ++i) {
        const Vec2 &p = hexagon.boundary[std::size_t(picture.nodeNumbers[i] - 1)];
        QVERIFY(distance(picture.nodes[i], after.toScreen({p.x(), p.y()})) < 1e-9);
    }
}

void FieldViewTest::dragPans()
{
    const QPoint from(300, 300);
    const QPoint to(420, 250);
    const QPointF anchor = view_->viewTransform().toWorld(QPointF(from));
    const double scale = view_->viewTransform().scale();
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::NoModifier, from);
    QTest::mouseMove(view_.get(), (from + to) / 2);
    QTest::mouseMove(view_.get(), to);
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, to);
    QVERIFY(distance(view_->viewTransform().toScreen(anchor), QPointF(to)) < 1e-9);
    QCOMPARE(view_->viewTransform().scale(), scale);
    QVERIFY(!view_->isFitted());
}

void FieldViewTest::doubleClickFits()
{
    const ViewTransform fitted = view_->viewTransform();
    sendWheel(view_.get(), QPointF(100, 100), 480);
    QVERIFY(view_->viewTransform().scale() > fitted.scale() * 2.0);
    QTest::mouseDClick(view_.get(), Qt::LeftButton, Qt::NoModifier, QPoint(200, 200));
    QVERIFY(view_->isFitted());
    QVERIFY(std::abs(view_->viewTransform().scale() - fitted.scale()) < 1e-9 * fitted.scale());
    QVERIFY(distance(view_->viewTransform().origin(), fitted.origin()) < 1e-6);
}

void FieldViewTest::reportsCursorInMetres()
{
    QSignalSpy moved(view_.get(), &FieldView::cursorMoved);
    // Over node 3, (25, 75) m.
    const QPointF node3 = view_->picture().nodes[2];
    QMouseEvent move(QEvent::MouseMove, node3, view_->mapToGlobal(node3), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view_.get(), &move);
    QCOMPARE(moved.count(), 1);
    const QPointF metres = moved.last().first().toPointF();
    QVERIFY2(std::abs(metres.x() - 25.0) <= 1e-9 && std::abs(metres.y() - 75.0) <= 1e-9,
             qPrintable(QStringLiteral("(%1, %2)").arg(metres.x()).arg(metres.y())));
}

void FieldViewTest::editedFieldStaysZoomed()
{
    sendWheel(view_.get(), QPointF(450, 320), 120);
    const ViewTransform zoomed = view_->viewTransform();
    Field edited = document_->field();
    edited.boundary[1] = Vec2(90.0, 135.0);
    document_->setField(edited);
    QCOMPARE(view_->viewTransform().scale(), zoomed.scale());
    // A new project is fitted again.
    Project other;
    other.field = field({{0.0, 0.0}, {1000.0, 0.0}, {1000.0, 400.0}, {0.0, 400.0}});
    document_->setProject(other, QString());
    QVERIFY(view_->isFitted());
    view_->repaint();
    QVERIFY(QRectF(view_->rect()).contains(view_->picture().boundary.boundingRect()));
    QCOMPARE(view_->picture().nodeNumbers.size(), 4);
}

void FieldViewTest::drawsBadFieldsWithoutCrashing_data()
{
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    constexpr double inf = std::numeric_limits<double>::infinity();
    QTest::addColumn<std::vector<Vec2>>("boundary");
    QTest::addColumn<int>("finiteNodes");
    QTest::addColumn<QList<int>>("numbers");
    QTest::newRow("empty") << std::vector<Vec2> {} << 0 << QList<int> {};
    QTest::newRow("one point") << std::vector<Vec2> {{5.0, 5.0}} << 1 << QList<int> {1};
    QTest::newRow("two points") << std::vector<Vec2> {{0.0, 0.0}, {50.0, 0.0}} << 2 << QList<int> {1, 2};
    // The numbers stay the input's: the corner after the bad one is still 3.
    QTest::newRow("NaN corner") << std::vector<Vec2> {{0.0, 0.0}, {nan, 10.0}, {10.0, 10.0}, {10.0, 0.0}} << 3
                                << QList<int> {1, 3, 4};
    QTest::newRow("all infinite") << std::vector<Vec2> {{inf, 0.0}, {0.0, -inf}, {inf, inf}} << 0 << QList<int> {};
    // Three corners on one point: one marker place, number 1 wins it.
    QTest::newRow("repeated corners") << std::vector<Vec2> {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}} << 3 << QList<int> {1};
    QTest::newRow("self-intersecting") << std::vector<Vec2> {{0.0, 0.0}, {10.0, 10.0}, {10.0, 0.0}, {0.0, 10.0}} << 4
                                       << QList<int> {1, 2, 3, 4};
    QTest::newRow("100 km across") << std::vector<Vec2> {{0.0, 0.0}, {100000.0, 0.0}, {100000.0, 60000.0}} << 3
                                   << QList<int> {1, 2, 3};
    QTest::newRow("1 mm triangle") << std::vector<Vec2> {{0.0, 0.0}, {0.001, 0.0}, {0.0, 0.001}} << 3
                                   << QList<int> {1, 2, 3};
}

void FieldViewTest::drawsBadFieldsWithoutCrashing()
{
    QFETCH(std::vector<Vec2>, boundary);
    QFETCH(int, finiteNodes);
    QFETCH(QList<int>, numbers);
    Project project;
    project.field = field(boundary);
    document_->setProject(project, QString());
    view_->repaint();
    QCOMPARE(view_->picture().boundary.size(), finiteNodes);
    QCOMPARE(view_->picture().nodeNumbers, numbers);
    // Zoomed all the way in and out, it still draws.
    for (int i = 0; i < 60; ++i)
        sendWheel(view_.get(), QPointF(450, 320), 1200);
    view_->repaint();
    QVERIFY(view_->viewTransform().scale() <= ViewTransform::kMaximumScale);
    for (int i = 0; i < 60; ++i)
        sendWheel(view_.get(), QPointF(450, 320), -1200);
    view_->repaint();
    QVERIFY(std::isfinite(view_->viewTransform().scale()));
}

void FieldViewTest::drawsThePlansPath()
{
    Project project;
    project.field = shiehHexagonField();
    project.machine = shiehPreset().machine;
    project.settings = shiehPreset().settings;
    document_->setProject(project, QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    const std::shared_ptr<const Plan> plan = document_->plan();
    QVERIFY(plan);
    QVERIFY(document_->isPlanCurrent());
    view_->repaint();
    const FieldPicture &picture = view_->picture();

    // Every piece is drawn.
    int drawable = 0;
    for (const PathPiece &piece : plan->pieces)
        drawable += piece.length > 0.0 ? 1 : 0;
    QVERIFY(drawable > 100);
    QCOMPARE(picture.pathPieces, drawable);
    QVERIFY(!picture.planOutOfDate);
    QVERIFY(picture.strokes.contains(PlanDrawing::Stroke::WorkForward));
    QVERIFY(picture.strokes.contains(PlanDrawing::Stroke::TurnForward));
    QVERIFY(picture.legend.contains(QStringLiteral("working path")));
    QCOMPARE(picture.unworkedDrawn, !plan->unworked.empty());

    // The drawn path covers exactly the plan's extent (core's points, sampled), mapped
    // through the view, within a pixel; and it lies inside the widget.
    double minX = std::numeric_limits<double>::infinity(), minY = minX, maxX = -minX, maxY = -minX;
    for (const PathPiece &piece : plan->pieces) {
        const int samples = piece.isArc() ? 64 : 1;
        for (int i = 0; i <= samples; ++i) {
            const Vec2 p = piece.pointAt(piece.length * i / samples);
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
    }
    const QRectF expected = view_->viewTransform().toScreen(QRectF(QPointF(minX, minY), QPointF(maxX, maxY)));
    const QRectF drawn = picture.pathBounds;
    constexpr double kPixel = 1.0;
    QVERIFY2(std::abs(drawn.left() - expected.left()) <= kPixel && std::abs(drawn.right() - expected.right()) <= kPixel
                 && std::abs(drawn.top() - expected.top()) <= kPixel
                 && std::abs(drawn.bottom() - expected.bottom()) <= kPixel,
             qPrintable(QStringLiteral("drawn %1,%2 %3x%4 vs %5,%6 %7x%8")
                            .arg(drawn.x()).arg(drawn.y()).arg(drawn.width()).arg(drawn.height())
                            .arg(expected.x()).arg(expected.y()).arg(expected.width()).arg(expected.height())));
    QVERIFY(QRectF(view_->rect()).contains(drawn));
    // Inside the field too (the plan stays in it), so inside the drawn boundary's box.
    QVERIFY(picture.boundary.boundingRect().adjusted(-kPixel, -kPixel, kPixel, kPixel).contains(drawn));

    // Zoomed, the same drawing follows the new mapping.
    view_->zoomAt(QRectF(view_->rect()).center(), 2.0);
    view_->repaint();
    const QRectF zoomed = view_->viewTransform().toScreen(QRectF(QPointF(minX, minY), QPointF(maxX, maxY)));
    QVERIFY(std::abs(view_->picture().pathBounds.width() - zoomed.width()) <= kPixel);
    QVERIFY(std::abs(view_->picture().pathBounds.center().x() - zoomed.center().x()) <= kPixel);

    // An edit fades the old path until the new plan is in.
    Machine machine = document_->machine();
    machine.turningRadius = 2.0;
    document_->setMachine(machine);
    view_->repaint();
    QVERIFY(view_->picture().planOutOfDate);
    QCOMPARE(view_->picture().pathPieces, drawable);
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    view_->repaint();
    QVERIFY(!view_->picture().planOutOfDate);
    QVERIFY(view_->planDrawing().pieceCount() > 0);

    // Hidden on request: nothing of the path, and no legend entry for it.
    view_->setPathVisible(false);
    view_->repaint();
    QCOMPARE(view_->picture().pathPieces, 0);
    QVERIFY(view_->picture().pathBounds.isNull());
    QVERIFY(!view_->picture().legend.contains(QStringLiteral("working path")));
}

void FieldViewTest::drawsTheMachineEnvelopeOnDemand()
{
    Project project;
    project.field = shiehHexagonField();
    project.machine = shiehPreset().machine;
    project.settings = shiehPreset().settings;
    document_->setProject(project, QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    const std::shared_ptr<const Plan> plan = document_->plan();
    QVERIFY(plan);
    view_->repaint();
    QVERIFY(!view_->isEnvelopeVisible());
    QVERIFY(!view_->picture().envelopeDrawn);
    QVERIFY(view_->envelopeDrawing().isEmpty());
    const QString envelopeLegend = FieldPainter::legendText(FieldPainter::LegendEntry::Envelope);
    QVERIFY(!view_->picture().legend.contains(envelopeLegend));
    const QImage without = view_->grab().toImage();

    view_->setEnvelopeVisible(true);
    view_->repaint();
    QVERIFY(view_->picture().envelopeDrawn);
    // The legend names it, last, after what the path's strokes mean.
    QCOMPARE(view_->picture().legend.last(), envelopeLegend);
    const QPainterPath &envelope = view_->envelopeDrawing();
    QVERIFY(!envelope.isEmpty());
    QCOMPARE(envelope.fillRule(), Qt::WindingFill);
    // The envelope holds the machine's outline (core's) at the start and at the end of
    // every piece, the tractor's front ahead of the path included.
    const MachineShape shape = machineShape(plan->machine);
    const QRectF box = envelope.boundingRect().adjusted(-1e-6, -1e-6, 1e-6, 1e-6);
    for (const PathPiece &piece : plan->pieces)
        for (double s : {0.0, piece.length})
            for (const Vec2 &corner : machineOutline(shape, piece.pointAt(s), piece.headingAt(s)).tractor)
                QVERIFY(box.contains(QPointF(corner.x(), corner.y())));
    // At the tractor's middle at the start it is tinted, and the picture differs from the
    // one without it.
    const PathPiece &first = plan->pieces.front();
    const Vec2 middle = first.start + unitVector(first.heading) * (0.5 * (shape.tractor.rear + shape.tractor.front));
    QVERIFY(envelope.contains(QPointF(middle.x(), middle.y())));
    const QImage with = view_->grab().toImage();
    QCOMPARE(with.size(), without.size());
    QVERIFY(with != without);

    view_->setEnvelopeVisible(false);
    view_->repaint();
    QVERIFY(!view_->picture().envelopeDrawn);
    QVERIFY(view_->envelopeDrawing().isEmpty());
    QVERIFY(!view_->picture().legend.contains(envelopeLegend));
}

void FieldViewTest::drawsObstaclesAsHoles()
{
    Project project;
    project.field = fieldWithObstacles();
    document_->setProject(project, QString());
    QVERIFY(validate(project.field).empty());
    view_->repaint();
    const FieldPicture &picture = view_->picture();
    QCOMPARE(picture.obstacles.size(), qsizetype(2));
    QCOMPARE(picture.obstacleLabels, QStringList({QStringLiteral("pond"), QStringLiteral("Obstacle 2")}));
    QCOMPARE(picture.obstacles[0].size(), qsizetype(4));
    const ViewTransform &view = view_->viewTransform();
    QVERIFY(distance(picture.obstacles[0][2], view.toScreen({80.0, 70.0})) < kAnchorTolerance);

    // The margin is core's ring grown by 5 m, the one the planner keeps out of: mitred, so
    // its box is the ring's box grown by the margin on every side; the triangle without a
    // margin has none.
    const QPainterPath margin = FieldPainter::marginOutline(project.field.obstacles[0]);
    const std::vector<Vec2> grown = grownObstacle(project.field.obstacles[0]);
    const QPolygonF drawn = margin.toFillPolygon();
    QVERIFY(drawn.size() >= qsizetype(grown.size()));
    for (const Vec2 &corner : grown)
        QVERIFY2(std::any_of(drawn.begin(), drawn.end(),
                             [&corner](const QPointF &p) { return distance(p, QPointF(corner.x(), corner.y())) < 1e-9; }),
                 qPrintable(QStringLiteral("(%1, %2)").arg(corner.x()).arg(corner.y())));
    const QRectF box = margin.boundingRect();
    constexpr double kOutlineTolerance = 1e-6; // [m]
    QVERIFY2(std::abs(box.left() - 35.0) < kOutlineTolerance && std::abs(box.right() - 85.0) < kOutlineTolerance
                 && std::abs(box.top() - 25.0) < kOutlineTolerance && std::abs(box.bottom() - 75.0) < kOutlineTolerance,
             qPrintable(QStringLiteral("%1 %2 %3 %4").arg(box.left()).arg(box.top()).arg(box.right()).arg(box.bottom())));
    QVERIFY(FieldPainter::marginOutline(project.field.obstacles[1]).isEmpty());
    // A ring being edited into a bad shape, or with a corner that is not a number, is drawn
    // without crashing.
    const Obstacle bowTie {"", {{40.0, 30.0}, {80.0, 70.0}, {80.0, 30.0}, {40.0, 70.0}}, 3.0};
    (void)FieldPainter::marginOutline(bowTie);
    const Obstacle notANumber {"", {{40.0, 30.0}, {std::numeric_limits<double>::quiet_NaN(), 70.0}, {80.0, 30.0}}, 3.0};
    QVERIFY(FieldPainter::marginOutline(notANumber).isEmpty());
    QVERIFY(!picture.obstacleMargins[0].isEmpty());
    QVERIFY(picture.obstacleMargins[1].isEmpty());
    QVERIFY(picture.legend.contains(FieldPainter::legendText(FieldPainter::LegendEntry::Obstacle)));
    QVERIFY(picture.legend.contains(FieldPainter::legendText(FieldPainter::LegendEntry::ObstacleMargin)));

    // Inside the pond the picture is not the field's green; out in the field it is.
    const QImage image = view_->grab().toImage();
    const QColor fill = FieldStyle().fill;
    const QPoint field = view.toScreen({20.0, 20.0}).toPoint();
    QCOMPARE(image.pixelColor(field), fill);
    int hatched = 0;
    const QPoint from = view.toScreen({45.0, 35.0}).toPoint();
    const QPoint to = view.toScreen({55.0, 45.0}).toPoint();
    for (int x = std::min(from.x(), to.x()); x <= std::max(from.x(), to.x()); ++x)
        for (int y = std::min(from.y(), to.y()); y <= std::max(from.y(), to.y()); ++y) {
            const QColor pixel = image.pixelColor(x, y);
            QVERIFY2(pixel != fill, qPrintable(QStringLiteral("(%1, %2)").arg(x).arg(y)));
            hatched += pixel != FieldStyle().obstacleFill ? 1 : 0;
        }
    QVERIFY(hatched > 0); // the hatching shows
    // Between the ring and the margin's outline it is still field.
    QCOMPARE(image.pixelColor(view.toScreen({38.0, 50.0}).toPoint()), fill);

    // The title gives the net area (core's) and the obstacles.
    const QString summary = FieldPainter::areaSummary(project.field, QLocale());
    QVERIFY2(summary.contains(areaText(project.field.netArea(), QLocale())), qPrintable(summary));
    QVERIFY(summary.contains(QStringLiteral("2 obstacle"))); // "obstacle(s)" without a translation loaded
    QVERIFY(areaText(project.field.netArea(), QLocale()) != areaText(project.field.area(), QLocale()));
    QCOMPARE(FieldPainter::areaSummary(shiehHexagonField(), QLocale()), areaText(shiehHexagonField().area(), QLocale()));
}

void FieldViewTest::marksTheObstaclesProblems_data()
{
    QTest::addColumn<std::vector<Vec2>>("ring");
    QTest::addColumn<Marks>("corners");
    QTest::addColumn<Marks>("edges");
    QTest::addColumn<QList<int>>("whole");
    QTest::newRow("repeated corner") << std::vector<Vec2> {{40.0, 30.0}, {80.0, 30.0}, {80.0, 30.0}, {40.0, 70.0}}
                                     << Marks {{0, 2}} << Marks {} << QList<int> {};
    QTest::newRow("crossing itself") << std::vector<Vec2> {{40.0, 30.0}, {80.0, 70.0}, {80.0, 30.0}, {40.0, 70.0}}
                                     << Marks {} << Marks {{0, 0}, {0, 2}} << QList<int> {};
    QTest::newRow("corner outside") << std::vector<Vec2> {{40.0, 30.0}, {80.0, 30.0}, {80.0, 130.0}, {40.0, 70.0}}
                                    << Marks {{0, 2}} << Marks {} << QList<int> {};
    // Smaller than kMinimumObstacleArea: no one corner is at fault.
    QTest::newRow("no area") << std::vector<Vec2> {{40.0, 30.0}, {40.1, 30.0}, {40.0, 30.1}} << Marks {} << Marks {}
                             << QList<int> {0};
}

void FieldViewTest::marksTheObstaclesProblems()
{
    QFETCH(std::vector<Vec2>, ring);
    QFETCH(Marks, corners);
    QFETCH(Marks, edges);
    QFETCH(QList<int>, whole);
    Project project;
    project.field = fieldWithObstacles();
    project.field.obstacles.resize(1);
    project.field.obstacles[0].ring = ring;
    project.field.obstacles[0].margin = 0.0;
    document_->setProject(project, QString());
    view_->repaint();
    const FieldPicture &picture = view_->picture();
    QVERIFY(picture.fieldInvalid);
    QCOMPARE(picture.problemObstacleCorners, corners);
    QCOMPARE(picture.problemObstacleEdges, edges);
    QCOMPARE(picture.problemObstacles, whole);
    // The boundary's own corners are not blamed; the banner gives core's reason.
    QVERIFY(picture.problemCorners.isEmpty());
    QCOMPARE(picture.problemText, FieldPainter::problemText(validate(project.field)));
    QVERIFY(!picture.problemText.isEmpty());
    // A ring drawn where the marks are.
    const QImage image = view_->grab().toImage();
    const QColor invalid = FieldStyle().invalid;
    int red = 0;
    for (const QPolygonF &obstacle : picture.obstacles)
        for (const QPointF &corner : obstacle)
            for (int dx = -10; dx <= 10; ++dx)
                for (int dy = -10; dy <= 10; ++dy) {
                    const QPoint at = corner.toPoint() + QPoint(dx, dy);
                    if (image.rect().contains(at) && image.pixelColor(at) == invalid)
                        ++red;
                }
    QVERIFY(red > 0);
}

QTEST_MAIN(FieldViewTest)
#include "field_view_test.moc"
