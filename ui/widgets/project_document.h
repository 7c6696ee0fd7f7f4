// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/project.h"

#include <QObject>
#include <QString>

namespace furrow {

/// The open project: owns the Field, Machine and PlanSettings and announces every change.
///
/// Views only listen to its signals; edits go through its setters (later through undo
/// commands that call them), so there is one place where the project changes and one
/// place that says so.
class ProjectDocument : public QObject {
    Q_OBJECT

public:
    explicit ProjectDocument(QObject *parent = nullptr);

    const Project &project() const { return project_; }
    const Field &field() const { return project_.field; }
    const Machine &machine() const { return project_.machine; }
    const PlanSettings &settings() const { return project_.settings; }

    /// The file the project came from or was last saved to; empty for a new project or
    /// the bundled example.
    QString fileName() const { return fileName_; }
    /// Whether the project changed since it was opened or saved.
    bool isModified() const { return modified_; }
    /// What to call the project: its name, else the field's, else the file's, else "Untitled".
    QString displayName() const;

    /// Replaces the whole project (a file was opened). Not a modification.
    void setProject(Project project, const QString &fileName);
    void setField(Field field);
    void setMachine(Machine machine);
    void setSettings(PlanSettings settings);
    void setName(const QString &name);
    void setFileName(const QString &fileName);
    void setModified(bool modified);

signals:
    /// A different project was put in place; views reset (fit the field, clear selections).
    void projectReplaced();
    /// The field, machine or settings changed, also after projectReplaced().
    void fieldChanged();
    void machineChanged();
    void settingsChanged();
    /// The display name may have changed.
    void nameChanged();
    void fileNameChanged(const QString &fileName);
    void modifiedChanged(bool modified);

private:
    Project project_;
    QString fileName_;
    bool modified_ {false};
};

} // namespace furrow
