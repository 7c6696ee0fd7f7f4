// SPDX-License-Identifier: GPL-3.0-or-later
#include "workbench/main_window.h"

#include "io/field_import.h"
#include "io/gis_import.h"
#include "io/file_access.h"
#include "io/plan_export.h"
#include "io/project_file.h"
#include "io/report_csv.h"
#include "model/presets.h"
#include "text/problem_text.h"
#include "charts/charts_panel.h"
#include "editor/corner_table.h"
#include "exchange/field_import_dialog.h"
#include "preferences/preferences.h"
#include "preferences/preferences_dialog.h"
#include "scenarios/scenario_panel.h"
#include "setup/setup_panel.h"
#include "widgets/field_editing.h"
#include "workbench/exporter.h"
#include "workbench/recovery.h"
#include "widgets/field_view.h"
#include "widgets/playback_bar.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QIcon>
#include <QLabel>
#include <QLocale>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScreen>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QToolBar>
#include <QUndoStack>
#include <QUndoView>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>

namespace furrow {

namespace {

// A message box lists this many problems; the rest are in its details.
constexpr int kProblemsListed = 8;
// The first window covers this share of the screen.
constexpr double kInitialScreenShare = 0.9;
constexpr int kStatusMessageTimeout = 5000; // [ms]
// A polygon's holes are the field's obstacles, which the planner plans around (issue 11).
constexpr FieldFileChoice kFieldFileChoice {true};

// The warnings of a file just read that ask something of the user. A boundary that is not
// convex is planned on convex cells (issue 11): core says so at each dent (and the GIS import
// where a dent is too deep for the hull, which its dialog shows), nothing to act on, and it
// would greet every real parcel with a box.
Problems worthShowing(const Problems &problems)
{
    Problems shown;
    std::copy_if(problems.begin(), problems.end(), std::back_inserter(shown), [](const Problem &p) {
        return p.isError() || (p.code != ProblemCode::FieldNotConvex && p.code != ProblemCode::DentTooDeep);
    });
    return shown;
}

// An ISOXML file of several partfields: core took the first and says so; the window lets the
// user choose one in the import dialog instead (issue 11).
bool holdsSeveralPartfields(const Problems &problems)
{
    return std::any_of(problems.begin(), problems.end(),
                       [](const Problem &p) { return p.code == ProblemCode::IsoxmlSeveralPartfields; });
}

// A field file refused because it holds several polygons (a multipolygon's parts, a GIS
// layer's features): the user chooses one in the import dialog (issue 11).
bool holdsSeveralPolygons(const Problems &problems)
{
    return std::any_of(problems.begin(), problems.end(), [](const Problem &p) {
        return p.code == ProblemCode::GeoJsonMultiPolygon || p.code == ProblemCode::GisMultiPolygon
            || p.code == ProblemCode::GisSeveralPolygons;
    });
}
constexpr int kStatisticsDockWidth = 400;   // [px] first width, room for a label and its figure
constexpr int kSetupDockWidth = 500;        // [px] first width: the setup panel's widest form
constexpr double kChartsDockShare = 0.3;    // first height of the charts, of the window's

const char *const kGeometryKey = "mainWindow/geometry";
const char *const kStateKey = "mainWindow/state";
const char *const kLastDirectoryKey = "files/lastDirectory";
const char *const kShowPathKey = "view/showPath";
const char *const kRecentFilesKey = "files/recent";
const char *const kPassNumbersKey = "view/passNumbers";
const char *const kCellsKey = "view/cells";
const char *const kArrowsKey = "view/directionArrows";
const char *const kEnvelopeKey = "view/machineEnvelope";
const char *const kPlaybackKey = "view/playbackBar";
const char *const kProjectSuffix = "furrow";
// Bumped when the docks change, so an old layout is not restored over new docks.
constexpr int kStateVersion = 2;

// The desktop's icon when it has one, else Furrow's own drawing of it.
QIcon themeIcon(const QString &name)
{
    return QIcon::fromTheme(name, QIcon(QStringLiteral(":/icons/actions/%1.svg").arg(name)));
}

// The bundled example when the resource is missing or unreadable: the same field and preset.
Project builtInExample()
{
    const Preset preset = shiehPreset();
    Project project;
    project.field = shiehHexagonField();
    project.name = project.field.name;
    project.machine = preset.machine;
    project.settings = preset.settings;
    return project;
}

} // namespace

MainWindow::MainWindow(QWidget *parent)
    : QMainWindow(parent), document_(new ProjectDocument(this)), preferences_(new PreferencesStore(this)),
      fieldView_(new FieldView(document_, this)),
      statisticsPanel_(new StatisticsPanel(document_, this)), undoView_(new QUndoView(document_->undoStack(), this))
{
    setObjectName(QStringLiteral("mainWindow"));
    fieldView_->setObjectName(QStringLiteral("fieldView"));
    fieldView_->setStatusTip(tr("Wheel: zoom around the cursor · drag: pan · double-click: whole field"));
    // The field view with the playback bar under it.
    auto *central = new QWidget(this);
    central->setObjectName(QStringLiteral("centralArea"));
    auto *centralLayout = new QVBoxLayout(central);
    centralLayout->setContentsMargins(0, 0, 0, 0);
    centralLayout->setSpacing(0);
    centralLayout->addWidget(fieldView_, 1);
    playbackBar_ = new PlaybackBar(fieldView_, central);
    playbackBar_->setObjectName(QStringLiteral("playbackBar"));
    centralLayout->addWidget(playbackBar_);
    setCentralWidget(central);
    exporter_ = new Exporter(document_, fieldView_, this);
    connect(exporter_, &Exporter::exported, this, [this](const QString &path) {
        statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), kStatusMessageTimeout);
    });
    connect(exporter_, &Exporter::failed, this,
            [this](const QString &path, const Problems &problems) { showSaveProblems(path, problems, true); });
    connect(exporter_, &Exporter::message, this,
            [this](const QString &text) { statusBar()->showMessage(text, kStatusMessageTimeout); });
    createActions();
    createDocks();
    exporter_->setReportSources(chartsPanel_, scenarioPanel_);
    createMenus();
    createToolBar();
    createStatusBar();
    connect(document_, &ProjectDocument::nameChanged, this, &MainWindow::updateTitle);
    connect(document_, &ProjectDocument::fileNameChanged, this, &MainWindow::updateTitle);
    connect(document_, &ProjectDocument::fileNameChanged, this, &MainWindow::updateFileActions);
    connect(document_, &ProjectDocument::modifiedChanged, this, &QWidget::setWindowModified);
    connect(document_, &ProjectDocument::modifiedChanged, this, &MainWindow::updateFileActions);
    connect(fieldView_, &FieldView::cursorMoved, this, &MainWindow::showCursorPosition);
    connect(fieldView_, &FieldView::cursorLeft, cursorLabel_, &QLabel::clear);
    connect(fieldView_, &FieldView::statusMessage, this,
            [this](const QString &message) { statusBar()->showMessage(message, kStatusMessageTimeout); });
    // The reason a drawn field cannot be planned stays in the bar until it is fixed.
    connect(fieldView_, &FieldView::fieldProblemChanged, this, [this](const QString &problem) {
        fieldProblemLabel_->setText(problem);
        fieldProblemLabel_->setVisible(!problem.isEmpty());
    });
    connect(fieldView_, &FieldView::drawingChanged, drawFieldAction_, &QAction::setChecked);
    // A pass or turn chosen in the figures is marked on the path.
    connect(statisticsPanel_, &StatisticsPanel::highlightRequested, fieldView_, &FieldView::setHighlight);
    connect(document_, &ProjectDocument::planStarted, this, &MainWindow::showPlanStatus);
    connect(document_, &ProjectDocument::planReady, this, &MainWindow::showPlanStatus);
    connect(document_, &ProjectDocument::planFailed, this, &MainWindow::showPlanStatus);
    connect(document_, &ProjectDocument::planStarted, this, &MainWindow::offerLeastHeadland);
    connect(document_, &ProjectDocument::planFailed, this, &MainWindow::offerLeastHeadland);
    recovery_ = new RecoveryFile(document_, this);
    connect(preferences_, &PreferencesStore::changed, this, &MainWindow::applyPreferences);
    applyPreferences(preferences_->preferences());
    updateTitle();
    updateFileActions();
    readSettings();
    updateRecentMenu();
}

