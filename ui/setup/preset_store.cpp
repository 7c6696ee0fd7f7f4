// SPDX-License-Identifier: GPL-3.0-or-later
#include "setup/preset_store.h"

#include "io/project_file.h"
#include "model/presets.h"
#include "model/project.h"

#include <QSettings>
#include <QUrl>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace furrow {

namespace {

const QString kGroup = QStringLiteral("presets");

// The project format needs a field and checks the start node against it; a preset has no
// field of its own, so it is stored with a regular polygon of as many corners as its start
// node needs. Reading ignores it.
constexpr double kCarrierFieldRadius = 1000.0; // [m]
constexpr int kLeastFieldCorners = 3;

Field carrierField(int startNode)
{
    const int corners = std::max(kLeastFieldCorners, startNode);
    Field field;
    field.name = "preset";
    for (int i = 0; i < corners; ++i) {
        const double angle = 2.0 * std::numbers::pi * double(i) / double(corners);
        field.boundary.emplace_back(kCarrierFieldRadius * std::cos(angle), kCarrierFieldRadius * std::sin(angle));
    }
    return field;
}

QString settingsKey(const QString &name) { return QString::fromLatin1(QUrl::toPercentEncoding(name)); }

QString nameOfKey(const QString &key) { return QUrl::fromPercentEncoding(key.toLatin1()); }

} // namespace

PresetStore::PresetStore(QObject *parent) : QObject(parent) { reload(); }

void PresetStore::reload()
{
    presets_.clear();
    for (const Preset &preset : furrow::presets())
        presets_.push_back({QString::fromStdString(preset.name), preset.machine, preset.settings, true});

    std::vector<NamedPreset> user;
    QSettings settings;
    settings.beginGroup(kGroup);
    for (const QString &key : settings.childKeys()) {
        const QString name = nameOfKey(key);
        const std::string text = settings.value(key).toString().toStdString();
        Loaded<Project> loaded = projectFromJson(text, "presets/" + name.toStdString());
        // An entry another version wrote, or one edited by hand, is skipped, not lost.
        if (!loaded.ok() || name.trimmed().isEmpty() || isBuiltIn(name))
            continue;
        user.push_back({name, loaded.value->machine, loaded.value->settings, false});
    }
    settings.endGroup();
    std::sort(user.begin(), user.end(),
              [](const NamedPreset &a, const NamedPreset &b) { return a.name.localeAwareCompare(b.name) < 0; });
    presets_.insert(presets_.end(), user.begin(), user.end());
    emit changed();
}

const NamedPreset *PresetStore::find(const QString &name) const
{
    for (const NamedPreset &preset : presets_)
        if (preset.name == name)
            return &preset;
    return nullptr;
}

bool PresetStore::isBuiltIn(const QString &name) const
{
    // As --preset finds them: by name or key, whatever the case.
    return furrow::findPreset(name.trimmed().toStdString()).has_value();
}

QString PresetStore::nameProblem(const QString &name) const
{
    const QString trimmed = name.trimmed();
    if (trimmed.isEmpty())
        return tr("Give the preset a name.");
    if (isBuiltIn(trimmed))
        return tr("“%1” is the name of a built-in preset; choose another name.").arg(trimmed);
    return QString();
}

bool PresetStore::save(const QString &name, const Machine &machine, const PlanSettings &settings)
{
    if (!nameProblem(name).isEmpty())
        return false;
    const QString trimmed = name.trimmed();
    Project project;
    project.name = trimmed.toStdString();
    project.field = carrierField(settings.startNode);
    project.machine = machine;
    project.settings = settings;
    QSettings store;
    store.beginGroup(kGroup);
    store.setValue(settingsKey(trimmed), QString::fromStdString(projectToJson(project)));
    store.endGroup();
    store.sync();
    reload();
    return true;
}

bool PresetStore::rename(const QString &from, const QString &to)
{
    const NamedPreset *preset = find(from);
    const QString trimmed = to.trimmed();
    if (!preset || preset->builtIn || !nameProblem(trimmed).isEmpty())
        return false;
    if (trimmed == from)
        return true;
    if (find(trimmed))
        return false;
    QSettings store;
    store.beginGroup(kGroup);
    const QVariant value = store.value(settingsKey(from));
    store.setValue(settingsKey(trimmed), value);
    store.remove(settingsKey(from));
    store.endGroup();
    store.sync();
    reload();
    return true;
}

bool PresetStore::remove(const QString &name)
{
    const NamedPreset *preset = find(name);
    if (!preset || preset->builtIn)
        return false;
    QSettings store;
    store.beginGroup(kGroup);
    store.remove(settingsKey(name));
    store.endGroup();
    store.sync();
    reload();
    return true;
}

} // namespace furrow
