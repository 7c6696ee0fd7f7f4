// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/project.h"

#include <QDateTime>
#include <QObject>
#include <QString>

#include <optional>

class QTimer;

namespace furrow {

class ProjectDocument;

/// Keeps a copy of the unsaved project on disk, so that a crash or a killed process loses
/// nothing: while the document is modified it is written (atomically, as a .furrow file)
/// shortly after every edit and at least every kSaveInterval; saving the project, opening
/// another or closing Furrow normally removes it. The next start finds the copies whose
/// process is gone and offers them back (MainWindow::offerRecovery()).
///
/// One file per running Furrow ("recovery-<pid>.furrow" beside "recovery-<pid>.path", which
/// holds the project's own file name), in the application's data folder.
class RecoveryFile : public QObject {
    Q_OBJECT

public:
    /// Written at least this often while there are unsaved changes. [ms]
    static constexpr int kSaveInterval = 30'000;
    /// An edit is written this long after the last one (a drag is written once it rests). [ms]
    static constexpr int kEditDelay = 1'000;

    explicit RecoveryFile(ProjectDocument *document, QObject *parent = nullptr);
    ~RecoveryFile() override;

    /// Writes the copy now if the project has unsaved changes; removes it if not.
    void update();
    /// Removes this process's copy (a normal close).
    void remove();
    /// This process's copy, whether it exists or not.
    QString path() const;

    /// A copy left by a Furrow that did not close.
    struct Found {
        QString recoveryPath;  ///< the copy
        QString projectFile;   ///< the file the project belonged to; empty when it had none
        QDateTime written;
        Project project;
    };
    /// The newest copy left by a process that no longer runs; copies that cannot be read
    /// are left alone.
    static std::optional<Found> findLeftOver();
    /// Removes a copy found by findLeftOver().
    static void discard(const Found &found);
    /// The folder of the copies.
    static QString folder();

private:
    ProjectDocument *document_;
    QTimer *editTimer_;
    QTimer *intervalTimer_;
};

} // namespace furrow
