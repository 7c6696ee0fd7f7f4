// SPDX-License-Identifier: GPL-3.0-or-later
#include "preferences/preferences.h"

#include "preferences/language.h"

#include <QSettings>

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

const QString kLanguageKey = QStringLiteral("preferences/language");
const QString kAreaUnitKey = QLatin1String(kAreaUnitSettingsKey);
const QString kSnapStepKey = QStringLiteral("preferences/snapStep");
// Steps read back from text compare within this. [m]
constexpr double kSnapStepTolerance = 1e-9;

} // namespace

PreferencesStore::PreferencesStore(QObject *parent) : QObject(parent), preferences_(read())
{
    setAreaUnit(preferences_.areaUnit); // areas show in the stored unit from the start
}

Preferences PreferencesStore::read()
{
    const QSettings settings;
    Preferences preferences;
    const QString language = settings.value(kLanguageKey).toString();
    if (languageCodes().contains(language))
        preferences.language = language;
    preferences.areaUnit = areaUnitFromCode(settings.value(kAreaUnitKey).toString()).value_or(kDefaultAreaUnit);
    // QSettings keeps numbers as text in the C locale; anything else reads as "off".
    bool isNumber = false;
    const double step = settings.value(kSnapStepKey).toString().toDouble(&isNumber);
    const auto offered = std::find_if(kSnapSteps.begin(), kSnapSteps.end(),
                                      [step](double s) { return std::abs(s - step) < kSnapStepTolerance; });
    if (isNumber && offered != kSnapSteps.end())
        preferences.snapStep = *offered;
    return preferences;
}

void PreferencesStore::setPreferences(const Preferences &preferences)
{
    if (preferences == preferences_)
        return;
    preferences_ = preferences;
    QSettings settings;
    settings.setValue(kLanguageKey, preferences.language);
    settings.setValue(kAreaUnitKey, areaUnitCode(preferences.areaUnit));
    settings.setValue(kSnapStepKey, preferences.snapStep);
    setAreaUnit(preferences.areaUnit);
    emit changed(preferences_);
}

} // namespace furrow
