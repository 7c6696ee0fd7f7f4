// SPDX-License-Identifier: GPL-3.0-or-later
// The field editor in the field view: a field drawn with clicks (snapped or not, closed by
// Enter, a double click or a click on the first corner) becomes the document's boundary in
// one undo step; Esc takes back the corner being placed; a dragged corner is one step, and a
// shape that cannot be planned is drawn red with core's reason, not planned, and undone;
// double clicks insert, Delete and the context menu delete, the context menu sets the start
// node; every kind of edit undoes and redoes. Obstacle mode (issue 11): an obstacle placed
// with clicks is one step that undo removes and redo restores, Esc cancels it; a dragged
// obstacle corner is one step and the boundary holds still; double clicks insert a corner on
// an obstacle's edge, Delete removes corners but never below three, and the obstacle; the
// context menu deletes it; margin and name typed merge into one step each.
#include "model/field.h"
#include "text/problem_text.h"
#include "widgets/field_editing.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <memory>

Q_DECLARE_METATYPE(std::vector<furrow::Vec2>)

using namespace furrow;

namespace {

constexpr int kPlanTimeout = 60'000; // [ms]
constexpr double kExact = 1e-9;      // [m] snapped corners are on the grid

const std::vector<Vec2> kSquare {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}};

Project squareProject()
{
    Project project;
    project.field.name = "square";
    project.field.boundary = kSquare;
    return project;
}

const std::vector<Vec2> kPond {{30.0, 30.0}, {60.0, 30.0}, {60.0, 60.0}, {30.0, 60.0}};

// The square with a pond in it.
Project pondProject()
{
    Project project = squareProject();
    project.field.obstacles.push_back({"pond", kPond, 2.0});
    return project;
}

bool near(const Vec2 &a, const Vec2 &b, double tolerance) { return (a - b).norm() <= tolerance; }

QString text(const Vec2 &p) { return QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y()); }

} // namespace

class FieldEditorTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void newProjectHasAGridToDrawOn();
    void drawsAFieldWithClicks_data();
    void drawsAFieldWithClicks();
    void escapeTakesBackTheCornerBeingPlaced();
    void dragToACrossingShapeIsShownWithItsReasonAndUndone();
    void doubleClickOnAnEdgeInsertsACorner();
    void deleteKeyRemovesTheSelectedCorner();
    void contextMenuDeletesInsertsAndSetsTheStartNode();
    void everyKindOfEditUndoesAndRedoes();
    void editingOffOnlyPans();
    void obstacleModeIsACheckableAction();
    void placesAnObstacleWithClicks_data();
    void placesAnObstacleWithClicks();
    void escapeCancelsTheObstacle();
    void dragsAnObstacleCornerInOneStep();
    void insertsAndDeletesObstacleCorners();
    void contextMenuDeletesTheObstacle();
    void marginAndNameMergeIntoOneStep();

private:
    QPoint pixel(const Vec2 &metres) const
    {
        return view_->viewTransform().toScreen({metres.x(), metres.y()}).toPoint();
    }
    // Two pixels of the view in metres: a press and a release each land on a whole pixel.
    double pixelTolerance() const { return 2.0 / view_->viewTransform().scale(); }
    void setProject(const Project &project);
    // What a real double click delivers: press, release, double click, release.
    void doubleClick(QPoint at);
    // A drag with the button held during the moves (QTest::mouseMove sends no buttons).
    void drag(QPoint from, QPoint to);
    const Field &field() const { return document_->field(); }
    QUndoStack *undo() const { return document_->undoStack(); }

    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<FieldView> view_;
};

void FieldEditorTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("furrow-test"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-editor"));
    QSettings().clear();
}

void FieldEditorTest::init()
{
    document_ = std::make_unique<ProjectDocument>();
    // New: an empty field.
    document_->setProject(Project {}, QString());
    view_ = std::make_unique<FieldView>(document_.get());
    view_->resize(900, 640);
    view_->show();
    QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
    view_->repaint();
}

void FieldEditorTest::cleanup()
{
    view_.reset();
    document_.reset();
}

void FieldEditorTest::setProject(const Project &project)
{
    document_->setProject(project, QString());
    view_->repaint();
}

void FieldEditorTest::doubleClick(QPoint at)
{
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseDClick(view_.get(), Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, at);
}

