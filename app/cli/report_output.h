// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// furrow-cli's PDF report: the window's report module (ui/report) when furrow-cli is built
// with the GUI libraries (FURROW_CLI_REPORTS), and the application that painting needs.

#include "model/project.h"

#include <QCoreApplication>

#include <memory>
#include <string>

namespace furrow::cli {

/// Whether the command line asks for something painted (a PDF report), which needs a
/// QApplication; the other commands run with a QCoreApplication and no display.
bool needsPainting(int argc, char **argv);
/// A QApplication on the offscreen platform (unless QT_QPA_PLATFORM says otherwise) when
/// the command line needs painting and furrow-cli can paint; else a QCoreApplication.
std::unique_ptr<QCoreApplication> makeApplication(int &argc, char **argv);

/// Writes the PDF report of `project` at `path` on `paper` ("a4" or "letter"). Returns false,
/// with the reason (naming the file) on stderr, when it cannot. Throws UsageError for an
/// unknown paper or when furrow-cli was built without the report.
bool writeReportPdf(const Project &project, const std::string &projectFile, const std::string &path,
                    const std::string &paper);

} // namespace furrow::cli
