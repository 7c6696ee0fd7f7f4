// SPDX-License-Identifier: GPL-3.0-or-later
#include "workbench/exporter.h"

#include "charts/charts_panel.h"
#include "io/file_access.h"
#include "io/gis_export.h"
#include "io/isoxml.h"
#include "io/plan_export.h"
#include "io/report_csv.h"
#include "planning/plan.h"
#include "report/report.h"
#include "report/report_preview.h"
#include "scenarios/scenario_panel.h"
#include "scenarios/scenario_table_model.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"

#include <QAction>
#include <QCoreApplication>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPrintPreviewDialog>
#include <QVBoxLayout>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QIcon>
#include <QKeySequence>
#include <QLocale>
#include <QPageSize>
#include <QProgressDialog>
#include <QSettings>
#include <QtConcurrent/QtConcurrentRun>

#include <memory>

namespace furrow {

namespace {

const char *const kLastDirectoryKey = "files/lastDirectory"; // shared with the window's Open/Save
// A write that takes longer than this shows its progress dialog. [ms]
constexpr int kProgressDelay = 400;

// What File ▸ Export offers, in menu order. Texts are translated in Exporter's context.
struct FormatSpec {
    Exporter::Format format;
    const char *objectName;
    const char *text;
    const char *statusTip;
    const char *filter;
    const char *suffix;
    const char *stemSuffix; // appended to the project's name for the suggested file
    bool needsPlan;
    bool folder {false};    // written into a folder the user picks (ISOXML's TASKDATA.XML)
};

const FormatSpec kFormats[] = {
    {Exporter::Format::ViewPng, "actionExportPng", QT_TRANSLATE_NOOP("furrow::Exporter", "View as &PNG…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the field and its path as shown, as a picture"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "PNG pictures (*.png)"), "png", "", false},
    {Exporter::Format::ViewSvg, "actionExportSvg", QT_TRANSLATE_NOOP("furrow::Exporter", "View as &SVG…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the field and its path as shown, as a vector drawing"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "SVG drawings (*.svg)"), "svg", "", false},
    {Exporter::Format::SummaryCsv, "actionExportSummaryCsv", QT_TRANSLATE_NOOP("furrow::Exporter", "Plan &Figures as CSV…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the plan's figures as one CSV row, for a spreadsheet"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "CSV files (*.csv)"), "csv", "-summary", true},
    {Exporter::Format::PassesCsv, "actionExportPassCsv", QT_TRANSLATE_NOOP("furrow::Exporter", "P&asses and Turns as CSV…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save one row per pass: its length, and at each end α and the turn"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "CSV files (*.csv)"), "csv", "-passes", true},
    {Exporter::Format::CellsCsv, "actionExportCellsCsv", QT_TRANSLATE_NOOP("furrow::Exporter", "&Cells as CSV…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save one row per convex cell: its order, area, passes, turns and time, the transit to it and its direction"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "CSV files (*.csv)"), "csv", "-cells", true},
    {Exporter::Format::PathCsv, "actionExportPathCsv", QT_TRANSLATE_NOOP("furrow::Exporter", "Pa&th as CSV…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the path sampled along its length: position, heading, kind and gear"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "CSV files (*.csv)"), "csv", "-path", true},
    {Exporter::Format::PdfReport, "actionExportPdf", QT_TRANSLATE_NOOP("furrow::Exporter", "PDF &Report…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the report: map, inputs, figures, every pass and turn, the charts"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "PDF documents (*.pdf)"), "pdf", "", true},
    {Exporter::Format::IsoXml, "actionExportIsoxml", QT_TRANSLATE_NOOP("furrow::Exporter", "&ISOXML Task Data…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save TASKDATA.XML (ISO 11783-10) with the boundary, headland and guidance lines, for the tractor's terminal"),
     "", "", "", true, true},
    {Exporter::Format::Kml, "actionExportKml", QT_TRANSLATE_NOOP("furrow::Exporter", "&KML for Google Earth…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the boundary, headland, passes, turns and path as placemarks"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "KML files (*.kml)"), "kml", "", true},
    {Exporter::Format::GeoJson, "actionExportGeoJson", QT_TRANSLATE_NOOP("furrow::Exporter", "&GeoJSON…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the boundary, headland, passes, turns and path as GeoJSON features"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "GeoJSON files (*.geojson)"), "geojson", "", true},
    {Exporter::Format::Shapefile, "actionExportShapefile", QT_TRANSLATE_NOOP("furrow::Exporter", "S&hapefiles…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save one Shapefile per layer: boundary, headland, passes, turns, path"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Shapefiles (*.shp)"), "shp", "", true},
    {Exporter::Format::GeoPackage, "actionExportGeoPackage", QT_TRANSLATE_NOOP("furrow::Exporter", "Geo&Package…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the boundary, headland, passes, turns and path as GeoPackage tables"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "GeoPackage files (*.gpkg)"), "gpkg", "", true},
};

// The status tip of Cells as CSV while the plan has none, instead of what it would save.
const char *const kNoCellsTip = QT_TRANSLATE_NOOP(
    "furrow::Exporter", "No cells to save: a convex field without obstacles is planned whole, not on cells");

// Where a local field is placed when the user has never said: nowhere in particular, so the
// dialog asks rather than guesses. [deg]
constexpr double kReferenceDecimals = 7; // 1 cm of latitude
const char *const kReferenceLongitudeKey = "export/referenceLongitude";
const char *const kReferenceLatitudeKey = "export/referenceLatitude";

GisFormat gisFormat(Exporter::Format format)
{
    switch (format) {
    case Exporter::Format::Kml:
        return GisFormat::Kml;
    case Exporter::Format::Shapefile:
        return GisFormat::Shapefile;
    case Exporter::Format::GeoPackage:
        return GisFormat::GeoPackage;
    default:
        return GisFormat::GeoJson;
    }
}

const FormatSpec &specOf(Exporter::Format format)
{
    for (const FormatSpec &spec : kFormats)
        if (spec.format == format)
            return spec;
    Q_UNREACHABLE();
}

QString translated(const char *text) { return QCoreApplication::translate("furrow::Exporter", text); }

std::string localPath(const QString &path) { return QFile::encodeName(path).toStdString(); }

} // namespace

Exporter::Exporter(ProjectDocument *document, FieldView *view, QWidget *window)
    : QObject(window), document_(document), view_(view), window_(window)
{
    for (const FormatSpec &spec : kFormats) {
        auto *action = new QAction(translated(spec.text), this);
        action->setObjectName(QString::fromLatin1(spec.objectName));
        action->setStatusTip(translated(spec.statusTip));
        const Format format = spec.format;
        connect(action, &QAction::triggered, this, [this, format] { choose(format); });
        actions_[format] = action;
    }
    printAction_ = new QAction(QIcon::fromTheme(QStringLiteral("document-print")), tr("&Print…"), this);
    printAction_->setObjectName(QStringLiteral("actionPrint"));
    printAction_->setShortcut(QKeySequence::Print);
    printAction_->setStatusTip(tr("Print the report, after a preview of its pages"));
    connect(printAction_, &QAction::triggered, this, [this] { showPrintPreview(); });
    connect(document_, &ProjectDocument::planStarted, this, &Exporter::updateActions);
    connect(document_, &ProjectDocument::planReady, this, &Exporter::updateActions);
    connect(document_, &ProjectDocument::planFailed, this, &Exporter::updateActions);
    updateActions();
}

QAction *Exporter::action(Format format) const { return actions_.at(format); }

void Exporter::setReportSources(ChartsPanel *charts, ScenarioPanel *scenarios)
{
    charts_ = charts;
    scenarios_ = scenarios;
}

ReportInput Exporter::reportInput() const
{
    ReportInput input;
    input.document = document_;
    input.charts = charts_;
    if (scenarios_ && scenarios_->model()->rowCount() > 0) {
        input.scenarioTable = scenarios_->sortModel(); // in the order the table shows
        input.scenarioChart = scenarios_->chart();
    }
    // Letter where the user's locale prints on it, else A4.
    input.pageSize = QPageSize(QLocale().measurementSystem() == QLocale::ImperialUSSystem ? QPageSize::Letter
                                                                                          : QPageSize::A4);
    return input;
}

QPrintPreviewDialog *Exporter::showPrintPreview()
{
    if (!document_->plan()) {
        emit message(tr("There is no plan of the current project to print yet."));
        return nullptr;
    }
    QPrintPreviewDialog *dialog = createReportPreview(reportInput(), window_);
    dialog->setObjectName(QStringLiteral("printPreview"));
    dialog->open();
    return dialog;
}

bool Exporter::askReferencePoint()
{
    QSettings settings;
    QDialog dialog(window_);
    dialog.setObjectName(QStringLiteral("referencePointDialog"));
    dialog.setWindowTitle(tr("Place the Field on Earth"));
    auto *layout = new QVBoxLayout(&dialog);
    auto *explanation = new QLabel(tr("This field was drawn in local metres. KML and ISOXML need longitude "
                                      "and latitude: give the place of the field's origin (0, 0), in WGS 84 degrees."),
                                   &dialog);
    explanation->setWordWrap(true);
    layout->addWidget(explanation);
    auto *form = new QFormLayout;
    auto *longitude = new QDoubleSpinBox(&dialog);
    longitude->setObjectName(QStringLiteral("referenceLongitude"));
    longitude->setRange(-180.0, 180.0);
    longitude->setDecimals(int(kReferenceDecimals));
    longitude->setSuffix(QStringLiteral(" °"));
    longitude->setValue(settings.value(kReferenceLongitudeKey, 0.0).toDouble());
    auto *latitude = new QDoubleSpinBox(&dialog);
    latitude->setObjectName(QStringLiteral("referenceLatitude"));
    latitude->setRange(-90.0, 90.0);
    latitude->setDecimals(int(kReferenceDecimals));
    latitude->setSuffix(QStringLiteral(" °"));
    latitude->setValue(settings.value(kReferenceLatitudeKey, 0.0).toDouble());
    auto *longitudeLabel = new QLabel(tr("&Longitude (east +):"), &dialog);
    longitudeLabel->setBuddy(longitude);
    auto *latitudeLabel = new QLabel(tr("L&atitude (north +):"), &dialog);
    latitudeLabel->setBuddy(latitude);
    longitude->setAccessibleName(longitudeLabel->text().remove(QLatin1Char('&')));
    latitude->setAccessibleName(latitudeLabel->text().remove(QLatin1Char('&')));
    form->addRow(longitudeLabel, longitude);
    form->addRow(latitudeLabel, latitude);
    layout->addLayout(form);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    layout->addWidget(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return false;
    settings.setValue(kReferenceLongitudeKey, longitude->value());
    settings.setValue(kReferenceLatitudeKey, latitude->value());
    referencePoint_ = Vec2(longitude->value(), latitude->value());
    return true;
}

QString Exporter::withSuffix(const QString &path, const QString &suffix)
{
    if (suffix.isEmpty() || QFileInfo(path).suffix().compare(suffix, Qt::CaseInsensitive) == 0)
        return path;
    return path + QLatin1Char('.') + suffix;
}

void Exporter::updateActions()
{
    const std::shared_ptr<const Plan> plan = document_->plan();
    const bool planned = plan && document_->isPlanCurrent();
    for (const FormatSpec &spec : kFormats)
        if (spec.needsPlan)
            actions_.at(spec.format)->setEnabled(planned);
    printAction_->setEnabled(planned);
    // A plan made whole has no cells table; the tip says so rather than leave a grey entry
    // unexplained.
    const bool noCells = planned && plan->cells.empty();
    QAction *cells = actions_.at(Format::CellsCsv);
    cells->setEnabled(planned && !noCells);
    cells->setStatusTip(translated(noCells ? kNoCellsTip : specOf(Format::CellsCsv).statusTip));
}

void Exporter::choose(Format format)
{
    const FormatSpec &spec = specOf(format);
    const std::shared_ptr<const Plan> plan = document_->plan();
    if ((format == Format::Kml || format == Format::IsoXml) && plan && !plan->field.geo && !askReferencePoint())
        return;
    QSettings settings;
    if (spec.folder) {
        const QString folder = QFileDialog::getExistingDirectory(
            window_, QString(translated(spec.text)).remove(QLatin1Char('&')).remove(QChar(0x2026)),
            settings.value(kLastDirectoryKey, QDir::homePath()).toString());
        if (folder.isEmpty())
            return;
        settings.setValue(kLastDirectoryKey, folder);
        exportTo(format, folder);
        return;
    }
    const QString suffix = QString::fromLatin1(spec.suffix);
    const QString suggested = QDir(settings.value(kLastDirectoryKey, QDir::homePath()).toString())
                                  .filePath(document_->displayName() + QString::fromLatin1(spec.stemSuffix)
                                            + QLatin1Char('.') + suffix);
    QFileDialog dialog(window_, QString(translated(spec.text)).remove(QLatin1Char('&')).remove(QChar(0x2026)),
                       suggested, translated(spec.filter));
    dialog.setObjectName(QStringLiteral("exportFileDialog"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix(suffix);
    dialog.selectFile(suggested);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty())
        return;
    const QString path = dialog.selectedFiles().constFirst();
    settings.setValue(kLastDirectoryKey, QFileInfo(path).absolutePath());
    exportTo(format, path);
}

bool Exporter::exportTo(Format format, const QString &path)
{
    const FormatSpec &spec = specOf(format);
    const QString target = withSuffix(path, QString::fromLatin1(spec.suffix));
    const std::shared_ptr<const Plan> plan = document_->plan();
    if (spec.needsPlan && (!plan || !document_->isPlanCurrent())) {
        emit message(tr("There is no plan of the current project to export yet."));
        return false;
    }
    if (format == Format::CellsCsv && plan->cells.empty()) {
        emit message(translated(kNoCellsTip));
        return false;
    }
    Problems problems;
    const std::string file = localPath(target);
    switch (format) {
    case Format::ViewPng:
    case Format::ViewSvg:
        // Painted on this thread: the view's painting is the screen's.
        if (!(format == Format::ViewSvg ? view_->exportSvg(target) : view_->exportPng(target)))
            problems.push_back(Problem {ProblemCode::FileWriteFailed, Severity::Error, {}, -1, -1, {},
                                        tr("the folder does not exist or cannot be written to").toStdString(), file});
        break;
    case Format::SummaryCsv: {
        // The same writers as furrow-cli plan --summary-csv / --pass-csv / --path-csv.
        const std::string name = document_->displayName().toStdString();
        problems = runWithProgress(target, [plan, name, file] {
            return writeFileAtomically(file, summaryCsv({SummaryRow {name, planFigures(*plan), {}}}));
        });
        break;
    }
    case Format::PassesCsv:
        problems = runWithProgress(target, [plan, file] { return writeFileAtomically(file, passTableCsv(*plan)); });
        break;
    case Format::CellsCsv:
        problems = runWithProgress(target, [plan, file] { return writeFileAtomically(file, cellTableCsv(*plan)); });
        break;
    case Format::PathCsv:
        problems = runWithProgress(target, [plan, file] { return writeFileAtomically(file, pathCsv(*plan)); });
        break;
    case Format::PdfReport: {
        // On this thread: the report paints the screen's widgets (charts, figures).
        const QString error = writePdfReport(target, reportInput());
        if (!error.isEmpty())
            problems.push_back(
                Problem {ProblemCode::FileWriteFailed, Severity::Error, {}, -1, -1, {}, error.toStdString(), file});
        break;
    }
    case Format::IsoXml: {
        IsoxmlExportOptions options;
        options.customer = tr("Customer").toStdString();
        options.farm = tr("Farm").toStdString();
        options.referencePoint = referencePoint_;
        problems = runWithProgress(target, [plan, file, options] { return writeIsoxml(file, *plan, options); });
        break;
    }
    case Format::Kml:
    case Format::GeoJson:
    case Format::Shapefile:
    case Format::GeoPackage: {
        GisExportOptions options;
        options.referencePoint = referencePoint_;
        options.name = document_->displayName().toStdString();
        const GisFormat gis = gisFormat(format);
        problems = runWithProgress(target, [plan, file, options, gis] { return writeGisExport(gis, file, *plan, options); });
        break;
    }
    }
    if (hasErrors(problems)) {
        emit failed(target, problems);
        return false;
    }
    emit exported(format == Format::IsoXml ? QDir(target).filePath(QString::fromLatin1(kTaskDataFileName)) : target);
    return true;
}

Problems Exporter::runWithProgress(const QString &what, std::function<Problems()> write)
{
    QFutureWatcher<Problems> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcher<Problems>::finished, &loop, &QEventLoop::quit);
    watcher.setFuture(QtConcurrent::run(std::move(write)));
    if (!watcher.isFinished()) {
        // Modal while it writes: the plan being written cannot change under it.
        QProgressDialog progress(tr("Writing “%1”…").arg(QDir::toNativeSeparators(what)), QString(), 0, 0, window_);
        progress.setObjectName(QStringLiteral("exportProgress"));
        progress.setWindowTitle(tr("Exporting"));
        progress.setWindowModality(Qt::WindowModal);
        progress.setMinimumDuration(kProgressDelay);
        progress.setCancelButton(nullptr); // a half-written file is never left: the write is atomic
        loop.exec();
    }
    return watcher.result();
}

} // namespace furrow
