// SPDX-License-Identifier: GPL-3.0-or-later
// The path view (FieldView with its PathOverlay): every piece of the plan drawn; pass numbers
// and driving-direction arrows, one per pass of the plan, pointing the way the pass is
// driven; the tooltip names the piece under the cursor as the plan has it (pass, turn type
// and reason, lengths, times); the selected turn or pass highlighted where its pieces are;
// the tractor drawn where core's Timeline puts it; PNG and SVG exports that read back.
#include "cell_fields.h"
#include "model/presets.h"
#include "stats/timeline.h"
#include "text/problem_text.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QHelpEvent>
#include <QImage>
#include <QPainter>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QToolTip>
#include <QTreeWidget>
#include <QXmlStreamReader>

#include <cmath>

using namespace furrow;

namespace {

constexpr double kPixel = 1.0; // [px]

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

// Shieh's Table 2 rectangle, return method: passes, U or reverse turns between them.
Project rectangleProject(ReturnTurns turns)
{
    Project project;
    const Preset preset = shiehPreset();
    project.machine = preset.machine;
    project.settings = preset.settings;
    project.settings.method = Method::Return;
    project.settings.returnTurns = turns;
    project.field.name = "rectangle";
    project.field.boundary = {{25, 25}, {205, 25}, {205, 145}, {25, 145}};
    return project;
}

} // namespace

class PathViewTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void drawsEveryPiece();
    void passNumbersAndArrows();
    void passNumbersLeaveOutWhatWouldOverlap();
    void toolTipNamesThePieceUnderTheCursor();
    void highlightsTheSelectedTurnOrPass();
    void figuresListSelectsTheHighlight();
    void tractorFollowsTheTimeline();
    void trailedImplementRunsOnItsTrack();
    void exportsPngAndSvg();
    void cellsOutlinedAndNumbered_data();
    void cellsOutlinedAndNumbered();
    void transitsDrawnInTheirColourWithArrows();
    void cellNotPlannedIsTintedWithItsReason();
    void convexPlanDrawsAsBefore();

private:
    void load(ReturnTurns turns);
    void loadCells(const Field &field);

    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<FieldView> view_;
    std::shared_ptr<const Plan> plan_;
};

void PathViewTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-path-view"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void PathViewTest::init()
{
    document_ = std::make_unique<ProjectDocument>();
    view_ = std::make_unique<FieldView>(document_.get());
    view_->resize(1000, 760);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    load(ReturnTurns::Reverse);
}