MainWindow::~MainWindow() = default;

QString MainWindow::exampleResourcePath() { return QStringLiteral(":/examples/shieh1993-hexagon.furrow"); }

QStringList MainWindow::exampleResourcePaths()
{
    return {exampleResourcePath(), QStringLiteral(":/examples/shieh1993-rectangle.furrow"),
            QStringLiteral(":/examples/notched-parcel-with-pond.furrow")};
}

QString MainWindow::openFilter()
{
    return tr("Projects and fields (*.furrow *.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml);;"
              "Furrow projects (*.furrow);;%1;;All files (*)")
        .arg(fieldFilter());
}

QString MainWindow::fieldFilter()
{
    return tr("Fields (*.csv *.geojson *.json *.shp *.gpkg *.kml *.gml *.xml)");
}

void MainWindow::createActions()
{
    newAction_ = new QAction(themeIcon(QStringLiteral("document-new")), tr("&New"), this);
    newAction_->setObjectName(QStringLiteral("actionNew"));
    newAction_->setShortcuts(QKeySequence::New);
    newAction_->setStatusTip(tr("Start a project with an empty field to draw, keeping the machine and the plan settings"));
    connect(newAction_, &QAction::triggered, this, [this] {
        if (maybeSave())
            newProject();
    });

    openAction_ = new QAction(themeIcon(QStringLiteral("document-open")), tr("&Open…"), this);
    openAction_->setObjectName(QStringLiteral("actionOpen"));
    openAction_->setShortcuts(QKeySequence::Open);
    openAction_->setStatusTip(tr("Open a project (.furrow) or a field (.csv, .geojson)"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::chooseAndOpen);

    openExampleAction_ = new QAction(tr("Shieh (1993): the &hexagon"), this);
    openExampleAction_->setObjectName(QStringLiteral("actionOpenExample"));
    openExampleAction_->setStatusTip(tr("Open the hexagonal field of Shieh (1993), Table 1"));
    connect(openExampleAction_, &QAction::triggered, this, [this] {
        if (maybeSave())
            openExample();
    });
    const QStringList examples = exampleResourcePaths();
    const std::array<std::pair<QString, QString>, 2> others {{
        {tr("Shieh (1993): the &rectangle"), tr("Open the rectangular field of Shieh (1993), Table 1")},
        {tr("A &parcel with a notch and a pond"),
         tr("Open a field that is not convex and holds a pond: planned on convex cells joined by transits")},
    }};
    for (std::size_t i = 0; i < others.size(); ++i) {
        const QString resource = examples[qsizetype(i) + 1];
        auto *action = new QAction(others[i].first, this);
        action->setObjectName(QStringLiteral("actionOpenExample%1").arg(i + 2));
        action->setStatusTip(others[i].second);
        connect(action, &QAction::triggered, this, [this, resource] {
            if (maybeSave())
                openExample(resource);
        });
        otherExampleActions_.append(action);
    }

    importFieldAction_ = new QAction(tr("&Import Field…"), this);
    importFieldAction_->setObjectName(QStringLiteral("actionImportField"));
    importFieldAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_I));
    importFieldAction_->setStatusTip(tr("Replace the field of this project by one from a CSV or GeoJSON file (undoable)"));
    connect(importFieldAction_, &QAction::triggered, this, &MainWindow::chooseAndImportField);

    saveAction_ = new QAction(themeIcon(QStringLiteral("document-save")), tr("&Save"), this);
    saveAction_->setObjectName(QStringLiteral("actionSave"));
    saveAction_->setShortcuts(QKeySequence::Save);
    saveAction_->setStatusTip(tr("Save the project"));
    connect(saveAction_, &QAction::triggered, this, &MainWindow::save);

    saveAsAction_ = new QAction(themeIcon(QStringLiteral("document-save-as")), tr("Save &As…"), this);
    saveAsAction_->setObjectName(QStringLiteral("actionSaveAs"));
    saveAsAction_->setShortcuts(QKeySequence::SaveAs);
    saveAsAction_->setStatusTip(tr("Save the project to another file"));
    connect(saveAsAction_, &QAction::triggered, this, &MainWindow::chooseAndSaveAs);

    revertAction_ = new QAction(themeIcon(QStringLiteral("document-revert")), tr("Re&vert"), this);
    revertAction_->setObjectName(QStringLiteral("actionRevert"));
    revertAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    revertAction_->setStatusTip(tr("Drop the unsaved changes and read the project's file again"));
    connect(revertAction_, &QAction::triggered, this, [this] {
        const auto answer = QMessageBox::question(
            this, tr("Revert"), tr("Drop every change since the project was saved and read “%1” again?")
                                    .arg(QFileInfo(document_->fileName()).fileName()),
            QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
        if (answer == QMessageBox::Discard)
            revert();
    });

    clearRecentAction_ = new QAction(tr("&Clear List"), this);
    clearRecentAction_->setObjectName(QStringLiteral("actionClearRecent"));
    connect(clearRecentAction_, &QAction::triggered, this, [this] {
        QSettings().remove(QLatin1String(kRecentFilesKey));
        updateRecentMenu();
    });

    quitAction_ = new QAction(themeIcon(QStringLiteral("application-exit")), tr("&Quit"), this);
    quitAction_->setObjectName(QStringLiteral("actionQuit"));
    quitAction_->setShortcuts(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    quitAction_->setStatusTip(tr("Quit Furrow"));
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    QUndoStack *stack = document_->undoStack();
    undoAction_ = stack->createUndoAction(this, tr("&Undo"));
    undoAction_->setObjectName(QStringLiteral("actionUndo"));
    undoAction_->setIcon(themeIcon(QStringLiteral("edit-undo")));
    undoAction_->setShortcuts(QKeySequence::Undo);
    undoAction_->setStatusTip(tr("Undo the last edit"));
    redoAction_ = stack->createRedoAction(this, tr("&Redo"));
    redoAction_->setObjectName(QStringLiteral("actionRedo"));
    redoAction_->setIcon(themeIcon(QStringLiteral("edit-redo")));
    redoAction_->setShortcuts(QKeySequence::Redo);
    redoAction_->setStatusTip(tr("Redo the edit last undone"));

    drawFieldAction_ = new QAction(tr("&Draw Field"), this);
    drawFieldAction_->setObjectName(QStringLiteral("actionDrawField"));
    drawFieldAction_->setCheckable(true);
    drawFieldAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    drawFieldAction_->setStatusTip(tr("Draw a new field corner by corner (the current one is replaced when it is closed)"));
    connect(drawFieldAction_, &QAction::triggered, this, [this](bool checked) {
        if (checked && !fieldView_->isDrawing())
            fieldView_->startDrawing();
        else if (!checked && fieldView_->isDrawing())
            fieldView_->editing()->cancelDrawing();
    });

    snapGroup_ = new QActionGroup(this);
    snapGroup_->setExclusive(true);
    const std::pair<double, QString> snaps[] = {
        {0.0, tr("&Off")}, {0.1, tr("0.1 m")}, {1.0, tr("&1 m")}, {10.0, tr("10 &m")}};
    for (const auto &[step, text] : snaps) {
        QAction *action = snapGroup_->addAction(text);
        action->setCheckable(true);
        action->setData(step);
        action->setObjectName(QStringLiteral("actionSnap%1").arg(int(std::lround(step * 10.0))));
        action->setStatusTip(step > 0.0 ? tr("Place corners on a %1 m grid").arg(QLocale().toString(step))
                                        : tr("Place corners where clicked"));
        connect(action, &QAction::triggered, this, [this, step = step] { setSnapStep(step); });
    }

    preferencesAction_ = new QAction(themeIcon(QStringLiteral("preferences-system")), tr("&Preferences…"), this);
    preferencesAction_->setObjectName(QStringLiteral("actionPreferences"));
    preferencesAction_->setShortcuts(QKeySequence::Preferences);
    preferencesAction_->setMenuRole(QAction::PreferencesRole);
    preferencesAction_->setStatusTip(tr("Language, units of area, snapping"));
    connect(preferencesAction_, &QAction::triggered, this, [this] {
        PreferencesDialog dialog(preferences_, this);
        dialog.exec();
    });

    fitAction_ = new QAction(themeIcon(QStringLiteral("zoom-fit-best")), tr("&Fit Field"), this);
    fitAction_->setObjectName(QStringLiteral("actionFit"));
    fitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    fitAction_->setStatusTip(tr("Show the whole field (or double-click the field)"));
    connect(fitAction_, &QAction::triggered, fieldView_, &FieldView::fitToField);

    zoomInAction_ = new QAction(themeIcon(QStringLiteral("zoom-in")), tr("Zoom &In"), this);
    zoomInAction_->setObjectName(QStringLiteral("actionZoomIn"));
    zoomInAction_->setShortcuts(QKeySequence::ZoomIn);
    zoomInAction_->setStatusTip(tr("Zoom in on the middle of the view"));
    connect(zoomInAction_, &QAction::triggered, fieldView_, &FieldView::zoomIn);

    zoomOutAction_ = new QAction(themeIcon(QStringLiteral("zoom-out")), tr("Zoom &Out"), this);
    zoomOutAction_->setObjectName(QStringLiteral("actionZoomOut"));
    zoomOutAction_->setShortcuts(QKeySequence::ZoomOut);
    zoomOutAction_->setStatusTip(tr("Zoom out from the middle of the view"));
    connect(zoomOutAction_, &QAction::triggered, fieldView_, &FieldView::zoomOut);

    showPathAction_ = new QAction(tr("Show &Path"), this);
    showPathAction_->setObjectName(QStringLiteral("actionShowPath"));
    showPathAction_->setCheckable(true);
    showPathAction_->setChecked(fieldView_->isPathVisible());
    showPathAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_P));
    showPathAction_->setStatusTip(tr("Draw the planned path and the unworked areas on the field"));
    connect(showPathAction_, &QAction::toggled, fieldView_, &FieldView::setPathVisible);

    passNumbersAction_ = new QAction(tr("Pass &Numbers"), this);
    passNumbersAction_->setObjectName(QStringLiteral("actionPassNumbers"));
    passNumbersAction_->setCheckable(true);
    passNumbersAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_N));
    passNumbersAction_->setStatusTip(tr("Number the working passes in the order they are driven"));
    connect(passNumbersAction_, &QAction::toggled, fieldView_, &FieldView::setPassNumbersVisible);

    cellsAction_ = new QAction(tr("&Cells"), this);
    cellsAction_->setObjectName(QStringLiteral("actionShowCells"));
    cellsAction_->setCheckable(true);
    cellsAction_->setChecked(true);
    cellsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_L));
    cellsAction_->setStatusTip(tr("Outline the convex cells a field that is not convex or holds obstacles is planned on, "
                                  "with their driving order"));
    connect(cellsAction_, &QAction::toggled, fieldView_, &FieldView::setCellsVisible);

    arrowsAction_ = new QAction(tr("Driving &Direction Arrows"), this);
    arrowsAction_->setObjectName(QStringLiteral("actionDirectionArrows"));
    arrowsAction_->setCheckable(true);
    arrowsAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    arrowsAction_->setStatusTip(tr("Mark each pass with the direction it is driven"));
    connect(arrowsAction_, &QAction::toggled, fieldView_, &FieldView::setDirectionArrowsVisible);

    envelopeAction_ = new QAction(tr("Machine &Envelope"), this);
    envelopeAction_->setObjectName(QStringLiteral("actionMachineEnvelope"));
    envelopeAction_->setCheckable(true);
    envelopeAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_E));
    envelopeAction_->setStatusTip(tr("Draw the ground the whole machine, tractor and implement, sweeps along the path"));
    connect(envelopeAction_, &QAction::toggled, fieldView_, &FieldView::setEnvelopeVisible);

    playbackAction_ = new QAction(tr("Play&back Bar"), this);
    playbackAction_->setObjectName(QStringLiteral("actionPlaybackBar"));
    playbackAction_->setCheckable(true);
    playbackAction_->setChecked(true);
    playbackAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B));
    playbackAction_->setStatusTip(tr("Show the bar that drives the tractor along the path"));
    connect(playbackAction_, &QAction::toggled, playbackBar_, &QWidget::setVisible);

    aboutAction_ = new QAction(themeIcon(QStringLiteral("help-about")), tr("&About Furrow"), this);
    aboutAction_->setObjectName(QStringLiteral("actionAbout"));
    aboutAction_->setMenuRole(QAction::AboutRole);
    connect(aboutAction_, &QAction::triggered, this, &MainWindow::about);

    aboutQtAction_ = new QAction(tr("About &Qt"), this);
    aboutQtAction_->setObjectName(QStringLiteral("actionAboutQt"));
    aboutQtAction_->setMenuRole(QAction::AboutQtRole);
    connect(aboutQtAction_, &QAction::triggered, qApp, &QApplication::aboutQt);
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("menuFile"));
    file->addAction(newAction_);
    file->addAction(openAction_);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    recentMenu_->setObjectName(QStringLiteral("menuRecent"));
    QMenu *examples = file->addMenu(tr("Open &Example"));
    examples->setObjectName(QStringLiteral("menuExamples"));
    examples->addAction(openExampleAction_);
    examples->addActions(otherExampleActions_);
    file->addSeparator();
    file->addAction(saveAction_);
    file->addAction(saveAsAction_);
    file->addAction(revertAction_);
    file->addSeparator();
    file->addAction(importFieldAction_);
    exportMenu_ = file->addMenu(themeIcon(QStringLiteral("document-export")), tr("&Export"));
    exportMenu_->setObjectName(QStringLiteral("menuExport"));
    exportMenu_->addAction(exporter_->action(Exporter::Format::ViewPng));
    exportMenu_->addAction(exporter_->action(Exporter::Format::ViewSvg));
    exportMenu_->addAction(chartsPanel_->saveChartAction());
    exportMenu_->addSeparator();
    exportMenu_->addAction(exporter_->action(Exporter::Format::SummaryCsv));
    exportMenu_->addAction(exporter_->action(Exporter::Format::PassesCsv));
    exportMenu_->addAction(exporter_->action(Exporter::Format::CellsCsv));
    exportMenu_->addAction(exporter_->action(Exporter::Format::PathCsv));
    exportMenu_->addSeparator();
    exportMenu_->addAction(exporter_->action(Exporter::Format::PdfReport));
    exportMenu_->addSeparator();
    exportMenu_->addAction(exporter_->action(Exporter::Format::IsoXml));
    exportMenu_->addAction(exporter_->action(Exporter::Format::Kml));
    exportMenu_->addAction(exporter_->action(Exporter::Format::GeoJson));
    exportMenu_->addAction(exporter_->action(Exporter::Format::Shapefile));
    exportMenu_->addAction(exporter_->action(Exporter::Format::GeoPackage));
    file->addAction(exporter_->printAction());
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("menuEdit"));
    edit->addAction(undoAction_);
    edit->addAction(redoAction_);
    edit->addSeparator();
    edit->addAction(drawFieldAction_);
    edit->addAction(fieldView_->obstacleModeAction());
    QMenu *snap = edit->addMenu(tr("&Snap to Grid"));
    snap->setObjectName(QStringLiteral("menuSnap"));
    snap->addActions(snapGroup_->actions());
    edit->addSeparator();
    edit->addAction(preferencesAction_);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    viewMenu_->setObjectName(QStringLiteral("menuView"));
    viewMenu_->addAction(fitAction_);
    viewMenu_->addAction(zoomInAction_);
    viewMenu_->addAction(zoomOutAction_);
    viewMenu_->addSeparator();
    viewMenu_->addAction(showPathAction_);
    viewMenu_->addAction(passNumbersAction_);
    viewMenu_->addAction(cellsAction_);
    viewMenu_->addAction(arrowsAction_);
    viewMenu_->addAction(envelopeAction_);
    viewMenu_->addAction(playbackAction_);
    viewMenu_->addAction(playbackBar_->playAction());
    docksSeparator_ = viewMenu_->addSeparator();
    // The docks' own toggles, named for the menu.
    QAction *statisticsToggle = statisticsDock_->toggleViewAction();
    statisticsToggle->setObjectName(QStringLiteral("actionShowStatistics"));
    statisticsToggle->setText(tr("Plan Fi&gures"));
    statisticsToggle->setStatusTip(tr("Show or hide the plan's figures"));
    for (QDockWidget *dock : std::as_const(docks_))
        viewMenu_->addAction(dock->toggleViewAction());

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("menuHelp"));
    help->addAction(aboutAction_);
    help->addAction(aboutQtAction_);
}

