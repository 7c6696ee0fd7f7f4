// SPDX-License-Identifier: GPL-3.0-or-later
// The PDF report as a reader checks it: read back with poppler-utils (pdfinfo, pdftotext,
// pdftoppm), its pages are numbered "Page i of N" for the pages the file really has; its text
// holds Shieh's four figures and every row of the per-pass table as core's planner computed
// them, worded as the window words them, in English and in Bulgarian; the pages are not
// blank and the map shows the path's colours; a file that cannot be written is named with
// the reason and an existing file is left as it was. furrow-cli plan --report-pdf as well.
#include "process_run.h"
#include "cell_fields.h"
#include "io/cell_table.h"
#include "benchmarks/pentagon.h"
#include "io/pass_table.h"
#include "planning/planner.h"
#include "preferences/language.h"
#include "report/report.h"
#include "stats/timeline.h"
#include "report/report_preview.h"
#include "scenarios/scenario_text.h"
#include "widgets/display_units.h"
#include "widgets/field_painter.h"
#include "widgets/path_overlay.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QTest>

#include <QApplication>
#include <QImage>
#include <QPrintPreviewDialog>
#include <QPrintPreviewWidget>
#include <QPrinter>
#include <QProcess>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QTemporaryDir>

#include <csignal>
#include <sys/resource.h>

using namespace furrow;

namespace {

const QString kCli = QStringLiteral(FURROW_CLI_PATH);

using Run = furrow::testing::ProcessRun;

Run run(const QString &program, const QStringList &arguments,
        const QProcessEnvironment &environment = QProcessEnvironment::systemEnvironment())
{
    return furrow::testing::runProcess(program, arguments, environment);
}

// A quarter-size pentagon (about 6 ha): enough passes for the table to run over pages.
constexpr double kReportBoundaryMargin = 0.75; // [m]

Project testProject()
{
    Project project;
    project.name = "Report test";
    project.field = bench::pentagon(0.25);
    project.machine = bench::pentagonMachine();
    project.settings = bench::pentagonSettings();
    // A margin no default has, so the report's inputs must give the project's own.
    project.settings.boundaryMargin = kReportBoundaryMargin;
    return project;
}

// Text as pdftotext gives it back and as the report meant it, made comparable: numbers
// grouped with no-break spaces (Bulgarian) read back as plain spaces, the "fi" ligature as two
// letters, and Chinese characters that share their glyph with a Kangxi radical (Noto CJK:
// 里 and ⾥) as the radical (Qt's PDF text map takes the first character of a glyph).
// NFKC folds all of these.
QString normalised(QString text)
{
    text = text.normalized(QString::NormalizationForm_KC);
    text.replace(QChar(0x00a0), QLatin1Char(' '));
    text.replace(QChar(0x202f), QLatin1Char(' '));
    return text;
}

int pageCountOf(const QString &pdf)
{
    const Run info = run(QStringLiteral("pdfinfo"), {pdf});
    const QRegularExpressionMatch match = QRegularExpression(QStringLiteral("^Pages:\\s+(\\d+)"),
                                                             QRegularExpression::MultilineOption)
                                              .match(QString::fromUtf8(info.out));
    return match.hasMatch() ? match.captured(1).toInt() : -1;
}

QString pageText(const QString &pdf, int page)
{
    const Run text = run(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), QStringLiteral("-f"),
                                                       QString::number(page), QStringLiteral("-l"),
                                                       QString::number(page), pdf, QStringLiteral("-")});
    return normalised(QString::fromUtf8(text.out));
}

// The regular expression of a pass's row on its first line: the numbers in column order,
// the turns' names (which may wrap) skipped.
QRegularExpression rowPattern(const PassRow &row, const QLocale &locale)
{
    const auto e = [](const QString &text) { return QRegularExpression::escape(normalised(text)); };
    QString pattern = QStringLiteral("^\\s*") + e(locale.toString(row.number)) + QStringLiteral("\\s+")
        + e(ReportPainter::passLengthText(row.length, locale));
    for (const std::optional<PassEndTurn> &turn : {row.start, row.end}) {
        if (!turn) {
            pattern += QStringLiteral("\\s+") + e(ReportPainter::tr("–")) + QStringLiteral("\\s+")
                + e(ReportPainter::tr("none"));
            continue;
        }
        pattern += QStringLiteral("\\s+") + e(ReportPainter::angleText(turn->alpha, locale)) + QStringLiteral("\\s.*?")
            + e(ReportPainter::passLengthText(turn->length, locale)) + QStringLiteral("\\s+")
            + e(ReportPainter::turnTimeText(turn->time, locale));
    }
    return QRegularExpression(pattern, QRegularExpression::MultilineOption);
}

