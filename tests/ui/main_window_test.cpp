// SPDX-License-Identifier: GPL-3.0-or-later
// MainWindow: starts on the paper's example field drawn whole and to scale; a file that
// cannot be opened is explained (the exact problem, where it is) and the current project
// stays; the status bar shows the cursor in metres; the window remembers its size.
#include "cell_fields.h"
#include "csv_reader.h"
#include "exchange/field_import_dialog.h"
#include "io/field_import.h"
#include "io/gis_import.h"
#include "io/isoxml.h"
#include "io/plan_export.h"
#include "io/project_file.h"
#include "io/report_csv.h"
#include "planning/planner.h"
#include "preferences/preferences.h"
#include "model/field.h"
#include "text/problem_text.h"
#include "widgets/field_view.h"
#include "widgets/path_overlay.h"
#include "widgets/playback_bar.h"
#include "widgets/statistics_panel.h"
#include "workbench/exporter.h"
#include "workbench/main_window.h"
#include "widgets/project_document.h"
#include "workbench/recovery.h"

#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QPrintPreviewDialog>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSettings>
#include <QSignalSpy>
#include <QStatusBar>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QAbstractItemModel>
#include <QAbstractItemView>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QProcess>
#include <QPushButton>
#include <QTimer>
#include <QUndoStack>
#include <QUndoView>
#include <QWindow>
#include <QXmlStreamReader>

#include <cmath>
#include <functional>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)

namespace {

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &content)
{
    const QString path = dir.filePath(name);
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(content) != content.size())
        qFatal("cannot write %s", qPrintable(path));
    return path;
}

bool sameBoundary(const Field &a, const Field &b)
{
    if (a.boundary.size() != b.boundary.size())
        return false;
    for (std::size_t i = 0; i < a.boundary.size(); ++i)
        if ((a.boundary[i] - b.boundary[i]).norm() > 1e-9)
            return false;
    return true;
}

QMessageBox *problemBox(QWidget *window) { return window->findChild<QMessageBox *>(QStringLiteral("problemMessageBox")); }

// Runs `act` on the field import dialog once it is the active modal window (its exec()).
void whenImportDialogShows(const std::function<void(FieldImportDialog &)> &act)
{
    constexpr int kPollInterval = 10; // [ms]
    QTimer::singleShot(kPollInterval, qApp, [act] {
        if (auto *dialog = qobject_cast<FieldImportDialog *>(QApplication::activeModalWidget()))
            act(*dialog);
        else
            whenImportDialogShows(act);
    });
}

// Answers the import dialog once it is up: its table focused, `look` sees it first, then the
// table's first row, `keys`, and Return where the dialog is still open.
void answerImportDialog(const QList<Qt::Key> &keys,
                        const std::function<void(FieldImportDialog &, QAbstractItemView &)> &look)
{
    whenImportDialogShows([keys, look](FieldImportDialog &dialog) {
        auto *view = dialog.findChild<QAbstractItemView *>();
        QVERIFY(view);
        view->setFocus();
        look(dialog, *view);
        QTest::keyClick(view, Qt::Key_Home, Qt::ControlModifier);
        for (Qt::Key key : keys)
            QTest::keyClick(view, key);
        if (dialog.isVisible())
            QTest::keyClick(view, Qt::Key_Return);
    });
}

} // namespace

class MainWindowTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();

    void showsExampleField();
    void badFileIsExplainedAndProjectKept_data();
    void badFileIsExplainedAndProjectKept();
    void badFileAtStartHasNoProjectToKeep();
    void opensFieldFile();
    void opensHolesAsObstaclesAndPlansOnCells();
    void importsOnePartOfAMultipolygon();
    void choosesAPartfieldOfAnIsoxmlFile();
    void warningsAreShownButFileOpens();
    void statusBarShowsCursorInMetres();
    void remembersGeometry();
    void menusHoldStandardActions();
    void newStartsWithEmptyField();
    void saveAndOpenAgain();
    void saveFailureKeepsProject();
    void titleShowsFileAndModifiedMark();
    void closingAsksAboutUnsavedChanges();
    void recentFilesNewestFirst();
    void undoRedoActions();
    void revertReadsFileAgain();
    void everyActionHasShortcutOrMenuEntry();
    void rendersWithoutQtWarnings();
    void snappingFollowsMenuAndPreferences();
    void unplannableFieldIsNamedInStatusBar();
    void pathViewTogglesAndExports();
    void offersTheLeastHeadlandThatFits();
    void offersTheLeastWidthThatHoldsTheMachine();
    void exportsReportCsv();
    void exportsCellsCsv();
    void opensEveryBundledExample();
    void exportsTheReportAndExchangeFormats();
    void restoresEditsAfterTheProcessIsKilled();
    void normalCloseLeavesNothingToRecover();
};

void MainWindowTest::initTestCase()
{
    // Never the user's settings: own names, and Qt's test locations.
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-main-window-test"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void MainWindowTest::init()
{
    QSettings().clear();
    // No recovery copies left by an earlier run of the tests.
    QDir folder(RecoveryFile::folder());
    for (const QString &name : folder.entryList({QStringLiteral("recovery-*")}, QDir::Files))
        folder.remove(name);
}

void MainWindowTest::showsExampleField()
{
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    FieldView *view = window.fieldView();
    view->repaint();

    // The hexagon of Shieh (1993), Table 1, node 5 corrected to (95, 10) m.
    QVERIFY(sameBoundary(window.document()->field(), shiehHexagonField()));
    QVERIFY(window.document()->fileName().isEmpty()); // the bundled example is not a file to save over

    const ViewTransform &mapping = view->viewTransform();
    const QPointF o = mapping.toScreen({0.0, 0.0});
    const double sx = distance(mapping.toScreen({1.0, 0.0}), o);
    const double sy = distance(mapping.toScreen({0.0, 1.0}), o);
    QVERIFY2(std::abs(sx - sy) <= 1e-9 * sx, qPrintable(QStringLiteral("%1 vs %2 px/m").arg(sx).arg(sy)));

    const FieldPicture &picture = view->picture();
    QCOMPARE(picture.nodeNumbers.size(), 6);
    QCOMPARE(picture.nodeNumbers, (QList<int> {1, 2, 3, 4, 5, 6}));
    const QRectF inside(view->rect());
    QVERIFY(inside.contains(picture.boundary.boundingRect()));
    for (const QRectF &label : picture.nodeLabels)
        QVERIFY(inside.contains(label));
    QVERIFY(picture.guidingEdgeDrawn);

    const QString name = window.document()->displayName();
    QVERIFY(!name.isEmpty() && name != QStringLiteral("Untitled"));
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("%1 — Furrow").arg(name));
}