void MainWindow::createToolBar()
{
    fileToolBar_ = addToolBar(tr("Main Toolbar"));
    fileToolBar_->setObjectName(QStringLiteral("mainToolBar"));
    fileToolBar_->addAction(newAction_);
    fileToolBar_->addAction(openAction_);
    fileToolBar_->addAction(saveAction_);
    fileToolBar_->addSeparator();
    fileToolBar_->addAction(undoAction_);
    fileToolBar_->addAction(redoAction_);
    fileToolBar_->addSeparator();
    fileToolBar_->addAction(drawFieldAction_);
    fileToolBar_->addAction(fieldView_->obstacleModeAction());
    fileToolBar_->addSeparator();
    fileToolBar_->addAction(fitAction_);
    fileToolBar_->addAction(zoomInAction_);
    fileToolBar_->addAction(zoomOutAction_);
    QAction *toggle = fileToolBar_->toggleViewAction();
    toggle->setObjectName(QStringLiteral("actionShowToolBar"));
    toggle->setText(tr("&Toolbar"));
    viewMenu_->insertAction(docksSeparator_, toggle);
}

void MainWindow::createStatusBar()
{
    cursorLabel_ = new QLabel(this);
    cursorLabel_->setObjectName(QStringLiteral("cursorPosition"));
    // Wide enough for "x −12 345.678 m, y −12 345.678 m" so the bar does not jump.
    cursorLabel_->setMinimumWidth(cursorLabel_->fontMetrics().horizontalAdvance(
        tr("x %1 m, y %2 m").arg(QStringLiteral("-00000.000"), QStringLiteral("-00000.000"))));
    // When a fixed headland (or band) is too narrow for the turns, or for the whole machine on
    // a hard boundary, the planner says the least that does: one click applies it (one undo
    // step).
    leastHeadlandButton_ = new QPushButton(this);
    leastHeadlandButton_->setObjectName(QStringLiteral("leastHeadlandButton"));
    leastHeadlandButton_->setVisible(false);
    connect(leastHeadlandButton_, &QPushButton::clicked, this, [this] {
        PlanSettings settings = document_->settings();
        if (leastIsBand_) {
            settings.bandWidth = leastHeadland_;
            document_->editSettings(settings, tr("Use the least band that holds the machine"));
        } else {
            settings.headlandWidth = leastHeadland_;
            document_->editSettings(settings, tr("Use the least headland that fits"));
        }
    });
    statusBar()->addPermanentWidget(leastHeadlandButton_);

    fieldProblemLabel_ = new QLabel(this);
    fieldProblemLabel_->setObjectName(QStringLiteral("fieldProblem"));
    fieldProblemLabel_->setStyleSheet(QStringLiteral("color: #b00020;"));
    fieldProblemLabel_->setVisible(false);
    // Permanent: temporary messages ("Planning…") must not hide it.
    statusBar()->addPermanentWidget(fieldProblemLabel_, 1);
    statusBar()->addPermanentWidget(cursorLabel_);
}