double colourDistance(QRgb a, const QColor &b)
{
    return std::abs(qRed(a) - b.red()) + std::abs(qGreen(a) - b.green()) + std::abs(qBlue(a) - b.blue());
}

} // namespace

class ReportTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void textHoldsThePlan_data();
    void textHoldsThePlan();
    void pagesAreDrawn();
    void scenarioComparison();
    void unwritablePath();
    void failedWriteKeepsTheOldFile();
    void printing();
    void printPreview();
    void commandLine();
    void listsTheCellsInDrivingOrder_data();
    void listsTheCellsInDrivingOrder();
    void convexPlanHasNoCells();

private:
    QString writeReport(ProjectDocument &document, const QString &name, ReportInput input = {});
    QString writeReportOf(ProjectDocument &document, const Project &project, const QString &name,
                          ReportInput input = {});
    QTemporaryDir directory_;
};

void ReportTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("Furrow"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-report"));
    QSettings().clear();
    setAreaUnit(AreaUnit::Hectares);
    QVERIFY(directory_.isValid());
    for (const char *tool : {"pdfinfo", "pdftotext", "pdftoppm"})
        QVERIFY2(!QStandardPaths::findExecutable(QString::fromLatin1(tool)).isEmpty(),
                 "poppler-utils (pdfinfo, pdftotext, pdftoppm) must be installed");
}

void ReportTest::cleanup()
{
    installLanguage(*qApp, QStringLiteral("en"));
    QLocale::setDefault(QLocale::c());
}

QString ReportTest::writeReport(ProjectDocument &document, const QString &name, ReportInput input)
{
    return writeReportOf(document, testProject(), name, input);
}

QString ReportTest::writeReportOf(ProjectDocument &document, const Project &project, const QString &name,
                                  ReportInput input)
{
    const Problems problems = planForReport(document, project, QString());
    if (!problems.empty())
        return {};
    input.document = &document;
    const QString path = directory_.filePath(name);
    const QString error = writePdfReport(path, input);
    if (!error.isEmpty())
        qWarning("%s", qPrintable(error));
    // For looking at the pages: FURROW_REPORT_TEST_KEEP=DIR keeps a copy of each report.
    if (const QString keep = qEnvironmentVariable("FURROW_REPORT_TEST_KEEP"); !keep.isEmpty() && error.isEmpty()) {
        QFile::remove(QDir(keep).filePath(name));
        QFile::copy(path, QDir(keep).filePath(name));
    }
    return error.isEmpty() ? path : QString();
}

void ReportTest::textHoldsThePlan_data()
{
    QTest::addColumn<QString>("language");
    QTest::addColumn<QLocale>("locale");
    QTest::newRow("English") << "en" << QLocale(QLocale::English, QLocale::UnitedStates);
    QTest::newRow("Bulgarian") << "bg" << QLocale(QLocale::Bulgarian, QLocale::Bulgaria);
    QTest::newRow("Traditional Chinese") << "zh_TW" << QLocale(QLocale::Chinese, QLocale::Taiwan);
}