void MainWindowTest::badFileIsExplainedAndProjectKept_data()
{
    QTest::addColumn<QString>("fileName");
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<ProblemCode>("code");
    QTest::addColumn<int>("line");

    QTest::newRow("CSV with a word for a number") << "words.csv" << QByteArray("x,y\n0,0\n100,abc\n100,100\n")
                                                  << ProblemCode::CsvBadNumber << 3;
    QTest::newRow("CSV with three columns") << "columns.csv" << QByteArray("0,0\n100,0,7\n100,100\n")
                                            << ProblemCode::CsvWrongColumnCount << 2;
    // The edge from corner 2 crosses the one back to corner 1 (a bow tie): the problem is at
    // corner 2, line 2 of the file. (A field that is only not convex opens and plans on cells,
    // issue 11.)
    QTest::newRow("self-crossing field") << "bow-tie.csv" << QByteArray("0,0\n100,0\n0,100\n100,100\n")
                                         << ProblemCode::FieldSelfIntersection << 2;
    QTest::newRow("empty file") << "empty.geojson" << QByteArray() << ProblemCode::FileEmpty << 0;
    QTest::newRow("broken JSON") << "broken.furrow" << QByteArray("{\"schema_version\": 1,\n  \"field\": [\n")
                                 << ProblemCode::JsonSyntax << 3;
    QTest::newRow("newer project") << "future.furrow" << QByteArray("{\"schema_version\": 99}\n")
                                   << ProblemCode::SchemaVersionUnsupported << 1;
    QTest::newRow("unknown extension") << "field.txt" << QByteArray("0,0\n1,0\n0,1\n")
                                       << ProblemCode::FileFormatUnknown << 0;
    QTest::newRow("missing file") << "" << QByteArray() << ProblemCode::FileUnreadable << 0;
}

void MainWindowTest::badFileIsExplainedAndProjectKept()
{
    QFETCH(QString, fileName);
    QFETCH(QByteArray, content);
    QFETCH(ProblemCode, code);
    QFETCH(int, line);
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const QString path = fileName.isEmpty() ? dir.filePath(QStringLiteral("nowhere.csv")) : writeFile(dir, fileName, content);

    // The exact problem core reports for this file.
    const Loaded<Project> expected = furrow::openFile(QFile::encodeName(path).toStdString());
    QVERIFY(!expected.ok());
    QVERIFY(!expected.problems.empty());
    const Problem &problem = expected.problems.front();
    QCOMPARE(problem.code, code);
    QCOMPARE(problem.line, line);

    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString titleBefore = window.windowHandle()->title();
    QVERIFY(!problemBox(&window));

    QVERIFY(!window.openFile(path));

    QMessageBox *box = problemBox(&window);
    QVERIFY(box);
    QVERIFY(box->isVisible());
    QCOMPARE(box->icon(), QMessageBox::Critical);
    const QString text = box->text();
    const QString baseName = QFileInfo(path).fileName();
    QVERIFY2(text.contains(ProblemText::message(problem)), qPrintable(text));
    QVERIFY2(text.contains(baseName), qPrintable(text));
    if (line > 0)
        QVERIFY2(text.contains(QStringLiteral("%1:%2").arg(baseName).arg(line)), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("The current project was kept.")));
    QVERIFY(box->detailedText().contains(ProblemText::line(problem)));

    // The example is still there, untouched.
    QVERIFY(sameBoundary(window.document()->field(), shiehHexagonField()));
    QVERIFY(window.document()->fileName().isEmpty());
    QVERIFY(!window.document()->isModified());
    QCOMPARE(window.windowHandle()->title(), titleBefore);
    box->close();
}

void MainWindowTest::badFileAtStartHasNoProjectToKeep()
{
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("words.csv"), "0,0\nten,0\n");
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(!window.openFile(path));
    QMessageBox *box = problemBox(&window);
    QVERIFY(box);
    QVERIFY(box->text().contains(QStringLiteral("words.csv:2:1")));
    QVERIFY(!box->text().contains(QStringLiteral("kept")));
    QVERIFY(window.document()->field().boundary.empty());
    QCOMPARE(window.document()->displayName(), QStringLiteral("Untitled"));
    box->close();
}

void MainWindowTest::opensFieldFile()
{
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("square.csv"), "x;y\n0;0\n100;0\n100;100\n0;100\n");
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(path));
    QVERIFY(!problemBox(&window));
    QCOMPARE(window.document()->field().boundary.size(), std::size_t(4));
    // A field is not a project file: Save must ask where, never write JSON over the CSV.
    QVERIFY(window.document()->fileName().isEmpty());
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("%1 — Furrow").arg(window.document()->displayName()));
    QCOMPARE(window.recentFiles().value(0), QFileInfo(path).absoluteFilePath());
    QCOMPARE(window.document()->displayName(), QStringLiteral("square"));
    window.fieldView()->repaint();
    QCOMPARE(window.fieldView()->picture().nodeNumbers, (QList<int> {1, 2, 3, 4}));
    // A 100 m square stays square on screen.
    const QRectF drawn = window.fieldView()->picture().boundary.boundingRect();
    QVERIFY(std::abs(drawn.width() - drawn.height()) < 1e-9);
}

// Issue 11 from the window: a GeoJSON polygon with a hole opens with the hole as an obstacle,
// an L-shaped field too, and both are planned on convex cells; obstacle mode is in the Edit menu.
void MainWindowTest::importsOnePartOfAMultipolygon()
{
    // A GeoJSON multipolygon of two parcels: the import dialog lists each part; the second,
    // chosen with the keyboard, becomes the field, as core imports that part.
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString path = QStringLiteral(FURROW_FIXTURES_DIR "/gis/two_part_field.geojson");
    FieldFileChoice second;
    second.holesAsObstacles = true;
    second.part = 1;
    const Loaded<Field> expected = loadField(QFile::encodeName(path).toStdString(), second);
    QVERIFY(expected.ok());
    // Answers the dialog once it is up: `key` on its table from the first row, then Return.
    int shown = 0;
    const auto choose = [&](Qt::Key key) {
        answerImportDialog({key}, [&](FieldImportDialog &, QAbstractItemView &view) {
            ++shown;
            QCOMPARE(view.model()->rowCount(), 2);
        });
    };
    choose(Qt::Key_Down);
    QVERIFY(window.importField(path));
    QCOMPARE(shown, 1);
    QCOMPARE(window.document()->field().boundary.size(), expected.value->boundary.size());
    QVERIFY(std::abs(window.document()->field().area() - expected.value->area()) < 1e-6 * expected.value->area());

    // Project ▸ Open of the same file: the same dialog, and the part chosen opens as a new
    // project of its own (no file name: Save asks where), as a field file opens; Escape keeps
    // the project open before.
    const Field imported = window.document()->field();
    window.document()->markSaved();
    choose(Qt::Key_Down);
    QVERIFY(window.openFile(path));
    QCOMPARE(shown, 2);
    QVERIFY(window.document()->project() == projectOfField(imported));
    QVERIFY(window.document()->fileName().isEmpty());
    QVERIFY(!problemBox(&window));
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(window.document()->plan() && !window.document()->plan()->pieces.empty());
    choose(Qt::Key_Escape);
    QVERIFY(!window.openFile(path));
    QCOMPARE(shown, 3);
    QVERIFY(window.document()->field() == imported);
}