void FieldEditorTest::drag(QPoint from, QPoint to)
{
    QTest::mousePress(view_.get(), Qt::LeftButton, Qt::NoModifier, from);
    constexpr int kSteps = 5;
    for (int i = 1; i <= kSteps; ++i) {
        const QPointF at = QPointF(from) + QPointF(to - from) * (double(i) / kSteps);
        QMouseEvent move(QEvent::MouseMove, at, view_->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view_.get(), &move);
    }
    QTest::mouseRelease(view_.get(), Qt::LeftButton, Qt::NoModifier, to);
}

void FieldEditorTest::newProjectHasAGridToDrawOn()
{
    QVERIFY(field().boundary.empty());
    QVERIFY(view_->picture().gridStep > 0.0);
    // The default extent, 200 m square around the origin, lies in the field area.
    const QRectF area = view_->fieldArea().adjusted(-1.0, -1.0, 1.0, 1.0);
    const double half = FieldEditing::kEmptyFieldExtent / 2.0;
    for (const Vec2 &corner : {Vec2(-half, -half), Vec2(half, -half), Vec2(half, half), Vec2(-half, half)})
        QVERIFY2(area.contains(view_->viewTransform().toScreen({corner.x(), corner.y()})), qPrintable(text(corner)));
    // Not a problem yet: nothing is drawn red.
    QVERIFY(view_->fieldProblem().isEmpty());
    QVERIFY(!view_->picture().fieldInvalid);
}

void FieldEditorTest::drawsAFieldWithClicks_data()
{
    QTest::addColumn<double>("snap");
    QTest::addColumn<std::vector<Vec2>>("clicks");
    QTest::addColumn<std::vector<Vec2>>("expected");
    QTest::addColumn<double>("tolerance"); // [m]; -1: pixelTolerance()
    QTest::addColumn<QString>("closing");
    QTest::addColumn<bool>("plannable");

    const std::vector<Vec2> square {{-50.0, -40.0}, {60.0, -40.0}, {60.0, 70.0}, {-50.0, 70.0}};
    const std::vector<Vec2> nearSquare {{-50.3, -39.8}, {60.2, -40.3}, {59.7, 70.2}, {-49.8, 69.7}};
    const std::vector<Vec2> roughSquare {{-53.0, -37.0}, {63.0, -41.0}, {58.0, 72.0}, {-47.0, 68.0}};
    QTest::newRow("no snapping, Enter") << 0.0 << nearSquare << nearSquare << -1.0 << "enter" << true;
    QTest::newRow("1 m grid, Enter") << 1.0 << nearSquare
                                     << std::vector<Vec2> {{-50.0, -40.0}, {60.0, -40.0}, {60.0, 70.0}, {-50.0, 70.0}}
                                     << kExact << "enter" << true;
    QTest::newRow("10 m grid, double click") << 10.0 << roughSquare
                                             << std::vector<Vec2> {{-50.0, -40.0}, {60.0, -40.0}, {60.0, 70.0},
                                                                   {-50.0, 70.0}}
                                             << kExact << "double click" << true;
    QTest::newRow("0.1 m grid, click on corner 1") << 0.1 << square << square << -1.0 << "first corner" << true;
    // Drawn as the user drew it, crossing itself: kept, red, not planned.
    QTest::newRow("bow tie, Enter") << 1.0
                                    << std::vector<Vec2> {{-50.0, -50.0}, {50.0, 50.0}, {50.0, -50.0}, {-50.0, 50.0}}
                                    << std::vector<Vec2> {{-50.0, -50.0}, {50.0, 50.0}, {50.0, -50.0}, {-50.0, 50.0}}
                                    << kExact << "enter" << false;
}

