// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"
#include "model/project.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QLocale>
#include <QPageSize>
#include <QString>

#include <memory>

class QAbstractItemModel;
class QChart;
class QPagedPaintDevice;
class QPainter;
class QPrinter;

namespace furrow {

class ChartsPanel;
class ProjectDocument;
class StatisticsPanel;

/// What a plan's report is made of. The project and its plan are the document's (its
/// plan() should be current: ProjectDocument::isPlanCurrent()); the charts and the scenario
/// comparison are the window's own objects, so that paper and screen never differ.
struct ReportInput {
    /// The project and its plan; required.
    ProjectDocument *document {nullptr};
    /// The charts dock, whose charts are drawn as it shows them (its turn choice included);
    /// null: the report makes its own charts of `document`.
    ChartsPanel *charts {nullptr};
    /// A scenario comparison to add (ScenarioPanel::sortModel() and chart()); left out when
    /// null or empty.
    const QAbstractItemModel *scenarioTable {nullptr};
    QChart *scenarioChart {nullptr};
    /// A4 or Letter; the PDF's page size (printing takes the printer's).
    QPageSize pageSize {QPageSize::A4};
    /// The date in the title block; null: now.
    QDateTime date;
};

/// Lays out and paints a plan's report, page by page, onto a PDF writer or a printer:
/// a title block with the field map (FieldPainter, the screen's drawing: the path coloured
/// by kind with its legend, the scale bar, unworked areas hatched, a north arrow when the
/// field is geo-referenced), every input, the figures as the statistics panel words them,
/// the count of each turn with its reason, for a field planned on convex cells the cells in
/// driving order with the transit to each (core's cellTable; the map shows them as the path
/// view does), the per-pass table (its header repeated on every page), the charts dock's
/// charts and, when given, the scenario table and chart. A header
/// and the page number on every page. Text is drawn as text, so the PDF's is selectable.
///
/// The page is laid out in pixels of kResolution per inch, the unit the screen's painting
/// code measures its pens and gaps in; writePdfReport() and printReport() set the device to
/// that resolution.
class ReportPainter {
    Q_DECLARE_TR_FUNCTIONS(ReportPainter)

public:
    /// The report's unit: one screen pixel. [dots per inch]
    static constexpr int kResolution = 96;
    /// Around the page's content, for the PDF. [mm]
    static constexpr double kPageMarginMillimetres = 15.0;

    explicit ReportPainter(const ReportInput &input);
    ~ReportPainter();
    ReportPainter(const ReportPainter &) = delete;
    ReportPainter &operator=(const ReportPainter &) = delete;

    /// Paints every page on `device` with `painter`, already begun on it. Returns the number
    /// of pages, 0 when there is no plan to report.
    int paint(QPainter &painter, QPagedPaintDevice &device);
    /// How many pages paint() makes on `device` (laid out, nothing painted).
    int pageCount(QPagedPaintDevice &device);

    /// The words and numbers of the per-pass table, also for checking the report.
    static QString passLengthText(double metres, const QLocale &locale);
    static QString angleText(double radians, const QLocale &locale);
    static QString turnTimeText(double seconds, const QLocale &locale);
    /// "Page 2 of 9".
    static QString pageText(int page, int pages);

private:
    struct Layout;
    int run(QPainter *painter, QPagedPaintDevice &device);

    ReportInput input_;
    int pagesKnown_ {0}; ///< while painting: the total for the footers
    std::unique_ptr<ChartsPanel> ownCharts_;
    std::unique_ptr<StatisticsPanel> statistics_;
};

/// Writes the report as a PDF at `path`, atomically (core's writeFileAtomically: an
/// existing file stays as it was when writing fails). Returns why it could not: the file
/// named with the system's reason, or why there is no plan; empty when written.
QString writePdfReport(const QString &path, const ReportInput &input);
/// The PDF's bytes (for a preview or a test); empty when there is no plan.
QByteArray pdfReport(const ReportInput &input);
/// Prints the report on `printer` (from a QPrintDialog or a QPrintPreviewDialog's
/// paintRequested). Sets the printer to ReportPainter::kResolution. Returns whether a page
/// was printed.
bool printReport(QPrinter &printer, const ReportInput &input);

/// For the command line: puts `project` into `document` and waits, in an event loop, until
/// it is planned. Returns why it cannot be planned; empty once document.plan() is current.
Problems planForReport(ProjectDocument &document, const Project &project, const QString &fileName);

} // namespace furrow
