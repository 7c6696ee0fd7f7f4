// SPDX-License-Identifier: GPL-3.0-or-later
#include "preferences/preferences_dialog.h"

#include "preferences/language.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace furrow {

PreferencesDialog::PreferencesDialog(PreferencesStore *store, QWidget *parent)
    : QDialog(parent),
      store_(store),
      language_(new QComboBox(this)),
      restartNote_(new QLabel(tr("The language changes when Furrow is restarted."), this)),
      areaUnit_(new QComboBox(this)),
      snapStep_(new QComboBox(this)),
      buttons_(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::Apply, this))
{
    setObjectName(QStringLiteral("preferencesDialog"));
    setWindowTitle(tr("Preferences"));

    language_->setObjectName(QStringLiteral("languageBox"));
    for (const QString &code : languageCodes())
        language_->addItem(languageName(code), code);
    restartNote_->setObjectName(QStringLiteral("restartNote"));
    restartNote_->setWordWrap(true);

    areaUnit_->setObjectName(QStringLiteral("areaUnitBox"));
    for (const AreaUnit unit : {AreaUnit::SquareMetres, AreaUnit::Hectares})
        areaUnit_->addItem(areaUnitName(unit), QVariant::fromValue(int(unit)));

    snapStep_->setObjectName(QStringLiteral("snapStepBox"));
    const QLocale locale;
    for (const double step : kSnapSteps)
        snapStep_->addItem(step > 0.0 ? tr("%1 m").arg(locale.toString(step)) : tr("Off"), step);

    buttons_->setObjectName(QStringLiteral("buttons"));

    auto *form = new QFormLayout;
    const auto addRow = [this, form](const QString &text, QWidget *control) {
        auto *label = new QLabel(text, this);
        label->setBuddy(control); // Alt+letter
        // A combo box tells assistive technology its current entry, not its label's text.
        control->setAccessibleName(QString(text).remove(QLatin1Char('&')));
        form->addRow(label, control);
    };
    addRow(tr("&Language:"), language_);
    form->addRow(static_cast<QWidget *>(nullptr), restartNote_); // under the language, unlabelled
    addRow(tr("&Area unit:"), areaUnit_);
    addRow(tr("&Snap corners to:"), snapStep_);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addStretch(1);
    layout->addWidget(buttons_);

    // Tab goes down the form, then to the buttons.
    setTabOrder(language_, areaUnit_);
    setTabOrder(areaUnit_, snapStep_);
    setTabOrder(snapStep_, buttons_);

    showPreferences(store_->preferences());
    for (QComboBox *box : {language_, areaUnit_, snapStep_})
        connect(box, &QComboBox::currentIndexChanged, this, &PreferencesDialog::updateState);
    connect(buttons_, &QDialogButtonBox::accepted, this, [this] {
        apply();
        accept();
    });
    connect(buttons_, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(buttons_->button(QDialogButtonBox::Apply), &QPushButton::clicked, this, &PreferencesDialog::apply);
    updateState();
}

Preferences PreferencesDialog::chosen() const
{
    Preferences preferences;
    preferences.language = language_->currentData().toString();
    preferences.areaUnit = AreaUnit(areaUnit_->currentData().toInt());
    preferences.snapStep = snapStep_->currentData().toDouble();
    return preferences;
}

void PreferencesDialog::showPreferences(const Preferences &preferences)
{
    language_->setCurrentIndex(std::max(0, language_->findData(preferences.language)));
    areaUnit_->setCurrentIndex(std::max(0, areaUnit_->findData(int(preferences.areaUnit))));
    snapStep_->setCurrentIndex(std::max(0, snapStep_->findData(preferences.snapStep)));
}

void PreferencesDialog::apply()
{
    store_->setPreferences(chosen());
    updateState();
}

void PreferencesDialog::updateState()
{
    const Preferences preferences = chosen();
    buttons_->button(QDialogButtonBox::Apply)->setEnabled(preferences != store_->preferences());
    restartNote_->setVisible(preferences.language != installedLanguage());
}

} // namespace furrow