void FieldEditorTest::drawsAFieldWithClicks()
{
    QFETCH(double, snap);
    QFETCH(std::vector<Vec2>, clicks);
    QFETCH(std::vector<Vec2>, expected);
    QFETCH(double, tolerance);
    QFETCH(QString, closing);
    QFETCH(bool, plannable);

    QSignalSpy drawing(view_.get(), &FieldView::drawingChanged);
    QSignalSpy status(view_.get(), &FieldView::statusMessage);
    view_->setSnapStep(snap);
    view_->startDrawing();
    QVERIFY(view_->isDrawing());
    QCOMPARE(drawing.count(), 1);
    QVERIFY(!status.isEmpty());
    if (tolerance < 0.0)
        tolerance = pixelTolerance() + snap / 2.0;

    for (std::size_t i = 0; i < clicks.size(); ++i) {
        if (closing == "double click" && i + 1 == clicks.size())
            doubleClick(pixel(clicks[i]));
        else
            QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(clicks[i]));
    }
    if (closing == "enter") {
        // Placed corners live in the view until the field is closed.
        QCOMPARE(view_->editing()->drawnCorners().size(), clicks.size());
        QVERIFY(field().boundary.empty());
        QTest::keyClick(view_.get(), Qt::Key_Return);
    } else if (closing == "first corner") {
        QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(view_->editing()->drawnCorners().front()));
    }

    QVERIFY(!view_->isDrawing());
    QCOMPARE(drawing.count(), 2);
    QCOMPARE(field().boundary.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        const Vec2 &corner = field().boundary[i];
        QVERIFY2(near(corner, expected[i], tolerance),
                 qPrintable(QStringLiteral("corner %1 at %2, expected %3 ± %4 m")
                                .arg(i + 1).arg(text(corner), text(expected[i])).arg(tolerance)));
        if (snap > 0.0)
            for (const double c : {corner.x(), corner.y()})
                QVERIFY2(std::abs(c / snap - std::round(c / snap)) < 1e-6, qPrintable(text(corner)));
    }
    // One step, and undo empties the field again.
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Draw field"));

    // The view agrees with core: red with core's reason exactly when core refuses the field.
    view_->repaint();
    const Problems problems = validate(field());
    QCOMPARE(hasErrors(problems), !plannable);
    QCOMPARE(view_->picture().fieldInvalid, !plannable);
    QCOMPARE(view_->fieldProblem(), plannable ? QString() : ProblemText::message(problems.front()));
    if (!plannable) {
        QVERIFY(!view_->picture().problemEdges.isEmpty());
        QVERIFY(QRectF(view_->rect()).contains(view_->picture().problemBanner));
        QTRY_VERIFY_WITH_TIMEOUT(!document_->isPlanning(), kPlanTimeout);
        QVERIFY(!document_->isPlanCurrent());
        QVERIFY(hasErrors(document_->planProblems()));
    }
    // Drawn where the document says, in pixels.
    QCOMPARE(view_->picture().boundary.size(), qsizetype(expected.size()));

    undo()->undo();
    QVERIFY(field().boundary.empty());
    undo()->redo();
    QCOMPARE(field().boundary.size(), expected.size());
}

void FieldEditorTest::escapeTakesBackTheCornerBeingPlaced()
{
    view_->setSnapStep(1.0);
    view_->startDrawing();
    const std::vector<Vec2> corners {{-40.0, -40.0}, {40.0, -40.0}, {40.0, 40.0}};
    for (const Vec2 &corner : corners)
        QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(corner));
    QCOMPARE(view_->editing()->drawnCorners().size(), std::size_t(3));
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QCOMPARE(view_->editing()->drawnCorners(), (std::vector<Vec2> {corners[0], corners[1]}));
    // Two corners are no field: Enter says so and keeps drawing.
    QSignalSpy status(view_.get(), &FieldView::statusMessage);
    QTest::keyClick(view_.get(), Qt::Key_Return);
    QVERIFY(view_->isDrawing());
    QCOMPARE(status.count(), 1);
    QVERIFY(field().boundary.empty());
    // Placing it again and closing works.
    QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(corners[2]));
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QVERIFY(view_->editing()->drawnCorners().empty());
    QVERIFY(view_->isDrawing());
    // With nothing placed, Esc leaves drawing; the document never changed.
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QVERIFY(!view_->isDrawing());
    QCOMPARE(undo()->count(), 0);
    QVERIFY(field().boundary.empty());
}

