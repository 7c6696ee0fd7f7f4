// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QString>
#include <QStringList>

class QCoreApplication;

namespace furrow {

/// The languages Furrow speaks, as codes: "" (the system's), "en", "bg", "zh_TW".
QStringList languageCodes();
/// A language's name in that language ("Български"), so that anyone finds their own
/// whatever the window speaks; the system's is named in the current language.
QString languageName(const QString &code);

/// Installs Furrow's translation for `code` (":/i18n/furrow_<code>.qm", where the application
/// bundles them) and Qt's own (qtbase_<code> from QLibraryInfo::TranslationsPath), replacing
/// those a previous call installed. An empty code takes the system's language. Where Furrow
/// has no translation for the language, English (furrow_en.qm) supplies the plural forms.
/// Texts already built stay as they are: windows and dialogs opened afterwards speak the new
/// language. Returns whether Furrow's translation for the language was found.
bool installLanguage(QCoreApplication &app, const QString &code);
/// The code installLanguage() was last called with; empty before.
QString installedLanguage();

} // namespace furrow