void MainWindowTest::choosesAPartfieldOfAnIsoxmlFile()
{
    // An ISOXML file of three partfields: Import Field lists them; Cancel keeps the field, the
    // third (no boundary) cannot be imported, the second chosen by keyboard becomes the field as
    // core reads it, undo brings the old one back; Open makes a project of the one chosen.
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const QString path = QStringLiteral(FURROW_FIXTURES_DIR "/isoxml/three-partfields.xml");
    FieldFileChoice second;
    second.holesAsObstacles = true;
    second.partfieldIndex = 1;
    const Loaded<Field> expected = loadField(QFile::encodeName(path).toStdString(), second);
    QVERIFY(expected.ok());
    QCOMPARE(expected.value->obstacles.size(), std::size_t(2));
    const Field before = window.document()->field();
    const int steps = window.document()->undoStack()->count();

    // Answers the dialog once it is up: `keys` on its table, then Return.
    int shown = 0;
    int rows = 0;
    bool thirdRefused = false;
    const auto answer = [&](const QList<Qt::Key> &keys) {
        answerImportDialog(keys, [&](FieldImportDialog &dialog, QAbstractItemView &view) {
            ++shown;
            rows = view.model()->rowCount();
            QPushButton *ok = dialog.findChild<QDialogButtonBox *>()->button(QDialogButtonBox::Ok);
            QTest::keyClick(&view, Qt::Key_End, Qt::ControlModifier); // the last row
            thirdRefused = !ok->isEnabled() && !dialog.field();
        });
    };

    answer({Qt::Key_Escape});
    QVERIFY(!window.importField(path));
    QCOMPARE(shown, 1);
    QCOMPARE(rows, 3);
    QVERIFY(thirdRefused);
    QVERIFY(window.document()->field() == before);
    QCOMPARE(window.document()->undoStack()->count(), steps);

    answer({Qt::Key_Down});
    QVERIFY(window.importField(path));
    QCOMPARE(shown, 2);
    QVERIFY(window.document()->field() == *expected.value);
    QCOMPARE(window.document()->field().name, std::string("Pond Field"));
    QCOMPARE(window.document()->undoStack()->count(), steps + 1);
    QVERIFY(!problemBox(&window)); // chosen, nothing to warn about
    window.document()->undoStack()->undo();
    QVERIFY(window.document()->field() == before);

    // Project ▸ Open: the same choice, a new project of that partfield.
    answer({Qt::Key_Down});
    QVERIFY(window.openFile(path));
    QCOMPARE(shown, 3);
    QVERIFY(window.document()->field() == *expected.value);
    QVERIFY(!problemBox(&window));
    answer({Qt::Key_Escape});
    QVERIFY(!window.openFile(path)); // cancelled: the project stays
    QCOMPARE(shown, 4);
    QVERIFY(window.document()->field() == *expected.value);
}

void MainWindowTest::opensHolesAsObstaclesAndPlansOnCells()
{
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(QStringLiteral(FURROW_FIXTURES_DIR "/bad/geojson-hole.geojson")));
    QCOMPARE(window.document()->field().obstacles.size(), std::size_t(1));
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(window.document()->plan());
    QVERIFY(window.document()->plan()->cells.size() >= 2);

    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("ell.csv"), "0,0\n120,0\n120,50\n50,50\n50,110\n0,110\n");
    QVERIFY(window.openFile(path));
    QVERIFY(!problemBox(&window));
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(window.document()->plan());
    QVERIFY(window.document()->plan()->cells.size() >= 2);
    QVERIFY(window.findChild<QLabel *>(QStringLiteral("fieldProblem"))->isHidden());

    auto *edit = window.findChild<QMenu *>(QStringLiteral("menuEdit"));
    QVERIFY(edit);
    QVERIFY(edit->actions().contains(window.fieldView()->obstacleModeAction()));
    QCOMPARE(window.fieldView()->obstacleModeAction()->objectName(), QStringLiteral("actionObstacleMode"));
    // The cells are drawn until the View menu hides them.
    auto *cells = window.findChild<QAction *>(QStringLiteral("actionShowCells"));
    QVERIFY(cells && cells->isChecked());
    QVERIFY(window.fieldView()->pathOverlay().cellsVisible());
    cells->setChecked(false);
    QVERIFY(!window.fieldView()->pathOverlay().cellsVisible());
}

void MainWindowTest::warningsAreShownButFileOpens()
{
    // A 100 m square near 42.5 N 26.5 E and a second field: Furrow takes the first and says so.
    QTemporaryDir dir;
    const QString path = writeFile(dir, QStringLiteral("two.geojson"), R"({"type": "FeatureCollection", "features": [
  {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates":
    [[[26.5, 42.5], [26.5012, 42.5], [26.5012, 42.5009], [26.5, 42.5009], [26.5, 42.5]]]}},
  {"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates":
    [[[26.6, 42.5], [26.6012, 42.5], [26.6012, 42.5009], [26.6, 42.5]]]}}
]})");
    const Loaded<Project> expected = furrow::openFile(QFile::encodeName(path).toStdString());
    QVERIFY(expected.ok());
    QCOMPARE(expected.problems.size(), std::size_t(1));
    QCOMPARE(expected.problems.front().code, ProblemCode::GeoJsonSeveralPolygons);

    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.openFile(path));
    QCOMPARE(window.document()->field().boundary.size(), std::size_t(4));
    QMessageBox *box = problemBox(&window);
    QVERIFY(box);
    QCOMPARE(box->icon(), QMessageBox::Warning);
    QVERIFY(box->text().contains(ProblemText::message(expected.problems.front())));
    QVERIFY(!box->text().contains(QStringLiteral("kept")));
    box->close();
}

void MainWindowTest::statusBarShowsCursorInMetres()
{
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    FieldView *view = window.fieldView();
    view->repaint();
    auto *label = window.findChild<QLabel *>(QStringLiteral("cursorPosition"));
    QVERIFY(label);
    QVERIFY(label->text().isEmpty());

    // Node 3 lies at (25, 75) m.
    const QPointF node3 = view->picture().nodes[2];
    QMouseEvent move(QEvent::MouseMove, node3, view->mapToGlobal(node3), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(view, &move);
    const QRegularExpression expected(QStringLiteral(R"(^x 25(\.0+)? m, y 75(\.0+)? m$)"));
    QVERIFY2(expected.match(label->text()).hasMatch(), qPrintable(label->text()));

    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(view, &leave);
    QVERIFY(label->text().isEmpty());
}

void MainWindowTest::remembersGeometry()
{
    const QSize size(1330, 830);
    {
        MainWindow first;
        first.show();
        QVERIFY(QTest::qWaitForWindowExposed(&first));
        first.resize(size);
        QTRY_COMPARE(first.size(), size);
        QVERIFY(first.close());
    }
    QVERIFY(QSettings().contains(QStringLiteral("mainWindow/geometry")));
    MainWindow second;
    QCOMPARE(second.size(), size);
}

void MainWindowTest::menusHoldStandardActions()
{
    MainWindow window;
    const auto action = [&](const char *name) { return window.findChild<QAction *>(QLatin1String(name)); };
    QVERIFY(action("actionOpen"));
    QCOMPARE(action("actionOpen")->shortcut(), QKeySequence(QKeySequence::Open));
    QCOMPARE(action("actionQuit")->shortcut(), QKeySequence(QKeySequence::Quit));
    QVERIFY(action("actionFit"));
    QVERIFY(action("actionAbout"));
    // Each icon is there even without a desktop icon theme (the bundled fallback).
    for (const char *name : {"actionOpen", "actionQuit", "actionFit", "actionZoomIn", "actionZoomOut", "actionAbout"})
        QVERIFY2(!action(name)->icon().pixmap(QSize(16, 16)).isNull(), name);
    QStringList menus;
    for (QAction *menu : window.menuBar()->actions())
        menus << menu->text();
    QCOMPARE(menus, (QStringList {QStringLiteral("&File"), QStringLiteral("&Edit"), QStringLiteral("&View"),
                                  QStringLiteral("&Help")}));

    // Fit returns to the whole field after zooming.
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const double fitted = window.fieldView()->viewTransform().scale();
    action("actionZoomIn")->trigger();
    QVERIFY(std::abs(window.fieldView()->viewTransform().scale() / fitted - FieldView::kZoomPerNotch) < 1e-9);
    action("actionFit")->trigger();
    QVERIFY(std::abs(window.fieldView()->viewTransform().scale() - fitted) < 1e-9 * fitted);
}

namespace {

// Answers the next modal message box with `button` once it is shown.
void answerNextMessageBox(QMessageBox::StandardButton button, QString *text = nullptr)
{
    QTimer::singleShot(0, qApp, [button, text] {
        auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget());
        if (!box) {
            answerNextMessageBox(button, text); // not shown yet
            return;
        }
        if (text)
            *text = box->text();
        // A button of our own (such as Restore) is the box's default.
        QAbstractButton *target = box->button(button);
        (target ? target : box->defaultButton())->click();
    });
}

Machine editedMachine(const Machine &machine)
{
    Machine edited = machine;
    edited.turningRadius += 0.4;
    return edited;
}

QStringList menuEntries(QMenu *menu)
{
    QStringList entries;
    for (QAction *action : menu->actions()) {
        if (action->menu())
            entries << menuEntries(action->menu());
        else if (!action->isSeparator())
            entries << action->objectName();
    }
    return entries;
}

} // namespace