void FieldEditorTest::dragToACrossingShapeIsShownWithItsReasonAndUndone()
{
    setProject(squareProject());
    QTRY_VERIFY_WITH_TIMEOUT(!document_->isPlanning(), kPlanTimeout);
    QVERIFY(document_->planProblems().empty());
    QVERIFY(view_->fieldProblem().isEmpty());
    const Field before = field();

    QSignalSpy problem(view_.get(), &FieldView::fieldProblemChanged);
    QSignalSpy failed(document_.get(), &ProjectDocument::planFailed);
    // Corner 3 pulled across the edge from corner 4 to corner 1: the edge from corner 2
    // crosses it.
    const Vec2 across(-30.0, 50.0);
    drag(pixel(kSquare[2]), pixel(across));

    // One step for the whole drag, the corner where it was let go.
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Move corner 3"));
    QVERIFY2(near(field().boundary[2], across, pixelTolerance()), qPrintable(text(field().boundary[2])));
    QCOMPARE(field().boundary[0], kSquare[0]);
    QCOMPARE(field().boundary[1], kSquare[1]);
    QCOMPARE(field().boundary[3], kSquare[3]);

    // Core says why; the view shows it in the banner and tells the window.
    const Problems problems = validate(field());
    QVERIFY(hasErrors(problems));
    const auto error = std::find_if(problems.begin(), problems.end(), [](const Problem &p) { return p.isError(); });
    QCOMPARE(error->code, ProblemCode::FieldSelfIntersection);
    QCOMPARE(std::min(error->index, error->otherIndex), 1);
    QCOMPARE(std::max(error->index, error->otherIndex), 3);
    const QString reason = FieldPainter::problemText(problems);
    QVERIFY(reason.contains(ProblemText::message(*error)));
    QCOMPARE(view_->fieldProblem(), reason);
    QVERIFY(!problem.isEmpty());
    QCOMPARE(problem.last().first().toString(), reason);
    view_->repaint();
    const FieldPicture &picture = view_->picture();
    QVERIFY(picture.fieldInvalid);
    QCOMPARE(picture.problemText, reason);
    QVERIFY(picture.problemEdges.contains(1) && picture.problemEdges.contains(3));
    QVERIFY(!picture.problemBanner.isEmpty());
    QVERIFY(QRectF(view_->rect()).contains(picture.problemBanner));
    // Nothing lost: all four corners are still drawn and numbered.
    QCOMPARE(picture.boundary.size(), 4);

    // Not planned: the document's planning fails with the same reason.
    QTRY_VERIFY_WITH_TIMEOUT(!failed.isEmpty(), kPlanTimeout);
    QTRY_VERIFY_WITH_TIMEOUT(!document_->isPlanning(), kPlanTimeout);
    QVERIFY(!document_->isPlanCurrent());
    bool sameReason = false;
    for (const Problem &p : document_->planProblems())
        sameReason = sameReason || (p.code == ProblemCode::FieldSelfIntersection && p.index == error->index);
    QVERIFY(sameReason);

    // Undo puts the square back, and the view is no longer red.
    undo()->undo();
    QCOMPARE(field(), before);
    QVERIFY(view_->fieldProblem().isEmpty());
    QCOMPARE(problem.last().first().toString(), QString());
    view_->repaint();
    QVERIFY(!view_->picture().fieldInvalid);
    QTRY_VERIFY_WITH_TIMEOUT(document_->isPlanCurrent(), kPlanTimeout);
    // Still editable after the bad shape: drag the corner outwards, a convex field again.
    drag(pixel(kSquare[2]), pixel({110.0, 110.0}));
    QVERIFY(near(field().boundary[2], {110.0, 110.0}, pixelTolerance()));
    QVERIFY(!hasErrors(validate(field())));
    QCOMPARE(undo()->count(), 1); // the new drag replaced the undone one
}

void FieldEditorTest::doubleClickOnAnEdgeInsertsACorner()
{
    Project project = squareProject();
    project.settings.startNode = 3;
    setProject(project);
    // Halfway along edge 2 (corner 2 to corner 3).
    doubleClick(pixel({100.0, 50.0}));
    QCOMPARE(field().boundary.size(), std::size_t(5));
    QVERIFY2(near(field().boundary[2], {100.0, 50.0}, pixelTolerance()), qPrintable(text(field().boundary[2])));
    // On the edge itself, so the shape is the same and still plannable.
    QVERIFY(std::abs(field().boundary[2].x() - 100.0) < 1e-9);
    QVERIFY(!hasErrors(validate(field())));
    QCOMPARE(field().boundary[3], kSquare[2]);
    QCOMPARE(view_->selectedCorner(), 2);
    // The start stays on its corner, now number 4; one step for both.
    QCOMPARE(document_->settings().startNode, 4);
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Insert corner 3"));
    undo()->undo();
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(document_->settings().startNode, 3);
    // A double click away from the edges still fits the view.
    doubleClick(pixel({50.0, 50.0}));
    QCOMPARE(field().boundary, kSquare);
    QVERIFY(view_->isFitted());
}

