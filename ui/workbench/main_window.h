// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <QMainWindow>
#include <QPointF>
#include <QStringList>

class QAction;
class QActionGroup;
class QDockWidget;
class QLabel;
class QMenu;
class QPushButton;
class QToolBar;
class QUndoView;

namespace furrow {

class ChartsPanel;
class CornerTable;
class Exporter;
class FieldView;
class PlaybackBar;
class ScenarioPanel;
class SetupPanel;
class PreferencesStore;
class ProjectDocument;
class RecoveryFile;
struct Preferences;
class StatisticsPanel;

/// The desktop application's window: menus, toolbar, the field view with the plan, the
/// workbench's docks (setup, corners, figures, charts, scenarios, undo history) and the
/// status bar. Wiring only; the project lives in the ProjectDocument and every computation
/// in core/.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// How many files File > Open Recent lists.
    static constexpr int kMaximumRecentFiles = 8;

    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    ProjectDocument *document() const { return document_; }
    FieldView *fieldView() const { return fieldView_; }
    StatisticsPanel *statisticsPanel() const { return statisticsPanel_; }
    SetupPanel *setupPanel() const { return setupPanel_; }
    ChartsPanel *chartsPanel() const { return chartsPanel_; }
    CornerTable *cornerTable() const { return cornerTable_; }
    ScenarioPanel *scenarioPanel() const { return scenarioPanel_; }
    PlaybackBar *playbackBar() const { return playbackBar_; }
    /// File ▸ Export: the view, the reports and the exchange formats.
    Exporter *exporter() const { return exporter_; }
    /// Corners are placed on a grid of this step (0: off); kept in the preferences.
    void setSnapStep(double metres);
    PreferencesStore *preferences() const { return preferences_; }

    /// Opens a project (.furrow) or a field (.csv, .geojson). When the file cannot be
    /// opened, a message box says why and the current project stays. Warnings are shown
    /// too, but the file is opened. Returns whether the project was replaced. Does not ask
    /// about unsaved changes (see openFileAsking()).
    bool openFile(const QString &path);
    /// The bundled example project: the hexagon of Shieh (1993), Table 1.
    void openExample();
    /// A bundled example project by its resource path (one of exampleResourcePaths()); the
    /// hexagon, or the project core builds, if it cannot be read.
    void openExample(const QString &resourcePath);
    /// A new project: the current machine and settings, an empty field, the view drawing.
    void newProject();
    /// Saves to the project's file, or asks for one (Save As) when it has none. Returns
    /// whether the project was saved; on failure a message box says why and nothing is lost.
    bool save();
    /// Saves to `path` (a .furrow file; the suffix is added when missing).
    bool saveAs(const QString &path);
    /// Reads the project's file again, dropping the unsaved changes.
    bool revert();

    /// After a crash: offers the unsaved project a Furrow that did not close left behind
    /// (RecoveryFile). Returns whether it was restored.
    bool offerRecovery();
    RecoveryFile *recovery() const { return recovery_; }

    /// The files File > Open Recent lists, newest first.
    QStringList recentFiles() const;

    /// Where the example is bundled (a Qt resource).
    static QString exampleResourcePath();
    /// Every bundled example, as File > Open Example lists them: Shieh's hexagon and
    /// rectangle (Table 1), and a parcel with a notch and a pond, planned on convex cells.
    static QStringList exampleResourcePaths();
    /// The file dialog's filter for everything openFile() reads.
    static QString openFilter();
    /// The filter for the field files importField() reads.
    static QString fieldFilter();
    /// Replaces the field (one undo step) with the one in `path`: a GIS file (Shapefile,
    /// GeoPackage, KML, GML) through the dialog that chooses its feature and tolerances, any
    /// other field file directly. False when it is refused (said in a message box) or cancelled.
    bool importField(const QString &path);

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void createActions();
    void createMenus();
    void createToolBar();
    void createStatusBar();
    void createDocks();
    QDockWidget *addDock(QWidget *widget, const QString &title, const QString &objectName, Qt::DockWidgetArea area);
    void readSettings();
    void writeSettings() const;

    /// Asks whether to save unsaved changes. False when the user cancels (or saving failed).
    bool maybeSave();
    void chooseAndOpen();
    void chooseAndSaveAs();
    void chooseAndImportField();
    void openRecent(const QString &path);
    void addRecentFile(const QString &path);
    void updateRecentMenu();
    void about();
    void updateTitle();
    void updateFileActions();
    void showCursorPosition(QPointF metres);
    void showProblems(const QString &path, const Problems &problems, bool opened);
    /// `report`: an exported report, not the project, could not be written.
    void showSaveProblems(const QString &path, const Problems &problems, bool report = false);
    void showPlanStatus();

    void applyPreferences(const Preferences &preferences);
    void offerLeastHeadland();

    ProjectDocument *document_;
    PreferencesStore *preferences_;
    FieldView *fieldView_;
    StatisticsPanel *statisticsPanel_;
    QUndoView *undoView_;
    SetupPanel *setupPanel_ {nullptr};
    ChartsPanel *chartsPanel_ {nullptr};
    CornerTable *cornerTable_ {nullptr};
    ScenarioPanel *scenarioPanel_ {nullptr};
    Exporter *exporter_ {nullptr};
    QDockWidget *scenarioDock_ {nullptr};
    QDockWidget *cornerDock_ {nullptr};
    QLabel *fieldProblemLabel_ {nullptr};
    QActionGroup *snapGroup_ {nullptr};
    QAction *drawFieldAction_ {nullptr};
    QAction *preferencesAction_ {nullptr};
    QAction *passNumbersAction_ {nullptr};
    QAction *cellsAction_ {nullptr};
    QAction *arrowsAction_ {nullptr};
    QAction *envelopeAction_ {nullptr};
    QAction *playbackAction_ {nullptr};
    PlaybackBar *playbackBar_ {nullptr};
    QPushButton *leastHeadlandButton_ {nullptr};
    RecoveryFile *recovery_ {nullptr};
    double leastHeadland_ {0.0}; // [m] offered by leastHeadlandButton_; 0 when none
    bool leastIsBand_ {false};   ///< the offer is a band (continuous method), not a headland
    QDockWidget *setupDock_ {nullptr};
    QDockWidget *chartsDock_ {nullptr};
    QDockWidget *statisticsDock_ {nullptr};
    QDockWidget *undoDock_ {nullptr};
    QList<QDockWidget *> docks_;
    QToolBar *fileToolBar_ {nullptr};
    QLabel *cursorLabel_ {nullptr};
    QMenu *viewMenu_ {nullptr};
    QMenu *recentMenu_ {nullptr};
    QMenu *exportMenu_ {nullptr};
    QAction *docksSeparator_ {nullptr};

    QAction *newAction_ {nullptr};
    QAction *openAction_ {nullptr};
    QAction *openExampleAction_ {nullptr};      ///< the hexagon
    QList<QAction *> otherExampleActions_;     ///< the other examples of the same menu
    QAction *importFieldAction_ {nullptr};
    QAction *saveAction_ {nullptr};
    QAction *saveAsAction_ {nullptr};
    QAction *revertAction_ {nullptr};
    QAction *clearRecentAction_ {nullptr};
    QAction *quitAction_ {nullptr};
    QAction *undoAction_ {nullptr};
    QAction *redoAction_ {nullptr};
    QAction *fitAction_ {nullptr};
    QAction *zoomInAction_ {nullptr};
    QAction *zoomOutAction_ {nullptr};
    QAction *showPathAction_ {nullptr};
    QAction *aboutAction_ {nullptr};
    QAction *aboutQtAction_ {nullptr};
};

} // namespace furrow
