// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/project_document.h"

#include "commands/project_commands.h"
#include "widgets/plan_runner.h"

#include <QFileInfo>
#include <QUndoStack>

#include <utility>

namespace furrow {

ProjectDocument::ProjectDocument(QObject *parent)
    : QObject(parent), planner_(new PlanRunner(this)), undoStack_(new QUndoStack(this))
{
    undoStack_->setObjectName(QStringLiteral("undoStack"));
    // Undoing back to the saved state makes the project unmodified again.
    connect(undoStack_, &QUndoStack::cleanChanged, this, [this](bool clean) { setModified(!clean); });
    connect(planner_, &PlanRunner::planStarted, this, &ProjectDocument::planStarted);
    connect(planner_, &PlanRunner::planReady, this, &ProjectDocument::planReady);
    connect(planner_, &PlanRunner::planFailed, this, &ProjectDocument::planFailed);
}

std::shared_ptr<const Plan> ProjectDocument::plan() const { return planner_->plan(); }

const Problems &ProjectDocument::planProblems() const
{
    static const Problems none;
    return planner_->isBusy() ? none : planner_->problems();
}

bool ProjectDocument::isPlanning() const { return planner_->isBusy(); }

bool ProjectDocument::isPlanCurrent() const { return planner_->isCurrent(); }

void ProjectDocument::replan() { planner_->request(project_.field, project_.machine, project_.settings); }

QString ProjectDocument::displayName() const
{
    if (!project_.name.empty())
        return QString::fromStdString(project_.name);
    if (!project_.field.name.empty())
        return QString::fromStdString(project_.field.name);
    if (!fileName_.isEmpty())
        return QFileInfo(fileName_).completeBaseName();
    return tr("Untitled");
}

void ProjectDocument::setProject(Project project, const QString &fileName)
{
    project_ = std::move(project);
    const bool fileNameDiffers = fileName_ != fileName;
    fileName_ = fileName;
    // The old project's path must not be drawn over the new field.
    planner_->clear();
    undoStack_->clear();
    ++editSession_;
    emit projectReplaced();
    emit fieldChanged();
    emit machineChanged();
    emit settingsChanged();
    emit nameChanged();
    if (fileNameDiffers)
        emit fileNameChanged(fileName_);
    replan();
    setModified(false);
}

void ProjectDocument::push(std::unique_ptr<ProjectEditCommand> command)
{
    // An edit that changes nothing is no step (and must not mark the project modified).
    if (command->isNoOp())
        return;
    undoStack_->push(command.release()); // the stack owns its commands
}

void ProjectDocument::edit(ProjectEditCommand::Change after, const QString &text, const QString &mergeKey)
{
    // Before: the same parts as the project has them now.
    ProjectEditCommand::Change before;
    if (after.field)
        before.field = project_.field;
    if (after.machine)
        before.machine = project_.machine;
    if (after.settings)
        before.settings = project_.settings;
    if (after.name)
        before.name = project_.name;
    push(std::make_unique<ProjectEditCommand>(this, std::move(before), std::move(after), text, mergeKey, editSession_));
}

void ProjectDocument::editField(Field field, const QString &text, const QString &mergeKey)
{
    edit({.field = std::move(field)}, text, mergeKey);
}

void ProjectDocument::editMachine(Machine machine, const QString &text, const QString &mergeKey)
{
    edit({.machine = std::move(machine)}, text, mergeKey);
}

void ProjectDocument::editSettings(PlanSettings settings, const QString &text, const QString &mergeKey)
{
    edit({.settings = std::move(settings)}, text, mergeKey);
}

void ProjectDocument::editMachineAndSettings(Machine machine, PlanSettings settings, const QString &text)
{
    edit({.machine = std::move(machine), .settings = std::move(settings)}, text, QString());
}

void ProjectDocument::editName(const QString &name, const QString &text, const QString &mergeKey)
{
    edit({.name = name.toStdString()}, text, mergeKey);
}

void ProjectDocument::markSaved()
{
    undoStack_->setClean();
    setModified(false);
}

void ProjectDocument::setField(Field field)
{
    const bool nameDiffers = field.name != project_.field.name;
    project_.field = std::move(field);
    emit fieldChanged();
    if (nameDiffers)
        emit nameChanged();
    replan();
    setModified(true);
}

void ProjectDocument::setMachineAndSettings(Machine machine, PlanSettings settings)
{
    project_.machine = std::move(machine);
    project_.settings = std::move(settings);
    emit machineChanged();
    emit settingsChanged();
    replan(); // once, not once for each
    setModified(true);
}

void ProjectDocument::setMachine(Machine machine)
{
    project_.machine = std::move(machine);
    emit machineChanged();
    replan();
    setModified(true);
}

void ProjectDocument::setSettings(PlanSettings settings)
{
    project_.settings = std::move(settings);
    emit settingsChanged();
    replan();
    setModified(true);
}

void ProjectDocument::setName(const QString &name)
{
    const std::string value = name.toStdString();
    if (value == project_.name)
        return;
    project_.name = value;
    emit nameChanged();
    setModified(true);
}

void ProjectDocument::setFileName(const QString &fileName)
{
    if (fileName == fileName_)
        return;
    fileName_ = fileName;
    emit fileNameChanged(fileName_);
    emit nameChanged();
}

void ProjectDocument::setModified(bool modified)
{
    if (modified == modified_)
        return;
    modified_ = modified;
    emit modifiedChanged(modified_);
}

} // namespace furrow
