// SPDX-License-Identifier: GPL-3.0-or-later
// PlanDrawing: the plan's pieces as painter paths in metres. Arcs are the pieces' own
// circles (left and right, forward and reverse, any heading), every piece goes to the
// stroke of its kind and gear, consecutive pieces join, a 5 000-piece plan is held whole,
// and bad numbers are skipped rather than drawn.
#include "cell_fields.h"
#include "geometry/path_piece.h"
#include "geometry/piece_distance.h"
#include "widgets/plan_drawing.h"

#include <QTest>

#include <cmath>
#include <limits>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::Gear)

namespace {

// QPainterPath approximates a quarter circle by one cubic Bézier: radial error 2.7e-4 r.
constexpr double kArcTolerance = 1e-3; // [m] for radii up to 3 m
constexpr int kSamples = 256;

double distance(QPointF a, Vec2 b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

// The box of the traced curve, from core's own points.
QRectF sampledBounds(const std::vector<PathPiece> &pieces)
{
    double minX = std::numeric_limits<double>::infinity(), minY = minX;
    double maxX = -minX, maxY = -minX;
    for (const PathPiece &piece : pieces)
        for (int i = 0; i <= kSamples; ++i) {
            const Vec2 p = piece.pointAt(piece.length * i / kSamples);
            minX = std::min(minX, p.x());
            maxX = std::max(maxX, p.x());
            minY = std::min(minY, p.y());
            maxY = std::max(maxY, p.y());
        }
    return QRectF(QPointF(minX, minY), QPointF(maxX, maxY));
}

Plan planOf(std::vector<PathPiece> pieces)
{
    Plan plan;
    plan.pieces = std::move(pieces);
    return plan;
}

} // namespace

class PlanDrawingTest : public QObject {
    Q_OBJECT

private slots:
    void arcsAreThePiecesCircles_data();
    void arcsAreThePiecesCircles();
    void piecesGoToTheirStroke();
    void consecutivePiecesJoin();
    void holdsFiveThousandPieces();
    void skipsBadNumbers();
    void unworkedAreasAreFilled();
    void linesAreChordsOfThePieces_data();
    void linesAreChordsOfThePieces();
    void cellPlanHasItsOutlinesAndTransits();
};

void PlanDrawingTest::arcsAreThePiecesCircles_data()
{
    QTest::addColumn<double>("heading");   // [rad]
    QTest::addColumn<double>("curvature"); // [1/m]
    QTest::addColumn<double>("sweep");     // [rad] absolute
    QTest::addColumn<Gear>("gear");
    QTest::newRow("left quarter, east") << 0.0 << 1.0 / 1.4 << kPi / 2 << Gear::Forward;
    QTest::newRow("right quarter, east") << 0.0 << -1.0 / 1.4 << kPi / 2 << Gear::Forward;
    QTest::newRow("left half, north-west") << 2.3 << 0.5 << kPi << Gear::Forward;
    QTest::newRow("right three quarters, south") << -kPi / 2 << -1.0 / 3.0 << 1.5 * kPi << Gear::Forward;
    QTest::newRow("reverse left, east") << 0.0 << 1.0 / 1.4 << kPi / 2 << Gear::Reverse;
    QTest::newRow("reverse right, 200 deg") << radians(200.0) << -1.0 / 2.0 << 2.0 << Gear::Reverse;
    QTest::newRow("full circle") << 1.0 << 1.0 / 1.4 << 2.0 * kPi << Gear::Forward;
    QTest::newRow("a sliver of arc") << 0.7 << 1.0 / 2.5 << 0.01 << Gear::Forward;
}

void PlanDrawingTest::arcsAreThePiecesCircles()
{
    QFETCH(double, heading);
    QFETCH(double, curvature);
    QFETCH(double, sweep);
    QFETCH(Gear, gear);
    PathPiece piece;
    piece.start = {12.0, -7.0};
    piece.heading = heading;
    piece.curvature = curvature;
    piece.length = sweep / std::abs(curvature);
    piece.gear = gear;
    piece.kind = PieceKind::Turn;
    const PlanDrawing drawing(planOf({piece}));
    const QPainterPath &path =
        drawing.stroke(gear == Gear::Forward ? PlanDrawing::Stroke::TurnForward : PlanDrawing::Stroke::TurnReverse);
    QCOMPARE(drawing.pieceCount(), 1);

    // The drawn curve lies on the piece's circle, from core's start to core's end, through
    // core's midpoint.
    const Vec2 centre = piece.start + leftNormal(unitVector(piece.motionHeading())) / curvature;
    const double radius = 1.0 / std::abs(curvature);
    QVERIFY(distance(path.pointAtPercent(0.0), piece.start) < kArcTolerance);
    QVERIFY(distance(path.pointAtPercent(1.0), piece.end()) < kArcTolerance);
    // Core's points lie on the drawn curve (densely sampled: 0.5 mm apart at most).
    constexpr int kDrawnSamples = 20'000;
    for (int i = 0; i <= 8; ++i) {
        const Vec2 p = piece.pointAt(piece.length * i / 8);
        double nearest = std::numeric_limits<double>::infinity();
        for (int j = 0; j <= kDrawnSamples; ++j)
            nearest = std::min(nearest, distance(path.pointAtPercent(double(j) / kDrawnSamples), p));
        QVERIFY2(nearest < kArcTolerance, qPrintable(QStringLiteral("point %1 is %2 m off").arg(i).arg(nearest)));
    }
    for (int i = 0; i <= 64; ++i) {
        const double off = std::abs(distance(path.pointAtPercent(i / 64.0), centre) - radius);
        QVERIFY2(off < kArcTolerance, qPrintable(QStringLiteral("sample %1 is %2 m off the circle").arg(i).arg(off)));
    }
    // And nothing else is drawn: the boxes agree.
    const QRectF expected = sampledBounds({piece});
    const QRectF drawn = drawing.pathBounds();
    QVERIFY(std::abs(drawn.left() - expected.left()) < kArcTolerance);
    QVERIFY(std::abs(drawn.right() - expected.right()) < kArcTolerance);
    QVERIFY(std::abs(drawn.top() - expected.top()) < kArcTolerance);
    QVERIFY(std::abs(drawn.bottom() - expected.bottom()) < kArcTolerance);
}

void PlanDrawingTest::piecesGoToTheirStroke()
{
    PathBuilder builder({0.0, 0.0}, 0.0);
    builder.straight(10.0, Gear::Forward, PieceKind::Work, SpeedClass::Working)
        .arc(1.4, kPi / 2, Gear::Forward, PieceKind::Turn, SpeedClass::Curve)
        .straight(2.0, Gear::Reverse, PieceKind::Turn, SpeedClass::Reverse)
        .straight(3.0, Gear::Reverse, PieceKind::Work, SpeedClass::Reverse)
        .straight(4.0, Gear::Forward, PieceKind::Transit, SpeedClass::Turning);
    const PlanDrawing drawing(planOf(builder.take()));
    QCOMPARE(drawing.pieceCount(), 5);
    using Stroke = PlanDrawing::Stroke;
    // Straights are one line each: moveTo + lineTo.
    QCOMPARE(drawing.stroke(Stroke::WorkForward).elementCount(), 2);
    QCOMPARE(drawing.stroke(Stroke::WorkReverse).elementCount(), 2);
    QCOMPARE(drawing.stroke(Stroke::TurnReverse).elementCount(), 2);
    QCOMPARE(drawing.stroke(Stroke::Transit).elementCount(), 2);
    QVERIFY(drawing.stroke(Stroke::TurnForward).elementCount() >= 4); // moveTo, then a Bézier
    QCOMPARE(drawing.stroke(Stroke::WorkReverse).pointAtPercent(0.0), QPointF(11.4, 1.4 - 2.0));
}

void PlanDrawingTest::consecutivePiecesJoin()
{
    PathBuilder builder({5.0, 5.0}, 0.3);
    for (int i = 0; i < 10; ++i)
        builder.straight(1.0, Gear::Forward, PieceKind::Work, SpeedClass::Working);
    const PlanDrawing drawing(planOf(builder.take()));
    const QPainterPath &work = drawing.stroke(PlanDrawing::Stroke::WorkForward);
    // One subpath: a single moveTo, then a lineTo per piece.
    QCOMPARE(work.elementCount(), 11);
    for (int i = 1; i < work.elementCount(); ++i)
        QVERIFY(work.elementAt(i).isLineTo());
    QVERIFY(std::abs(work.length() - 10.0) < 1e-9);
}

void PlanDrawingTest::holdsFiveThousandPieces()
{
    // A field's worth of passes and U turns: 2 500 straights and 2 500 half circles.
    constexpr int kPasses = 2500;
    constexpr double kPassLength = 300.0; // [m]
    constexpr double kSpacing = 3.0;      // [m]
    PathBuilder builder({0.0, 0.0}, 0.0);
    for (int i = 0; i < kPasses; ++i) {
        builder.straight(kPassLength, Gear::Forward, PieceKind::Work, SpeedClass::Working);
        builder.arc(kSpacing / 2.0, i % 2 == 0 ? kPi : -kPi, Gear::Forward, PieceKind::Turn, SpeedClass::Curve);
    }
    const std::vector<PathPiece> pieces = builder.take();
    const PlanDrawing drawing(planOf(pieces));
    QCOMPARE(drawing.pieceCount(), 2 * kPasses);
    const QRectF expected = sampledBounds(pieces);
    QVERIFY(std::abs(drawing.pathBounds().left() - expected.left()) < kArcTolerance);
    QVERIFY(std::abs(drawing.pathBounds().right() - expected.right()) < kArcTolerance);
    QVERIFY(std::abs(drawing.pathBounds().bottom() - expected.bottom()) < kArcTolerance);
    QVERIFY(std::abs(expected.height() - kPasses * kSpacing) < kArcTolerance);
    const double drawnLength = drawing.stroke(PlanDrawing::Stroke::WorkForward).length()
        + drawing.stroke(PlanDrawing::Stroke::TurnForward).length();
    QVERIFY(std::abs(drawnLength - totalLength(pieces)) < 1e-3 * totalLength(pieces));
}

void PlanDrawingTest::skipsBadNumbers()
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<PathPiece> pieces(5);
    pieces[0].start = {nan, 0.0};
    pieces[0].length = 1.0;
    pieces[1].length = inf;
    pieces[2].length = 1.0;
    pieces[2].curvature = nan;
    pieces[3].length = 0.0; // nothing to draw
    pieces[4].length = 2.0; // the one good piece
    const PlanDrawing drawing(planOf(pieces));
    QCOMPARE(drawing.pieceCount(), 1);
    QCOMPARE(drawing.pathBounds(), QRectF(0.0, 0.0, 2.0, 0.0));
}

