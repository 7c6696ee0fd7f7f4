// SPDX-License-Identifier: GPL-3.0-or-later
#include "workbench/main_window.h"

#include "io/field_import.h"
#include "io/project_file.h"
#include "model/presets.h"
#include "text/problem_text.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QAction>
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
#include <QScreen>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// A message box lists this many problems; the rest are in its details.
constexpr int kProblemsListed = 8;
// The first window covers this share of the screen.
constexpr double kInitialScreenShare = 0.7;
constexpr int kStatusMessageTimeout = 5000; // [ms]
constexpr int kStatisticsDockWidth = 400;   // [px] first width, room for a label and its figure

const char *const kGeometryKey = "mainWindow/geometry";
const char *const kStateKey = "mainWindow/state";
const char *const kLastDirectoryKey = "files/lastDirectory";
const char *const kShowPathKey = "view/showPath";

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
    : QMainWindow(parent), document_(new ProjectDocument(this)), fieldView_(new FieldView(document_, this)),
      statisticsPanel_(new StatisticsPanel(document_, this))
{
    setObjectName(QStringLiteral("mainWindow"));
    fieldView_->setObjectName(QStringLiteral("fieldView"));
    fieldView_->setStatusTip(tr("Wheel: zoom around the cursor · drag: pan · double-click: whole field"));
    setCentralWidget(fieldView_);
    createDocks();
    createActions();
    createMenus();
    createStatusBar();
    connect(document_, &ProjectDocument::nameChanged, this, &MainWindow::updateTitle);
    connect(document_, &ProjectDocument::modifiedChanged, this, &QWidget::setWindowModified);
    connect(fieldView_, &FieldView::cursorMoved, this, &MainWindow::showCursorPosition);
    connect(fieldView_, &FieldView::cursorLeft, cursorLabel_, &QLabel::clear);
    connect(document_, &ProjectDocument::planStarted, this, &MainWindow::showPlanStatus);
    connect(document_, &ProjectDocument::planReady, this, &MainWindow::showPlanStatus);
    connect(document_, &ProjectDocument::planFailed, this, &MainWindow::showPlanStatus);
    updateTitle();
    readSettings();
}

MainWindow::~MainWindow() = default;

QString MainWindow::exampleResourcePath() { return QStringLiteral(":/examples/shieh1993-hexagon.furrow"); }

QString MainWindow::openFilter()
{
    return tr("Projects and fields (*.furrow *.csv *.geojson *.json);;Furrow projects (*.furrow);;"
              "Fields (*.csv *.geojson *.json);;All files (*)");
}

void MainWindow::createActions()
{
    openAction_ = new QAction(themeIcon(QStringLiteral("document-open")), tr("&Open…"), this);
    openAction_->setObjectName(QStringLiteral("actionOpen"));
    openAction_->setShortcuts(QKeySequence::Open);
    openAction_->setStatusTip(tr("Open a project (.furrow) or a field (.csv, .geojson)"));
    connect(openAction_, &QAction::triggered, this, &MainWindow::chooseAndOpen);

    openExampleAction_ = new QAction(tr("Open &Example"), this);
    openExampleAction_->setObjectName(QStringLiteral("actionOpenExample"));
    openExampleAction_->setStatusTip(tr("Open the hexagonal field of Shieh (1993), Table 1"));
    connect(openExampleAction_, &QAction::triggered, this, &MainWindow::openExample);

    quitAction_ = new QAction(themeIcon(QStringLiteral("application-exit")), tr("&Quit"), this);
    quitAction_->setObjectName(QStringLiteral("actionQuit"));
    quitAction_->setShortcuts(QKeySequence::Quit);
    quitAction_->setMenuRole(QAction::QuitRole);
    quitAction_->setStatusTip(tr("Quit Furrow"));
    connect(quitAction_, &QAction::triggered, this, &QWidget::close);

    fitAction_ = new QAction(themeIcon(QStringLiteral("zoom-fit-best")), tr("&Fit Field"), this);
    fitAction_->setObjectName(QStringLiteral("actionFit"));
    fitAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    fitAction_->setStatusTip(tr("Show the whole field (or double-click the field)"));
    connect(fitAction_, &QAction::triggered, fieldView_, &FieldView::fitToField);

    zoomInAction_ = new QAction(themeIcon(QStringLiteral("zoom-in")), tr("Zoom &In"), this);
    zoomInAction_->setObjectName(QStringLiteral("actionZoomIn"));
    zoomInAction_->setShortcuts(QKeySequence::ZoomIn);
    connect(zoomInAction_, &QAction::triggered, fieldView_, &FieldView::zoomIn);

    zoomOutAction_ = new QAction(themeIcon(QStringLiteral("zoom-out")), tr("Zoom &Out"), this);
    zoomOutAction_->setObjectName(QStringLiteral("actionZoomOut"));
    zoomOutAction_->setShortcuts(QKeySequence::ZoomOut);
    connect(zoomOutAction_, &QAction::triggered, fieldView_, &FieldView::zoomOut);

    showPathAction_ = new QAction(tr("Show &Path"), this);
    showPathAction_->setObjectName(QStringLiteral("actionShowPath"));
    showPathAction_->setCheckable(true);
    showPathAction_->setChecked(fieldView_->isPathVisible());
    showPathAction_->setStatusTip(tr("Draw the planned path and the unworked areas on the field"));
    connect(showPathAction_, &QAction::toggled, fieldView_, &FieldView::setPathVisible);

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
    file->addAction(openAction_);
    file->addAction(openExampleAction_);
    file->addSeparator();
    file->addAction(quitAction_);

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("menuView"));
    view->addAction(fitAction_);
    view->addAction(zoomInAction_);
    view->addAction(zoomOutAction_);
    view->addSeparator();
    view->addAction(showPathAction_);
    QAction *statisticsToggle = statisticsDock_->toggleViewAction();
    statisticsToggle->setObjectName(QStringLiteral("actionShowStatistics"));
    statisticsToggle->setText(tr("Plan &Figures"));
    statisticsToggle->setStatusTip(tr("Show or hide the plan's figures"));
    view->addAction(statisticsToggle);

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("menuHelp"));
    help->addAction(aboutAction_);
    help->addAction(aboutQtAction_);
}