QDockWidget *MainWindow::addDock(QWidget *widget, const QString &title, const QString &objectName,
                                 Qt::DockWidgetArea area)
{
    auto *dock = new QDockWidget(title, this);
    dock->setObjectName(objectName);
    dock->setWidget(widget);
    addDockWidget(area, dock);
    QAction *toggle = dock->toggleViewAction();
    toggle->setObjectName(QStringLiteral("actionShow") + objectName.left(1).toUpper() + objectName.mid(1));
    toggle->setStatusTip(tr("Show or hide the dock “%1”").arg(title));
    docks_ << dock;
    return dock;
}

void MainWindow::createDocks()
{
    setupPanel_ = new SetupPanel(document_, this);
    setupPanel_->setObjectName(QStringLiteral("setupPanel"));
    setupDock_ = addDock(setupPanel_, tr("Setup"), QStringLiteral("setupDock"), Qt::LeftDockWidgetArea);

    cornerTable_ = new CornerTable(document_, this);
    cornerTable_->setObjectName(QStringLiteral("cornerTable"));
    cornerDock_ = addDock(cornerTable_, tr("Corners"), QStringLiteral("cornerDock"), Qt::LeftDockWidgetArea);
    tabifyDockWidget(setupDock_, cornerDock_);
    setupDock_->raise();
    // A row selects the corner in the view, a corner its row.
    connect(cornerTable_, &CornerTable::currentCornerChanged, fieldView_, &FieldView::selectCorner);
    connect(fieldView_, &FieldView::selectedCornerChanged, cornerTable_, &CornerTable::setCurrentCorner);
    connect(cornerTable_, &CornerTable::currentObstacleCornerChanged, fieldView_, &FieldView::selectObstacleCorner);
    connect(fieldView_, &FieldView::selectedObstacleCornerChanged, cornerTable_, &CornerTable::setCurrentObstacleCorner);

    chartsPanel_ = new ChartsPanel(document_, this);
    chartsPanel_->setObjectName(QStringLiteral("chartsPanel"));
    chartsDock_ = addDock(chartsPanel_, tr("Charts"), QStringLiteral("chartsDock"), Qt::BottomDockWidgetArea);

    scenarioPanel_ = new ScenarioPanel(document_, this);
    scenarioPanel_->setObjectName(QStringLiteral("scenarioPanel"));
    scenarioDock_ = addDock(scenarioPanel_, tr("Scenarios"), QStringLiteral("scenarioDock"), Qt::BottomDockWidgetArea);
    tabifyDockWidget(chartsDock_, scenarioDock_);
    chartsDock_->raise();

    statisticsPanel_->setObjectName(QStringLiteral("statisticsPanel"));
    statisticsDock_ = addDock(statisticsPanel_, tr("Plan Figures"), QStringLiteral("statisticsDock"),
                              Qt::RightDockWidgetArea);

    undoView_->setObjectName(QStringLiteral("undoView"));
    undoView_->setEmptyLabel(tr("<opened>"));
    undoView_->setAccessibleName(tr("Edit history"));
    undoDock_ = addDock(undoView_, tr("History"), QStringLiteral("undoDock"), Qt::RightDockWidgetArea);
    tabifyDockWidget(statisticsDock_, undoDock_);
    statisticsDock_->raise();
}

