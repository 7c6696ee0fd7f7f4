// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "geometry/vec2.h"
#include "model/problem.h"

#include <QObject>
#include <QString>

#include <functional>
#include <map>
#include <optional>

class QAction;
class QPrintPreviewDialog;
class QWidget;

namespace furrow {

class ChartsPanel;
class FieldView;
class ProjectDocument;
class ScenarioPanel;
struct ReportInput;

/// File ▸ Export: every file the window writes besides the project, one action per format.
/// Asks where (in the folder used last, named after the project, the extension added when
/// missing), writes atomically through the same writers as furrow-cli, and shows a progress
/// dialog when a write takes long. The window shows what it says (exported / failed).
class Exporter : public QObject {
    Q_OBJECT
public:
    enum class Format {
        ViewPng,    ///< the view as shown (FieldView::exportPng)
        ViewSvg,    ///< the view as shown, vector
        SummaryCsv, ///< the plan's figures, one row (core summaryCsv)
        PassesCsv,  ///< one row per pass (core passTableCsv)
        CellsCsv,   ///< one row per convex cell (core cellTableCsv); only for a plan on cells
        PathCsv,    ///< the sampled path (core pathCsv), as furrow-cli plan --path-csv
        PdfReport,  ///< the report (ui/report), as furrow-cli plan --report-pdf
        IsoXml,     ///< a TASKDATA.XML in a folder (core writeIsoxml), for the tractor's terminal
        Kml,        ///< Google Earth (core writeGisExport)
        GeoJson,
        Shapefile,  ///< one .shp per layer, named after the file chosen
        GeoPackage,
    };

    Exporter(ProjectDocument *document, FieldView *view, QWidget *window);
    /// What the report draws besides the plan: the charts dock as shown and, when a
    /// comparison has rows, the scenario table and chart.
    void setReportSources(ChartsPanel *charts, ScenarioPanel *scenarios);

    /// File ▸ Print…: the report in a print preview, printed from there.
    QAction *printAction() const { return printAction_; }
    /// Opens the print preview of the report (non-modal); null when there is nothing to print.
    QPrintPreviewDialog *showPrintPreview();

    /// Where a field drawn in local metres has its origin on Earth (longitude, latitude,
    /// WGS 84 degrees), for the formats that need one (KML, ISOXML). choose() asks for it and
    /// remembers it; tests set it.
    void setReferencePoint(std::optional<Vec2> longitudeLatitude) { referencePoint_ = longitudeLatitude; }
    std::optional<Vec2> referencePoint() const { return referencePoint_; }

    /// The action of File ▸ Export that exports `format` (object name "actionExport…").
    QAction *action(Format format) const;
    /// Writes `format` to `path` (its extension added when missing) and waits for it. False
    /// when there is no current plan to export (for CellsCsv: no plan on cells; message()
    /// says why) or the write failed (then failed() was emitted and nothing of the project
    /// was touched).
    bool exportTo(Format format, const QString &path);
    /// Asks for the file, then exportTo().
    void choose(Format format);

    /// `path` ending in ".suffix" (case-insensitive), adding it when missing.
    static QString withSuffix(const QString &path, const QString &suffix);

signals:
    void exported(const QString &path);
    void failed(const QString &path, const furrow::Problems &problems);
    /// Something to show in the status bar (e.g. that there is nothing to export yet).
    void message(const QString &text);

private:
    /// Runs `write` on a worker thread while a progress dialog says what is written; the
    /// window stays drawn. Returns the write's problems.
    Problems runWithProgress(const QString &what, std::function<Problems()> write);
    void updateActions();
    ReportInput reportInput() const;
    /// Asks where the local field lies on Earth; false when the user cancels.
    bool askReferencePoint();

    ProjectDocument *document_;
    FieldView *view_;
    QWidget *window_;
    std::map<Format, QAction *> actions_;
    QAction *printAction_;
    ChartsPanel *charts_ {nullptr};
    ScenarioPanel *scenarios_ {nullptr};
    std::optional<Vec2> referencePoint_;
};

} // namespace furrow