void MainWindow::createStatusBar()
{
    cursorLabel_ = new QLabel(this);
    cursorLabel_->setObjectName(QStringLiteral("cursorPosition"));
    // Wide enough for "x −12 345.678 m, y −12 345.678 m" so the bar does not jump.
    cursorLabel_->setMinimumWidth(cursorLabel_->fontMetrics().horizontalAdvance(
        tr("x %1 m, y %2 m").arg(QStringLiteral("-00000.000"), QStringLiteral("-00000.000"))));
    statusBar()->addPermanentWidget(cursorLabel_);
}

void MainWindow::createDocks()
{
    statisticsPanel_->setObjectName(QStringLiteral("statisticsPanel"));
    statisticsDock_ = new QDockWidget(tr("Plan Figures"), this);
    statisticsDock_->setObjectName(QStringLiteral("statisticsDock"));
    statisticsDock_->setWidget(statisticsPanel_);
    addDockWidget(Qt::RightDockWidgetArea, statisticsDock_);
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
    if (!restoreState(settings.value(kStateKey).toByteArray()))
        resizeDocks({statisticsDock_}, {kStatisticsDockWidth}, Qt::Horizontal);
    showPathAction_->setChecked(settings.value(kShowPathKey, true).toBool());
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState());
    settings.setValue(kShowPathKey, showPathAction_->isChecked());
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    writeSettings();
    event->accept();
}

void MainWindow::chooseAndOpen()
{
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
    const Loaded<Project> loaded = furrow::openFile(QFile::encodeName(path).toStdString());
    if (!loaded.ok()) {
        showProblems(path, loaded.problems, false);
        return false;
    }
    document_->setProject(*loaded.value, QFileInfo(path).absoluteFilePath());
    statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), kStatusMessageTimeout);
    if (!loaded.problems.empty())
        showProblems(path, loaded.problems, true);
    return true;
}

void MainWindow::openExample()
{
    QFile file(exampleResourcePath());
    if (file.open(QIODevice::ReadOnly)) {
        const QByteArray text = file.readAll();
        const Loaded<Project> loaded =
            projectFromJson(std::string_view(text.constData(), std::size_t(text.size())),
                            QFileInfo(exampleResourcePath()).fileName().toStdString());
        if (loaded.ok() && !hasErrors(loaded.problems)) {
            document_->setProject(*loaded.value, QString());
            return;
        }
        for (const Problem &problem : loaded.problems)
            qWarning("bundled example: %s", qPrintable(ProblemText::line(problem)));
    }
    document_->setProject(builtInExample(), QString());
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

void MainWindow::updateTitle()
{
    setWindowTitle(tr("%1[*] — Furrow").arg(document_->displayName()));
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
