// SPDX-License-Identifier: GPL-3.0-or-later
#include "workbench/recovery.h"

#include "io/file_access.h"
#include "io/project_file.h"
#include "widgets/project_document.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTimer>
#include <QUndoStack>

#include <cerrno>
#include <csignal>
#include <sys/types.h>

namespace furrow {

namespace {

const QString kPrefix = QStringLiteral("recovery-");
const QString kProjectSuffix = QStringLiteral(".furrow");
const QString kPathSuffix = QStringLiteral(".path");

QString pathFileOf(const QString &recoveryPath)
{
    return recoveryPath.left(recoveryPath.size() - kProjectSuffix.size()) + kPathSuffix;
}

// Whether the process that wrote a copy still runs (then the copy is its own, not left over).
bool processRuns(qint64 pid)
{
    if (pid == QCoreApplication::applicationPid())
        return true;
    if (pid <= 0)
        return false;
    // Signal 0 only asks whether the process exists; EPERM means it does, as someone else's.
    return ::kill(pid_t(pid), 0) == 0 || errno == EPERM;
}

} // namespace

RecoveryFile::RecoveryFile(ProjectDocument *document, QObject *parent)
    : QObject(parent), document_(document), editTimer_(new QTimer(this)), intervalTimer_(new QTimer(this))
{
    editTimer_->setSingleShot(true);
    editTimer_->setInterval(kEditDelay);
    intervalTimer_->setInterval(kSaveInterval);
    connect(editTimer_, &QTimer::timeout, this, &RecoveryFile::update);
    connect(intervalTimer_, &QTimer::timeout, this, &RecoveryFile::update);
    // Every edit, undo and redo moves the stack's index (or merges into its top step).
    connect(document_->undoStack(), &QUndoStack::indexChanged, editTimer_, qOverload<>(&QTimer::start));
    connect(document_, &ProjectDocument::modifiedChanged, this, [this](bool modified) {
        if (modified) {
            intervalTimer_->start();
            editTimer_->start();
        } else {
            intervalTimer_->stop();
            editTimer_->stop();
            remove(); // saved, reverted, or another project opened
        }
    });
}

// Destroyed in an orderly way (the window closed, Furrow quit): nothing to recover.
RecoveryFile::~RecoveryFile() { remove(); }

QString RecoveryFile::folder() { return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation); }

QString RecoveryFile::path() const
{
    return QDir(folder()).filePath(kPrefix + QString::number(QCoreApplication::applicationPid()) + kProjectSuffix);
}

void RecoveryFile::update()
{
    if (!document_->isModified()) {
        remove();
        return;
    }
    QDir().mkpath(folder());
    const QString projectPath = path();
    // The project's file name first, so that a copy is never without it.
    writeFileAtomically(QFile::encodeName(pathFileOf(projectPath)).toStdString(),
                        document_->fileName().toStdString());
    const Problems problems =
        writeFileAtomically(QFile::encodeName(projectPath).toStdString(), projectToJson(document_->project()));
    if (hasErrors(problems))
        qWarning("Furrow could not write its recovery copy %s", qPrintable(projectPath));
}

void RecoveryFile::remove()
{
    QFile::remove(path());
    QFile::remove(pathFileOf(path()));
}

std::optional<RecoveryFile::Found> RecoveryFile::findLeftOver()
{
    const QRegularExpression name(QStringLiteral("^recovery-(\\d+)\\.furrow$"));
    std::optional<Found> newest;
    const QFileInfoList files = QDir(folder()).entryInfoList({kPrefix + QStringLiteral("*") + kProjectSuffix}, QDir::Files);
    for (const QFileInfo &file : files) {
        const QRegularExpressionMatch match = name.match(file.fileName());
        if (!match.hasMatch() || processRuns(match.captured(1).toLongLong()))
            continue;
        const Loaded<Project> loaded = loadProject(QFile::encodeName(file.absoluteFilePath()).toStdString());
        if (!loaded.ok())
            continue;
        if (newest && newest->written >= file.lastModified())
            continue;
        QString projectFile;
        QFile pathFile(pathFileOf(file.absoluteFilePath()));
        if (pathFile.open(QIODevice::ReadOnly))
            projectFile = QString::fromUtf8(pathFile.readAll());
        newest = Found {file.absoluteFilePath(), projectFile, file.lastModified(), *loaded.value};
    }
    return newest;
}

void RecoveryFile::discard(const Found &found)
{
    QFile::remove(found.recoveryPath);
    QFile::remove(pathFileOf(found.recoveryPath));
}

} // namespace furrow
