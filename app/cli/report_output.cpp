// SPDX-License-Identifier: GPL-3.0-or-later
#include "report_output.h"

#include "cli_common.h"

#ifdef FURROW_CLI_REPORTS
#include "report/report.h"
#include "widgets/project_document.h"

#include <QApplication>
#include <QPageSize>
#include <QTranslator>
#endif

#include <cstdio>
#include <cstring>

namespace furrow::cli {

namespace {

// The options whose output is painted.
const char *const kPaintingOptions[] = {"--report-pdf", "--report-dir"};

} // namespace

bool needsPainting(int argc, char **argv)
{
    for (int i = 1; i < argc; ++i)
        for (const char *option : kPaintingOptions)
            if (std::strcmp(argv[i], option) == 0)
                return true;
    return false;
}

std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv)
{
#ifdef FURROW_CLI_REPORTS
    if (needsPainting(argc, argv)) {
        // A command-line tool paints without a display; the platform is read when the
        // application is made.
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        return std::make_unique<QApplication>(argc, argv);
    }
#endif
    return std::make_unique<QCoreApplication>(argc, argv);
}

bool writeReportPdf(const Project &project, const std::string &projectFile, const std::string &path,
                    const std::string &paper)
{
#ifdef FURROW_CLI_REPORTS
    if (paper != "a4" && paper != "letter")
        throw UsageError {FurrowCli::tr("--paper expects a4 or letter, not “%1”")
                              .arg(QString::fromStdString(paper))
                              .toUtf8()
                              .toStdString()};
    // English supplies the plural forms ("6 corners"), as in the window.
    QTranslator english;
    if (english.load(QStringLiteral(":/i18n/furrow_en.qm")))
        QCoreApplication::installTranslator(&english);
    ProjectDocument document;
    const Problems problems = planForReport(document, project, QString::fromStdString(projectFile));
    if (printProblems(problems, path))
        return false;
    ReportInput input;
    input.document = &document;
    input.pageSize = QPageSize(paper == "letter" ? QPageSize::Letter : QPageSize::A4);
    const QString error = writePdfReport(QString::fromStdString(path), input);
    if (!error.isEmpty()) {
        std::fprintf(stderr, "%s\n", error.toUtf8().constData());
        return false;
    }
    return true;
#else
    Q_UNUSED(project);
    Q_UNUSED(projectFile);
    Q_UNUSED(path);
    Q_UNUSED(paper);
    throw UsageError {FurrowCli::tr("--report-pdf needs furrow-cli built with the desktop libraries (FURROW_BUILD_GUI)")
                          .toUtf8()
                          .toStdString()};
#endif
}

} // namespace furrow::cli
