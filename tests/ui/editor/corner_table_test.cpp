// SPDX-License-Identifier: GPL-3.0-or-later
// The corner table: it shows the document's corners in order; typed coordinates (in the
// user's locale or the C locale) edit the field in one undo step each and bad text is
// refused with a reason; Add corner / Remove corner / Delete add and remove rows; x/y
// columns pasted from a spreadsheet replace from the current row or append; and the table,
// the document and the field view's drawing agree after edits on either side. Per ring
// (issue 11): the selector lists the boundary and each obstacle, shows the chosen obstacle's
// corners, and a typed cell, a pasted column, Add and Remove corner change that obstacle
// only, in one undo step each; its margin and name are edited beside the table; its
// problems show on its own rows; the table and the view's obstacle selection follow each other.
#include "editor/corner_table.h"
#include "editor/corner_table_model.h"
#include "model/field.h"
#include "text/problem_text.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"

#include <QApplication>
#include <QClipboard>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QMouseEvent>
#include <QPointer>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <memory>

Q_DECLARE_METATYPE(std::vector<furrow::Vec2>)

using namespace furrow;

namespace {

const std::vector<Vec2> kSquare {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}};

QString text(const Vec2 &p) { return QStringLiteral("(%1, %2)").arg(p.x()).arg(p.y()); }

const std::vector<Vec2> kPond {{20.0, 20.0}, {40.0, 20.0}, {40.0, 40.0}, {20.0, 40.0}};
const std::vector<Vec2> kRock {{60.0, 60.0}, {80.0, 60.0}, {70.0, 80.0}};

// The square with a named pond and an unnamed rock.
Field squareWithObstacles()
{
    Field field;
    field.name = "square";
    field.boundary = kSquare;
    field.obstacles.push_back({"pond", kPond, 1.5});
    field.obstacles.push_back({"", kRock, 0.0});
    return field;
}

// The label whose buddy is `control`, or null.
QLabel *labelOf(QWidget *control)
{
    for (QLabel *label : control->window()->findChildren<QLabel *>())
        if (label->buddy() == control)
            return label;
    return nullptr;
}

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

} // namespace

class CornerTableTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void showsTheCornersInOrder();
    void typedCoordinatesEditTheField_data();
    void typedCoordinatesEditTheField();
    void addsAndRemovesRows();
    void pasteReplacesFromTheCurrentRowOrAppends_data();
    void pasteReplacesFromTheCurrentRowOrAppends();
    void refusesABadPasteAndKeepsTheField();
    void ctrlVPastesTheClipboard();
    void tableAndDrawingAgreeAfterEditsOnEitherSide();
    void obstacleProblemsStayOffTheBoundaryRows();
    void ringSelectorShowsAnObstaclesCorners();
    void typedCornerEditsThatObstacle();
    void addsAndRemovesObstacleCorners();
    void marginAndNameEditedBesideTheTable();
    void obstacleProblemsShowOnItsRows();
    void addAndDeleteObstacleButtons();
    void tableAndViewSelectTheSameObstacleCorner();

private:
    // Types `typed` into cell (row, column) as a user does: open the editor, type, Enter.
    void typeInto(int row, int column, const QString &typed);
    // The table, the document and the drawing show the same corners.
    void verifyAgreement();
    const Field &field() const { return document_->field(); }
    QUndoStack *undo() const { return document_->undoStack(); }
    QModelIndex cell(int row, int column) const { return table_->model()->index(row, column); }

    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<QWidget> window_;
    CornerTable *table_ {nullptr};
    FieldView *view_ {nullptr};
};

void CornerTableTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("furrow-test"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-corner-table"));
    QSettings().clear();
}

