// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/project_document.h"

#include <QFileInfo>

#include <utility>

namespace furrow {

ProjectDocument::ProjectDocument(QObject *parent) : QObject(parent) {}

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
    emit projectReplaced();
    emit fieldChanged();
    emit machineChanged();
    emit settingsChanged();
    emit nameChanged();
    if (fileNameDiffers)
        emit fileNameChanged(fileName_);
    setModified(false);
}

void ProjectDocument::setField(Field field)
{
    const bool nameDiffers = field.name != project_.field.name;
    project_.field = std::move(field);
    emit fieldChanged();
    if (nameDiffers)
        emit nameChanged();
    setModified(true);
}

void ProjectDocument::setMachine(Machine machine)
{
    project_.machine = std::move(machine);
    emit machineChanged();
    setModified(true);
}

void ProjectDocument::setSettings(PlanSettings settings)
{
    project_.settings = std::move(settings);
    emit settingsChanged();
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