void MainWindowTest::newStartsWithEmptyField()
{
    MainWindow window;
    window.openExample();
    const Machine machine = editedMachine(window.document()->machine());
    window.document()->setProject(Project {"x", shiehHexagonField(), machine, window.document()->settings()}, QString());
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.findChild<QAction *>(QStringLiteral("actionNew"))->trigger();
    QVERIFY(window.document()->field().boundary.empty());
    QVERIFY(window.document()->fileName().isEmpty());
    QVERIFY(!window.document()->isModified());
    QCOMPARE(window.document()->displayName(), QStringLiteral("Untitled"));
    // The machine is kept: a new field for the same tractor.
    QVERIFY(window.document()->machine() == machine);
    QCOMPARE(window.document()->undoStack()->count(), 0);
    // The view waits for the corners, and says how.
    QVERIFY(window.fieldView()->isDrawing());
    QVERIFY(window.findChild<QAction *>(QStringLiteral("actionDrawField"))->isChecked());
    QVERIFY(!window.statusBar()->currentMessage().isEmpty());
}

void MainWindowTest::saveAndOpenAgain()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    QVERIFY(window.document()->isModified());
    const QString path = dir.filePath(QStringLiteral("north"));
    QVERIFY(window.saveAs(path));
    // The suffix is added, the project is clean and knows its file.
    QCOMPARE(window.document()->fileName(), QFileInfo(path + QStringLiteral(".furrow")).absoluteFilePath());
    QVERIFY(!window.document()->isModified());
    QCOMPARE(window.recentFiles().value(0), window.document()->fileName());
    const Project saved = window.document()->project();

    MainWindow other;
    QVERIFY(other.openFile(path + QStringLiteral(".furrow")));
    QVERIFY(other.document()->project() == saved);
    QCOMPARE(other.document()->fileName(), window.document()->fileName());

    // Save (Ctrl+S) writes to the same file again.
    Field moved = window.document()->field();
    moved.boundary[0] += Vec2(1.0, 0.0);
    window.document()->editField(moved, QStringLiteral("Move"));
    window.findChild<QAction *>(QStringLiteral("actionSave"))->trigger();
    QVERIFY(!window.document()->isModified());
    const Loaded<Project> reread = loadProject(QFile::encodeName(window.document()->fileName()).toStdString());
    QVERIFY(reread.ok());
    QVERIFY(reread.value->field == moved);
}

void MainWindowTest::saveFailureKeepsProject()
{
    QTemporaryDir dir;
    // A folder that cannot exist: its parent is a file (root ignores permissions, not this).
    const QString blocker = writeFile(dir, QStringLiteral("plain-file"), "x");
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    const Project before = window.document()->project();
    QVERIFY(!window.saveAs(blocker + QStringLiteral("/sub/field.furrow")));
    auto *box = window.findChild<QMessageBox *>(QStringLiteral("saveProblemBox"));
    QVERIFY(box);
    QVERIFY(box->text().contains(QStringLiteral("field.furrow")));
    QVERIFY(box->text().contains(QStringLiteral("Nothing was lost")));
    box->close();
    QVERIFY(window.document()->isModified());
    QVERIFY(window.document()->project() == before);
    QVERIFY(window.document()->fileName().isEmpty());
    QCOMPARE(window.document()->undoStack()->count(), 1);
}

void MainWindowTest::titleShowsFileAndModifiedMark()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(window.saveAs(dir.filePath(QStringLiteral("plot 7.furrow"))));
    QCOMPARE(window.windowHandle()->title(), QStringLiteral("plot 7.furrow — Furrow"));
    QVERIFY(!window.isWindowModified());
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    QVERIFY(window.isWindowModified());
    QCOMPARE(window.windowTitle(), QStringLiteral("plot 7.furrow[*] — Furrow"));
    window.findChild<QAction *>(QStringLiteral("actionUndo"))->trigger();
    QVERIFY(!window.isWindowModified());
}

void MainWindowTest::closingAsksAboutUnsavedChanges()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    // Unmodified: closes without asking.
    QVERIFY(window.close());
    window.show();
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));

    // Cancel: the window stays, with the edit.
    QString asked;
    answerNextMessageBox(QMessageBox::Cancel, &asked);
    QVERIFY(!window.close());
    QVERIFY(asked.contains(window.document()->displayName()));
    QVERIFY(window.isVisible());
    QVERIFY(window.document()->isModified());

    // Opening another project over the edit asks the same; Cancel keeps the project.
    answerNextMessageBox(QMessageBox::Cancel);
    window.findChild<QAction *>(QStringLiteral("actionOpenExample"))->trigger();
    QVERIFY(window.document()->isModified());
    QCOMPARE(window.document()->undoStack()->count(), 1);

    // Save: asks where (no file yet); the file dialog is skipped by giving the file first.
    QVERIFY(window.saveAs(dir.filePath(QStringLiteral("kept.furrow"))));
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    answerNextMessageBox(QMessageBox::Save);
    QVERIFY(window.close());
    const Loaded<Project> saved = loadProject(QFile::encodeName(dir.filePath(QStringLiteral("kept.furrow"))).toStdString());
    QVERIFY(saved.ok());
    QVERIFY(saved.value->machine == window.document()->machine());

    // Discard: closes and the file is as it was.
    window.show();
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    answerNextMessageBox(QMessageBox::Discard);
    QVERIFY(window.close());
    const Loaded<Project> unchanged = loadProject(QFile::encodeName(dir.filePath(QStringLiteral("kept.furrow"))).toStdString());
    QVERIFY(unchanged.value->machine == saved.value->machine);
}