void FieldEditorTest::deleteKeyRemovesTheSelectedCorner()
{
    Project project = squareProject();
    project.field.boundary.insert(project.field.boundary.begin() + 2, Vec2(120.0, 50.0));
    setProject(project);
    QSignalSpy selected(view_.get(), &FieldView::selectedCornerChanged);
    // The cursor says where a corner can be grabbed.
    const auto hover = [this](QPoint at) {
        QMouseEvent move(QEvent::MouseMove, QPointF(at), view_->mapToGlobal(QPointF(at)), Qt::NoButton, Qt::NoButton,
                         Qt::NoModifier);
        QApplication::sendEvent(view_.get(), &move);
        return view_->cursor().shape();
    };
    QCOMPARE(hover(pixel({120.0, 50.0}) + QPoint(3, 2)), Qt::SizeAllCursor);
    QCOMPARE(hover(pixel({60.0, 50.0})), Qt::CrossCursor);
    // A click on corner 3 selects it and moves nothing.
    QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel({120.0, 50.0}));
    QCOMPARE(view_->selectedCorner(), 2);
    QCOMPARE(selected.count(), 1);
    QCOMPARE(undo()->count(), 0);
    view_->setFocus();
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(view_->selectedCorner(), -1);
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Delete corner 3"));
    // Nothing selected: Delete does nothing.
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QCOMPARE(field().boundary.size(), std::size_t(4));
    undo()->undo();
    QCOMPARE(field(), project.field);
    // A click off the corners selects none and pans as before.
    QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel({50.0, 50.0}));
    QCOMPARE(view_->selectedCorner(), -1);
}

void FieldEditorTest::contextMenuDeletesInsertsAndSetsTheStartNode()
{
    setProject(squareProject());
    const auto trigger = [this](const Vec2 &at, const char *name) {
        const std::unique_ptr<QMenu> menu = view_->createContextMenu(QPointF(pixel(at)));
        if (!menu)
            return false;
        auto *action = menu->findChild<QAction *>(QString::fromLatin1(name));
        if (!action || !action->isEnabled())
            return false;
        action->trigger();
        return true;
    };
    // Start node: corner 3.
    QVERIFY(trigger(kSquare[2], "setStartNodeAction"));
    QCOMPARE(document_->settings().startNode, 3);
    QCOMPARE(undo()->text(undo()->count() - 1), QStringLiteral("Start at corner 3"));
    // Already the start: offered disabled.
    QVERIFY(!trigger(kSquare[2], "setStartNodeAction"));
    // An edge has no corner actions, but inserting.
    QVERIFY(!trigger({50.0, 0.0}, "deleteCornerAction"));
    QVERIFY(trigger({50.0, 0.0}, "insertCornerAction"));
    QCOMPARE(field().boundary.size(), std::size_t(5));
    QVERIFY(near(field().boundary[1], {50.0, 0.0}, pixelTolerance()));
    QCOMPARE(document_->settings().startNode, 4); // still the corner at (100, 100)
    // Deleting corner 1 keeps the start on its corner, now number 3.
    QVERIFY(trigger(kSquare[0], "deleteCornerAction"));
    QCOMPARE(field().boundary.size(), std::size_t(4));
    QCOMPARE(field().boundary[2], kSquare[2]);
    QCOMPARE(document_->settings().startNode, 3);
    // Deleting the start corner passes the start to the next corner.
    QVERIFY(trigger(kSquare[2], "deleteCornerAction"));
    QCOMPARE(field().boundary[2], kSquare[3]);
    QCOMPARE(document_->settings().startNode, 3);
    // Undo goes back through each, field and start node together.
    undo()->undo();
    QCOMPARE(field().boundary.size(), std::size_t(4));
    QCOMPARE(document_->settings().startNode, 3);
    QCOMPARE(field().boundary[2], kSquare[2]);
    undo()->undo();
    QCOMPARE(field().boundary.size(), std::size_t(5));
    QCOMPARE(document_->settings().startNode, 4);
    undo()->undo();
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(document_->settings().startNode, 3);
    undo()->undo();
    QCOMPARE(document_->settings().startNode, 1);
    QVERIFY(!undo()->canUndo());
}