void MainWindow::readSettings()
{
    QSettings settings;
    const QByteArray geometry = settings.value(kGeometryKey).toByteArray();
    if (geometry.isEmpty() || !restoreGeometry(geometry)) {
        const QRect available = screen() ? screen()->availableGeometry() : QRect(0, 0, 1280, 800);
        resize((QSizeF(available.size()) * kInitialScreenShare).toSize());
        move(available.center() - rect().center());
    }
    if (!restoreState(settings.value(kStateKey).toByteArray(), kStateVersion)) {
        // Once the window has its size (the docks share what is there then): the setup as
        // wide as its widest row needs in the language shown.
        QTimer::singleShot(0, this, [this] {
            const int setupWidth = std::max(kSetupDockWidth, setupPanel_->fittingWidth());
            resizeDocks({setupDock_, statisticsDock_}, {setupWidth, kStatisticsDockWidth}, Qt::Horizontal);
            resizeDocks({chartsDock_}, {int(height() * kChartsDockShare)}, Qt::Vertical);
        });
    }
    showPathAction_->setChecked(settings.value(kShowPathKey, true).toBool());
    passNumbersAction_->setChecked(settings.value(kPassNumbersKey, false).toBool());
    cellsAction_->setChecked(settings.value(kCellsKey, true).toBool());
    arrowsAction_->setChecked(settings.value(kArrowsKey, false).toBool());
    envelopeAction_->setChecked(settings.value(kEnvelopeKey, false).toBool());
    playbackAction_->setChecked(settings.value(kPlaybackKey, true).toBool());
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState(kStateVersion));
    settings.setValue(kShowPathKey, showPathAction_->isChecked());
    settings.setValue(kPassNumbersKey, passNumbersAction_->isChecked());
    settings.setValue(kCellsKey, cellsAction_->isChecked());
    settings.setValue(kArrowsKey, arrowsAction_->isChecked());
    settings.setValue(kEnvelopeKey, envelopeAction_->isChecked());
    settings.setValue(kPlaybackKey, playbackAction_->isChecked());
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    recovery_->remove(); // a normal close: nothing to recover next time
    event->accept();
}