void MainWindowTest::recentFilesNewestFirst()
{
    QTemporaryDir dir;
    MainWindow window;
    QStringList written;
    for (int i = 0; i < MainWindow::kMaximumRecentFiles + 2; ++i) {
        written.prepend(writeFile(dir, QStringLiteral("f%1.csv").arg(i), "0,0\n100,0\n100,100\n0,100\n"));
        QVERIFY(window.openFile(written.first()));
    }
    QCOMPARE(window.recentFiles(), written.mid(0, MainWindow::kMaximumRecentFiles));
    // Opened again: moves to the top, no duplicate.
    QVERIFY(window.openFile(written[3]));
    QCOMPARE(window.recentFiles().value(0), written[3]);
    QCOMPARE(window.recentFiles().count(written[3]), 1);
    auto *menu = window.findChild<QMenu *>(QStringLiteral("menuRecent"));
    QVERIFY(menu);
    auto *first = window.findChild<QAction *>(QStringLiteral("actionRecent1"));
    QVERIFY(first);
    QCOMPARE(first->data().toString(), written[3]);
    QCOMPARE(first->text(), QStringLiteral("&1 f%1.csv").arg(MainWindow::kMaximumRecentFiles + 2 - 1 - 3));
    // Choosing one opens it.
    window.findChild<QAction *>(QStringLiteral("actionRecent2"))->trigger();
    QCOMPARE(window.document()->displayName(), QFileInfo(written[0]).completeBaseName());
    // Kept across windows (QSettings), cleared on request.
    MainWindow next;
    QCOMPARE(next.recentFiles(), window.recentFiles());
    next.findChild<QAction *>(QStringLiteral("actionClearRecent"))->trigger();
    QVERIFY(next.recentFiles().isEmpty());
    QVERIFY(!next.findChild<QAction *>(QStringLiteral("actionRecent1")));
}

void MainWindowTest::undoRedoActions()
{
    MainWindow window;
    window.openExample();
    QAction *undo = window.findChild<QAction *>(QStringLiteral("actionUndo"));
    QAction *redo = window.findChild<QAction *>(QStringLiteral("actionRedo"));
    QVERIFY(undo && redo);
    QCOMPARE(undo->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_Z));
    QVERIFY(redo->shortcuts().contains(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)));
    QVERIFY(!undo->isEnabled());
    const Machine before = window.document()->machine();
    window.document()->editMachine(editedMachine(before), QStringLiteral("Change turning radius"));
    QVERIFY(undo->isEnabled());
    QCOMPARE(undo->text(), QStringLiteral("&Undo Change turning radius"));
    undo->trigger();
    QVERIFY(window.document()->machine() == before);
    QVERIFY(redo->isEnabled());
    redo->trigger();
    QVERIFY(window.document()->machine() == editedMachine(before));
    // The history view lists the steps.
    auto *view = window.findChild<QUndoView *>(QStringLiteral("undoView"));
    QVERIFY(view);
    QCOMPARE(view->model()->rowCount(), 2); // the opened state and one edit
    QCOMPARE(view->model()->index(1, 0).data().toString(), QStringLiteral("Change turning radius"));
    // Clicking the first row goes back to the opened state.
    view->setCurrentIndex(view->model()->index(0, 0));
    QVERIFY(window.document()->machine() == before);
}

void MainWindowTest::revertReadsFileAgain()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    QAction *revert = window.findChild<QAction *>(QStringLiteral("actionRevert"));
    QVERIFY(!revert->isEnabled()); // no file
    QVERIFY(window.saveAs(dir.filePath(QStringLiteral("r.furrow"))));
    const Project saved = window.document()->project();
    QVERIFY(!revert->isEnabled()); // nothing to revert
    window.document()->editMachine(editedMachine(saved.machine), QStringLiteral("Radius"));
    QVERIFY(revert->isEnabled());
    answerNextMessageBox(QMessageBox::Discard);
    revert->trigger();
    QVERIFY(window.document()->project() == saved);
    QVERIFY(!window.document()->isModified());
}

void MainWindowTest::everyActionHasShortcutOrMenuEntry()
{
    MainWindow window;
    window.openExample();
    QStringList inMenus;
    for (QAction *menu : window.menuBar()->actions())
        inMenus << menuEntries(menu->menu());
    const QList<QAction *> actions = window.findChildren<QAction *>();
    QVERIFY(actions.size() > 20);
    for (QAction *action : actions) {
        if (action->isSeparator() || action->menu() || action->objectName().isEmpty())
            continue;
        QVERIFY2(!action->shortcut().isEmpty() || inMenus.contains(action->objectName()),
                 qPrintable(action->objectName()));
    }
    // The standard ones have the standard keys.
    const auto key = [&](const char *name) { return window.findChild<QAction *>(QLatin1String(name))->shortcut(); };
    QCOMPARE(key("actionNew"), QKeySequence(QKeySequence::New));
    QCOMPARE(key("actionSave"), QKeySequence(QKeySequence::Save));
    QCOMPARE(key("actionSaveAs"), QKeySequence(QKeySequence::SaveAs));
    QCOMPARE(key("actionOpen"), QKeySequence(QKeySequence::Open));
    QCOMPARE(key("actionQuit"), QKeySequence(QKeySequence::Quit));
    // Every dock can be shown and hidden from the View menu.
    for (QDockWidget *dock : window.findChildren<QDockWidget *>())
        QVERIFY2(inMenus.contains(dock->toggleViewAction()->objectName()), qPrintable(dock->objectName()));
}

void MainWindowTest::rendersWithoutQtWarnings()
{
    static QStringList messages;
    messages.clear();
    const QtMessageHandler previous = qInstallMessageHandler([](QtMsgType type, const QMessageLogContext &, const QString &text) {
        // The offscreen platform cannot resize native windows to hints; not the window's fault.
        if (type != QtDebugMsg && type != QtInfoMsg && !text.contains(QLatin1String("propagateSizeHints")))
            messages << text;
    });
    {
        MainWindow window;
        window.openExample();
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QTRY_VERIFY(window.document()->isPlanCurrent());
        const QImage picture = window.grab().toImage();
        QVERIFY(!picture.isNull());
        for (QDockWidget *dock : window.findChildren<QDockWidget *>()) {
            dock->show();
            dock->raise();
            QVERIFY(!dock->grab().toImage().isNull());
        }
    }
    qInstallMessageHandler(previous);
    QVERIFY2(messages.isEmpty(), qPrintable(messages.join(QLatin1Char('\n'))));
}

void MainWindowTest::snappingFollowsMenuAndPreferences()
{
    MainWindow window;
    QCOMPARE(window.fieldView()->snapStep(), 0.0);
    QVERIFY(window.findChild<QAction *>(QStringLiteral("actionSnap0"))->isChecked());
    window.findChild<QAction *>(QStringLiteral("actionSnap10"))->trigger(); // 1 m
    QCOMPARE(window.fieldView()->snapStep(), 1.0);
    QCOMPARE(window.preferences()->preferences().snapStep, 1.0);
    // The dialog's store and the menu agree.
    Preferences preferences = window.preferences()->preferences();
    preferences.snapStep = 10.0;
    window.preferences()->setPreferences(preferences);
    QCOMPARE(window.fieldView()->snapStep(), 10.0);
    QVERIFY(window.findChild<QAction *>(QStringLiteral("actionSnap100"))->isChecked());
    QVERIFY(!window.findChild<QAction *>(QStringLiteral("actionSnap10"))->isChecked());
    // Kept for the next start.
    MainWindow next;
    QCOMPARE(next.fieldView()->snapStep(), 10.0);
}

