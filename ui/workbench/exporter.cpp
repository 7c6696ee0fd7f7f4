// SPDX-License-Identifier: GPL-3.0-or-later
#include "workbench/exporter.h"

#include "io/file_access.h"
#include "io/plan_export.h"
#include "io/report_csv.h"
#include "planning/plan.h"
#include "widgets/field_view.h"
#include "widgets/project_document.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QEventLoop>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFutureWatcher>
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
    {Exporter::Format::PathCsv, "actionExportPathCsv", QT_TRANSLATE_NOOP("furrow::Exporter", "Pa&th as CSV…"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "Save the path sampled along its length: position, heading, kind and gear"),
     QT_TRANSLATE_NOOP("furrow::Exporter", "CSV files (*.csv)"), "csv", "-path", true},
};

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
    connect(document_, &ProjectDocument::planStarted, this, &Exporter::updateActions);
    connect(document_, &ProjectDocument::planReady, this, &Exporter::updateActions);
    connect(document_, &ProjectDocument::planFailed, this, &Exporter::updateActions);
    updateActions();
}

QAction *Exporter::action(Format format) const { return actions_.at(format); }

QString Exporter::withSuffix(const QString &path, const QString &suffix)
{
    if (QFileInfo(path).suffix().compare(suffix, Qt::CaseInsensitive) == 0)
        return path;
    return path + QLatin1Char('.') + suffix;
}

void Exporter::updateActions()
{
    const bool planned = document_->plan() && document_->isPlanCurrent();
    for (const FormatSpec &spec : kFormats)
        if (spec.needsPlan)
            actions_.at(spec.format)->setEnabled(planned);
}

void Exporter::choose(Format format)
{
    const FormatSpec &spec = specOf(format);
    QSettings settings;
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
    case Format::PathCsv:
        problems = runWithProgress(target, [plan, file] { return writeFileAtomically(file, pathCsv(*plan)); });
        break;
    }
    if (hasErrors(problems)) {
        emit failed(target, problems);
        return false;
    }
    emit exported(target);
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
