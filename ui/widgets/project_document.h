// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "commands/project_commands.h"
#include "model/project.h"
#include "planning/plan.h"

#include <QObject>
#include <QString>

#include <memory>

class QUndoStack;

namespace furrow {

class PlanRunner;

/// The open project: owns the Field, Machine and PlanSettings and announces every change.
///
/// Views only listen to its signals; every edit a user makes goes through edit*(), which
/// pushes an undoable ProjectEditCommand onto undoStack(); the commands call the set*()
/// setters. So there is one place where the project changes and one place that says so. Every change of the field, machine or settings re-plans off the GUI
/// thread (PlanRunner); the document keeps the last good plan and why the newest failed.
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

    /// Replaces the whole project (a file was opened, New, Revert). Not a modification;
    /// clears the undo history.
    void setProject(Project project, const QString &fileName);

    /// The undo history of this project's edits; clean when it matches the file.
    QUndoStack *undoStack() const { return undoStack_; }

    /// Undoable edits, each one step named `text` ("Move corner 3"). Edits with the same
    /// non-empty `mergeKey` merge into one step until endEditSession() (a drag, a spin box
    /// being typed into). An edit that changes nothing pushes nothing.
    void editField(Field field, const QString &text, const QString &mergeKey = QString());
    void editMachine(Machine machine, const QString &text, const QString &mergeKey = QString());
    void editSettings(PlanSettings settings, const QString &text, const QString &mergeKey = QString());
    /// Machine and settings together in one step (a preset, a scenario loaded).
    void editMachineAndSettings(Machine machine, PlanSettings settings, const QString &text);
    void editName(const QString &name, const QString &text, const QString &mergeKey = QString());
    /// Ends the current merge session: the next edit is a step of its own, whatever its key.
    void endEditSession() { ++editSession_; }

    /// The setters the undo commands call: they change the project and announce it, with no
    /// undo step. Views use edit*().
    void setField(Field field);
    void setMachine(Machine machine);
    /// Both, planned once.
    void setMachineAndSettings(Machine machine, PlanSettings settings);
    void setSettings(PlanSettings settings);
    void setName(const QString &name);
    void setFileName(const QString &fileName);
    void setModified(bool modified);
    /// The project was saved: marks the undo history clean and the project unmodified.
    void markSaved();

    /// The last plan that could be made (of older inputs while planning or after a
    /// failure); null before the first, and after another project was opened until its
    /// first plan is ready.
    std::shared_ptr<const Plan> plan() const;
    /// Why the current inputs cannot be planned; empty when they can or while planning.
    const Problems &planProblems() const;
    bool isPlanning() const;
    /// Whether plan() is the plan of the current inputs.
    bool isPlanCurrent() const;
    PlanRunner *planRunner() const { return planner_; }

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
    /// Planning the current inputs began; plan() is out of date (or null).
    void planStarted();
    /// plan() is the plan of the current inputs.
    void planReady();
    /// The current inputs cannot be planned; plan() stays the last good one.
    void planFailed(const furrow::Problems &problems);

private:
    void replan();
    void push(std::unique_ptr<ProjectEditCommand> command);
    void edit(ProjectEditCommand::Change after, const QString &text, const QString &mergeKey);

    PlanRunner *planner_;
    QUndoStack *undoStack_;
    quint64 editSession_ {0};
    Project project_;
    QString fileName_;
    bool modified_ {false};
};

} // namespace furrow