void FieldEditorTest::everyKindOfEditUndoesAndRedoes()
{
    view_->setSnapStep(10.0);
    view_->startDrawing();
    for (const Vec2 &corner : kSquare)
        QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(corner));
    QTest::keyClick(view_.get(), Qt::Key_Return);
    view_->repaint();
    struct State { Field field; int startNode; QString step; };
    std::vector<State> states {{Field {}, 1, QString()}};
    const auto record = [&] {
        states.push_back({field(), document_->settings().startNode, undo()->text(undo()->count() - 1)});
    };
    record(); // drawn
    drag(pixel(kSquare[2]), pixel({120.0, 110.0}));
    record(); // moved
    doubleClick(pixel({50.0, 0.0}));
    record(); // inserted
    view_->selectCorner(0);
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    record(); // deleted
    const std::unique_ptr<QMenu> menu = view_->createContextMenu(QPointF(pixel(field().boundary[1])));
    QVERIFY(menu);
    menu->findChild<QAction *>(QStringLiteral("setStartNodeAction"))->trigger();
    record(); // start node

    QCOMPARE(undo()->count(), 5);
    const QStringList steps {QStringLiteral("Draw field"), QStringLiteral("Move corner 3"),
                             QStringLiteral("Insert corner 2"), QStringLiteral("Delete corner 1"),
                             QStringLiteral("Start at corner 2")};
    for (int i = 0; i < 5; ++i)
        QCOMPARE(states[std::size_t(i) + 1].step, steps[i]);
    QCOMPARE(states[2].field.boundary[2], Vec2(120.0, 110.0)); // snapped while dragged
    for (std::size_t i = 1; i < states.size(); ++i)
        QVERIFY2(states[i].field != states[i - 1].field || states[i].startNode != states[i - 1].startNode,
                 qPrintable(steps[int(i) - 1]));

    for (std::size_t i = states.size() - 1; i > 0; --i) {
        undo()->undo();
        QCOMPARE(field(), states[i - 1].field);
        QCOMPARE(document_->settings().startNode, states[i - 1].startNode);
        view_->repaint();
        QCOMPARE(view_->picture().boundary.size(), qsizetype(states[i - 1].field.boundary.size()));
    }
    for (std::size_t i = 1; i < states.size(); ++i) {
        undo()->redo();
        QCOMPARE(field(), states[i].field);
        QCOMPARE(document_->settings().startNode, states[i].startNode);
    }
}

void FieldEditorTest::editingOffOnlyPans()
{
    setProject(squareProject());
    view_->setEditingEnabled(false);
    const ViewTransform before = view_->viewTransform();
    drag(pixel(kSquare[2]), pixel({40.0, 35.0}));
    QCOMPARE(field().boundary, kSquare);
    QVERIFY(view_->viewTransform().origin() != before.origin());
    view_->startDrawing();
    QVERIFY(!view_->isDrawing());
}

void FieldEditorTest::obstacleModeIsACheckableAction()
{
    setProject(squareProject());
    QAction *mode = view_->obstacleModeAction();
    QVERIFY(mode);
    QCOMPARE(mode->objectName(), QStringLiteral("actionObstacleMode"));
    QVERIFY(mode->isCheckable());
    QVERIFY(!mode->text().isEmpty());
    QVERIFY(!view_->isObstacleMode());
    QSignalSpy changed(view_.get(), &FieldView::obstacleModeChanged);
    mode->trigger();
    QVERIFY(view_->isObstacleMode());
    QVERIFY(mode->isChecked());
    QCOMPARE(changed.count(), 1);
    // Drawing a new field leaves it; the action follows.
    view_->startDrawing();
    QVERIFY(!view_->isObstacleMode());
    QVERIFY(!mode->isChecked());
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    // Playback turns editing off: the mode goes and cannot come back until it is on again.
    mode->trigger();
    view_->setEditingEnabled(false);
    QVERIFY(!view_->isObstacleMode());
    QVERIFY(!mode->isEnabled());
    view_->setEditingEnabled(true);
    QVERIFY(mode->isEnabled());
    // By keyboard: its shortcut in the view's window.
    QVERIFY(!mode->shortcut().isEmpty());
    view_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(view_.get()));
    QTest::keyClick(view_.get(), Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(view_->isObstacleMode());
    QTest::keyClick(view_.get(), Qt::Key_O, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(!view_->isObstacleMode());
}

void FieldEditorTest::placesAnObstacleWithClicks_data()
{
    QTest::addColumn<QString>("closing");
    QTest::newRow("Enter") << QStringLiteral("enter");
    QTest::newRow("double click") << QStringLiteral("double click");
    QTest::newRow("click on corner 1") << QStringLiteral("first corner");
}

void FieldEditorTest::placesAnObstacleWithClicks()
{
    QFETCH(QString, closing);
    setProject(squareProject());
    view_->obstacleModeAction()->trigger();
    const std::vector<Vec2> corners {{20.0, 20.0}, {45.0, 22.0}, {40.0, 50.0}, {18.0, 44.0}};
    const std::size_t clicked = closing == QStringLiteral("double click") ? corners.size() - 1 : corners.size();
    for (std::size_t i = 0; i < clicked; ++i)
        QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(corners[i]));
    QVERIFY(view_->editing()->isPlacingObstacle());
    QCOMPARE(view_->editing()->drawnCorners().size(), clicked);
    QVERIFY(field().obstacles.empty());
    if (closing == QStringLiteral("enter"))
        QTest::keyClick(view_.get(), Qt::Key_Return);
    else if (closing == QStringLiteral("double click"))
        doubleClick(pixel(corners.back()));
    else
        QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel(corners.front()));

    QVERIFY(!view_->editing()->isPlacingObstacle());
    QCOMPARE(field().obstacles.size(), std::size_t(1));
    const Obstacle &added = field().obstacles.front();
    QCOMPARE(added.ring.size(), corners.size());
    for (std::size_t i = 0; i < corners.size(); ++i)
        QVERIFY2(near(added.ring[i], corners[i], pixelTolerance()), qPrintable(text(added.ring[i])));
    QCOMPARE(added.margin, 0.0);
    QCOMPARE(field().boundary, kSquare); // the boundary stays
    QVERIFY(validate(field()).empty());
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Add obstacle 1"));
    view_->repaint();
    QCOMPARE(view_->picture().obstacles.size(), qsizetype(1));
    QCOMPARE(view_->selectedObstacleCorner(), (ObstacleCorner {0, -1}));

    // Undo removes it, redo restores it.
    const Field withObstacle = field();
    undo()->undo();
    QVERIFY(field().obstacles.empty());
    QCOMPARE(field().boundary, kSquare);
    view_->repaint();
    QVERIFY(view_->picture().obstacles.isEmpty());
    undo()->redo();
    QCOMPARE(field(), withObstacle);
}

