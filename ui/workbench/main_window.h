// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <QMainWindow>
#include <QPointF>

class QAction;
class QDockWidget;
class QLabel;

namespace furrow {

class FieldView;
class ProjectDocument;
class StatisticsPanel;

/// The desktop application's window: menus, the field view with the plan, the plan's
/// figures in a dock, and the status bar. Wiring
/// only; the project lives in the ProjectDocument and every computation in core/.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    ProjectDocument *document() const { return document_; }
    FieldView *fieldView() const { return fieldView_; }
    StatisticsPanel *statisticsPanel() const { return statisticsPanel_; }

    /// Opens a project (.furrow) or a field (.csv, .geojson). When the file cannot be
    /// opened, a message box says why and the current project stays. Warnings are shown
    /// too, but the file is opened. Returns whether the project was replaced.
    bool openFile(const QString &path);
    /// The bundled example project: the hexagon of Shieh (1993), Table 1.
    void openExample();

    /// Where the example is bundled (a Qt resource).
    static QString exampleResourcePath();
    /// The file dialog's filter for everything openFile() reads.
    static QString openFilter();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createStatusBar();
    void createDocks();
    void readSettings();
    void writeSettings() const;

    void chooseAndOpen();
    void about();
    void updateTitle();
    void showCursorPosition(QPointF metres);
    void showProblems(const QString &path, const Problems &problems, bool opened);
    void showPlanStatus();

    ProjectDocument *document_;
    FieldView *fieldView_;
    StatisticsPanel *statisticsPanel_;
    QDockWidget *statisticsDock_ {nullptr};
    QLabel *cursorLabel_ {nullptr};

    QAction *openAction_ {nullptr};
    QAction *openExampleAction_ {nullptr};
    QAction *quitAction_ {nullptr};
    QAction *fitAction_ {nullptr};
    QAction *zoomInAction_ {nullptr};
    QAction *zoomOutAction_ {nullptr};
    QAction *showPathAction_ {nullptr};
    QAction *aboutAction_ {nullptr};
    QAction *aboutQtAction_ {nullptr};
};

} // namespace furrow