void PlanDrawingTest::unworkedAreasAreFilled()
{
    Plan plan;
    plan.unworked.push_back({UnworkedArea::Reason::CornerTip, {{0.0, 0.0}, {2.0, 0.0}, {0.0, 1.0}}, 1.0});
    plan.unworked.push_back({UnworkedArea::Reason::CornerSliver, {{5.0, 5.0}, {6.0, 5.0}}, 0.0}); // no area
    const PlanDrawing drawing(plan);
    QVERIFY(!drawing.isEmpty());
    QCOMPARE(drawing.pieceCount(), 0);
    QCOMPARE(drawing.unworked().boundingRect(), QRectF(0.0, 0.0, 2.0, 1.0));
    QVERIFY(drawing.unworked().contains(QPointF(0.5, 0.25)));
    QVERIFY(!drawing.unworked().contains(QPointF(1.5, 0.9)));
}

void PlanDrawingTest::linesAreChordsOfThePieces_data()
{
    QTest::addColumn<double>("curvature"); // [1/m]
    QTest::addColumn<double>("sweep");     // [rad] absolute
    QTest::newRow("straight") << 0.0 << 0.0;
    QTest::newRow("tight left half turn") << 1.0 / 1.4 << kPi;
    QTest::newRow("wide right quarter") << -1.0 / 40.0 << kPi / 2;
}