void FieldEditorTest::escapeCancelsTheObstacle()
{
    setProject(squareProject());
    view_->obstacleModeAction()->trigger();
    // A press on a boundary corner in obstacle mode does not grab it: it starts an obstacle.
    drag(pixel(kSquare[2]), pixel({80.0, 70.0}));
    QCOMPARE(field().boundary, kSquare);
    QVERIFY(view_->editing()->isPlacingObstacle());
    QCOMPARE(view_->editing()->drawnCorners().size(), std::size_t(1));
    QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel({50.0, 20.0}));
    // Two corners are no obstacle: Enter says so and keeps placing.
    QSignalSpy status(view_.get(), &FieldView::statusMessage);
    QTest::keyClick(view_.get(), Qt::Key_Return);
    QVERIFY(view_->editing()->isPlacingObstacle());
    QCOMPARE(status.count(), 1);
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QVERIFY(!view_->editing()->isPlacingObstacle());
    QVERIFY(view_->isObstacleMode());
    QVERIFY(field().obstacles.empty());
    QCOMPARE(undo()->count(), 0);
    // With nothing selected, Esc leaves obstacle mode.
    QTest::keyClick(view_.get(), Qt::Key_Escape);
    QVERIFY(!view_->isObstacleMode());
    QVERIFY(!view_->obstacleModeAction()->isChecked());
}

void FieldEditorTest::dragsAnObstacleCornerInOneStep()
{
    setProject(pondProject());
    view_->obstacleModeAction()->trigger();
    const Vec2 to(25.0, 20.0);
    drag(pixel(kPond[2]), pixel(to));
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Move corner 3 of pond"));
    QVERIFY2(near(field().obstacles[0].ring[2], to, pixelTolerance()), qPrintable(text(field().obstacles[0].ring[2])));
    QCOMPARE(field().obstacles[0].ring[0], kPond[0]);
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(view_->selectedObstacleCorner(), (ObstacleCorner {0, 2}));
    // The next drag of the same corner is a step of its own.
    drag(pixel(field().obstacles[0].ring[2]), pixel({50.0, 50.0}));
    QCOMPARE(undo()->count(), 2);
    undo()->undo();
    undo()->undo();
    QCOMPARE(field().obstacles[0].ring, kPond);

    // Out of obstacle mode its corners hold still (the view pans).
    view_->obstacleModeAction()->trigger();
    drag(pixel(kPond[0]), pixel({10.0, 10.0}));
    QCOMPARE(field().obstacles[0].ring, kPond);
    QCOMPARE(undo()->index(), 0);
}

