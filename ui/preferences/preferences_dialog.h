// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "preferences/preferences.h"

#include <QDialog>

class QComboBox;
class QDialogButtonBox;
class QLabel;

namespace furrow {

/// The preferences: the language, the unit of areas, the snapping step for corners.
///
/// Shows the store's preferences; OK and Apply write the chosen ones through the store,
/// Cancel leaves what was last applied. A language other than the one the window speaks
/// takes effect when Furrow is restarted, as the note beside it says: the window's texts
/// are built once. Areas and snapping change at once.
class PreferencesDialog : public QDialog {
    Q_OBJECT

public:
    explicit PreferencesDialog(PreferencesStore *store, QWidget *parent = nullptr);

    /// What the controls show now.
    Preferences chosen() const;

private:
    void showPreferences(const Preferences &preferences);
    void apply();
    void updateState();

    PreferencesStore *store_;
    QComboBox *language_;
    QLabel *restartNote_;
    QComboBox *areaUnit_;
    QComboBox *snapStep_;
    QDialogButtonBox *buttons_;
};

} // namespace furrow