bool MainWindow::offerRecovery()
{
    const std::optional<RecoveryFile::Found> found = RecoveryFile::findLeftOver();
    if (!found)
        return false;
    const QString name = !found->project.name.empty() ? QString::fromStdString(found->project.name)
        : !found->projectFile.isEmpty()               ? QFileInfo(found->projectFile).fileName()
                                                      : tr("Untitled");
    QMessageBox box(QMessageBox::Warning, tr("Restore Unsaved Changes"),
                    tr("Furrow did not close properly. “%1” had changes that were not saved (last kept %2).")
                        .arg(name, QLocale().toString(found->written, QLocale::ShortFormat)),
                    QMessageBox::NoButton, this);
    box.setObjectName(QStringLiteral("recoveryBox"));
    box.setInformativeText(tr("Restore them? Otherwise they are deleted."));
    QPushButton *restore = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
    box.addButton(QMessageBox::Discard);
    box.setDefaultButton(restore);
    box.exec();
    if (box.clickedButton() != restore) {
        RecoveryFile::discard(*found);
        return false;
    }
    document_->setProject(found->project, found->projectFile);
    // Unsaved against its file, and no undo step leads back to a saved state.
    document_->undoStack()->resetClean();
    RecoveryFile::discard(*found);
    recovery_->update(); // now kept as this process's copy
    statusBar()->showMessage(tr("Restored the unsaved changes of “%1”.").arg(name), kStatusMessageTimeout);
    return true;
}

bool MainWindow::maybeSave()
{
    if (!document_->isModified())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved Changes"),
                    tr("“%1” has changes that are not saved.").arg(document_->displayName()),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    box.setInformativeText(tr("Save them before going on?"));
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    switch (box.exec()) {
    case QMessageBox::Save:
        return save();
    case QMessageBox::Discard:
        return true;
    default:
        return false;
    }
}

void MainWindow::chooseAndOpen()
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString directory = settings.value(kLastDirectoryKey, QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project or Field"), directory, openFilter());
    if (path.isEmpty())
        return;
    settings.setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
    openFile(path);
}

bool MainWindow::openFile(const QString &path)
{
    Loaded<Project> loaded = furrow::openFile(QFile::encodeName(path).toStdString(), kFieldFileChoice);
    if (holdsSeveralPartfields(loaded.problems)) {
        // The partfield chosen as Import Field offers it; core makes the project of it.
        FieldImportDialog dialog(path, this);
        if (dialog.exec() != QDialog::Accepted || !dialog.field())
            return false;
        FieldFileChoice chosen = kFieldFileChoice;
        chosen.partfieldIndex = dialog.partfieldChoice().index;
        chosen.holesAsObstacles = dialog.partfieldChoice().obstacles;
        loaded = furrow::openFile(QFile::encodeName(path).toStdString(), chosen);
    } else if (!loaded.ok() && holdsSeveralPolygons(loaded.problems)) {
        // The part or feature chosen as Import Field offers it, with its tolerances, becomes
        // a new project as a field file opens.
        FieldImportDialog dialog(path, this);
        if (dialog.exec() != QDialog::Accepted || !dialog.field())
            return false;
        loaded = Loaded<Project> {projectOfField(*dialog.field()), dialog.problems()};
    }
    if (!loaded.ok()) {
        showProblems(path, loaded.problems, false);
        return false;
    }
    // Only a project file is the project's file: a field opened from CSV or GeoJSON is a new
    // project, and Save asks where (it never writes a project over the field's file).
    const bool isProject = QFileInfo(path).suffix().compare(QLatin1String(kProjectSuffix), Qt::CaseInsensitive) == 0;
    document_->setProject(*loaded.value, isProject ? QFileInfo(path).absoluteFilePath() : QString());
    addRecentFile(path);
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), kStatusMessageTimeout);
    if (const Problems shown = worthShowing(loaded.problems); !shown.empty())
        showProblems(path, shown, true);
    return true;
}

void MainWindow::newProject()
{
    Project project;
    project.machine = document_->machine();
    project.settings = document_->settings();
    project.settings.startNode = 1;
    document_->setProject(std::move(project), QString());
    fieldView_->startDrawing(); // says how in the status bar
}

bool MainWindow::save()
{
    if (document_->fileName().isEmpty()) {
        chooseAndSaveAs();
        return !document_->isModified() && !document_->fileName().isEmpty();
    }
    return saveAs(document_->fileName());
}

bool MainWindow::saveAs(const QString &requested)
{
    QString path = requested;
    if (QFileInfo(path).suffix().isEmpty())
        path += QLatin1Char('.') + QLatin1String(kProjectSuffix);
    const Problems problems = saveProject(document_->project(), QFile::encodeName(path).toStdString());
    if (hasErrors(problems)) {
        showSaveProblems(path, problems);
        return false;
    }
    document_->setFileName(QFileInfo(path).absoluteFilePath());
    document_->markSaved();
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), kStatusMessageTimeout);
    return true;
}