void ReportTest::textHoldsThePlan()
{
    QFETCH(QString, language);
    QFETCH(QLocale, locale);
    QVERIFY(installLanguage(*qApp, language));
    QLocale::setDefault(locale);
    const QString netLabel = QCoreApplication::translate("furrow::StatisticsPanel", "Net working path");
    if (language != QLatin1String("en"))
        QVERIFY2(netLabel != QLatin1String("Net working path"), "the translation is not loaded");

    ProjectDocument document;
    const QString pdf = writeReport(document, QStringLiteral("report-%1.pdf").arg(language));
    QVERIFY(!pdf.isEmpty());

    // What the planner computes, asked directly.
    const Project project = testProject();
    const auto planned = planField(project.field, project.machine, project.settings);
    QVERIFY(planned.ok());
    const Plan &plan = planned.value();
    const PlanStatistics &stats = plan.statistics;

    const int pages = pageCountOf(pdf);
    QVERIFY2(pages >= 5, qPrintable(QString::number(pages)));
    QString all;
    std::vector<QString> texts;
    for (int page = 1; page <= pages; ++page) {
        texts.push_back(pageText(pdf, page));
        QVERIFY2(texts.back().contains(normalised(ReportPainter::pageText(page, pages))),
                 qPrintable(QStringLiteral("page %1 of %2 is not numbered so").arg(page).arg(pages)));
        all += texts.back();
    }
    // Page 1: the title block and the map (the field's name drawn by FieldPainter).
    QVERIFY(texts.front().contains(QStringLiteral("Report test")));
    QVERIFY(texts.front().contains(QStringLiteral(FURROW_VERSION)));
    QVERIFY(texts.front().contains(normalised(FieldPainter::legendText(FieldPainter::LegendEntry::Work))));

    // Shieh's four figures and the totals, labelled and worded as the statistics panel does.
    const std::vector<std::pair<QString, QString>> figures {
        {netLabel, StatisticsPanel::lengthText(stats.netLength, locale)},
        {QCoreApplication::translate("furrow::StatisticsPanel", "Net working time"),
         StatisticsPanel::durationText(stats.netTime, locale)},
        {QCoreApplication::translate("furrow::StatisticsPanel", "Turning path"),
         StatisticsPanel::lengthText(stats.turningLength, locale)},
        {QCoreApplication::translate("furrow::StatisticsPanel", "Turning time (with gear shifts)"),
         StatisticsPanel::durationText(stats.turningTime, locale)},
        {QCoreApplication::translate("furrow::StatisticsPanel", "Total time"),
         StatisticsPanel::durationText(stats.totalTime, locale)},
        {QCoreApplication::translate("furrow::StatisticsPanel", "Coverage"),
         StatisticsPanel::percentText(stats.coverageRatio, locale)},
        // The whole machine against the boundary: the figure, and among the inputs the
        // boundary's kind and margin it was planned under.
        {plan.settings.boundary == BoundaryKind::Hard
             ? QCoreApplication::translate("furrow::StatisticsPanel", "Machine past the boundary (hard)")
             : QCoreApplication::translate("furrow::StatisticsPanel", "Machine past the boundary (soft)"),
         StatisticsPanel::lengthText(stats.boundaryExcursion, locale)},
        {ReportPainter::tr("Field boundary"), plan.settings.boundary == BoundaryKind::Hard
                                                  ? ReportPainter::tr("hard: the whole machine stays inside")
                                                  : ReportPainter::tr("soft: passable, turns may cross it")},
        {ReportPainter::tr("Boundary margin"),
         ReportPainter::tr("%1 m").arg(locale.toString(plan.settings.boundaryMargin, 'g', 6))},
    };
    for (const auto &[label, value] : figures) {
        const QRegularExpression line(QRegularExpression::escape(normalised(label)) + QStringLiteral("\\s+")
                                      + QRegularExpression::escape(normalised(value)));
        QVERIFY2(all.contains(line), qPrintable(label + QStringLiteral(": ") + value));
    }

    // Every pass's row, and on every page that holds rows the table's header again.
    const std::vector<PassRow> rows = passTable(plan);
    QVERIFY(rows.size() > 40);
    std::size_t next = 0;
    int tablePages = 0;
    for (const QString &text : texts) {
        const std::size_t before = next;
        while (next < rows.size() && text.contains(rowPattern(rows[next], locale)))
            ++next;
        if (next > before) {
            ++tablePages;
            QVERIFY2(text.contains(normalised(ReportPainter::tr("Start of the pass"))), "a table page without its header");
        }
    }
    QVERIFY2(next == rows.size(), qPrintable(QStringLiteral("row %1 of %2 not found, e.g. %3")
                                                 .arg(next + 1)
                                                 .arg(rows.size())
                                                 .arg(rowPattern(rows[std::min(next, rows.size() - 1)], locale).pattern())));
    QVERIFY2(tablePages >= 2, "the table should run over pages");
}

