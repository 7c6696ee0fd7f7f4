// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/plan_settings.h"

#include <QObject>
#include <QString>

#include <vector>

namespace furrow {

/// A machine with its plan settings under a name people chose or the program ships.
struct NamedPreset {
    QString name;
    Machine machine;
    PlanSettings settings;
    bool builtIn {false}; ///< core's presets(): cannot be renamed or deleted
};

/// The presets the setup panel offers: core's built-in ones, then the user's own.
///
/// The user's presets live in QSettings, group "presets", one key per preset (its name,
/// percent-encoded, since QSettings reads '/' as a group separator), each holding the
/// .furrow project JSON of core/io, so a preset is read and checked like a project file.
/// An entry that cannot be read is skipped and left in place, never deleted.
class PresetStore : public QObject {
    Q_OBJECT

public:
    /// Reads the user's presets from QSettings.
    explicit PresetStore(QObject *parent = nullptr);

    /// Built-in presets first (in core's order), then the user's, by name.
    const std::vector<NamedPreset> &presets() const { return presets_; }
    /// The preset of that name, or null.
    const NamedPreset *find(const QString &name) const;
    bool isBuiltIn(const QString &name) const;

    /// Why `name` cannot be the name of a user preset (empty, a built-in preset's name);
    /// empty when it can. Names are taken as trimmed.
    QString nameProblem(const QString &name) const;

    /// Stores the user preset `name`, replacing a user preset of that name. False (and
    /// nothing stored) when nameProblem(name) is not empty.
    bool save(const QString &name, const Machine &machine, const PlanSettings &settings);
    /// False when `from` is not a user preset, `to` has a nameProblem() or names another
    /// preset.
    bool rename(const QString &from, const QString &to);
    /// False when `name` is not a user preset.
    bool remove(const QString &name);

    /// Reads QSettings again (another window may have changed them).
    void reload();

signals:
    /// presets() changed.
    void changed();

private:
    std::vector<NamedPreset> presets_;
};

} // namespace furrow
