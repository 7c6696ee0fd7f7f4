// SPDX-License-Identifier: GPL-3.0-or-later
// furrow: the desktop application. Application setup only; the window does the rest.
#include "preferences/language.h"
#include "preferences/preferences.h"
#include "workbench/main_window.h"
#include "widgets/project_document.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTimer>

int main(int argc, char *argv[])
{
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Furrow"));
    QApplication::setApplicationName(QStringLiteral("furrow"));
    QApplication::setApplicationDisplayName(QStringLiteral("Furrow"));
    QApplication::setApplicationVersion(QStringLiteral(FURROW_VERSION));
    QApplication::setDesktopFileName(QStringLiteral("furrow"));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/furrow.svg")));
    // The user's language (Preferences), else the system's; English supplies the plural forms.
    furrow::installLanguage(app, furrow::PreferencesStore::read().language);

    QCommandLineParser parser;
    parser.setApplicationDescription(
        QApplication::translate("main", "Furrow plans the tillage path of a tractor in a field."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("file"),
                                 QApplication::translate("main", "A project (.furrow) or a field (.csv, .geojson) to open."),
                                 QStringLiteral("[file]"));
    // For looking at the window without a screen: saves a picture of it and quits.
    QCommandLineOption screenshot(QStringLiteral("screenshot"), QString(), QStringLiteral("png"));
    screenshot.setFlags(QCommandLineOption::HiddenFromHelp);
    parser.addOption(screenshot);
    parser.process(app);

    furrow::MainWindow window;
    window.show();
    const QStringList files = parser.positionalArguments();
    // After a crash the unsaved work comes first; else the file asked for, or the example.
    if (!window.offerRecovery()) {
        if (files.isEmpty())
            window.openExample();
        else
            window.openFile(files.first());
    }

    if (parser.isSet(screenshot)) {
        const QString path = parser.value(screenshot);
        // Once the first plan is in (or is known to fail), and after the window has laid
        // itself out and painted.
        const auto grab = [&window, path] {
            QTimer::singleShot(0, &window, [&window, path] {
                const bool saved = window.grab().save(path);
                QApplication::exit(saved ? 0 : 1);
            });
        };
        furrow::ProjectDocument *document = window.document();
        if (document->isPlanning()) {
            QObject::connect(document, &furrow::ProjectDocument::planReady, &window, grab, Qt::SingleShotConnection);
            QObject::connect(document, &furrow::ProjectDocument::planFailed, &window, grab, Qt::SingleShotConnection);
        } else {
            grab();
        }
    }
    return QApplication::exec();
}