void ReportTest::pagesAreDrawn()
{
    ProjectDocument document;
    const QString pdf = writeReport(document, QStringLiteral("drawn.pdf"));
    QVERIFY(!pdf.isEmpty());
    const int pages = pageCountOf(pdf);
    constexpr int kDpi = 50;
    const QString prefix = directory_.filePath(QStringLiteral("drawn"));
    QCOMPARE(run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QString::number(kDpi), QStringLiteral("-png"), pdf,
                                              prefix})
                 .exitCode,
             0);
    const QStringList images = QDir(directory_.path()).entryList({QStringLiteral("drawn-*.png")}, QDir::Files, QDir::Name);
    QCOMPARE(images.size(), pages);
    for (const QString &name : images) {
        const QImage image(directory_.filePath(name));
        QVERIFY(!image.isNull());
        qsizetype inked = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                if (colourDistance(image.pixel(x, y), Qt::white) > 60)
                    ++inked;
        // More than the header and the footer.
        QVERIFY2(inked > image.width() * image.height() / 200, qPrintable(name));
    }

    // The map page, finer: the working path and the turns in their own colours.
    QCOMPARE(run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("150"), QStringLiteral("-png"),
                                              QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                                              QStringLiteral("1"), QStringLiteral("-singlefile"), pdf,
                                              directory_.filePath(QStringLiteral("map"))})
                 .exitCode,
             0);
    const QImage map(directory_.filePath(QStringLiteral("map.png")));
    QVERIFY(!map.isNull());
    const FieldStyle style;
    constexpr double kTolerance = 45.0;
    qsizetype work = 0, turn = 0;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x) {
            const QRgb pixel = map.pixel(x, y);
            work += colourDistance(pixel, style.work) < kTolerance;
            turn += colourDistance(pixel, style.turn) < kTolerance;
        }
    QVERIFY2(work > 1000, qPrintable(QString::number(work)));
    QVERIFY2(turn > 100, qPrintable(QString::number(turn)));
}

void ReportTest::scenarioComparison()
{
    QStandardItemModel table(2, 2);
    table.setHorizontalHeaderLabels({QStringLiteral("Scenario"), QStringLiteral("Total time")});
    table.setItem(0, 0, new QStandardItem(QStringLiteral("Headland width 12 m")));
    table.setItem(0, 1, new QStandardItem(QStringLiteral("1:02:03")));
    table.setItem(1, 0, new QStandardItem(QStringLiteral("Headland width 18 m")));
    table.setItem(1, 1, new QStandardItem(QStringLiteral("1:04:05")));
    ReportInput input;
    input.scenarioTable = &table;
    ProjectDocument document;
    const QString pdf = writeReport(document, QStringLiteral("scenarios.pdf"), input);
    QVERIFY(!pdf.isEmpty());
    const QString last = pageText(pdf, pageCountOf(pdf));
    QVERIFY(last.contains(ReportPainter::tr("Scenario comparison")));
    QVERIFY(last.contains(QRegularExpression(QStringLiteral("Headland width 12 m\\s+1:02:03"))));
    QVERIFY(last.contains(QRegularExpression(QStringLiteral("Headland width 18 m\\s+1:04:05"))));
}

void ReportTest::unwritablePath()
{
    ProjectDocument document;
    QVERIFY(planForReport(document, testProject(), QString()).empty());
    ReportInput input;
    input.document = &document;
    const QString path = QStringLiteral("/nonexistent/folder/report.pdf");
    const QString error = writePdfReport(path, input);
    QVERIFY2(error.contains(path), qPrintable(error));
    QVERIFY(!QFileInfo::exists(path));
}

void ReportTest::failedWriteKeepsTheOldFile()
{
    ProjectDocument document;
    QVERIFY(planForReport(document, testProject(), QString()).empty());
    ReportInput input;
    input.document = &document;
    const QString path = directory_.filePath(QStringLiteral("kept.pdf"));
    const QByteArray old = "the report of last week";
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QCOMPARE(file.write(old), old.size());
    }
    // Files may not grow past a few kilobytes (which the test runs as root cannot otherwise be
    // stopped from writing): the new report fails half-written.
    constexpr rlim_t kLimit = 4096; // [bytes]
    rlimit saved {};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &saved), 0);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = kLimit;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const QString error = writePdfReport(path, input);
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, oldHandler);

    QVERIFY2(error.contains(path), qPrintable(error));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QCOMPARE(file.readAll(), old);
    // No half-written temporary file left beside it.
    QCOMPARE(QDir(directory_.path()).entryList({QStringLiteral("*kept*")}, QDir::Files | QDir::Hidden).size(), 1);
}

