// SPDX-License-Identifier: GPL-3.0-or-later
#include "commands/project_commands.h"

#include "widgets/project_document.h"

#include <utility>

namespace furrow {

ProjectEditCommand::ProjectEditCommand(ProjectDocument *document, Change before, Change after, const QString &text,
                                       const QString &mergeKey, quint64 session)
    : QUndoCommand(text), document_(document), before_(std::move(before)), after_(std::move(after)),
      mergeKey_(mergeKey), session_(session)
{
    setObsolete(isNoOp());
}

void ProjectEditCommand::apply(ProjectDocument *document, const Change &change)
{
    if (change.field)
        document->setField(*change.field);
    if (change.machine && change.settings)
        document->setMachineAndSettings(*change.machine, *change.settings);
    else if (change.machine)
        document->setMachine(*change.machine);
    else if (change.settings)
        document->setSettings(*change.settings);
    if (change.name)
        document->setName(QString::fromStdString(*change.name));
}

void ProjectEditCommand::undo() { apply(document_, before_); }

void ProjectEditCommand::redo() { apply(document_, after_); }

bool ProjectEditCommand::mergeWith(const QUndoCommand *other)
{
    if (other->id() != id())
        return false;
    const auto *edit = static_cast<const ProjectEditCommand *>(other);
    if (edit->mergeKey_ != mergeKey_ || edit->session_ != session_)
        return false;
    // The same parts, else undoing the merged step would not restore what the second changed.
    if (edit->after_.field.has_value() != after_.field.has_value()
        || edit->after_.machine.has_value() != after_.machine.has_value()
        || edit->after_.settings.has_value() != after_.settings.has_value()
        || edit->after_.name.has_value() != after_.name.has_value())
        return false;
    after_ = edit->after_;
    setObsolete(isNoOp());
    return true;
}

bool ProjectEditCommand::isNoOp() const
{
    return before_.field == after_.field && before_.machine == after_.machine && before_.settings == after_.settings
        && before_.name == after_.name;
}

} // namespace furrow
