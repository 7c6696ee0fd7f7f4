// SPDX-License-Identifier: GPL-3.0-or-later
#include "report/report_preview.h"

#include "widgets/project_document.h"

#include <QPrintPreviewDialog>
#include <QPrinter>

namespace furrow {

QPrintPreviewDialog *createReportPreview(const ReportInput &input, QWidget *parent)
{
    auto *dialog = new QPrintPreviewDialog(parent);
    dialog->setObjectName(QStringLiteral("reportPreview"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    if (input.document)
        dialog->setWindowTitle(ReportPainter::tr("Print Preview · %1").arg(input.document->displayName()));
    dialog->printer()->setPageSize(input.pageSize);
    QObject::connect(dialog, &QPrintPreviewDialog::paintRequested, dialog,
                     [input](QPrinter *printer) { printReport(*printer, input); });
    return dialog;
}

} // namespace furrow