void ReportTest::printing()
{
    ProjectDocument document;
    const QString pdf = writeReport(document, QStringLiteral("exported.pdf"));
    QVERIFY(!pdf.isEmpty());
    ReportInput input;
    input.document = &document;
    // A printer that prints to a file: the same pages as the exported PDF, on Letter paper.
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setPageSize(QPageSize(QPageSize::Letter));
    const QString printed = directory_.filePath(QStringLiteral("printed.pdf"));
    printer.setOutputFileName(printed);
    QVERIFY(printReport(printer, input));
    QVERIFY(pageCountOf(printed) >= pageCountOf(pdf) - 1);
    const QString first = pageText(printed, 1);
    QVERIFY(first.contains(QStringLiteral("Report test")));
    QVERIFY(first.contains(normalised(ReportPainter::pageText(1, pageCountOf(printed)))));
    const Run info = run(QStringLiteral("pdfinfo"), {printed});
    QVERIFY2(info.out.contains("612 x 792 pts"), info.out.constData());
}

void ReportTest::printPreview()
{
    ProjectDocument document;
    QVERIFY(planForReport(document, testProject(), QString()).empty());
    ReportInput input;
    input.document = &document;
    QWidget parent;
    QPrintPreviewDialog *dialog = createReportPreview(input, &parent);
    QVERIFY(dialog);
    QCOMPARE(dialog->objectName(), QStringLiteral("reportPreview"));
    dialog->open();
    QVERIFY(QTest::qWaitForWindowExposed(dialog));
    auto *preview = dialog->findChild<QPrintPreviewWidget *>();
    QVERIFY(preview);
    // The preview lays the pages out once shown; then it holds the report's pages.
    QTRY_VERIFY(preview->pageCount() >= 5);
    dialog->close();
}

void ReportTest::commandLine()
{
    const QString example = QStringLiteral(FURROW_FIXTURES_DIR "/../../resources/examples/shieh1993-rectangle.furrow");
    QVERIFY(QFileInfo::exists(example));
    const QString pdf = directory_.filePath(QStringLiteral("cli.pdf"));
    const Run written = run(kCli, {QStringLiteral("plan"), example, QStringLiteral("--report-pdf"), pdf,
                                   QStringLiteral("--paper"), QStringLiteral("letter")});
    QVERIFY2(written.exitCode == 0, written.err.constData());
    QVERIFY(written.out.isEmpty()); // a file was asked for: no summary on stdout
    QVERIFY(pageCountOf(pdf) >= 4);
    const Run size = run(QStringLiteral("pdfinfo"), {pdf});
    QVERIFY2(size.out.contains("612 x 792 pts"), size.out.constData()); // Letter
    QVERIFY(pageText(pdf, 1).contains(QStringLiteral("Page 1 of")));

    const Run failed = run(kCli, {QStringLiteral("plan"), example, QStringLiteral("--report-pdf"),
                                  QStringLiteral("/nonexistent/report.pdf")});
    QCOMPARE(failed.exitCode, 2);
    QVERIFY2(failed.err.contains("/nonexistent/report.pdf"), failed.err.constData());

    // The commands that paint nothing need no display: an unknown platform does not matter.
    QProcessEnvironment noDisplay = QProcessEnvironment::systemEnvironment();
    noDisplay.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("no-such-platform"));
    const Run summary = run(kCli, {QStringLiteral("plan"), example, QStringLiteral("--summary"), QStringLiteral("json")},
                            noDisplay);
    QVERIFY2(summary.exitCode == 0, summary.err.constData());
    QVERIFY(summary.out.contains("net_length_m"));
}

namespace {

// How many pixels of the report's first page (the map) at 100 dpi have about the colour.
qsizetype mapPixelsOf(const QString &pdf, const QString &prefix, const QColor &colour)
{
    constexpr double kTolerance = 45.0;
    if (run(QStringLiteral("pdftoppm"), {QStringLiteral("-r"), QStringLiteral("100"), QStringLiteral("-png"),
                                         QStringLiteral("-f"), QStringLiteral("1"), QStringLiteral("-l"),
                                         QStringLiteral("1"), QStringLiteral("-singlefile"), pdf, prefix})
            .exitCode
        != 0)
        return -1;
    const QImage map(prefix + QStringLiteral(".png"));
    qsizetype count = 0;
    for (int y = 0; y < map.height(); ++y)
        for (int x = 0; x < map.width(); ++x)
            count += colourDistance(map.pixel(x, y), colour) < kTolerance;
    return map.isNull() ? -1 : count;
}

// The whole report's text.
QString reportText(const QString &pdf)
{
    QString all;
    const int pages = pageCountOf(pdf);
    for (int page = 1; page <= pages; ++page)
        all += pageText(pdf, page);
    return all;
}

} // namespace

