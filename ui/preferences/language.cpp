// SPDX-License-Identifier: GPL-3.0-or-later
#include "preferences/language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QTranslator>

namespace furrow {

namespace {

const QString kTranslationsDirectory = QStringLiteral(":/i18n");
const QString kFallbackTranslation = QStringLiteral(":/i18n/furrow_en.qm");
// The translators installLanguage() made carry this name, so the next call finds them.
const QString kTranslatorName = QStringLiteral("furrowLanguageTranslator");

QString &installedCode()
{
    static QString code;
    return code;
}

} // namespace

QStringList languageCodes()
{
    return {QString(), QStringLiteral("en"), QStringLiteral("bg"), QStringLiteral("zh_TW")};
}

QString languageName(const QString &code)
{
    if (code.isEmpty())
        return QCoreApplication::translate("furrow::Language", "System language");
    if (code == QLatin1String("en"))
        return QStringLiteral("English");
    if (code == QLatin1String("bg"))
        return QStringLiteral("Български");
    if (code == QLatin1String("zh_TW"))
        return QStringLiteral("繁體中文");
    return code;
}

bool installLanguage(QCoreApplication &app, const QString &code)
{
    for (QTranslator *old : app.findChildren<QTranslator *>(kTranslatorName, Qt::FindDirectChildrenOnly)) {
        QCoreApplication::removeTranslator(old);
        old->deleteLater();
    }
    installedCode() = code;

    // QLocale("zh_TW") looks for zh_Hant_TW, zh_TW, zh; the system's QLocale() for its
    // user interface languages in order.
    const QLocale locale = code.isEmpty() ? QLocale() : QLocale(code);
    auto *qt = new QTranslator(&app);
    qt->setObjectName(kTranslatorName);
    if (qt->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                 QLibraryInfo::path(QLibraryInfo::TranslationsPath)))
        QCoreApplication::installTranslator(qt);

    auto *furrow = new QTranslator(&app);
    furrow->setObjectName(kTranslatorName);
    const bool found = furrow->load(locale, QStringLiteral("furrow"), QStringLiteral("_"), kTranslationsDirectory);
    if (found || furrow->load(kFallbackTranslation))
        QCoreApplication::installTranslator(furrow);
    return found;
}

QString installedLanguage() { return installedCode(); }

} // namespace furrow