void MainWindow::chooseAndSaveAs()
{
    QSettings settings;
    QString suggested = document_->fileName();
    if (suggested.isEmpty())
        suggested = QDir(settings.value(kLastDirectoryKey, QDir::homePath()).toString())
                        .filePath(document_->displayName() + QLatin1Char('.') + QLatin1String(kProjectSuffix));
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save Project"), suggested, tr("Furrow projects (*.furrow)"));
    if (path.isEmpty())
        return;
    settings.setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
    saveAs(path);
}

bool MainWindow::revert()
{
    const QString path = document_->fileName();
    if (path.isEmpty())
        return false;
    const Loaded<Project> loaded = loadProject(QFile::encodeName(path).toStdString());
    if (!loaded.ok()) {
        showProblems(path, loaded.problems, false);
        return false;
    }
    document_->setProject(*loaded.value, path);
    statusBar()->showMessage(tr("Reverted to %1").arg(QDir::toNativeSeparators(path)), kStatusMessageTimeout);
    return true;
}

void MainWindow::chooseAndImportField()
{
    QSettings settings;
    const QString directory = settings.value(kLastDirectoryKey, QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Field"), directory,
                                                      fieldFilter() + tr(";;All files (*)"));
    if (path.isEmpty())
        return;
    settings.setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
    importField(path);
}

bool MainWindow::importField(const QString &path)
{
    const QString undoText = tr("Import field “%1”").arg(QFileInfo(path).fileName());
    // A GIS file may hold many polygons, and a recorded boundary needs its tolerances: the
    // user chooses and sees what the import makes of it before it replaces the field.
    const auto chooseInDialog = [&] {
        FieldImportDialog dialog(path, this);
        if (dialog.exec() != QDialog::Accepted || !dialog.field())
            return false;
        document_->editField(*dialog.field(), undoText);
        fieldView_->fitToField();
        if (const Problems shown = worthShowing(dialog.problems()); !shown.empty())
            showProblems(path, shown, true);
        return true;
    };
    if (isGisExtension(fileExtension(QFile::encodeName(path).toStdString())))
        return chooseInDialog();
    const Loaded<Field> loaded = loadField(QFile::encodeName(path).toStdString(), kFieldFileChoice);
    // A GeoJSON multipolygon: each part is a field of its own, chosen in the same dialog
    // (GDAL reads GeoJSON too).
    const bool severalParts = std::any_of(loaded.problems.begin(), loaded.problems.end(), [](const Problem &p) {
        return p.code == ProblemCode::GeoJsonMultiPolygon;
    });
    // An ISOXML file of several partfields: the user chooses one there too.
    if ((!loaded.ok() && severalParts) || holdsSeveralPartfields(loaded.problems))
        return chooseInDialog();
    if (!loaded.ok()) {
        showProblems(path, loaded.problems, false);
        return false;
    }
    document_->editField(*loaded.value, undoText);
    fieldView_->fitToField();
    if (const Problems shown = worthShowing(loaded.problems); !shown.empty())
        showProblems(path, shown, true);
    return true;
}

QStringList MainWindow::recentFiles() const { return QSettings().value(kRecentFilesKey).toStringList(); }

void MainWindow::addRecentFile(const QString &path)
{
    QStringList files = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaximumRecentFiles)
        files.removeLast();
    QSettings().setValue(kRecentFilesKey, files);
    updateRecentMenu();
}

void MainWindow::openRecent(const QString &path)
{
    if (maybeSave())
        openFile(path);
}