void PlanDrawingTest::linesAreChordsOfThePieces()
{
    QFETCH(double, curvature);
    QFETCH(double, sweep);
    PathPiece piece;
    piece.start = {10.0, 5.0};
    piece.heading = 0.4;
    piece.curvature = curvature;
    piece.length = curvature == 0.0 ? 25.0 : sweep / std::abs(curvature);
    for (const PieceKind kind : {PieceKind::Work, PieceKind::Turn}) {
        piece.kind = kind;
        const PlanDrawing drawing(planOf({piece}));
        const QList<QLineF> &lines = drawing.lines(PlanDrawing::strokeOf(piece));
        QVERIFY(!lines.isEmpty());
        // From the piece's start to its end, each chord starting where the last ended...
        QVERIFY(distance(lines.front().p1(), piece.start) <= 1e-9);
        QVERIFY(distance(lines.back().p2(), piece.end()) <= 1e-9);
        for (qsizetype i = 1; i < lines.size(); ++i)
            QCOMPARE(lines[i].p1(), lines[i - 1].p2());
        // ... and never farther from the arc than the tolerance (its middle is the farthest).
        for (const QLineF &line : lines) {
            const NearestOnPiece nearest = nearestOnPiece(piece, Vec2(line.center().x(), line.center().y()));
            QVERIFY2(nearest.distance <= PlanDrawing::kChordTolerance + 1e-9, qPrintable(QString::number(nearest.distance)));
        }
        QCOMPARE(lines.size() > 1, curvature != 0.0);
    }
    // Dashed strokes are drawn as paths only.
    piece.gear = Gear::Reverse;
    QVERIFY(PlanDrawing(planOf({piece})).lines(PlanDrawing::strokeOf(piece)).isEmpty());
}

