// SPDX-License-Identifier: GPL-3.0-or-later
// furrow-cli batch FILE...: plans many projects or fields in parallel threads and writes one
// summary CSV with a row per input. Argument parsing and output only; the reading, planning
// and the CSV are core's (planning/batch.h, io/report_csv.h).
#include "cli_common.h"

#include "io/file_access.h"
#include "io/report_csv.h"
#include "planning/batch.h"
#include "text/problem_text.h"

#include <QCoreApplication>
#include <QStringList>

#include <cstdio>

namespace furrow::cli {

namespace {

std::string utf8(const QString &text) { return text.toUtf8().toStdString(); }

void printBatchHelp()
{
    const QString help = FurrowCli::tr(
        "Usage: furrow-cli batch PROJECT_OR_FIELD... --summary-csv FILE [OPTIONS]\n"
        "\n"
        "Plans every project (.furrow) or field file (.csv, .geojson: with the shieh1993 machine\n"
        "and plan) given, several at once, and writes one summary CSV with a row per input in\n"
        "the order given: the file (name), the keys of plan --summary json, the turn counts as\n"
        "turns_<name>, and a last column problem saying why an input was not planned. An input\n"
        "that cannot be read or planned does not stop the others. Progress goes to standard\n"
        "error, then every problem found.\n"
        "\n"
        "  --summary-csv FILE  the summary (RFC 4180, CRLF, C locale); required\n"
        "  --threads N         how many inputs are planned at once (default: one per processor)\n"
        "  --help              show this help\n"
        "\n"
        "Exit status: 0 when every input was planned, 2 when any was not (the CSV is still\n"
        "written) or the CSV cannot be written.\n");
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

} // namespace

int runBatch(const std::vector<std::string> &argv)
{
    const Arguments args(argv, {"--summary-csv", "--threads"}, {"--help"});
    if (args.flag("--help")) {
        printBatchHelp();
        return kExitOk;
    }
    if (args.positional().empty())
        throw UsageError {utf8(FurrowCli::tr("batch needs at least one project or field file; try furrow-cli batch --help"))};
    const auto summaryFile = args.value("--summary-csv");
    if (!summaryFile)
        throw UsageError {utf8(FurrowCli::tr("batch needs --summary-csv FILE for its results"))};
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
    SummaryCsvOptions csv;
    csv.problemColumn = true; // the name column holds the file as given
    const std::string text = summaryCsv(batchSummaryRows(results, problemWords), csv);
    if (printProblems(writeFileAtomically(*summaryFile, text), *summaryFile))
        return kExitBadInput;
    return anyFailed ? kExitBadInput : kExitOk;
}

} // namespace furrow::cli