void CornerTableTest::init()
{
    QLocale::setDefault(QLocale::c());
    document_ = std::make_unique<ProjectDocument>();
    Project project;
    project.field.name = "square";
    project.field.boundary = kSquare;
    document_->setProject(project, QString());
    window_ = std::make_unique<QWidget>();
    auto *layout = new QHBoxLayout(window_.get());
    view_ = new FieldView(document_.get(), window_.get());
    table_ = new CornerTable(document_.get(), window_.get());
    layout->addWidget(view_, 2);
    layout->addWidget(table_, 1);
    // As the window wires them: a row selects the corner, a corner the row.
    connect(table_, &CornerTable::currentCornerChanged, view_, &FieldView::selectCorner);
    connect(view_, &FieldView::selectedCornerChanged, table_, &CornerTable::setCurrentCorner);
    connect(table_, &CornerTable::currentObstacleCornerChanged, view_, &FieldView::selectObstacleCorner);
    connect(view_, &FieldView::selectedObstacleCornerChanged, table_, &CornerTable::setCurrentObstacleCorner);
    window_->resize(1200, 640);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void CornerTableTest::cleanup()
{
    window_.reset();
    document_.reset();
    QLocale::setDefault(QLocale::c());
}

void CornerTableTest::typeInto(int row, int column, const QString &typed)
{
    QTableView *tableView = table_->tableView();
    tableView->setFocus();
    tableView->setCurrentIndex(cell(row, column));
    tableView->edit(cell(row, column));
    QPointer<QLineEdit> editor = qobject_cast<QLineEdit *>(QApplication::focusWidget());
    QVERIFY(editor);
    editor->selectAll();
    QTest::keyClick(editor, Qt::Key_Backspace);
    QTest::keyClicks(editor, typed);
    QTest::keyClick(editor, Qt::Key_Return);
    // The delegate commits after the editor has seen the key (queued).
    QTRY_VERIFY(!editor || !editor->isVisible());
}

void CornerTableTest::verifyAgreement()
{
    const CornerTableModel *model = table_->model();
    QCOMPARE(model->rowCount(), int(field().boundary.size()));
    view_->repaint();
    QCOMPARE(view_->picture().boundary.size(), qsizetype(field().boundary.size()));
    const QLocale locale;
    for (int row = 0; row < model->rowCount(); ++row) {
        const Vec2 &corner = field().boundary[std::size_t(row)];
        QCOMPARE(model->data(cell(row, 0)).toString(), locale.toString(corner.x(), 'f', 3));
        QCOMPARE(model->data(cell(row, 1)).toString(), locale.toString(corner.y(), 'f', 3));
        // What an editor opens with is the coordinate in full.
        const QString edited = model->data(cell(row, 0), Qt::EditRole).toString();
        const std::optional<double> x = CornerTableModel::parseCoordinate(edited);
        QVERIFY(x && std::abs(*x - corner.x()) <= 1e-12 * std::max(1.0, std::abs(corner.x())));
        QCOMPARE(model->headerData(row, Qt::Vertical).toString(), locale.toString(row + 1));
        const QPointF drawn = view_->picture().boundary[row];
        QVERIFY2(distance(drawn, view_->viewTransform().toScreen({corner.x(), corner.y()})) < 1e-6,
                 qPrintable(QStringLiteral("corner %1 %2").arg(row + 1).arg(text(corner))));
    }
}

// A field whose obstacle is bad (read from a file): its problem numbers the obstacle, not a
// corner of the boundary, so no boundary row shows it, while a boundary corner's own problem
// still shows on its row.
void CornerTableTest::obstacleProblemsStayOffTheBoundaryRows()
{
    Field bad = field();
    bad.obstacles.push_back({"pond", {{10.0, 10.0}, {20.0, 10.0}, {15.0, 10.0}}, 0.0}); // no area
    document_->editField(bad, QStringLiteral("pond"));
    const Problems problems = validate(document_->field());
    QVERIFY(std::any_of(problems.begin(), problems.end(), [](const Problem &p) { return p.subject == "obstacles"; }));
    const CornerTableModel *model = table_->model();
    for (int row = 0; row < model->rowCount(); ++row)
        QVERIFY2(model->data(cell(row, 0), Qt::ToolTipRole).toString().isEmpty(), qPrintable(QString::number(row)));
    bad.boundary[1] = bad.boundary[0]; // a repeated corner: the boundary's own problem
    document_->editField(bad, QStringLiteral("repeat"));
    bool shown = false;
    for (int row = 0; row < model->rowCount(); ++row)
        shown = shown || !model->data(cell(row, 0), Qt::ToolTipRole).toString().isEmpty();
    QVERIFY(shown);
}

void CornerTableTest::ringSelectorShowsAnObstaclesCorners()
{
    document_->setProject(Project {"", squareWithObstacles()}, QString());
    auto *rings = table_->findChild<QComboBox *>(QStringLiteral("ringSelector"));
    QVERIFY(rings);
    QCOMPARE(rings->count(), 3);
    QCOMPARE(rings->itemText(0), QStringLiteral("Boundary"));
    QCOMPARE(rings->itemText(1), QStringLiteral("pond"));
    QCOMPARE(rings->itemText(2), QStringLiteral("Obstacle 2"));
    QLabel *label = labelOf(rings);
    QVERIFY(label);
    QCOMPARE(rings->accessibleName(), QString(label->text()).remove(QLatin1Char('&')));
    auto *margin = table_->findChild<QDoubleSpinBox *>(QStringLiteral("obstacleMarginBox"));
    QVERIFY(margin);
    QVERIFY(!margin->isVisible()); // the boundary has no margin

    // By keyboard: Alt+O to the selector, Down to the pond.
    QTest::keyClick(window_.get(), Qt::Key_O, Qt::AltModifier);
    QTRY_VERIFY(rings->hasFocus());
    QTest::keyClick(rings, Qt::Key_Down);
    QCOMPARE(table_->currentRing(), 0);
    const CornerTableModel *model = table_->model();
    QCOMPARE(model->rowCount(), int(kPond.size()));
    for (int row = 0; row < model->rowCount(); ++row) {
        QCOMPARE(model->data(cell(row, 0)).toString(), QLocale().toString(kPond[std::size_t(row)].x(), 'f', 3));
        QCOMPARE(model->data(cell(row, 1)).toString(), QLocale().toString(kPond[std::size_t(row)].y(), 'f', 3));
    }
    QVERIFY(margin->isVisible());
    QCOMPARE(margin->value(), 1.5);
    // The start node is the boundary's: no obstacle row is bold.
    QVERIFY(!model->headerData(0, Qt::Vertical, Qt::FontRole).value<QFont>().bold());
    QTest::keyClick(rings, Qt::Key_Down);
    QCOMPARE(model->rowCount(), int(kRock.size()));
    QCOMPARE(margin->value(), 0.0);
    // The pond deleted (in the view, say): the table stays on the rock, now obstacle 1, and
    // follows it back when the deletion is undone.
    ObstacleEdits::removeObstacle(*document_, 0);
    QCOMPARE(table_->currentRing(), 0);
    QCOMPARE(rings->currentIndex(), 1);
    QCOMPARE(rings->itemText(1), QStringLiteral("Obstacle 1"));
    QCOMPARE(model->corners(), kRock);
    undo()->undo();
    QCOMPARE(table_->currentRing(), 1);
    QCOMPARE(rings->currentIndex(), 2);
    QCOMPARE(model->corners(), kRock);

    // The obstacle shown goes (undo of its adding, another project): the boundary again.
    document_->setProject(Project {"", {"square", kSquare, std::nullopt, {}}}, QString());
    QCOMPARE(table_->currentRing(), CornerTableModel::kBoundaryRing);
    QCOMPARE(rings->count(), 1);
    QCOMPARE(model->rowCount(), int(kSquare.size()));
}

void CornerTableTest::typedCornerEditsThatObstacle()
{
    document_->setProject(Project {"", squareWithObstacles()}, QString());
    table_->setCurrentRing(1);
    typeInto(2, CornerTableModel::YColumn, QStringLiteral("75.5"));
    QCOMPARE(field().obstacles[1].ring[2], Vec2(70.0, 75.5));
    QCOMPARE(field().obstacles[0].ring, kPond);
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Edit corner 3 of Obstacle 2"));
    QCOMPARE(table_->model()->data(cell(2, 1)).toString(), QStringLiteral("75.500"));
    // Refused text changes nothing and says why.
    typeInto(0, CornerTableModel::XColumn, QStringLiteral("far"));
    QCOMPARE(field().obstacles[1].ring, (std::vector<Vec2> {kRock[0], kRock[1], {70.0, 75.5}}));
    QVERIFY(!table_->reason().isEmpty());
    undo()->undo();
    QCOMPARE(field().obstacles[1].ring, kRock);
    // A pasted column replaces the obstacle's corners from the current row on.
    table_->setCurrentObstacleCorner(1, 1);
    QVERIFY(table_->paste(QStringLiteral("85\t65\n75\t85\n65\t70")));
    QCOMPARE(field().obstacles[1].ring, (std::vector<Vec2> {kRock[0], {85.0, 65.0}, {75.0, 85.0}, {65.0, 70.0}}));
    QCOMPARE(field().boundary, kSquare);
    QCOMPARE(undo()->count(), 1);
}

void CornerTableTest::addsAndRemovesObstacleCorners()
{
    document_->setProject(Project {"", squareWithObstacles()}, QString());
    table_->setCurrentObstacleCorner(0, 0);
    auto *add = table_->findChild<QPushButton *>(QStringLiteral("addCornerButton"));
    auto *remove = table_->findChild<QPushButton *>(QStringLiteral("removeCornerButton"));
    QTest::mouseClick(add, Qt::LeftButton);
    QCOMPARE(field().obstacles[0].ring.size(), std::size_t(5));
    QCOMPARE(field().obstacles[0].ring[1], Vec2(30.0, 20.0)); // halfway to the next
    QCOMPARE(table_->currentCorner(), 1);
    QCOMPARE(field().boundary, kSquare);
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(field().obstacles[0].ring, kPond);
    // The rock's three corners stay three: the reason is said.
    table_->setCurrentObstacleCorner(1, 0);
    QTest::keyClick(table_->tableView(), Qt::Key_Delete);
    QCOMPARE(field().obstacles[1].ring, kRock);
    QVERIFY(table_->reason().contains(QStringLiteral("three")));
    QCOMPARE(undo()->count(), 2);
}

void CornerTableTest::marginAndNameEditedBesideTheTable()
{
    document_->setProject(Project {"", squareWithObstacles()}, QString());
    table_->setCurrentRing(0);
    auto *margin = table_->findChild<QDoubleSpinBox *>(QStringLiteral("obstacleMarginBox"));
    auto *name = table_->findChild<QLineEdit *>(QStringLiteral("obstacleNameEdit"));
    QVERIFY(margin && name);
    for (QWidget *control : std::initializer_list<QWidget *> {margin, name}) {
        QLabel *label = labelOf(control);
        QVERIFY2(label, qPrintable(control->objectName()));
        QCOMPARE(control->accessibleName(), QString(label->text()).remove(QLatin1Char('&')));
    }
    QCOMPARE(name->text(), QStringLiteral("pond"));
    // Typed as a user types: every key an edit, one undo step when the box is left.
    margin->setFocus();
    QTRY_VERIFY(margin->hasFocus());
    QTest::keyClick(margin, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(margin, QStringLiteral("12.5"));
    QTest::keyClick(margin, Qt::Key_Tab);
    QCOMPARE(field().obstacles[0].margin, 12.5);
    QCOMPARE(field().obstacles[1].margin, 0.0);
    QTRY_VERIFY(name->hasFocus()); // the margin's Tab goes to the name
    QTest::keyClick(name, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(name, QStringLiteral("duck pond"));
    QTest::keyClick(name, Qt::Key_Return);
    QCOMPARE(field().obstacles[0].name, std::string("duck pond"));
    QCOMPARE(undo()->count(), 2);
    QCOMPARE(undo()->text(0), QStringLiteral("Safety margin of pond"));
    // The selector names it anew.
    QCOMPARE(table_->ringSelector()->itemText(1), QStringLiteral("duck pond"));
    undo()->undo();
    QCOMPARE(field().obstacles[0].name, std::string("pond"));
    QCOMPARE(name->text(), QStringLiteral("pond"));
    undo()->undo();
    QCOMPARE(field().obstacles[0].margin, 1.5);
    QCOMPARE(margin->value(), 1.5);
}

void CornerTableTest::obstacleProblemsShowOnItsRows()
{
    Field bad = squareWithObstacles();
    bad.obstacles[0].ring[2] = bad.obstacles[0].ring[1]; // corner 3 repeats corner 2
    bad.obstacles[1].margin = -1.0;                      // the whole rock is at fault
    document_->setProject(Project {"", bad}, QString());
    const Problems problems = validate(field());
    const auto message = [&problems](ProblemCode code) {
        for (const Problem &p : problems)
            if (p.code == code)
                return ProblemText::message(p);
        return QString();
    };
    const QString repeated = message(ProblemCode::ObstacleRepeatedVertex);
    const QString negative = message(ProblemCode::ObstacleMarginOutOfRange);
    QVERIFY(!repeated.isEmpty() && !negative.isEmpty());
    const CornerTableModel *model = table_->model();
    const auto tip = [&](int row) { return model->data(cell(row, 0), Qt::ToolTipRole).toString(); };
    // Not on the boundary's rows.
    for (int row = 0; row < model->rowCount(); ++row)
        QVERIFY(tip(row).isEmpty());
    table_->setCurrentRing(0);
    QVERIFY2(tip(2).contains(repeated), qPrintable(tip(2)));
    for (const int row : {0, 1, 3})
        QVERIFY2(tip(row).isEmpty(), qPrintable(tip(row)));
    QVERIFY(!tip(2).contains(negative));
    table_->setCurrentRing(1);
    for (int row = 0; row < model->rowCount(); ++row) {
        QVERIFY(tip(row).contains(negative));
        QVERIFY(!tip(row).contains(repeated));
    }
}

void CornerTableTest::addAndDeleteObstacleButtons()
{
    auto *add = table_->findChild<QPushButton *>(QStringLiteral("addObstacleButton"));
    auto *remove = table_->findChild<QPushButton *>(QStringLiteral("deleteObstacleButton"));
    QVERIFY(add && remove);
    QCOMPARE(add->accessibleName(), add->text());
    QTest::mouseClick(add, Qt::LeftButton);
    QCOMPARE(field().obstacles.size(), std::size_t(1));
    QCOMPARE(table_->currentRing(), 0);
    // A square in the middle of the field, inside it: the field can still be planned.
    const std::vector<Vec2> &ring = field().obstacles[0].ring;
    QCOMPARE(ring.size(), std::size_t(4));
    QVERIFY(validate(field()).empty());
    QCOMPARE(table_->model()->rowCount(), 4);
    QVERIFY(remove->isVisible());
    QTest::mouseClick(remove, Qt::LeftButton);
    QVERIFY(field().obstacles.empty());
    QCOMPARE(table_->currentRing(), CornerTableModel::kBoundaryRing);
    QCOMPARE(undo()->count(), 2);
    undo()->undo();
    QCOMPARE(field().obstacles.size(), std::size_t(1));
    undo()->undo();
    QCOMPARE(field(), Field({"square", kSquare, std::nullopt, {}}));
}

void CornerTableTest::tableAndViewSelectTheSameObstacleCorner()
{
    document_->setProject(Project {"", squareWithObstacles()}, QString());
    // A row of the pond selects its corner in the view.
    table_->setCurrentRing(0);
    table_->tableView()->setCurrentIndex(cell(2, 0));
    QCOMPARE(view_->selectedObstacleCorner(), (ObstacleCorner {0, 2}));
    QCOMPARE(view_->selectedCorner(), -1);
    // A corner of the rock pressed in the view (obstacle mode) shows the rock's row.
    view_->obstacleModeAction()->trigger();
    const QPoint at = view_->viewTransform().toScreen({kRock[1].x(), kRock[1].y()}).toPoint();
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, at);
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, at);
    QCOMPARE(table_->currentRing(), 1);
    QCOMPARE(table_->currentCorner(), 1);
    QCOMPARE(undo()->count(), 0); // a press without a move edits nothing
    // A boundary corner chosen in the view shows the boundary again.
    view_->obstacleModeAction()->trigger();
    view_->selectCorner(3);
    QCOMPARE(table_->currentRing(), CornerTableModel::kBoundaryRing);
    QCOMPARE(table_->currentCorner(), 3);
}

void CornerTableTest::showsTheCornersInOrder()
{
    const CornerTableModel *model = table_->model();
    QCOMPARE(model->rowCount(), 4);
    QCOMPARE(model->columnCount(), 2);
    QCOMPARE(model->headerData(0, Qt::Horizontal).toString(), QStringLiteral("x [m]"));
    QCOMPARE(model->headerData(1, Qt::Horizontal).toString(), QStringLiteral("y [m]"));
    QCOMPARE(model->data(cell(2, 0)).toString(), QStringLiteral("100.000"));
    QCOMPARE(model->data(cell(3, 1)).toString(), QStringLiteral("100.000"));
    // The start node's number is bold.
    QVERIFY(model->headerData(0, Qt::Vertical, Qt::FontRole).value<QFont>().bold());
    QVERIFY(!model->headerData(1, Qt::Vertical, Qt::FontRole).value<QFont>().bold());
    PlanSettings settings = document_->settings();
    settings.startNode = 2;
    document_->editSettings(settings, QStringLiteral("start"));
    QVERIFY(model->headerData(1, Qt::Vertical, Qt::FontRole).value<QFont>().bold());
    // Controls are named for assistive technology.
    QCOMPARE(table_->tableView()->accessibleName(), QStringLiteral("Corners"));
    auto *add = table_->findChild<QPushButton *>(QStringLiteral("addCornerButton"));
    auto *remove = table_->findChild<QPushButton *>(QStringLiteral("removeCornerButton"));
    QVERIFY(add && remove);
    QCOMPARE(add->accessibleName(), add->text());
    QCOMPARE(remove->accessibleName(), remove->text());
    verifyAgreement();
}

void CornerTableTest::typedCoordinatesEditTheField_data()
{
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("typed");
    QTest::addColumn<bool>("taken");
    QTest::addColumn<double>("value");
    QTest::newRow("whole metres") << "en_GB" << "120" << true << 120.0;
    QTest::newRow("decimal point") << "en_GB" << "120.25" << true << 120.25;
    QTest::newRow("negative") << "en_GB" << "-3.5" << true << -3.5;
    QTest::newRow("German decimal comma") << "de_DE" << "120,25" << true << 120.25;
    QTest::newRow("C locale in German") << "de_DE" << "120.25" << true << 120.25;
    QTest::newRow("spaces around") << "en_GB" << "  99.5 " << true << 99.5;
    QTest::newRow("a word") << "en_GB" << "abc" << false << 0.0;
    QTest::newRow("empty") << "en_GB" << "" << false << 0.0;
    QTest::newRow("comma is no decimal mark in English") << "en_GB" << "1,5" << false << 0.0;
    QTest::newRow("unit typed along") << "en_GB" << "12 m" << false << 0.0;
    QTest::newRow("not a number") << "en_GB" << "nan" << false << 0.0;
    QTest::newRow("infinite") << "en_GB" << "inf" << false << 0.0;
}

void CornerTableTest::typedCoordinatesEditTheField()
{
    QFETCH(QString, locale);
    QFETCH(QString, typed);
    QFETCH(bool, taken);
    QFETCH(double, value);
    QLocale::setDefault(QLocale(locale));
    const Field before = field();
    QSignalSpy refused(table_->model(), &CornerTableModel::editRefused);

    typeInto(1, CornerTableModel::XColumn, typed);

    if (taken) {
        QCOMPARE(field().boundary[1].x(), value);
        QCOMPARE(field().boundary[1].y(), before.boundary[1].y());
        QCOMPARE(undo()->count(), 1);
        QCOMPARE(undo()->text(0), QStringLiteral("Edit corner 2"));
        QVERIFY(refused.isEmpty());
        verifyAgreement();
        undo()->undo();
        QCOMPARE(field(), before);
        verifyAgreement();
        undo()->redo();
        QCOMPARE(field().boundary[1].x(), value);
    } else {
        // Nothing changes, nothing is lost, and the reason is said beside the table.
        QCOMPARE(field(), before);
        QCOMPARE(undo()->count(), 0);
        QCOMPARE(refused.count(), 1);
        auto *reason = table_->findChild<QLabel *>(QStringLiteral("cornerTableReason"));
        QVERIFY(reason && reason->isVisible());
        QCOMPARE(reason->text(), refused.first().first().toString());
        QVERIFY2(reason->text().contains(typed.trimmed()), qPrintable(reason->text()));
    }
    verifyAgreement();
}

void CornerTableTest::addsAndRemovesRows()
{
    auto *add = table_->findChild<QPushButton *>(QStringLiteral("addCornerButton"));
    auto *remove = table_->findChild<QPushButton *>(QStringLiteral("removeCornerButton"));
    table_->setCurrentCorner(1);
    QTest::mouseClick(add, Qt::LeftButton);
    // After corner 2, halfway to corner 3: the shape stays plannable.
    QCOMPARE(field().boundary.size(), std::size_t(5));
    QCOMPARE(field().boundary[2], Vec2(100.0, 50.0));
    QVERIFY(!hasErrors(validate(field())));
    QCOMPARE(table_->currentCorner(), 2);
    QCOMPARE(view_->selectedCorner(), 2);
    QCOMPARE(undo()->text(undo()->count() - 1), QStringLiteral("Insert corner 3"));
    verifyAgreement();

    // Rows 1 and 3 selected: both go in one step.
    QItemSelectionModel *selection = table_->tableView()->selectionModel();
    selection->select(cell(0, 0), QItemSelectionModel::ClearAndSelect);
    selection->select(cell(2, 1), QItemSelectionModel::Select);
    QTest::mouseClick(remove, Qt::LeftButton);
    QCOMPARE(field().boundary, (std::vector<Vec2> {kSquare[1], kSquare[2], kSquare[3]}));
    // The source text: the English plural comes from the application's .qm.
    QCOMPARE(undo()->text(undo()->count() - 1), QStringLiteral("Delete 2 corner(s)"));
    verifyAgreement();

    // Delete on the table removes the current row.
    table_->tableView()->setFocus();
    selection->clearSelection();
    table_->setCurrentCorner(0);
    selection->select(cell(0, 0), QItemSelectionModel::ClearAndSelect);
    QTest::keyClick(table_->tableView(), Qt::Key_Delete);
    QCOMPARE(field().boundary, (std::vector<Vec2> {kSquare[2], kSquare[3]}));
    verifyAgreement();
    // Two corners cannot be planned: the table says why, nothing crashes.
    QVERIFY(!table_->reason().isEmpty());
    view_->repaint();
    QVERIFY(view_->picture().fieldInvalid);

    // Every step undoes back to the square.
    QCOMPARE(undo()->count(), 3);
    undo()->undo();
    QCOMPARE(field().boundary, (std::vector<Vec2> {kSquare[1], kSquare[2], kSquare[3]}));
    undo()->undo();
    QCOMPARE(field().boundary.size(), std::size_t(5));
    undo()->undo();
    QCOMPARE(field().boundary, kSquare);
    verifyAgreement();
    QVERIFY(table_->reason().isEmpty());
}

void CornerTableTest::pasteReplacesFromTheCurrentRowOrAppends_data()
{
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("clipboard");
    QTest::addColumn<int>("currentRow");
    QTest::addColumn<std::vector<Vec2>>("expected");
    QTest::addColumn<int>("pasted");

    const std::vector<Vec2> replaced {{0.0, 0.0}, {150.5, -10.0}, {160.0, 120.25}, {0.0, 100.0}};
    QTest::newRow("spreadsheet columns with a header, from row 2")
        << "en_GB" << "x [m]\ty [m]\n150.5\t-10\n160\t120.25\n" << 1 << replaced << 2;
    QTest::newRow("German spreadsheet, decimal commas")
        << "de_DE" << "150,5\t-10\r\n160\t120,25\r\n" << 1 << replaced << 2;
    QTest::newRow("semicolons and decimal commas")
        << "de_DE" << "150,5;-10\n160;120,25" << 1 << replaced << 2;
    QTest::newRow("commas") << "en_GB" << "150.5,-10\n160, 120.25\n" << 1 << replaced << 2;
    QTest::newRow("spaces, quoted") << "en_GB" << "\"150.5\"   \"-10\"\n160 120.25" << 1 << replaced << 2;
    QTest::newRow("beyond the last row: appended")
        << "en_GB" << "1\t2\n3\t4\n" << 3
        << std::vector<Vec2> {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {1.0, 2.0}, {3.0, 4.0}} << 2;
    QTest::newRow("no current row: appended")
        << "en_GB" << "-20\t50\n" << -1
        << std::vector<Vec2> {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}, {-20.0, 50.0}} << 1;
}