void MainWindowTest::unplannableFieldIsNamedInStatusBar()
{
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto *label = window.findChild<QLabel *>(QStringLiteral("fieldProblem"));
    QVERIFY(label);
    QVERIFY(label->isHidden());
    // Nodes 3 and 4 swapped: the boundary crosses itself (a dent alone now plans on cells).
    Field dented = window.document()->field();
    std::swap(dented.boundary[2], dented.boundary[3]);
    window.document()->editField(dented, QStringLiteral("Swap corners 3 and 4"));
    const Problems problems = validate(dented);
    QVERIFY(hasErrors(problems));
    QTRY_VERIFY(label->isVisible());
    QVERIFY2(label->text().contains(ProblemText::message(problems.front())), qPrintable(label->text()));
    window.document()->undoStack()->undo();
    QTRY_VERIFY(label->isHidden());
}

void MainWindowTest::pathViewTogglesAndExports()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QTRY_VERIFY(window.document()->isPlanCurrent());
    FieldView *view = window.fieldView();
    const auto action = [&](const char *name) { return window.findChild<QAction *>(QLatin1String(name)); };

    action("actionPassNumbers")->setChecked(true);
    action("actionDirectionArrows")->setChecked(true);
    QVERIFY(view->pathOverlay().passNumbersVisible());
    QVERIFY(view->pathOverlay().directionArrowsVisible());
    action("actionPassNumbers")->setChecked(false);
    QVERIFY(!view->pathOverlay().passNumbersVisible());

    // The machine's swept envelope, on demand from the View menu, drawn from the plan.
    QVERIFY(!view->isEnvelopeVisible());
    QVERIFY(view->envelopeDrawing().isEmpty());
    action("actionMachineEnvelope")->setChecked(true);
    QVERIFY(view->isEnvelopeVisible());
    QVERIFY(!view->envelopeDrawing().isEmpty());
    QVERIFY(view->envelopeDrawing().boundingRect().width() > 0.0);
    action("actionMachineEnvelope")->setChecked(false);
    QVERIFY(!view->isEnvelopeVisible());

    // The playback bar under the view shows and hides from the View menu.
    QVERIFY(window.playbackBar()->isVisible());
    action("actionPlaybackBar")->setChecked(false);
    QVERIFY(!window.playbackBar()->isVisible());

    // A turn picked in the figures is marked on the path.
    const PlanHighlight second = PlanHighlight::turn(1);
    emit window.statisticsPanel()->highlightRequested(second);
    QVERIFY(view->pathOverlay().highlight() == second);

    // The view exported as it is shown, read back.
    const QString png = dir.filePath(QStringLiteral("view.png"));
    QVERIFY(window.exporter()->exportTo(Exporter::Format::ViewPng, png));
    const QImage image(png);
    QVERIFY(!image.isNull());
    QVERIFY(image.width() >= view->width());
    const QString svg = dir.filePath(QStringLiteral("view.svg"));
    QVERIFY(window.exporter()->exportTo(Exporter::Format::ViewSvg, svg));
    QFile file(svg);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    int paths = 0;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path"))
            ++paths;
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    QVERIFY(paths > 10);
    // A folder that does not exist: said, nothing written.
    QVERIFY(!window.exporter()->exportTo(Exporter::Format::ViewPng, dir.filePath(QStringLiteral("missing/view.png"))));
    auto *box = window.findChild<QMessageBox *>(QStringLiteral("saveProblemBox"));
    QVERIFY(box);
    QVERIFY(box->text().contains(QStringLiteral("view.png")));
    box->close();
}

namespace {

// The example shown and planned in `window`: its least-width button, or null.
QPushButton *exampleWithLeastWidthButton(MainWindow &window)
{
    window.openExample();
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        return nullptr;
    auto *button = window.findChild<QPushButton *>(QStringLiteral("leastHeadlandButton"));
    const bool planned = QTest::qWaitFor([&window] { return window.document()->isPlanCurrent(); });
    return planned ? button : nullptr;
}

} // namespace

void MainWindowTest::offersTheLeastHeadlandThatFits()
{
    MainWindow window;
    QPushButton *button = exampleWithLeastWidthButton(window);
    QVERIFY(button);
    QVERIFY(button->isHidden());
    // Return method with a 3 m headland and R 4 m: no turn fits; the planner knows the least.
    Machine machine = window.document()->machine();
    machine.turningRadius = 4.0;
    PlanSettings settings = window.document()->settings();
    settings.method = Method::Return;
    settings.headlandWidth = 3.0;
    settings.policy = TurnPolicy::Fastest;
    window.document()->editMachineAndSettings(machine, settings, QStringLiteral("Narrow headland"));
    auto expected = planField(window.document()->field(), machine, settings);
    QVERIFY(!expected.ok());
    double least = 0.0;
    for (const Problem &problem : expected.error())
        if (problem.values.size() > kLeastHeadlandValue)
            least = problem.values[kLeastHeadlandValue];
    QVERIFY(least > 3.0);
    QTRY_VERIFY(button->isVisible());
    QVERIFY2(button->text().contains(QLocale().toString(least, 'g', 4)), qPrintable(button->text()));
    button->click();
    QCOMPARE(window.document()->settings().headlandWidth.value_or(0.0), least);
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(button->isHidden());
    // One step: undo brings the narrow headland back.
    window.document()->undoStack()->undo();
    QCOMPARE(window.document()->settings().headlandWidth.value_or(0.0), 3.0);
}

// A hard boundary refused for a fixed headland: the planner's least headland that keeps the
// whole machine inside is offered, and one click plans with it.
void MainWindowTest::offersTheLeastWidthThatHoldsTheMachine()
{
    MainWindow window;
    QPushButton *button = exampleWithLeastWidthButton(window);
    QVERIFY(button);
    QVERIFY(button->isHidden());
    Machine machine = window.document()->machine();
    machine.tractorLength = 3.5;
    machine.tractorWidth = 2.0;
    PlanSettings settings = window.document()->settings();
    settings.method = Method::Return;
    settings.boundary = BoundaryKind::Hard;
    // The narrowest whole number of widths that the planner refuses with a remedy.
    double least = 0.0;
    for (int widths = 1; widths <= 4 && least == 0.0; ++widths) {
        settings.headlandWidth = widths * machine.implementWidth;
        const auto plan = planField(window.document()->field(), machine, settings);
        if (plan.ok())
            continue;
        for (const Problem &problem : plan.error())
            if (problem.code == ProblemCode::PlanMachineLeavesField && problem.values.size() > kLeastWidthInsideValue)
                least = problem.values[kLeastWidthInsideValue];
    }
    QVERIFY(least > *settings.headlandWidth);
    window.document()->editMachineAndSettings(machine, settings, QStringLiteral("Hard boundary"));
    QTRY_VERIFY(button->isVisible());
    QVERIFY2(button->text().contains(QLocale().toString(least, 'g', 4)), qPrintable(button->text()));
    QCOMPARE(button->accessibleName(), button->text());
    button->click();
    QCOMPARE(window.document()->settings().headlandWidth.value_or(0.0), least);
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(window.document()->plan());
    QVERIFY(window.document()->plan()->statistics.boundaryExcursion <= 1e-3);
    QVERIFY(button->isHidden());
}