void ReportTest::listsTheCellsInDrivingOrder_data()
{
    QTest::addColumn<bool>("pond");
    QTest::addColumn<bool>("perCell"); // each cell in its own direction, from a field's 30°
    QTest::newRow("L") << false << false;
    QTest::newRow("pond") << true << false;
    QTest::newRow("L, one direction per cell") << false << true;
}

void ReportTest::listsTheCellsInDrivingOrder()
{
    QFETCH(bool, pond);
    QFETCH(bool, perCell);
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    Project project;
    project.name = "Cells";
    project.field = pond ? test::pondField() : test::lShapedField();
    project.machine = test::cellMachine();
    project.settings = test::cellSettings();
    if (perCell) {
        project.settings.direction.angle = radians(30.0);
        project.settings.cellDirections = CellDirections::PerCell;
    }
    ProjectDocument document;
    const QString pdf = writeReportOf(document, project,
                                      QStringLiteral("cells-%1%2.pdf").arg(pond ? "pond" : "L", perCell ? "-per-cell" : ""));
    QVERIFY(!pdf.isEmpty());
    const auto planned = planField(project.field, project.machine, project.settings);
    QVERIFY(planned.ok());
    const Plan &plan = planned.value();
    QVERIFY(plan.cells.size() >= 2);
    const QLocale locale;
    const QString all = reportText(pdf);

    // The map shows the cells' badges and outlines in their colour.
    const qsizetype cellPixels = mapPixelsOf(pdf, directory_.filePath(QStringLiteral("cells-map")), PathOverlay::cellColour());
    QVERIFY2(cellPixels > 200, qPrintable(QString::number(cellPixels)));
    // The field's line: its net area and its obstacles, as the map's title words them.
    QVERIFY2(all.contains(normalised(FieldPainter::areaSummary(project.field, locale))), qPrintable(all.left(2000)));
    // The figures: the cells planned and the transits' totals.
    const auto figure = [&all](const QString &label, const QString &value) {
        return all.contains(QRegularExpression(QRegularExpression::escape(normalised(label)) + QStringLiteral("\\s+")
                                               + QRegularExpression::escape(normalised(value))));
    };
    QVERIFY(figure(QStringLiteral("Cells planned"),
                   QStringLiteral("%1 of %2").arg(locale.toString(int(plan.cells.size())),
                                                  locale.toString(int(plan.cells.size())))));
    QVERIFY(figure(QStringLiteral("Transits between cells"),
                   StatisticsPanel::lengthText(plan.statistics.cellTransitLength, locale)));
    QVERIFY(figure(QStringLiteral("Transit time (with gear shifts)"),
                   StatisticsPanel::durationText(plan.statistics.cellTransitTime, locale)));
    // Among the inputs, the setting the cells' directions were chosen under.
    QVERIFY(figure(ReportPainter::tr("Cell directions"),
                   perCell ? ReportPainter::tr("one per cell") : ReportPainter::tr("one for the whole field")));

    // The cells' table: every cell in driving order, its numbers from the plan's own ranges.
    const qsizetype table = all.indexOf(normalised(ReportPainter::tr("Cells in driving order")));
    QVERIFY(table >= 0);
    const QString after = all.mid(table);
    const auto e = [](const QString &text) { return QRegularExpression::escape(normalised(text)); };
    std::vector<int> byOrder(plan.cells.size(), -1);
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        QVERIFY(plan.cells[c].order >= 0);
        byOrder[std::size_t(plan.cells[c].order)] = int(c);
    }
    const Timeline timeline(plan.pieces, plan.machine);
    qsizetype at = 0;
    for (std::size_t order = 0; order < byOrder.size(); ++order) {
        const PlanCell &cell = plan.cells[std::size_t(byOrder[order])];
        double time = 0.0, transitLength = 0.0, transitTime = 0.0;
        for (int i = cell.firstPiece; i < cell.firstPiece + cell.pieceCount; ++i)
            time += timeline.entries()[std::size_t(i)].duration + timeline.entries()[std::size_t(i)].shift;
        for (int i = cell.transitFirstPiece; i < cell.transitFirstPiece + cell.transitPieceCount; ++i) {
            transitLength += plan.pieces[std::size_t(i)].length;
            transitTime += timeline.entries()[std::size_t(i)].duration + timeline.entries()[std::size_t(i)].shift;
        }
        Field polygon;
        polygon.boundary = cell.polygon;
        QString pattern = QStringLiteral("^\\s*") + e(locale.toString(int(order) + 1)) + QStringLiteral("\\s+")
            + e(locale.toString(byOrder[order] + 1)) + QStringLiteral("\\s+") + e(ScenarioText::methodName(cell.method))
            + QStringLiteral("\\s+") + e(ReportPainter::tr("%1 m").arg(locale.toString(cell.headlandWidth, 'g', 6)))
            + QStringLiteral("\\s+") + e(ReportPainter::angleText(cell.direction, locale))
            + QStringLiteral("\\s+") + e(FieldPainter::areaText(polygon.area(), locale)) + QStringLiteral("\\s+")
            + e(locale.toString(cell.passCount)) + QStringLiteral("\\s+") + e(locale.toString(cell.turnCount))
            + QStringLiteral("\\s+") + e(ReportPainter::turnTimeText(time, locale)) + QStringLiteral("\\s+");
        pattern += order == 0 ? e(ReportPainter::tr("–")) + QStringLiteral("\\s+") + e(ReportPainter::tr("–"))
                              : e(ReportPainter::passLengthText(transitLength, locale)) + QStringLiteral("\\s+")
                                    + e(ReportPainter::turnTimeText(transitTime, locale));
        const QRegularExpressionMatch match
            = QRegularExpression(pattern, QRegularExpression::MultilineOption).match(after, at);
        QVERIFY2(match.hasMatch(), qPrintable(QStringLiteral("cell %1 in order: %2\n%3")
                                                  .arg(order + 1)
                                                  .arg(pattern, after.left(3000))));
        at = match.capturedEnd();
    }
    // The passes' table gives each pass's cell beside its number, as the cells' ranges hold them.
    const qsizetype passes = all.indexOf(normalised(ReportPainter::tr("Start of the pass")));
    QVERIFY(passes > table);
    qsizetype from = passes;
    for (std::size_t c = 0; c < plan.cells.size(); ++c) {
        const PlanCell &cell = plan.cells[c];
        for (int p = cell.firstPass; p < cell.firstPass + cell.passCount; ++p) {
            const QRegularExpression row(QStringLiteral("^\\s*") + e(locale.toString(p + 1)) + QStringLiteral("\\s+")
                                             + e(locale.toString(int(c) + 1)) + QStringLiteral("\\s+")
                                             + e(ReportPainter::passLengthText(
                                                 (plan.passes[std::size_t(p)].end - plan.passes[std::size_t(p)].start).norm(),
                                                 locale)),
                                         QRegularExpression::MultilineOption);
            QVERIFY2(row.match(all, passes).hasMatch(), qPrintable(row.pattern()));
            from = std::max(from, row.match(all, passes).capturedEnd());
        }
    }
    QVERIFY(from > passes);
    // The totals' row: the transits as the statistics book them.
    QVERIFY(QRegularExpression(e(ReportPainter::tr("All cells")) + QStringLiteral(".*")
                               + e(ReportPainter::passLengthText(plan.statistics.cellTransitLength, locale))
                               + QStringLiteral("\\s+") + e(ReportPainter::turnTimeText(plan.statistics.cellTransitTime, locale)))
                .match(after, at)
                .hasMatch());
}

void ReportTest::convexPlanHasNoCells()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    ProjectDocument document;
    const QString pdf = writeReport(document, QStringLiteral("convex.pdf"));
    QVERIFY(!pdf.isEmpty());
    QVERIFY(document.plan()->cells.empty());
    const QString all = reportText(pdf);
    QVERIFY(!all.contains(normalised(ReportPainter::tr("Cells in driving order"))));
    QVERIFY(!all.contains(QStringLiteral("Cells planned")));
    QVERIFY(!all.contains(QStringLiteral("Transits between cells")));
    // Nothing of cells on the map.
    const qsizetype cellPixels = mapPixelsOf(pdf, directory_.filePath(QStringLiteral("convex-map")), PathOverlay::cellColour());
    QVERIFY2(cellPixels >= 0 && cellPixels < 20, qPrintable(QString::number(cellPixels)));
    // The field's line as before: the area inside the boundary.
    QVERIFY(all.contains(normalised(FieldPainter::areaText(document.field().area(), QLocale()))));
}

QTEST_MAIN(ReportTest)
#include "report_test.moc"
