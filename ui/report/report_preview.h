// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "report/report.h"

class QPrintPreviewDialog;
class QWidget;

namespace furrow {

/// A print preview of the report (File ▸ Print…): the pages as printReport() prints them,
/// with the dialog's own Print button and page set-up. The dialog is a child of `parent`
/// (deleted on close); call exec() or open(). The input's objects must outlive it.
QPrintPreviewDialog *createReportPreview(const ReportInput &input, QWidget *parent);

} // namespace furrow