void MainWindowTest::opensEveryBundledExample()
{
    MainWindow window;
    window.openExample();
    QTRY_VERIFY(window.document()->isPlanCurrent());
    // File > Open Example lists every bundled project, the hexagon first.
    auto *menu = window.findChild<QMenu *>(QStringLiteral("menuExamples"));
    QVERIFY(menu);
    const QList<QAction *> entries = menu->actions();
    const QStringList resources = MainWindow::exampleResourcePaths();
    QCOMPARE(entries.size(), resources.size());
    QCOMPARE(entries.first()->objectName(), QStringLiteral("actionOpenExample"));
    int onCells = 0;
    for (qsizetype i = entries.size() - 1; i >= 0; --i) {
        QAction *entry = entries[i];
        QVERIFY2(!entry->statusTip().isEmpty(), qPrintable(entry->objectName()));
        QVERIFY(entry->text().contains(QLatin1Char('&'))); // a keyboard accelerator
        entry->trigger();
        // The project is the resource as core reads it, unmodified and without a file.
        QFile file(resources[i]);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray text = file.readAll();
        const Loaded<Project> expected = projectFromJson(std::string_view(text.constData(), std::size_t(text.size())), "example");
        QVERIFY(expected.ok());
        QVERIFY2(window.document()->project() == *expected.value, qPrintable(resources[i]));
        QVERIFY(!window.document()->isModified());
        QVERIFY(window.document()->fileName().isEmpty());
        QTRY_VERIFY(window.document()->isPlanCurrent());
        const std::shared_ptr<const Plan> plan = window.document()->plan();
        QVERIFY2(plan && !plan->pieces.empty(), qPrintable(resources[i]));
        onCells += plan->cells.empty() ? 0 : 1;
    }
    // The parcel with a notch and a pond is planned on convex cells around the pond.
    QCOMPARE(onCells, 1);
    QCOMPARE(window.document()->project().field.obstacles.size(), std::size_t(0)); // the hexagon, last opened
}

void MainWindowTest::exportsCellsCsv()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    QTRY_VERIFY(window.document()->isPlanCurrent());
    Exporter *exporter = window.exporter();
    QAction *action = exporter->action(Exporter::Format::CellsCsv);
    QCOMPARE(action->objectName(), QStringLiteral("actionExportCellsCsv"));
    // In File ▸ Export, right after the passes table.
    auto *menu = window.findChild<QMenu *>(QStringLiteral("menuExport"));
    QVERIFY(menu);
    const QList<QAction *> entries = menu->actions();
    const qsizetype passes = entries.indexOf(exporter->action(Exporter::Format::PassesCsv));
    QVERIFY(passes >= 0);
    QCOMPARE(entries.indexOf(action), passes + 1);

    // The paper's hexagon is planned whole: nothing to save, and the entry says why.
    QVERIFY(window.document()->plan()->cells.empty());
    QVERIFY(!action->isEnabled());
    QVERIFY2(action->statusTip().contains(QStringLiteral("planned whole")), qPrintable(action->statusTip()));
    QSignalSpy messages(exporter, &Exporter::message);
    QVERIFY(!exporter->exportTo(Exporter::Format::CellsCsv, dir.filePath(QStringLiteral("none.csv"))));
    QCOMPARE(messages.size(), 1);
    QVERIFY(messages.first().first().toString().contains(QStringLiteral("planned whole")));
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("none.csv"))));

    // An L-shaped field is planned on convex cells: the entry is offered with what it saves.
    window.document()->editMachineAndSettings(test::cellMachine(), test::cellSettings(), QStringLiteral("Cell machine"));
    window.document()->editField(test::lShapedField(), QStringLiteral("L field"));
    QTRY_VERIFY(window.document()->isPlanCurrent());
    const std::shared_ptr<const Plan> plan = window.document()->plan();
    QVERIFY(plan->cells.size() >= 2);
    QVERIFY(action->isEnabled());
    QVERIFY2(action->statusTip().startsWith(QStringLiteral("Save one row per convex cell")), qPrintable(action->statusTip()));

    // Chosen in the menu: the save dialog suggests "<project>-cells.csv"; the user's name is
    // written, with ".csv" added.
    QString suggested;
    QString filter;
    QTimer::singleShot(0, &window, [&] {
        auto *dialog = window.findChild<QFileDialog *>(QStringLiteral("exportFileDialog"));
        if (!dialog)
            return;
        suggested = QFileInfo(dialog->selectedFiles().value(0)).fileName();
        filter = dialog->nameFilters().join(QLatin1Char(';'));
        dialog->selectFile(dir.filePath(QStringLiteral("parcel cells")));
        static_cast<QDialog *>(dialog)->accept(); // QFileDialog's own is protected; it checks the name
    });
    QSignalSpy exported(exporter, &Exporter::exported);
    action->trigger();
    QCOMPARE(suggested, window.document()->displayName() + QStringLiteral("-cells.csv"));
    QVERIFY2(filter.contains(QStringLiteral("*.csv")), qPrintable(filter));
    QCOMPARE(exported.size(), 1);
    const QString written = dir.filePath(QStringLiteral("parcel cells.csv"));
    QCOMPARE(exported.first().first().toString(), written);
    QFile file(written);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray text = file.readAll();
    // What furrow-cli plan --cells-csv writes for the same plan, and one row per cell under
    // core's header.
    QCOMPARE(text, QByteArray::fromStdString(cellTableCsv(*plan)));
    const auto records = test::readCsv(QString::fromUtf8(text));
    QVERIFY(records);
    QCOMPARE(records->size(), qsizetype(plan->cells.size()) + 1);
    QStringList header;
    for (const std::string &column : cellTableColumns())
        header << QString::fromStdString(column);
    QCOMPARE(records->front(), header);

    // Back to a convex field: the entry is withdrawn again.
    window.document()->undoStack()->undo();
    QTRY_VERIFY(window.document()->isPlanCurrent());
    QVERIFY(window.document()->plan()->cells.empty());
    QVERIFY(!action->isEnabled());
}

void MainWindowTest::exportsTheReportAndExchangeFormats()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    QTRY_VERIFY(window.document()->isPlanCurrent());
    const Plan &plan = *window.document()->plan();
    Exporter *exporter = window.exporter();
    QVERIFY(exporter->action(Exporter::Format::PdfReport)->isEnabled());
    QVERIFY(exporter->printAction()->isEnabled());

    // The report as furrow-cli plan --report-pdf writes it.
    QVERIFY(exporter->exportTo(Exporter::Format::PdfReport, dir.filePath(QStringLiteral("report"))));
    QFile pdf(dir.filePath(QStringLiteral("report.pdf")));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    QVERIFY(pdf.read(5) == "%PDF-");

    // The example is drawn in local metres: KML and ISOXML need a place on Earth first.
    QVERIFY(!plan.field.geo);
    QVERIFY(!exporter->exportTo(Exporter::Format::Kml, dir.filePath(QStringLiteral("nowhere.kml"))));
    auto *box = window.findChild<QMessageBox *>(QStringLiteral("saveProblemBox"));
    QVERIFY(box);
    box->close();
    QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("nowhere.kml"))));
    exporter->setReferencePoint(Vec2(26.51, 42.48)); // near Yambol

    // TASKDATA.XML reads back to the same field (its area; the corners are on a new plane).
    QVERIFY(exporter->exportTo(Exporter::Format::IsoXml, dir.filePath(QStringLiteral("terminal"))));
    const Loaded<Field> isoxml = loadField(QFile::encodeName(dir.filePath(QStringLiteral("terminal/TASKDATA.XML"))).toStdString());
    QVERIFY(isoxml.ok());
    QVERIFY(std::abs(isoxml.value->area() - plan.field.area()) < 1e-4 * plan.field.area());

    // The GIS formats: each holds the five layers (GeoJSON one collection), the boundary
    // polygon among them.
    QVERIFY(exporter->exportTo(Exporter::Format::Kml, dir.filePath(QStringLiteral("plan.kml"))));
    QVERIFY(exporter->exportTo(Exporter::Format::GeoJson, dir.filePath(QStringLiteral("plan"))));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("plan.geojson"))));
    QVERIFY(exporter->exportTo(Exporter::Format::GeoPackage, dir.filePath(QStringLiteral("plan.gpkg"))));
    QVERIFY(exporter->exportTo(Exporter::Format::Shapefile, dir.filePath(QStringLiteral("plan.shp"))));
    QVERIFY(QFile::exists(dir.filePath(QStringLiteral("plan_passes.shp"))));
    const Loaded<GisContents> gpkg = listGisFile(QFile::encodeName(dir.filePath(QStringLiteral("plan.gpkg"))).toStdString());
    QVERIFY(gpkg.ok());
    QStringList layers;
    for (const GisLayer &layer : gpkg.value->layers)
        layers << QString::fromStdString(layer.name);
    QVERIFY2(layers.contains(QStringLiteral("boundary")) && layers.contains(QStringLiteral("passes")),
             qPrintable(layers.join(QLatin1Char(','))));
    for (const GisLayer &layer : gpkg.value->layers)
        if (layer.name == "passes")
            QCOMPARE(layer.featureCount, plan.passes.size());
    const Loaded<GisContents> kml = listGisFile(QFile::encodeName(dir.filePath(QStringLiteral("plan.kml"))).toStdString());
    QVERIFY(kml.ok());
    QVERIFY(!kml.value->layers.empty());

    // File ▸ Print… opens the preview of the same report.
    QPrintPreviewDialog *preview = exporter->showPrintPreview();
    QVERIFY(preview);
    QTRY_VERIFY(preview->isVisible());
    preview->close();
}

