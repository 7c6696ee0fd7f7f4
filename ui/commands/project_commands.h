// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/project.h"

#include <QString>
#include <QUndoCommand>

#include <optional>

namespace furrow {

class ProjectDocument;

/// One edit of the project, undoable: the parts it changes (field, machine, settings, name),
/// each as it was before and as it is after. Every edit of the workbench is one of these,
/// pushed through ProjectDocument::edit*() (after Qt's undoframework example and
/// Subsurface's commands/: one entry point, views never change the project directly).
///
/// Consecutive edits with the same merge key, made while the document's edit session is
/// open, merge into one step: a corner dragged from press to release, a spin box edited
/// until it loses focus. ProjectDocument::endEditSession() closes the session.
class ProjectEditCommand : public QUndoCommand {
public:
    /// What the edit changes; unset parts are left alone.
    struct Change {
        std::optional<Field> field;
        std::optional<Machine> machine;
        std::optional<PlanSettings> settings;
        std::optional<std::string> name;
    };

    /// The id of every ProjectEditCommand (QUndoCommand::id()).
    static constexpr int kId = 0x46524f57; // "FROW"

    /// `before` holds the same parts as `after`, as the project has them now.
    ProjectEditCommand(ProjectDocument *document, Change before, Change after, const QString &text,
                       const QString &mergeKey, quint64 session);

    void undo() override;
    void redo() override;
    int id() const override { return mergeKey_.isEmpty() ? -1 : kId; }
    bool mergeWith(const QUndoCommand *other) override;

    const QString &mergeKey() const { return mergeKey_; }
    /// Whether the edit, after merging, changes nothing (QUndoStack then drops it).
    bool isNoOp() const;

private:
    static void apply(ProjectDocument *document, const Change &change);

    ProjectDocument *document_;
    Change before_;
    Change after_;
    QString mergeKey_;
    quint64 session_;
};

} // namespace furrow