void FieldEditorTest::insertsAndDeletesObstacleCorners()
{
    setProject(pondProject());
    view_->obstacleModeAction()->trigger();
    doubleClick(pixel({45.0, 30.0}));
    QCOMPARE(field().obstacles[0].ring.size(), std::size_t(5));
    QVERIFY(near(field().obstacles[0].ring[1], {45.0, 30.0}, pixelTolerance()));
    QCOMPARE(undo()->text(undo()->count() - 1), QStringLiteral("Insert corner 2 of pond"));
    QCOMPARE(view_->selectedObstacleCorner(), (ObstacleCorner {0, 1}));
    // Delete removes the selected corner.
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QCOMPARE(field().obstacles[0].ring, kPond);
    QCOMPARE(undo()->count(), 2);
    // Never below three corners: the fourth goes, the third stays with a reason.
    view_->selectObstacleCorner(0, 3);
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QCOMPARE(field().obstacles[0].ring.size(), std::size_t(3));
    QSignalSpy status(view_.get(), &FieldView::statusMessage);
    view_->selectObstacleCorner(0, 0);
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QCOMPARE(field().obstacles[0].ring.size(), std::size_t(3));
    QCOMPARE(status.count(), 1);
    QCOMPARE(undo()->count(), 3);
    // Shift+Delete deletes the whole obstacle; a click inside one selects it and Delete too.
    QTest::keyClick(view_.get(), Qt::Key_Delete, Qt::ShiftModifier);
    QVERIFY(field().obstacles.empty());
    QCOMPARE(undo()->text(undo()->count() - 1), QStringLiteral("Delete pond"));
    undo()->undo();
    QCOMPARE(field().obstacles.size(), std::size_t(1));
    QTest::mouseClick(view_.get(), Qt::LeftButton, Qt::NoModifier, pixel({40.0, 40.0}));
    QCOMPARE(view_->selectedObstacleCorner(), (ObstacleCorner {0, -1}));
    QVERIFY(!view_->editing()->isPlacingObstacle());
    QTest::keyClick(view_.get(), Qt::Key_Delete);
    QVERIFY(field().obstacles.empty());
    undo()->undo();
    undo()->undo();
    undo()->undo();
    undo()->undo();
    QCOMPARE(field(), pondProject().field);
}

void FieldEditorTest::contextMenuDeletesTheObstacle()
{
    setProject(pondProject());
    view_->obstacleModeAction()->trigger();
    const std::unique_ptr<QMenu> cornerMenu = view_->createContextMenu(QPointF(pixel(kPond[1])));
    QVERIFY(cornerMenu);
    QAction *deleteCorner = cornerMenu->findChild<QAction *>(QStringLiteral("deleteObstacleCornerAction"));
    QVERIFY(deleteCorner);
    QVERIFY(deleteCorner->isEnabled());
    QVERIFY(cornerMenu->findChild<QAction *>(QStringLiteral("obstacleMarginAction")));
    QVERIFY(cornerMenu->findChild<QAction *>(QStringLiteral("renameObstacleAction")));
    deleteCorner->trigger();
    QCOMPARE(field().obstacles[0].ring.size(), std::size_t(3));
    // A triangle's corner cannot go.
    const std::unique_ptr<QMenu> again = view_->createContextMenu(QPointF(pixel(kPond[0])));
    QVERIFY(!again->findChild<QAction *>(QStringLiteral("deleteObstacleCornerAction"))->isEnabled());
    const std::unique_ptr<QMenu> insideMenu = view_->createContextMenu(QPointF(pixel({35.0, 40.0})));
    QAction *deleteObstacle = insideMenu->findChild<QAction *>(QStringLiteral("deleteObstacleAction"));
    QVERIFY(deleteObstacle);
    deleteObstacle->trigger();
    QVERIFY(field().obstacles.empty());
    QCOMPARE(field().boundary, kSquare);
    // On open ground there is nothing to delete.
    const std::unique_ptr<QMenu> openGround = view_->createContextMenu(QPointF(pixel({80.0, 80.0})));
    QVERIFY(!openGround->findChild<QAction *>(QStringLiteral("deleteObstacleAction")));
    QVERIFY(openGround->findChild<QAction *>(QStringLiteral("leaveObstacleModeAction")));
}

void FieldEditorTest::marginAndNameMergeIntoOneStep()
{
    setProject(pondProject());
    for (const double margin : {2.5, 3.0, 3.5})
        ObstacleEdits::setMargin(*document_, 0, margin, ObstacleEdits::marginMergeKey(0));
    document_->endEditSession();
    ObstacleEdits::setName(*document_, 0, QStringLiteral("big"), ObstacleEdits::nameMergeKey(0));
    ObstacleEdits::setName(*document_, 0, QStringLiteral("big pond "), ObstacleEdits::nameMergeKey(0));
    document_->endEditSession();
    QCOMPARE(undo()->count(), 2);
    QCOMPARE(field().obstacles[0].margin, 3.5);
    QCOMPARE(field().obstacles[0].name, std::string("big pond"));
    undo()->undo();
    QCOMPARE(field().obstacles[0].name, std::string("pond"));
    undo()->undo();
    QCOMPARE(field().obstacles[0].margin, 2.0);
    // An edit that changes nothing pushes nothing.
    ObstacleEdits::setMargin(*document_, 0, 2.0);
    QCOMPARE(undo()->index(), 0);
}

QTEST_MAIN(FieldEditorTest)
#include "field_editor_test.moc"