void MainWindowTest::exportsReportCsv()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    QTRY_VERIFY(window.document()->isPlanCurrent());
    const Plan &plan = *window.document()->plan();
    const QString summary = dir.filePath(QStringLiteral("summary.csv"));
    QVERIFY(window.exporter()->exportTo(Exporter::Format::SummaryCsv, summary));
    QFile file(summary);
    QVERIFY(file.open(QIODevice::ReadOnly));
    // What the command line writes for the same plan.
    const QByteArray expected = QByteArray::fromStdString(
        summaryCsv({SummaryRow {window.document()->displayName().toStdString(), planFigures(plan), {}}}));
    QCOMPARE(file.readAll(), expected);
    const QString passes = dir.filePath(QStringLiteral("passes.csv"));
    QVERIFY(window.exporter()->exportTo(Exporter::Format::PassesCsv, passes));
    QFile passFile(passes);
    QVERIFY(passFile.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = passFile.readAll().split('\n');
    // A header and one row per pass (the file ends with a line break).
    QCOMPARE(lines.size(), int(plan.passes.size()) + 2);
    QVERIFY(lines.first().startsWith("pass,"));
    // The path as furrow-cli plan --path-csv writes it; the extension is added when missing.
    QVERIFY(window.exporter()->exportTo(Exporter::Format::PathCsv, dir.filePath(QStringLiteral("path"))));
    QFile pathFile(dir.filePath(QStringLiteral("path.csv")));
    QVERIFY(pathFile.open(QIODevice::ReadOnly));
    QCOMPARE(pathFile.readAll(), QByteArray::fromStdString(pathCsv(plan)));
    QCOMPARE(Exporter::withSuffix(QStringLiteral("a/Field.CSV"), QStringLiteral("csv")), QStringLiteral("a/Field.CSV"));
    // An unwritable place is said and nothing is lost.
    QVERIFY(!window.exporter()->exportTo(Exporter::Format::SummaryCsv, dir.filePath(QStringLiteral("missing/summary.csv"))));
    auto *box = window.findChild<QMessageBox *>(QStringLiteral("saveProblemBox"));
    QVERIFY(box);
    QVERIFY(box->text().contains(QStringLiteral("report")));
    box->close();
}

namespace {

// Starts the child with an unsaved edit (turning radius `radius`), waits until its recovery
// copy is written, and kills it with SIGKILL.
bool killChildWithUnsavedEdit(double radius)
{
    QProcess child;
    child.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    child.setProcessEnvironment(environment);
    child.start(QStringLiteral(FURROW_RECOVERY_CHILD), {QString::number(radius)});
    if (!child.waitForStarted())
        return false;
    QByteArray output;
    while (!output.contains("ready") && child.waitForReadyRead(20000))
        output += child.readAllStandardOutput();
    if (!output.contains("ready"))
        return false;
    child.kill(); // SIGKILL
    child.waitForFinished();
    return child.exitStatus() == QProcess::CrashExit;
}

} // namespace

void MainWindowTest::restoresEditsAfterTheProcessIsKilled()
{
    QVERIFY(!RecoveryFile::findLeftOver());
    QVERIFY(killChildWithUnsavedEdit(2.25));
    const std::optional<RecoveryFile::Found> found = RecoveryFile::findLeftOver();
    QVERIFY(found);
    QCOMPARE(found->project.machine.turningRadius, 2.25);

    // The next start offers it; Restore brings the edit back, unsaved.
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString asked;
    answerNextMessageBox(QMessageBox::Ok, &asked); // the Restore button (accept role) is the default
    QVERIFY(window.offerRecovery());
    QVERIFY(asked.contains(QStringLiteral("did not close properly")));
    QCOMPARE(window.document()->machine().turningRadius, 2.25);
    QVERIFY(window.document()->isModified());
    QVERIFY(window.isWindowModified());
    // The left-over copy is taken over: none is offered again.
    QVERIFY(!RecoveryFile::findLeftOver());
    QVERIFY(QFile::exists(window.recovery()->path()));

    // Discard deletes it.
    QVERIFY(killChildWithUnsavedEdit(2.5));
    QVERIFY(RecoveryFile::findLeftOver());
    answerNextMessageBox(QMessageBox::Discard);
    QVERIFY(!window.offerRecovery());
    QVERIFY(!RecoveryFile::findLeftOver());
    QCOMPARE(window.document()->machine().turningRadius, 2.25);
    answerNextMessageBox(QMessageBox::Discard);
    QVERIFY(window.close());
    QVERIFY(!QFile::exists(window.recovery()->path()));
}

void MainWindowTest::normalCloseLeavesNothingToRecover()
{
    QTemporaryDir dir;
    MainWindow window;
    window.openExample();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    // Written shortly after the edit, not at once (a drag is written once it rests).
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(window.recovery()->path()), 5000);
    const Loaded<Project> copy = loadProject(QFile::encodeName(window.recovery()->path()).toStdString());
    QVERIFY(copy.ok());
    QVERIFY(copy.value->machine == window.document()->machine());
    // Saving removes it; the next edit writes it again; closing removes it.
    QVERIFY(window.saveAs(dir.filePath(QStringLiteral("kept.furrow"))));
    QVERIFY(!QFile::exists(window.recovery()->path()));
    window.document()->editMachine(editedMachine(window.document()->machine()), QStringLiteral("Radius"));
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(window.recovery()->path()), 5000);
    answerNextMessageBox(QMessageBox::Discard);
    QVERIFY(window.close());
    QVERIFY(!QFile::exists(window.recovery()->path()));
    QVERIFY(!RecoveryFile::findLeftOver());
}

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