void MainWindow::updateRecentMenu()
{
    if (!recentMenu_)
        return;
    recentMenu_->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        const QString &path = files[i];
        // &1 … &8: the number is the keyboard accelerator.
        QAction *action = recentMenu_->addAction(
            tr("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName().replace(QLatin1Char('&'), QLatin1String("&&"))));
        action->setObjectName(QStringLiteral("actionRecent%1").arg(i + 1));
        action->setStatusTip(QDir::toNativeSeparators(path));
        action->setData(path);
        connect(action, &QAction::triggered, this, [this, path] { openRecent(path); });
    }
    if (!files.isEmpty())
        recentMenu_->addSeparator();
    recentMenu_->addAction(clearRecentAction_);
    clearRecentAction_->setEnabled(!files.isEmpty());
    recentMenu_->setEnabled(true);
}

void MainWindow::setSnapStep(double metres)
{
    Preferences preferences = preferences_->preferences();
    preferences.snapStep = metres;
    preferences_->setPreferences(preferences); // applyPreferences() follows
}

void MainWindow::applyPreferences(const Preferences &preferences)
{
    fieldView_->setSnapStep(preferences.snapStep);
    for (QAction *action : snapGroup_->actions())
        action->setChecked(std::abs(action->data().toDouble() - preferences.snapStep) < 1e-9);
    fieldView_->update(); // areas in the new unit
}

void MainWindow::updateFileActions()
{
    revertAction_->setEnabled(!document_->fileName().isEmpty() && document_->isModified());
}

void MainWindow::openExample() { openExample(exampleResourcePath()); }

void MainWindow::openExample(const QString &resourcePath)
{
    QFile file(resourcePath);
    if (file.open(QIODevice::ReadOnly)) {
        const QByteArray text = file.readAll();
        const Loaded<Project> loaded =
            projectFromJson(std::string_view(text.constData(), std::size_t(text.size())),
                            QFileInfo(resourcePath).fileName().toStdString());
        if (loaded.ok() && !hasErrors(loaded.problems)) {
            document_->setProject(*loaded.value, QString());
            return;
        }
        for (const Problem &problem : loaded.problems)
            qWarning("bundled example: %s", qPrintable(ProblemText::line(problem)));
    }
    document_->setProject(builtInExample(), QString());
}

void MainWindow::showSaveProblems(const QString &path, const Problems &problems, bool report)
{
    QStringList lines;
    for (const Problem &problem : problems)
        lines << ProblemText::message(problem);
    const QString where = QDir::toNativeSeparators(path);
    const QString headline = report ? tr("The report could not be written to “%1”:").arg(where)
                                    : tr("The project could not be saved to “%1”:").arg(where);
    auto *box = new QMessageBox(QMessageBox::Critical, report ? tr("Cannot Export") : tr("Cannot Save"),
                                headline + QLatin1String("\n\n") + lines.join(QLatin1Char('\n')) + QLatin1String("\n\n")
                                    + tr("Nothing was lost: the project is still open, and the file as it was before."),
                                QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("saveProblemBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    box->setTextFormat(Qt::PlainText);
    box->open();
}

void MainWindow::showProblems(const QString &path, const Problems &problems, bool opened)
{
    const QString name = QFileInfo(path).fileName();
    QStringList listed;
    QStringList details;
    for (const Problem &problem : problems) {
        // The box names the file once; each line then says where in it.
        Problem shown = problem;
        if (QString::fromStdString(shown.file) == path || QFileInfo(QString::fromStdString(shown.file)).fileName() == name)
            shown.file = name.toStdString();
        details << ProblemText::line(problem);
        if (listed.size() < kProblemsListed) {
            const QString where = ProblemText::location(shown);
            const QString message = ProblemText::message(problem);
            listed << (where.isEmpty() ? message : tr("%1: %2").arg(where, message));
        }
    }
    if (problems.size() > std::size_t(kProblemsListed))
        listed << tr("… and %n more (see the details).", nullptr, int(problems.size()) - kProblemsListed);

    auto *box = new QMessageBox(this);
    box->setObjectName(QStringLiteral("problemMessageBox"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    box->setTextFormat(Qt::PlainText);
    if (opened) {
        box->setIcon(QMessageBox::Warning);
        box->setWindowTitle(tr("Opened with Warnings"));
        box->setText(tr("“%1” was opened, but:").arg(name) + QLatin1String("\n\n") + listed.join(QLatin1Char('\n')));
    } else {
        box->setIcon(QMessageBox::Critical);
        box->setWindowTitle(tr("Cannot Open File"));
        const QString headline = problems.empty() ? tr("“%1” cannot be opened.").arg(name)
                                                  : tr("“%1” cannot be opened:").arg(name);
        QString text = headline + QLatin1String("\n\n") + listed.join(QLatin1Char('\n'));
        // Said only when there is a project to keep (not when furrow starts on a bad file).
        if (!document_->field().boundary.empty())
            text += QLatin1String("\n\n") + tr("The current project was kept.");
        box->setText(text);
    }
    if (!details.isEmpty())
        box->setDetailedText(details.join(QLatin1Char('\n')));
    box->setStandardButtons(QMessageBox::Ok);
    box->open();
}

void MainWindow::about()
{
    // Bibliographic entries stay in their own language; the sentences around them are translated.
    const QString shieh = QStringLiteral(
        "Jyh-Cherng Shieh (謝志誠), National Taiwan University (1993). <i>Development of Automatically "
        "Planning Tillage Path System for Tractor Mounted with Implement Worked on Farm</i> "
        "(曳引機攜帶作業機進行整地作業路徑自動規劃系統之研製).");
    const QString trendafilov = QStringLiteral(
        "Krasimir Trendafilov (2018). <i>Analysis of the width of the headland, the length of turns and time "
        "of their carrying out by trailed symmetrical agricultural units</i>. Rastenievadni nauki 55(4), 62–70.");
    const QString text =
        tr("<h3>Furrow %1</h3>"
           "<p>Tillage path planning for tractors: headlands, passes and turns.</p>"
           "<p>Furrow builds on two papers:</p><ul><li>%2</li><li>%3</li></ul>"
           "<p>Furrow is free software: you can redistribute it and/or modify it under the terms of the "
           "GNU General Public License as published by the Free Software Foundation, either version 3 of "
           "the License, or (at your option) any later version (GPL-3.0-or-later). It comes with "
           "ABSOLUTELY NO WARRANTY.</p>")
            .arg(QStringLiteral(FURROW_VERSION), shieh, trendafilov);
    QMessageBox::about(this, tr("About Furrow"), text);
}

void MainWindow::showPlanStatus()
{
    // The dock says what and why; the status bar only says that something happened.
    if (document_->isPlanning())
        statusBar()->showMessage(tr("Planning…"));
    else if (!document_->planProblems().empty())
        statusBar()->showMessage(tr("This project cannot be planned; the plan's figures say why."),
                                 kStatusMessageTimeout);
    else
        statusBar()->clearMessage();
}

void MainWindow::offerLeastHeadland()
{
    leastHeadland_ = 0.0;
    leastIsBand_ = false;
    bool keepsMachineInside = false;
    const PlanSettings &settings = document_->settings();
    if (!document_->isPlanning())
        for (const Problem &problem : document_->planProblems()) {
            if ((problem.code == ProblemCode::PlanTurnDoesNotFit || problem.code == ProblemCode::PlanHeadlandTooWide)
                && settings.headlandWidth && problem.values.size() > kLeastHeadlandValue) {
                leastHeadland_ = problem.values[kLeastHeadlandValue];
                break;
            }
            // A hard boundary: the least headland or band with which the machine stays inside.
            if (problem.code == ProblemCode::PlanMachineLeavesField && problem.values.size() > kLeastWidthInsideValue) {
                const bool band = problem.subject == "band_width_m";
                if (band ? !settings.bandWidth : !settings.headlandWidth)
                    continue;
                leastHeadland_ = problem.values[kLeastWidthInsideValue];
                leastIsBand_ = band;
                keepsMachineInside = true;
                break;
            }
        }
    leastHeadlandButton_->setVisible(leastHeadland_ > 0.0);
    if (leastHeadland_ > 0.0) {
        const QString width = QLocale().toString(leastHeadland_, 'g', 4);
        const QString text = leastIsBand_ ? tr("Use a %1 m band").arg(width) : tr("Use a %1 m headland").arg(width);
        leastHeadlandButton_->setText(text);
        leastHeadlandButton_->setAccessibleName(text);
        leastHeadlandButton_->setStatusTip(
            keepsMachineInside ? tr("The least width with which the whole machine stays inside the boundary, as the planner found it")
                               : tr("The least headland in which every turn fits, as the planner found it"));
    }
}

void MainWindow::updateTitle()
{
    // The file's name once there is a file; before that what the project is called.
    const QString fileName = document_->fileName();
    setWindowTitle(tr("%1[*] — Furrow").arg(fileName.isEmpty() ? document_->displayName()
                                                                 : QFileInfo(fileName).fileName()));
}

void MainWindow::showCursorPosition(QPointF metres)
{
    // As many decimals as one pixel resolves, from metres down to millimetres.
    const int decimals = std::clamp(int(std::ceil(std::log10(fieldView_->viewTransform().scale()))), 0, 3);
    const QLocale locale;
    cursorLabel_->setText(
        tr("x %1 m, y %2 m").arg(locale.toString(metres.x(), 'f', decimals), locale.toString(metres.y(), 'f', decimals)));
}

} // namespace furrow
