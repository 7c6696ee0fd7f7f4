// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/problem.h"

#include <QObject>
#include <QString>

#include <functional>
#include <map>

class QAction;
class QWidget;

namespace furrow {

class FieldView;
class ProjectDocument;

/// File ▸ Export: every file the window writes besides the project, one action per format.
/// Asks where (in the folder used last, named after the project, the extension added when
/// missing), writes atomically through the same writers as furrow-cli, and shows a progress
/// dialog when a write takes long. The window shows what it says (exported / failed).
class Exporter : public QObject {
    Q_OBJECT
public:
    enum class Format {
        ViewPng,    ///< the view as shown (FieldView::exportPng)
        ViewSvg,    ///< the view as shown, vector
        SummaryCsv, ///< the plan's figures, one row (core summaryCsv)
        PassesCsv,  ///< one row per pass (core passTableCsv)
        PathCsv,    ///< the sampled path (core pathCsv), as furrow-cli plan --path-csv
    };

    Exporter(ProjectDocument *document, FieldView *view, QWidget *window);

    /// The action of File ▸ Export that exports `format` (object name "actionExport…").
    QAction *action(Format format) const;
    /// Writes `format` to `path` (its extension added when missing) and waits for it. False
    /// when there is no current plan to export or the write failed (then failed() was emitted
    /// and nothing of the project was touched).
    bool exportTo(Format format, const QString &path);
    /// Asks for the file, then exportTo().
    void choose(Format format);

    /// `path` ending in ".suffix" (case-insensitive), adding it when missing.
    static QString withSuffix(const QString &path, const QString &suffix);

signals:
    void exported(const QString &path);
    void failed(const QString &path, const furrow::Problems &problems);
    /// Something to show in the status bar (e.g. that there is nothing to export yet).
    void message(const QString &text);

private:
    /// Runs `write` on a worker thread while a progress dialog says what is written; the
    /// window stays drawn. Returns the write's problems.
    Problems runWithProgress(const QString &what, std::function<Problems()> write);
    void updateActions();

    ProjectDocument *document_;
    FieldView *view_;
    QWidget *window_;
    std::map<Format, QAction *> actions_;
};

} // namespace furrow