void CornerTableTest::pasteReplacesFromTheCurrentRowOrAppends()
{
    QFETCH(QString, locale);
    QFETCH(QString, clipboard);
    QFETCH(int, currentRow);
    QFETCH(std::vector<Vec2>, expected);
    QFETCH(int, pasted);
    QLocale::setDefault(QLocale(locale));
    table_->setCurrentCorner(currentRow);
    QCOMPARE(table_->currentCorner(), currentRow);
    const Field before = field();

    QVERIFY(table_->paste(clipboard));
    QCOMPARE(field().boundary.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        QVERIFY2(field().boundary[i] == expected[i],
                 qPrintable(QStringLiteral("corner %1: %2").arg(i + 1).arg(text(field().boundary[i]))));
    QCOMPARE(undo()->count(), 1);
    QCOMPARE(undo()->text(0), QStringLiteral("Paste %1 corner(s)").arg(pasted));
    verifyAgreement();
    // The pasted rows are selected.
    const int first = currentRow >= 0 ? currentRow : int(before.boundary.size());
    QVERIFY(table_->tableView()->selectionModel()->isSelected(cell(first, 0)));
    QVERIFY(table_->tableView()->selectionModel()->isSelected(cell(first + pasted - 1, 1)));
    QCOMPARE(table_->currentCorner(), first);
    undo()->undo();
    QCOMPARE(field(), before);
    verifyAgreement();
    undo()->redo();
    QCOMPARE(field().boundary, expected);
}

void CornerTableTest::refusesABadPasteAndKeepsTheField()
{
    const Field before = field();
    table_->setCurrentCorner(0);
    QVERIFY(!table_->paste(QStringLiteral("1\t2\nthree\tfour\n5\t6\n")));
    QCOMPARE(field(), before);
    QCOMPARE(undo()->count(), 0);
    QVERIFY2(table_->reason().contains(QStringLiteral("Line 2")), qPrintable(table_->reason()));
    QVERIFY(!table_->paste(QStringLiteral("1\t2\t3\n")));
    QVERIFY(!table_->paste(QStringLiteral("\n  \n")));
    QCOMPARE(field(), before);
    // The next good edit clears the refusal.
    QVERIFY(table_->paste(QStringLiteral("0\t-5")));
    QVERIFY(table_->reason().isEmpty());
}

void CornerTableTest::ctrlVPastesTheClipboard()
{
    QClipboard *clipboard = QGuiApplication::clipboard();
    clipboard->setText(QStringLiteral("10\t20\n30\t40\n"));
    // The offscreen platform the tests run on has a clipboard of its own.
    QCOMPARE(clipboard->text(), QStringLiteral("10\t20\n30\t40\n"));
    table_->tableView()->setFocus();
    table_->setCurrentCorner(2);
    QTest::keyClick(table_->tableView(), Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(field().boundary, (std::vector<Vec2> {kSquare[0], kSquare[1], {10.0, 20.0}, {30.0, 40.0}}));
    QCOMPARE(undo()->count(), 1);
    verifyAgreement();
}

void CornerTableTest::tableAndDrawingAgreeAfterEditsOnEitherSide()
{
    view_->repaint();
    // A corner dragged in the view: the table follows.
    const QPoint from = view_->viewTransform().toScreen({100.0, 100.0}).toPoint();
    const QPoint to = view_->viewTransform().toScreen({130.0, 120.0}).toPoint();
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, from);
    for (int i = 1; i <= 4; ++i) {
        const QPointF at = QPointF(from) + QPointF(to - from) * (i / 4.0);
        QMouseEvent move(QEvent::MouseMove, at, view_->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(view_, &move);
    }
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, to);
    QVERIFY(field().boundary[2] != kSquare[2]);
    QCOMPARE(undo()->count(), 1);
    // The grabbed corner is the table's current row.
    QCOMPARE(view_->selectedCorner(), 2);
    QCOMPARE(table_->currentCorner(), 2);
    verifyAgreement();

    // Typed in the table: the drawing follows.
    typeInto(2, CornerTableModel::YColumn, QStringLiteral("140"));
    QCOMPARE(field().boundary[2].y(), 140.0);
    verifyAgreement();
    // A row chosen in the table selects the corner in the view.
    table_->setCurrentCorner(0);
    table_->tableView()->setCurrentIndex(cell(3, 0));
    QCOMPARE(view_->selectedCorner(), 3);

    // A corner inserted in the view is a new row; undo on either side keeps both in step.
    const QPoint edge = view_->viewTransform().toScreen({50.0, 0.0}).toPoint();
    QTest::mousePress(view_, Qt::LeftButton, Qt::NoModifier, edge);
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, edge);
    QTest::mouseDClick(view_, Qt::LeftButton, Qt::NoModifier, edge);
    QTest::mouseRelease(view_, Qt::LeftButton, Qt::NoModifier, edge);
    QCOMPARE(field().boundary.size(), std::size_t(5));
    QCOMPARE(table_->model()->rowCount(), 5);
    verifyAgreement();
    while (undo()->canUndo()) {
        undo()->undo();
        verifyAgreement();
    }
    QCOMPARE(field().boundary, kSquare);
    while (undo()->canRedo()) {
        undo()->redo();
        verifyAgreement();
    }
    QCOMPARE(field().boundary.size(), std::size_t(5));
}

QTEST_MAIN(CornerTableTest)
#include "corner_table_test.moc"