void PlanDrawingTest::cellPlanHasItsOutlinesAndTransits()
{
    // The pond field planned on cells: one closed outline per cell on its corners, and every
    // transit between cells in the transit stroke.
    const auto planned = planField(test::pondField(), test::cellMachine(), test::cellSettings());
    QVERIFY(planned.ok());
    const Plan &plan = planned.value();
    QVERIFY(plan.cells.size() >= 2);
    const PlanDrawing drawing(plan);
    QCOMPARE(drawing.cellCount(), int(plan.cells.size()));
    const QList<QPolygonF> outlines = drawing.cellOutlines().toSubpathPolygons();
    QCOMPARE(outlines.size(), qsizetype(plan.cells.size()));
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const std::vector<Vec2> &corners = plan.cells[c].polygon;
        // A closed subpath repeats its first corner at the end.
        QCOMPARE(outlines[int(c)].size(), qsizetype(corners.size()) + 1);
        for (std::size_t k = 0; k < corners.size(); ++k)
            QVERIFY(distance(outlines[int(c)][int(k)], corners[k]) < 1e-9);
    }
    int transits = 0;
    for (const PlanCell &cell : plan.cells)
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i) {
            QCOMPARE(PlanDrawing::strokeOf(plan.pieces[std::size_t(i)]), PlanDrawing::Stroke::Transit);
            ++transits;
        }
    QVERIFY(transits > 0);
    QVERIFY(!drawing.stroke(PlanDrawing::Stroke::Transit).isEmpty());

    // A convex field: no cells, as before.
    Field convex = test::pondField();
    convex.obstacles.clear();
    const auto whole = planField(convex, test::cellMachine(), test::cellSettings());
    QVERIFY(whole.ok());
    QVERIFY(whole.value().cells.empty());
    const PlanDrawing plain(whole.value());
    QCOMPARE(plain.cellCount(), 0);
    QVERIFY(plain.cellOutlines().isEmpty());
}

QTEST_MAIN(PlanDrawingTest)
#include "plan_drawing_test.moc"
