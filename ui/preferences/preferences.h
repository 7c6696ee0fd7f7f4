// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "widgets/display_units.h"

#include <QObject>
#include <QString>

#include <array>

namespace furrow {

/// The snapping steps offered for moving corners. [m] 0 is no snapping.
inline constexpr std::array<double, 4> kSnapSteps {0.0, 0.1, 1.0, 10.0};

/// What the user chose in the preferences.
struct Preferences {
    QString language;                     ///< a languageCodes() code; "" is the system's
    AreaUnit areaUnit {kDefaultAreaUnit}; ///< how areas are shown
    double snapStep {0.0};                ///< [m] corners snap to this grid; 0 is off

    bool operator==(const Preferences &) const = default;
};

/// The preferences in QSettings ("preferences/language", "preferences/areaUnit",
/// "preferences/snapStep"). The window keeps one store; the dialog edits through it.
///
/// Setting new preferences writes them, shows areas in the new unit at once
/// (widgets/display_units.h) and emits changed(). The language is for the window to apply:
/// installLanguage() (preferences/language.h) at start-up.
class PreferencesStore : public QObject {
    Q_OBJECT

public:
    /// Reads the preferences from QSettings.
    explicit PreferencesStore(QObject *parent = nullptr);

    const Preferences &preferences() const { return preferences_; }
    /// Stores `preferences`; nothing happens when they are the ones stored.
    void setPreferences(const Preferences &preferences);

    /// The preferences in QSettings now; a value that is not one Furrow offers (a
    /// hand-edited file) reads as its default.
    static Preferences read();

signals:
    void changed(const furrow::Preferences &preferences);

private:
    Preferences preferences_;
};

} // namespace furrow
