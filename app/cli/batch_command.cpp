// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli batch FILE...: plans many projects or fields in parallel threads and writes one
// summary CSV with a row per input. Argument parsing and output only; the reading, planning
// and the CSV are core's (planning/batch.h, io/report_csv.h).
#include "cli_common.h"
#include "report_output.h"

#include "io/field_import.h"
#include "io/file_access.h"
#include "io/report_csv.h"
#include "planning/batch.h"
#include "text/problem_text.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>
#include <system_error>

namespace furrow::cli {

namespace {

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

void printBatchHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli batch PROJECT_OR_FIELD... --summary-csv FILE [OPTIONS]\n"
        "\n"
        "Plans every project (.furrow) or field file (those validate opens, planned with the\n"
        "shieh1993 machine and plan) given, several at once, and writes one summary CSV with a\n"
        "row per input in the order given: the file (name), the keys of plan --summary json,\n"
        "the turn counts as turns_<name>, and a last column problem saying why an input was\n"
        "not planned. An input that cannot be read or planned does not stop the others.\n"
        "Progress goes to standard error, then every problem found.\n"
        "\n"
        "  --summary-csv FILE  the summary (RFC 4180, CRLF, C locale); required\n"
        "  --threads N         how many inputs are planned at once (default: one per processor)\n"
        "  --report-dir DIR    also write each planned input's PDF report there, as\n"
        "                      STEM.pdf after its file (STEM-2.pdf for a second of that stem);\n"
        "                      the folder is made if missing (needs the desktop libraries)\n"
        "  --paper a4|letter   the reports' paper (default a4)\n"
        "  --help              show this help\n"
        "\n"
        "Exit status: 0 when every input was planned, 2 when any was not (the CSV is still\n"
        "written) or the CSV or a report cannot be written.\n");
    std::fputs(help.toUtf8().constData(), stdout);
}

// The problem column: the input's errors as the command line prints them (each with where in
// the file), one after another.
std::string problemWords(const BatchResult &result)
{
    QStringList lines;
    for (const Problem &p : result.problems)
        if (p.isError())
            lines << ProblemText::line(p);
    return utf8(lines.join(QStringLiteral("; ")));
}

// The report files of the planned inputs: DIR/STEM.pdf, STEM-2.pdf for the second input of
// that stem, so that no report overwrites another's.
std::vector<std::string> reportPaths(const std::vector<BatchResult> &results, const std::filesystem::path &folder)
{
    std::vector<std::string> paths(results.size());
    std::set<std::string> taken;
    for (std::size_t i = 0; i < results.size(); ++i) {
        if (!results[i].ok())
            continue;
        std::string stem = fileStem(results[i].file);
        if (stem.empty())
            stem = "report";
        std::string name = stem + ".pdf";
        for (int n = 2; taken.count(name); ++n)
            name = stem + "-" + std::to_string(n) + ".pdf";
        taken.insert(name);
        paths[i] = (folder / name).string();
    }
    return paths;
}

// Writes the report of each planned input, here on the GUI thread (the report paints with
// the window's widgets and plans through a ProjectDocument). Returns the rows' problem for
// each input whose report could not be written (the reason is on stderr), else empty.
std::vector<std::string> writeReports(const std::vector<BatchResult> &results, const std::filesystem::path &folder,
                                      const std::string &paper)
{
    const std::vector<std::string> paths = reportPaths(results, folder);
    const std::size_t total = std::size_t(std::count_if(results.begin(), results.end(), [](const BatchResult &r) { return r.ok(); }));
    std::vector<std::string> failures(results.size());
    std::size_t done = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
        if (!results[i].ok())
            continue;
        // Read again: the batch keeps only the figures of each input, not the project.
        const Loaded<Project> project = openFile(results[i].file);
        const bool written = !printProblems(project.problems, results[i].file) && project.ok()
                          && writeReportPdf(*project.value, results[i].file, paths[i], paper);
        if (!written)
            failures[i] = utf8(FurrowCli::tr("the report %1 could not be written").arg(QString::fromStdString(paths[i])));
        std::fprintf(stderr, "\r%s", FurrowCli::tr("reports %1 / %2").arg(++done).arg(total).toUtf8().constData());
        std::fflush(stderr);
    }
    if (total > 0)
        std::fputc('\n', stderr);
    return failures;
}

} // namespace

int runBatch(const std::vector<std::string> &argv)
{
    const Arguments args(argv, {"--summary-csv", "--threads", "--report-dir", "--paper"}, {"--help"});
    if (args.flag("--help")) {
        printBatchHelp();
        return kExitOk;
    }
    if (args.positional().empty())
        throw UsageError {utf8(FurrowCli::tr("batch needs at least one project or field file; try furrow-cli batch --help"))};
    const auto summaryFile = args.value("--summary-csv");
    if (!summaryFile)
        throw UsageError {utf8(FurrowCli::tr("batch needs --summary-csv FILE for its results"))};
    const auto reportDir = args.value("--report-dir");
    const std::string paper = args.value("--paper").value_or("a4");
    if (paper != "a4" && paper != "letter")
        throw UsageError {utf8(FurrowCli::tr("--paper expects a4 or letter, not “%1”").arg(QString::fromStdString(paper)))};
    if (reportDir) {
#ifndef FURROW_CLI_REPORTS
        throw UsageError {utf8(FurrowCli::tr("--report-dir needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)"))};
#endif
        // Made before planning, so that a folder that cannot be made costs no planning.
        std::error_code error;
        std::filesystem::create_directories(*reportDir, error);
        if (error || !std::filesystem::is_directory(*reportDir)) {
            const QString reason = QString::fromStdString(error ? error.message() : std::make_error_code(std::errc::not_a_directory).message());
            std::fprintf(stderr, "%s\n",
                         FurrowCli::tr("%1: error: the report folder cannot be made: %2")
                             .arg(QString::fromStdString(*reportDir), reason)
                             .toUtf8()
                             .constData());
            return kExitBadInput;
        }
    }
    BatchOptions options;
    if (const auto threads = args.integer("--threads")) {
        if (*threads < 1)
            throw UsageError {utf8(FurrowCli::tr("--threads expects at least 1, not %1").arg(*threads))};
        options.threads = unsigned(*threads);
    }
    // One line rewritten in place; the workers call this one at a time.
    options.progress = [](std::size_t done, std::size_t total) {
        std::fprintf(stderr, "\r%s", FurrowCli::tr("planned %1 / %2").arg(done).arg(total).toUtf8().constData());
        std::fflush(stderr);
    };

    const std::vector<BatchResult> results = planBatch(args.positional(), options);
    std::fputc('\n', stderr);

    bool anyFailed = false;
    for (const BatchResult &r : results) {
        printProblems(r.problems, r.file);
        anyFailed = anyFailed || !r.ok();
    }
    std::vector<SummaryRow> rows = batchSummaryRows(results, problemWords);
    if (reportDir) {
        const std::vector<std::string> failures = writeReports(results, *reportDir, paper);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            if (failures[i].empty())
                continue;
            rows[i].problem = failures[i]; // planned, so its figures stay
            anyFailed = true;
        }
    }
    SummaryCsvOptions csv;
    csv.problemColumn = true; // the name column holds the file as given
    const std::string text = summaryCsv(rows, csv);
    if (printProblems(writeFileAtomically(*summaryFile, text), *summaryFile))
        return kExitBadInput;
    return anyFailed ? kExitBadInput : kExitOk;
}

} // namespace furrow::cli