void PathViewTest::load(ReturnTurns turns)
{
    QSignalSpy changed(view_.get(), &FieldView::pathChanged);
    document_->setProject(rectangleProject(turns), QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    plan_ = document_->plan();
    QVERIFY(plan_);
    QVERIFY(document_->isPlanCurrent());
    QVERIFY(changed.count() >= 1);
    QVERIFY(plan_->passes.size() >= 10);
    QVERIFY(plan_->turns.size() >= 9);
    view_->repaint();
}

void PathViewTest::loadCells(const Field &field)
{
    Project project;
    project.field = field;
    project.machine = test::cellMachine();
    project.settings = test::cellSettings();
    document_->setProject(project, QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    plan_ = document_->plan();
    QVERIFY(plan_);
    QVERIFY(document_->isPlanCurrent());
    QVERIFY(plan_->cells.size() >= 2);
    view_->repaint();
}

void PathViewTest::cleanup()
{
    view_.reset();
    document_.reset();
    plan_.reset();
}

void PathViewTest::drawsEveryPiece()
{
    // One element of the drawing for every piece of the plan that has a length, in order.
    std::vector<int> drawable;
    for (std::size_t i = 0; i < plan_->pieces.size(); ++i)
        if (plan_->pieces[i].length > 0.0)
            drawable.push_back(int(i));
    QCOMPARE(view_->planDrawing().drawnPieces(), drawable);
    QCOMPARE(view_->picture().pathPieces, int(drawable.size()));
    // The overlay's pieces are the plan's: the timeline has one entry per piece.
    QCOMPARE(view_->pathOverlay().timeline().entries().size(), plan_->pieces.size());
}

void PathViewTest::passNumbersAndArrows()
{
    QVERIFY(view_->pathPicture().passNumbers.isEmpty());
    QVERIFY(view_->pathPicture().arrows.isEmpty());
    view_->setPassNumbersVisible(true);
    view_->setDirectionArrowsVisible(true);
    view_->repaint();
    const PathPicture &picture = view_->pathPicture();
    const int passes = int(plan_->passes.size());
    QList<int> numbers, indices;
    for (int i = 0; i < passes; ++i) {
        numbers << i + 1;
        indices << i;
    }
    QCOMPARE(picture.passNumbers, numbers);
    QCOMPARE(picture.passNumbersHidden, 0);
    QCOMPARE(picture.arrowPasses, indices);
    QCOMPARE(picture.arrows.size(), passes);
    const ViewTransform &view = view_->viewTransform();
    for (int i = 0; i < passes; ++i) {
        const PlanPass &pass = plan_->passes[std::size_t(i)];
        const QPointF a = view.toScreen(toQPointF(pass.start));
        const QPointF b = view.toScreen(toQPointF(pass.end));
        // The arrow sits on the pass and its tip points from the start to the end.
        const QPolygonF &arrow = picture.arrows[i];
        const QPointF base = (arrow[1] + arrow[2]) / 2.0;
        const QPointF pointing = arrow[0] - base;
        const QPointF along = b - a;
        QVERIFY2(pointing.x() * along.x() + pointing.y() * along.y() > 0.0, qPrintable(QString::number(i)));
        QVERIFY(std::abs((along.x() * (arrow[0].y() - a.y()) - along.y() * (arrow[0].x() - a.x()))
                         / std::hypot(along.x(), along.y()))
                <= kPixel);
        // Each number near its pass's start.
        QVERIFY(distance(picture.passNumberBoxes[i].center(), a) < distance(picture.passNumberBoxes[i].center(), b));
    }
    view_->setPassNumbersVisible(false);
    view_->setDirectionArrowsVisible(false);
    view_->repaint();
    QVERIFY(view_->pathPicture().passNumbers.isEmpty());
    QVERIFY(view_->pathPicture().arrows.isEmpty());
}

void PathViewTest::passNumbersLeaveOutWhatWouldOverlap()
{
    view_->setPassNumbersVisible(true);
    view_->setDirectionArrowsVisible(true);
    view_->resize(260, 200);
    view_->fitToField();
    view_->repaint();
    const PathPicture &picture = view_->pathPicture();
    // Too small for every number: those drawn do not overlap, and none is lost uncounted.
    QCOMPARE(picture.passNumbers.size() + picture.passNumbersHidden, int(plan_->passes.size()));
    QVERIFY(picture.passNumbersHidden > 0);
    for (int i = 0; i < picture.passNumberBoxes.size(); ++i)
        for (int j = i + 1; j < picture.passNumberBoxes.size(); ++j)
            QVERIFY(!picture.passNumberBoxes[i].intersects(picture.passNumberBoxes[j]));
    // Arrows too small to tell apart are left out rather than run together.
    const double spacing = plan_->machine.passSpacing * view_->viewTransform().scale();
    QCOMPARE(picture.arrows.isEmpty(), spacing * 0.8 < PathOverlay::kSmallestArrow);
}

void PathViewTest::toolTipNamesThePieceUnderTheCursor()
{
    const ViewTransform &view = view_->viewTransform();
    const Timeline timeline(plan_->pieces, plan_->machine);
    const QLocale locale;
    int workChecked = 0, turnChecked = 0;
    for (std::size_t i = 0; i < plan_->pieces.size(); ++i) {
        const PathPiece &piece = plan_->pieces[i];
        // Long pieces only: a short one's middle lies within a pixel of its neighbours.
        if (piece.length * view.scale() < 40.0)
            continue;
        const QPointF pixel = view.toScreen(toQPointF(piece.pointAt(piece.length / 2.0)));
        const QString text = view_->pathToolTip(pixel);
        QVERIFY2(text.contains(StatisticsPanel::lengthText(piece.length, locale)), qPrintable(text));
        QVERIFY(text.contains(StatisticsPanel::durationText(timeline.entries()[i].duration, locale)));
        if (piece.kind == PieceKind::Work) {
            // The pass whose line the piece lies on.
            int pass = -1;
            for (std::size_t p = 0; p < plan_->passes.size(); ++p) {
                const Vec2 d = plan_->passes[p].end - plan_->passes[p].start;
                if (std::abs(cross(d.normalized(), piece.start - plan_->passes[p].start)) < 1e-3)
                    pass = int(p);
            }
            if (pass >= 0) {
                QVERIFY2(text.contains(StatisticsPanel::passTitle(*plan_, pass)), qPrintable(text));
                ++workChecked;
            } else {
                // Not a pass: the headland loop the plan drives around the passes.
                QVERIFY(piece.group >= 0 && std::size_t(piece.group) < plan_->loops.size());
                QVERIFY2(text.contains(QStringLiteral("headland loop %1").arg(piece.group + 1)), qPrintable(text));
            }
        }
    }
    QVERIFY(workChecked >= int(plan_->passes.size()));

    // Zoomed in on a turn, each of its pieces is named with its turn.
    const PlanTurn &middle = plan_->turns[plan_->turns.size() / 2];
    view_->zoomAt(view.toScreen(toQPointF(middle.at)), 12.0);
    view_->repaint();
    for (std::size_t i = 0; i < plan_->pieces.size(); ++i) {
        const PathPiece &piece = plan_->pieces[i];
        const QPointF pixel = view.toScreen(toQPointF(piece.pointAt(piece.length / 2.0)));
        if (piece.kind != PieceKind::Turn || piece.length * view.scale() < 40.0 || !view_->rect().contains(pixel.toPoint()))
            continue;
        const QString text = view_->pathToolTip(pixel);
        QVERIFY2(text.contains(StatisticsPanel::lengthText(piece.length, locale)), qPrintable(text));
        {
            const PlanTurn &turn = plan_->turns[std::size_t(piece.group)];
            QVERIFY(int(i) >= turn.firstPiece && int(i) < turn.firstPiece + turn.pieceCount);
            QVERIFY(text.contains(ProblemText::turnName(name(turn.type))));
            QVERIFY(text.contains(StatisticsPanel::turnReasonText(turn.reason)));
            QVERIFY(text.contains(StatisticsPanel::durationText(turn.time, locale)));
            QVERIFY(text.contains(piece.gear == Gear::Reverse ? QStringLiteral("reversing") : QStringLiteral("forward")));
            ++turnChecked;
        }
    }
    QVERIFY(turnChecked > 0);
    view_->fitToField();
    view_->repaint();
    // Away from the path, no tooltip.
    QVERIFY(view_->pathToolTip(QPointF(2.0, 2.0)).isEmpty());

    // Through the event a hovering user sends.
    const PathPiece &first = plan_->pieces.front();
    const QPoint at = view.toScreen(toQPointF(first.pointAt(first.length / 2.0))).toPoint();
    QHelpEvent help(QEvent::ToolTip, at, view_->mapToGlobal(at));
    QApplication::sendEvent(view_.get(), &help);
    QTRY_COMPARE(QToolTip::text(), view_->pathToolTip(QPointF(at)));
    QVERIFY(!QToolTip::text().isEmpty());
}

void PathViewTest::highlightsTheSelectedTurnOrPass()
{
    const ViewTransform &view = view_->viewTransform();
    QVERIFY(view_->pathPicture().highlightedPieces.isEmpty());
    const int turnIndex = int(plan_->turns.size() / 2);
    const PlanTurn &turn = plan_->turns[std::size_t(turnIndex)];
    view_->setHighlight(PlanHighlight::turn(turnIndex));
    view_->repaint();
    QList<int> expected;
    for (int i = turn.firstPiece; i < turn.firstPiece + turn.pieceCount; ++i)
        if (plan_->pieces[std::size_t(i)].length > 0.0)
            expected << i;
    QCOMPARE(view_->pathPicture().highlightedPieces, expected);
    // The highlight is where the turn is.
    const QRectF bounds = view_->pathPicture().highlightBounds;
    for (const int i : expected) {
        const PathPiece &piece = plan_->pieces[std::size_t(i)];
        for (const double s : {0.0, piece.length / 2.0, piece.length})
            QVERIFY(bounds.contains(view.toScreen(toQPointF(piece.pointAt(s)))));
    }
    QVERIFY(bounds.width() < view.toScreen(QRectF(25, 25, 180, 120)).width() / 2.0);

    const int passIndex = 3;
    view_->setHighlight(PlanHighlight::pass(passIndex));
    view_->repaint();
    const QList<int> pieces = view_->pathPicture().highlightedPieces;
    QVERIFY(!pieces.isEmpty());
    const PlanPass &pass = plan_->passes[std::size_t(passIndex)];
    double length = 0.0;
    for (const int i : pieces) {
        QCOMPARE(plan_->pieces[std::size_t(i)].kind, PieceKind::Work);
        length += plan_->pieces[std::size_t(i)].length;
    }
    // The pass's working pieces run from where it is lowered to where it is lifted.
    QVERIFY(std::abs(length - (pass.end - pass.start).norm()) <= 2.0 * plan_->machine.kinematicLength + 1e-6);
    QVERIFY(view_->pathPicture().highlightBounds.adjusted(-kPixel, -kPixel, kPixel, kPixel)
                .contains(view.toScreen(toQPointF((pass.start + pass.end) / 2.0))));

    // Out of the plan: nothing, and no crash.
    view_->setHighlight(PlanHighlight::turn(int(plan_->turns.size())));
    view_->repaint();
    QVERIFY(view_->pathPicture().highlightedPieces.isEmpty());
    QCOMPARE(view_->pathOverlay().highlight(), PlanHighlight {});
}

void PathViewTest::figuresListSelectsTheHighlight()
{
    StatisticsPanel panel(document_.get());
    panel.resize(400, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    connect(&panel, &StatisticsPanel::highlightRequested, view_.get(), &FieldView::setHighlight);
    // Every pass and every turn listed once, in driving order.
    const QList<PlanHighlight> listed = panel.listedItems();
    QCOMPARE(listed.size(), int(plan_->passes.size() + plan_->turns.size()));
    int lastPass = -1, lastTurn = -1;
    for (const PlanHighlight &item : listed) {
        if (item.kind == PlanHighlight::Kind::Pass) {
            QCOMPARE(item.index, lastPass + 1);
            lastPass = item.index;
        } else {
            QCOMPARE(item.kind, PlanHighlight::Kind::Turn);
            QCOMPARE(item.index, lastTurn + 1);
            lastTurn = item.index;
            // A pass-end turn comes right after its pass.
            if (plan_->turns[std::size_t(item.index)].pass >= 0)
                QCOMPARE(plan_->turns[std::size_t(item.index)].pass, lastPass);
        }
    }
    // Clicking a turn's row highlights that turn in the view.
    QSignalSpy requested(&panel, &StatisticsPanel::highlightRequested);
    QTreeWidget *items = panel.planItems();
    QCOMPARE(items->objectName(), QStringLiteral("planItems"));
    const int row = 3;
    const QRect rect = items->visualItemRect(items->topLevelItem(row));
    QTest::mouseClick(items->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    QCOMPARE(requested.count(), 1);
    const PlanHighlight clicked = requested.takeFirst().at(0).value<PlanHighlight>();
    QCOMPARE(clicked, listed[row]);
    view_->repaint();
    QCOMPARE(view_->pathOverlay().highlight(), listed[row]);
    QVERIFY(!view_->pathPicture().highlightedPieces.isEmpty());
    // Keyboard: Down moves to the next row and its highlight.
    QTest::keyClick(items, Qt::Key_Down);
    QCOMPARE(view_->pathOverlay().highlight(), listed[row + 1]);
    // Selecting from outside does not ask back.
    panel.selectItem(listed[0]);
    QCOMPARE(requested.count(), 1);
    QCOMPARE(items->currentItem(), items->topLevelItem(0));
}

void PathViewTest::tractorFollowsTheTimeline()
{
    const Timeline timeline(plan_->pieces, plan_->machine);
    QVERIFY(std::abs(timeline.totalTime() - plan_->statistics.totalTime) <= 1e-6);
    QVERIFY(!view_->pathPicture().machineDrawn);
    const ViewTransform &view = view_->viewTransform();
    const double scale = view.scale();
    for (const double share : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
        const double t = share * timeline.totalTime();
        view_->setPlaybackTime(t);
        view_->repaint();
        const PathPicture &picture = view_->pathPicture();
        QVERIFY(picture.machineDrawn);
        // Where the plan's own pieces put the tractor at t.
        const int index = timeline.entryAt(t);
        const Timeline::Entry &entry = timeline.entries()[std::size_t(index)];
        const PathPiece &piece = plan_->pieces[std::size_t(index)];
        const double along = std::clamp((t - entry.moveBegin()) * entry.speed, 0.0, piece.length);
        const QPointF expected = view.toScreen(toQPointF(piece.pointAt(along)));
        QVERIFY2(distance(picture.machineAt, expected) <= 1e-6,
                 qPrintable(QStringLiteral("%1 s: %2,%3 vs %4,%5").arg(t).arg(picture.machineAt.x())
                                .arg(picture.machineAt.y()).arg(expected.x()).arg(expected.y())));
        // The tractor and the implement drawn at the machine's size.
        QCOMPARE(picture.tractor.size(), 4);
        QVERIFY(std::abs(distance(picture.tractor[0], picture.tractor[1]) - plan_->machine.tractorLength * scale) <= 1e-6);
        QVERIFY(std::abs(distance(picture.tractor[0], picture.tractor[3]) - plan_->machine.tractorWidth * scale) <= 1e-6);
        QVERIFY(std::abs(distance(picture.implement[0], picture.implement[3]) - plan_->machine.implementWidth * scale)
                <= 1e-6);
    }
    // At the end, at the path's end.
    view_->setPlaybackTime(plan_->statistics.totalTime);
    view_->repaint();
    QVERIFY(distance(view_->pathPicture().machineAt, view.toScreen(toQPointF(plan_->pieces.back().end()))) <= 1e-6);
    view_->clearPlaybackTime();
    view_->repaint();
    QVERIFY(!view_->pathPicture().machineDrawn);
}

// A trailed implement is drawn where core's implement track puts it (stats/envelope.h, the
// coverage's and the envelope's placement): its middle the kinematic length behind the hitch
// along its own heading, swinging out of line with the tractor in the turns.
void PathViewTest::trailedImplementRunsOnItsTrack()
{
    Project project = rectangleProject(ReturnTurns::Any);
    project.machine.hitch = Hitch::Trailed;
    project.machine.kinematicLength = 3.0;
    document_->setProject(project, QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    const std::shared_ptr<const Plan> plan = document_->plan();
    QVERIFY(plan);
    QCOMPARE(plan->machine.hitch, Hitch::Trailed);
    const double trail = plan->machine.kinematicLength;
    const double scale = view_->viewTransform().scale();
    const double total = view_->pathOverlay().timeline().totalTime();
    const auto angle = [](QPointF a, QPointF b) {
        return std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y()));
    };
    constexpr int kMoments = 400;
    constexpr double kInterpolation = 0.02; // [m] between the track's samples
    constexpr double kAligned = 5e-3;       // [rad] the same interpolation seen from 3 m
    constexpr double kSwing = 0.3;          // [rad] at least, somewhere in the turns
    double largestSwing = 0.0;
    for (int moment = 0; moment <= kMoments; ++moment) {
        const double t = total * moment / kMoments;
        view_->setPlaybackTime(t);
        view_->repaint();
        const PathPicture &picture = view_->pathPicture();
        QVERIFY(picture.machineDrawn);
        QCOMPARE(picture.implement.size(), 4);
        const QPointF centre = (picture.implement[0] + picture.implement[1] + picture.implement[2] + picture.implement[3]) / 4.0;
        const QByteArray where = QByteArray::number(t, 'f', 1) + " s";
        QVERIFY2(std::abs(distance(picture.machineAt, centre) - trail * scale) <= kInterpolation * scale,
                 where.constData());
        const QPointF implementForward = picture.implement[1] - picture.implement[0];
        QVERIFY2(angle(implementForward, picture.machineAt - centre) <= kAligned, where.constData());
        largestSwing = std::max(largestSwing, angle(implementForward, picture.tractor[1] - picture.tractor[0]));
    }
    QVERIFY2(largestSwing >= kSwing, QByteArray::number(largestSwing).constData());
}

void PathViewTest::exportsPngAndSvg()
{
    view_->setPassNumbersVisible(true);
    view_->setDirectionArrowsVisible(true);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString png = dir.filePath(QStringLiteral("view.png"));
    QVERIFY(view_->exportPng(png, 2.0));
    QImage image;
    QVERIFY(image.load(png));
    QCOMPARE(image.size(), view_->size() * 2);
    // The path's colour is in it (the work stroke).
    const QColor work = FieldStyle().work;
    bool pathSeen = false;
    for (int y = 0; y < image.height() && !pathSeen; y += 2)
        for (int x = 0; x < image.width() && !pathSeen; x += 2)
            pathSeen = QColor(image.pixel(x, y)) == work;
    QVERIFY(pathSeen);

    const QString svg = dir.filePath(QStringLiteral("view.svg"));
    QVERIFY(view_->exportSvg(svg));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    int paths = 0;
    QString root;
    while (!xml.atEnd()) {
        if (xml.readNext() == QXmlStreamReader::StartElement) {
            if (root.isEmpty())
                root = xml.name().toString();
            if (xml.name() == QLatin1String("path"))
                ++paths;
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QCOMPARE(root, QStringLiteral("svg"));
    QVERIFY(std::size_t(paths) >= plan_->passes.size());

    // Where it cannot be written: false, and nothing is left behind.
    const QString nowhere = dir.filePath(QStringLiteral("missing/view.png"));
    QVERIFY(!view_->exportPng(nowhere));
    QVERIFY(!view_->exportSvg(dir.filePath(QStringLiteral("missing/view.svg"))));
    QVERIFY(!QFileInfo::exists(nowhere));
}

namespace {

// Whether a pixel within `reach` of `at` has about the colour `colour` (antialiasing and
// dotted lines blend it with what lies under).
bool colourNear(const QImage &image, QPointF at, const QColor &colour, int reach)
{
    constexpr int kColourTolerance = 40; // per channel, of 255
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const QPoint p(int(std::lround(at.x())) + dx, int(std::lround(at.y())) + dy);
            if (!image.rect().contains(p))
                continue;
            const QColor c = image.pixelColor(p);
            if (std::abs(c.red() - colour.red()) <= kColourTolerance
                && std::abs(c.green() - colour.green()) <= kColourTolerance
                && std::abs(c.blue() - colour.blue()) <= kColourTolerance)
                return true;
        }
    return false;
}

bool insidePolygon(const std::vector<Vec2> &ring, const Vec2 &p)
{
    QPolygonF polygon;
    for (const Vec2 &corner : ring)
        polygon << toQPointF(corner);
    return polygon.containsPoint(toQPointF(p), Qt::OddEvenFill);
}

} // namespace

void PathViewTest::cellsOutlinedAndNumbered_data()
{
    QTest::addColumn<bool>("pond");
    QTest::newRow("L") << false;
    QTest::newRow("pond") << true;
}

void PathViewTest::cellsOutlinedAndNumbered()
{
    QFETCH(bool, pond);
    loadCells(pond ? test::pondField() : test::lShapedField());
    const PathPicture &picture = view_->pathPicture();
    const ViewTransform &view = view_->viewTransform();
    const QLocale locale;
    // One outline per cell, on the cell's corners.
    QCOMPARE(picture.cellOutlines.size(), qsizetype(plan_->cells.size()));
    for (std::size_t c = 0; c < plan_->cells.size(); ++c) {
        const PlanCell &cell = plan_->cells[c];
        QCOMPARE(picture.cellOutlines[int(c)].size(), qsizetype(cell.polygon.size()));
        for (std::size_t k = 0; k < cell.polygon.size(); ++k)
            QVERIFY(distance(picture.cellOutlines[int(c)][int(k)], view.toScreen(toQPointF(cell.polygon[k]))) <= kPixel);
    }
    // A badge per cell at a point inside it, with its 1-based place in the driving order.
    QCOMPARE(picture.badgeCells.size(), qsizetype(plan_->cells.size()));
    QList<int> orders;
    for (int b = 0; b < picture.badgeCells.size(); ++b) {
        const PlanCell &cell = plan_->cells[std::size_t(picture.badgeCells[b])];
        QVERIFY(cell.order >= 0);
        QCOMPARE(picture.badgeTexts[b], locale.toString(cell.order + 1));
        const Vec2 anchor = PathOverlay::cellAnchor(cell);
        QVERIFY(insidePolygon(cell.polygon, anchor));
        QVERIFY(picture.badgeBoxes[b].contains(view.toScreen(toQPointF(anchor))));
        orders << cell.order;
    }
    std::sort(orders.begin(), orders.end());
    for (int i = 0; i < orders.size(); ++i)
        QCOMPARE(orders[i], i);
    QVERIFY(picture.unplannedCells.isEmpty());
    // The badges' cells' colour where each is drawn.
    const QImage image = view_->grab().toImage();
    for (const QRectF &box : picture.badgeBoxes)
        QVERIFY(colourNear(image, box.center() + QPointF(box.width() / 2.0 - 3.0, 0.0), PathOverlay::cellColour(), 1));
    // The tooltip over a cell's badge (away from the path) says which cell it is.
    const int first = picture.badgeCells.front();
    const QString tip = view_->pathOverlay().cellToolTip(first);
    QVERIFY2(tip.contains(locale.toString(plan_->cells[std::size_t(first)].order + 1)), qPrintable(tip));
    QCOMPARE(view_->pathOverlay().cellAt(PathOverlay::cellAnchor(plan_->cells[std::size_t(first)])), first);
    // The legend names the cells while they are shown.
    const QString cellEntry = FieldPainter::legendText(FieldPainter::LegendEntry::Cell);
    QVERIFY(view_->picture().cellsDrawn);
    QVERIFY(view_->picture().legend.contains(cellEntry));
    view_->setCellsVisible(false);
    view_->repaint();
    QVERIFY(!view_->picture().cellsDrawn);
    QVERIFY(!view_->picture().legend.contains(cellEntry));
    view_->setCellsVisible(true);
}

void PathViewTest::transitsDrawnInTheirColourWithArrows()
{
    loadCells(test::pondField());
    const PathPicture &picture = view_->pathPicture();
    const ViewTransform &view = view_->viewTransform();
    const QImage image = view_->grab().toImage();
    const QColor transit = FieldStyle().transit;
    int samples = 0, seen = 0, transits = 0;
    for (const PlanCell &cell : plan_->cells) {
        transits += cell.transitPieceCount > 0 ? 1 : 0;
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i) {
            const PathPiece &piece = plan_->pieces[std::size_t(i)];
            QCOMPARE(piece.kind, PieceKind::Transit);
            // Every two pixels along the piece.
            const int steps = int(piece.length * view.scale() / 2.0);
            for (int k = 1; k < steps; ++k) {
                const QPointF at = view.toScreen(toQPointF(piece.pointAt(piece.length * k / steps)));
                if (view_->picture().legendBox.contains(at))
                    continue; // under the legend
                ++samples;
                seen += colourNear(image, at, transit, 1) ? 1 : 0;
            }
        }
    }
    QVERIFY(transits >= 1);
    QVERIFY(samples > 20);
    // A transit's piece says which cells it joins, and the tractor on it where it is going.
    const QLocale locale;
    const Timeline timeline(plan_->pieces, plan_->machine);
    for (const PlanCell &cell : plan_->cells) {
        if (cell.transitPieceCount == 0)
            continue;
        const QString tip = view_->pathOverlay().toolTip(cell.transitFirstPiece);
        QVERIFY2(tip.contains(PathOverlay::tr("Transit from cell %1 to cell %2 in the driving order")
                                  .arg(locale.toString(cell.order), locale.toString(cell.order + 1))),
                 qPrintable(tip));
        const Timeline::Entry &entry = timeline.entries()[std::size_t(cell.transitFirstPiece)];
        const QString moving = PathOverlay::tr("Moving to cell %1").arg(locale.toString(cell.order + 1));
        QCOMPARE(view_->pathOverlay().activityText((entry.moveBegin() + entry.end()) / 2.0),
                 plan_->pieces[std::size_t(cell.transitFirstPiece)].gear == Gear::Reverse
                     ? PathOverlay::tr("%1, reversing").arg(moving)
                     : moving);
    }
    // Dotted (how many samples meet a dot depends on the scale: 58-65 %), and crossed here
    // and there by the turns drawn over it; without the transit stroke none would be.
    QVERIFY2(seen >= samples / 2, qPrintable(QStringLiteral("%1 of %2").arg(seen).arg(samples)));
    // Arrows on the transits, pointing the way each is driven.
    QVERIFY(!picture.transitArrows.isEmpty());
    QCOMPARE(picture.transitArrows.size(), picture.transitArrowPieces.size());
    for (int a = 0; a < picture.transitArrows.size(); ++a) {
        const PathPiece &piece = plan_->pieces[std::size_t(picture.transitArrowPieces[a])];
        QCOMPARE(piece.kind, PieceKind::Transit);
        const QPolygonF &arrow = picture.transitArrows[a];
        const QPointF base = (arrow[1] + arrow[2]) / 2.0;
        const Vec2 middle = piece.pointAt(piece.length / 2.0);
        const double heading = piece.headingAt(piece.length / 2.0) + (piece.gear == Gear::Reverse ? kPi : 0.0);
        const QPointF ahead = view.toScreen(toQPointF(middle + unitVector(heading))) - view.toScreen(toQPointF(middle));
        const QPointF pointing = arrow[0] - base;
        QVERIFY(pointing.x() * ahead.x() + pointing.y() * ahead.y() > 0.0);
        QVERIFY(distance((arrow[0] + base) / 2.0, view.toScreen(toQPointF(middle))) <= kPixel);
        QVERIFY(colourNear(image, (arrow[0] + arrow[1] + arrow[2]) / 3.0, transit, 0));
    }
}

void PathViewTest::cellNotPlannedIsTintedWithItsReason()
{
    // A cell as core leaves one it cannot plan: no order, no ranges, a warning naming it.
    loadCells(test::lShapedField());
    Plan plan = *plan_;
    const int unplanned = int(plan.cells.size()) - 1;
    PlanCell &cell = plan.cells[std::size_t(unplanned)];
    for (PlanCell &other : plan.cells)
        if (other.order > cell.order)
            --other.order;
    cell.order = -1;
    Problem warning {ProblemCode::PlanCellNotPlanned, Severity::Warning};
    warning.subject = "cells";
    warning.index = unplanned;
    warning.values = {1234.0};
    plan.warnings.push_back(warning);

    PathOverlay overlay;
    overlay.setPlan(std::make_shared<const Plan>(plan));
    QImage image(view_->size(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    const PathPicture picture = overlay.paint(painter, FieldStyle(), false, view_->viewTransform(), QRectF(image.rect()));
    painter.end();
    QCOMPARE(picture.unplannedCells, QList<int> {unplanned});
    const int badge = picture.badgeCells.indexOf(unplanned);
    QVERIFY(badge >= 0);
    QCOMPARE(picture.badgeTexts[badge], PathOverlay::tr("—", "a cell not planned"));
    // The others keep numbers 1..n-1.
    QStringList numbers;
    for (int b = 0; b < picture.badgeTexts.size(); ++b)
        if (b != badge)
            numbers << picture.badgeTexts[b];
    numbers.sort();
    QStringList expected;
    for (int i = 1; i < int(plan.cells.size()); ++i)
        expected << QLocale().toString(i);
    expected.sort();
    QCOMPARE(numbers, expected);
    // Tinted: inside the cell, away from its badge, the white paper shows grey.
    const Vec2 anchor = PathOverlay::cellAnchor(cell);
    const Vec2 corner = cell.polygon.front();
    const QColor under = image.pixelColor(view_->viewTransform().toScreen(toQPointF(anchor + (corner - anchor) * 0.5)).toPoint());
    QVERIFY2(under != QColor(Qt::white) && under.red() == under.green() && under.green() == under.blue(),
             qPrintable(under.name()));
    // Its tooltip is core's reason in words.
    QVERIFY(overlay.cellToolTip(unplanned).contains(ProblemText::message(warning)));
    // Off the path (the plan still drives there), the view's tooltip is the cell's.
    Vec2 offPath = anchor;
    for (double dy = 0.0; overlay.pieceAt(offPath, 0.5) >= 0 && dy < 6.0; dy += 0.5)
        offPath = anchor + Vec2(0.0, dy);
    QCOMPARE(overlay.pieceAt(offPath, 0.5), -1);
    QCOMPARE(overlay.toolTipAt(offPath, 0.5), overlay.cellToolTip(unplanned));
    // Hidden: nothing of the cells is drawn.
    overlay.setCellsVisible(false);
    QPainter again(&image);
    const PathPicture hidden = overlay.paint(again, FieldStyle(), false, view_->viewTransform(), QRectF(image.rect()));
    again.end();
    QVERIFY(hidden.cellOutlines.isEmpty() && hidden.badgeCells.isEmpty() && hidden.transitArrows.isEmpty());
    QVERIFY(overlay.toolTipAt(offPath, 0.5).isEmpty());
}

void PathViewTest::convexPlanDrawsAsBefore()
{
    // A convex field has no cells: nothing of them is drawn, and the picture is the same pixel
    // for pixel with the cells hidden.
    QVERIFY(plan_->cells.empty());
    const PathPicture &picture = view_->pathPicture();
    QVERIFY(picture.cellOutlines.isEmpty() && picture.badgeCells.isEmpty() && picture.transitArrows.isEmpty());
    PathOverlay overlay;
    overlay.setPlan(plan_);
    overlay.setPassNumbersVisible(true);
    overlay.setDirectionArrowsVisible(true);
    QImage shown(view_->size(), QImage::Format_ARGB32);
    QImage hidden(view_->size(), QImage::Format_ARGB32);
    for (QImage *image : {&shown, &hidden}) {
        image->fill(Qt::white);
        overlay.setCellsVisible(image == &shown);
        QPainter painter(image);
        overlay.paint(painter, FieldStyle(), false, view_->viewTransform(), QRectF(image->rect()));
    }
    QCOMPARE(shown, hidden);
    // The tooltip away from the path: none, as before.
    QVERIFY(overlay.toolTipAt(Vec2(-1000.0, -1000.0), 1.0).isEmpty());
}

QTEST_MAIN(PathViewTest)
#include "path_view_test.moc"
