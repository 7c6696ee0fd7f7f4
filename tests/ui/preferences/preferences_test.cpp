// SPDX-License-Identifier: GPL-3.0-or-later
// The preferences: the dialog writes what the user chose through the store into QSettings
// and shows what is stored; every control is named by its label and reached by keyboard;
// a new language is announced as taking effect on restart; areas are worded in the chosen
// unit, in the field view's title and the plan's figures at once; installLanguage() makes
// tr() speak the language, with Qt's own strings, and replaces the last one installed.
#include "io/project_file.h"
#include "preferences/language.h"
#include "preferences/preferences.h"
#include "preferences/preferences_dialog.h"
#include "widgets/display_units.h"
#include "widgets/field_painter.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QAccessible>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QLabel>
#include <QLibraryInfo>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTranslator>

using namespace furrow;

namespace {

QComboBox *box(const QDialog &dialog, const char *name)
{
    return dialog.findChild<QComboBox *>(QLatin1String(name));
}

QPushButton *button(const QDialog &dialog, QDialogButtonBox::StandardButton which)
{
    auto *buttons = dialog.findChild<QDialogButtonBox *>(QStringLiteral("buttons"));
    return buttons ? buttons->button(which) : nullptr;
}

// Picks the entry of a combo box holding `data`, as a user would: with the arrow keys.
bool choose(QComboBox *combo, const QVariant &data)
{
    const int target = combo->findData(data);
    if (target < 0)
        return false;
    combo->setFocus();
    while (combo->currentIndex() < target)
        QTest::keyClick(combo, Qt::Key_Down);
    while (combo->currentIndex() > target)
        QTest::keyClick(combo, Qt::Key_Up);
    return combo->currentIndex() == target;
}

} // namespace

class PreferencesTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void defaultsAndBadValues();
    void okWritesTheStore();
    void applyAndCancel();
    void dialogShowsWhatIsStored();
    void controlsNamedByTheirLabels();
    void keyboardReachesEveryControl();
    void restartNoteForANewLanguage();
    void areaTextFollowsTheUnit_data();
    void areaTextFollowsTheUnit();
    void figuresFollowTheUnitAtOnce();
    void installLanguageTranslates();
    void cleanupTestCase();
};

void PreferencesTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-preferences"));
}

void PreferencesTest::init()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    QSettings().clear();
    setAreaUnit(kDefaultAreaUnit);
}

void PreferencesTest::defaultsAndBadValues()
{
    QCOMPARE(PreferencesStore::read(), Preferences {});
    QCOMPARE(Preferences {}.snapStep, 0.0);
    QSettings settings;
    settings.setValue(QStringLiteral("preferences/language"), QStringLiteral("tlh"));
    settings.setValue(QStringLiteral("preferences/areaUnit"), QStringLiteral("acres"));
    settings.setValue(QStringLiteral("preferences/snapStep"), QStringLiteral("0.5"));
    QCOMPARE(PreferencesStore::read(), Preferences {});
    settings.setValue(QStringLiteral("preferences/snapStep"), QStringLiteral("banana"));
    QCOMPARE(PreferencesStore::read().snapStep, 0.0);
    settings.setValue(QStringLiteral("preferences/language"), QStringLiteral("zh_TW"));
    settings.setValue(QStringLiteral("preferences/areaUnit"), QStringLiteral("m2"));
    settings.setValue(QStringLiteral("preferences/snapStep"), QStringLiteral("10"));
    const Preferences read = PreferencesStore::read();
    QCOMPARE(read.language, QStringLiteral("zh_TW"));
    QCOMPARE(read.areaUnit, AreaUnit::SquareMetres);
    QCOMPARE(read.snapStep, 10.0);
}

void PreferencesTest::okWritesTheStore()
{
    PreferencesStore store;
    QSignalSpy changed(&store, &PreferencesStore::changed);
    QSignalSpy unitChanged(DisplayUnits::instance(), &DisplayUnits::areaUnitChanged);
    PreferencesDialog dialog(&store);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QVERIFY(choose(box(dialog, "languageBox"), QStringLiteral("bg")));
    QVERIFY(choose(box(dialog, "areaUnitBox"), int(AreaUnit::SquareMetres)));
    QVERIFY(choose(box(dialog, "snapStepBox"), 0.1));
    QCOMPARE(changed.count(), 0); // nothing is applied before OK
    QTest::mouseClick(button(dialog, QDialogButtonBox::Ok), Qt::LeftButton);

    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QVERIFY(!dialog.isVisible());
    QCOMPARE(changed.count(), 1);
    const Preferences expected {QStringLiteral("bg"), AreaUnit::SquareMetres, 0.1};
    QCOMPARE(changed.first().first().value<Preferences>(), expected);
    QCOMPARE(store.preferences(), expected);
    const QSettings settings;
    QCOMPARE(settings.value(QStringLiteral("preferences/language")).toString(), QStringLiteral("bg"));
    QCOMPARE(settings.value(QStringLiteral("preferences/areaUnit")).toString(), QStringLiteral("m2"));
    QCOMPARE(settings.value(QStringLiteral("preferences/snapStep")).toDouble(), 0.1);
    QCOMPARE(PreferencesStore::read(), expected);
    // Areas show in the new unit at once.
    QCOMPARE(areaUnit(), AreaUnit::SquareMetres);
    QCOMPARE(unitChanged.count(), 1);
}

void PreferencesTest::applyAndCancel()
{
    PreferencesStore store;
    QSignalSpy changed(&store, &PreferencesStore::changed);
    PreferencesDialog dialog(&store);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QPushButton *apply = button(dialog, QDialogButtonBox::Apply);
    QVERIFY(apply);
    QVERIFY(!apply->isEnabled()); // nothing to apply yet

    QVERIFY(choose(box(dialog, "snapStepBox"), 1.0));
    QVERIFY(apply->isEnabled());
    QTest::mouseClick(apply, Qt::LeftButton);
    QCOMPARE(changed.count(), 1);
    QCOMPARE(store.preferences().snapStep, 1.0);
    QCOMPARE(PreferencesStore::read().snapStep, 1.0);
    QVERIFY(dialog.isVisible()); // Apply keeps the dialog open
    QVERIFY(!apply->isEnabled());

    QVERIFY(choose(box(dialog, "snapStepBox"), 10.0));
    QVERIFY(choose(box(dialog, "areaUnitBox"), int(AreaUnit::SquareMetres)));
    QTest::mouseClick(button(dialog, QDialogButtonBox::Cancel), Qt::LeftButton);
    QCOMPARE(dialog.result(), int(QDialog::Rejected));
    QCOMPARE(changed.count(), 1);
    QCOMPARE(PreferencesStore::read().snapStep, 1.0);
    QCOMPARE(PreferencesStore::read().areaUnit, kDefaultAreaUnit);
    QCOMPARE(areaUnit(), kDefaultAreaUnit);
}

void PreferencesTest::dialogShowsWhatIsStored()
{
    {
        PreferencesStore store;
        store.setPreferences({QStringLiteral("zh_TW"), AreaUnit::SquareMetres, 10.0});
    }
    PreferencesStore store; // a new start reads them back
    PreferencesDialog dialog(&store);
    QCOMPARE(box(dialog, "languageBox")->currentData().toString(), QStringLiteral("zh_TW"));
    QCOMPARE(box(dialog, "languageBox")->currentText(), QStringLiteral("繁體中文"));
    QCOMPARE(box(dialog, "areaUnitBox")->currentData().toInt(), int(AreaUnit::SquareMetres));
    QCOMPARE(box(dialog, "snapStepBox")->currentData().toDouble(), 10.0);
    QCOMPARE(box(dialog, "snapStepBox")->currentText(), QStringLiteral("10 m"));
    QCOMPARE(dialog.chosen(), store.preferences());
    QCOMPARE(areaUnit(), AreaUnit::SquareMetres);
    // Every language Furrow speaks is offered, and every step.
    QCOMPARE(box(dialog, "languageBox")->count(), int(languageCodes().size()));
    QCOMPARE(box(dialog, "snapStepBox")->count(), int(kSnapSteps.size()));
    QCOMPARE(box(dialog, "snapStepBox")->itemText(0), QStringLiteral("Off"));
    QCOMPARE(box(dialog, "snapStepBox")->itemText(1), QStringLiteral("0.1 m"));
}

void PreferencesTest::controlsNamedByTheirLabels()
{
    PreferencesStore store;
    PreferencesDialog dialog(&store);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    QStringList named;
    for (const QLabel *label : dialog.findChildren<QLabel *>()) {
        if (!label->buddy())
            continue;
        const QString text = label->text().remove(QLatin1Char('&'));
        QCOMPARE(label->buddy()->accessibleName(), text);
        // Assistive technology on Linux reads a combo box's label through this relation:
        // "the label of" this control.
        QAccessibleInterface *accessible = QAccessible::queryAccessibleInterface(label->buddy());
        QVERIFY(accessible);
        bool labelled = false;
        for (const auto &[other, relation] : accessible->relations(QAccessible::Label))
            labelled = labelled || (other->object() == label && other->text(QAccessible::Name) == text);
        QVERIFY2(labelled, qPrintable(text));
        named << label->buddy()->objectName();
    }
    named.sort();
    QCOMPARE(named, (QStringList {QStringLiteral("areaUnitBox"), QStringLiteral("languageBox"),
                                  QStringLiteral("snapStepBox")}));
}

void PreferencesTest::keyboardReachesEveryControl()
{
    PreferencesStore store;
    PreferencesDialog dialog(&store);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowActive(&dialog));
    QComboBox *language = box(dialog, "languageBox");
    QComboBox *unit = box(dialog, "areaUnitBox");
    QComboBox *snap = box(dialog, "snapStepBox");
    QTRY_COMPARE(QApplication::focusWidget(), language); // the first control has the focus
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), unit);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
    QCOMPARE(QApplication::focusWidget(), snap);
    // The labels' mnemonics jump to their controls.
    QTest::keyClick(&dialog, Qt::Key_L, Qt::AltModifier);
    QCOMPARE(QApplication::focusWidget(), language);
    QTest::keyClick(&dialog, Qt::Key_S, Qt::AltModifier);
    QCOMPARE(QApplication::focusWidget(), snap);
    // Choose by keyboard and confirm with Enter: the default button is OK.
    QTest::keyClick(snap, Qt::Key_Down);
    QTest::keyClick(snap, Qt::Key_Return);
    QCOMPARE(dialog.result(), int(QDialog::Accepted));
    QCOMPARE(store.preferences().snapStep, kSnapSteps[1]);
}

void PreferencesTest::restartNoteForANewLanguage()
{
    installLanguage(*QCoreApplication::instance(), QStringLiteral("en"));
    PreferencesStore store;
    store.setPreferences({QStringLiteral("en"), kDefaultAreaUnit, 0.0});
    PreferencesDialog dialog(&store);
    dialog.show();
    QVERIFY(QTest::qWaitForWindowExposed(&dialog));
    auto *note = dialog.findChild<QLabel *>(QStringLiteral("restartNote"));
    QVERIFY(note);
    QCOMPARE(note->text(), QStringLiteral("The language changes when Furrow is restarted."));
    QVERIFY(!note->isVisible()); // the language the window speaks
    QVERIFY(choose(box(dialog, "languageBox"), QStringLiteral("bg")));
    QVERIFY(note->isVisible());
    QTest::mouseClick(button(dialog, QDialogButtonBox::Apply), Qt::LeftButton);
    QVERIFY(note->isVisible()); // applied, still waiting for the restart
    QCOMPARE(installedLanguage(), QStringLiteral("en"));
    QVERIFY(choose(box(dialog, "languageBox"), QStringLiteral("en")));
    QVERIFY(!note->isVisible());
}

void PreferencesTest::areaTextFollowsTheUnit_data()
{
    QTest::addColumn<double>("squareMetres");
    QTest::addColumn<int>("unit");
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("expected");
    const int ha = int(AreaUnit::Hectares);
    const int m2 = int(AreaUnit::SquareMetres);
    QTest::newRow("hectares") << 13'300.0 << ha << "en_US" << "1.33 ha";
    QTest::newRow("many hectares") << 1'234'567.0 << ha << "en_US" << "123.46 ha";
    QTest::newRow("below a hectare") << 870.0 << ha << "en_US" << "0.0870 ha";
    QTest::newRow("a corner tip") << 4.25 << ha << "en_US" << "0.000425 ha";
    QTest::newRow("hectares, German") << 13'300.0 << ha << "de_DE" << "1,33 ha";
    QTest::newRow("square metres") << 13'300.0 << m2 << "en_US" << "13,300 m²";
    QTest::newRow("square metres, German") << 13'300.0 << m2 << "de_DE" << "13.300 m²";
    QTest::newRow("a few square metres") << 4.25 << m2 << "en_US" << "4.25 m²";
    QTest::newRow("nothing") << 0.0 << m2 << "en_US" << "0.00 m²";
}

void PreferencesTest::areaTextFollowsTheUnit()
{
    QFETCH(double, squareMetres);
    QFETCH(int, unit);
    QFETCH(QString, locale);
    QFETCH(QString, expected);
    const QLocale l(locale);
    QCOMPARE(areaText(squareMetres, AreaUnit(unit), l), expected);
    // The field view's title and the plan's figures word areas in the chosen unit.
    setAreaUnit(AreaUnit(unit));
    QCOMPARE(FieldPainter::areaText(squareMetres, l), expected);
    QCOMPARE(areaText(squareMetres, l), expected);
}

void PreferencesTest::figuresFollowTheUnitAtOnce()
{
    const Loaded<Project> loaded = loadProject(FURROW_EXAMPLES_DIR "/shieh1993-hexagon.furrow");
    QVERIFY(loaded.ok());
    ProjectDocument document;
    StatisticsPanel panel(&document);
    document.setProject(*loaded.value, QString());
    QTRY_VERIFY_WITH_TIMEOUT(document.plan() && !document.isPlanning(), 60'000);
    const double fieldArea = document.plan()->statistics.fieldArea;
    const QLocale locale;
    QTRY_COMPARE(panel.valueText(QStringLiteral("fieldArea")), areaText(fieldArea, AreaUnit::Hectares, locale));
    QVERIFY(panel.valueText(QStringLiteral("fieldArea")).endsWith(QStringLiteral(" ha")));

    PreferencesStore store;
    store.setPreferences({QString(), AreaUnit::SquareMetres, 0.0});
    QCOMPARE(panel.valueText(QStringLiteral("fieldArea")), areaText(fieldArea, AreaUnit::SquareMetres, locale));
    QVERIFY(panel.valueText(QStringLiteral("fieldArea")).endsWith(QStringLiteral(" m²")));
    QCOMPARE(panel.valueText(QStringLiteral("workedArea")),
             areaText(document.plan()->statistics.workedArea, AreaUnit::SquareMetres, locale));
}

void PreferencesTest::installLanguageTranslates()
{
    QCoreApplication &app = *QCoreApplication::instance();
    const QString english = FieldPainter::tr("%n corner(s)", nullptr, 6);

    QVERIFY(installLanguage(app, QStringLiteral("bg")));
    QCOMPARE(installedLanguage(), QStringLiteral("bg"));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 6), QStringLiteral("6 ъгъла"));
    // Qt's own buttons speak it too.
    QTranslator qtBulgarian;
    QVERIFY(qtBulgarian.load(QStringLiteral("qtbase_bg"), QLibraryInfo::path(QLibraryInfo::TranslationsPath)));
    const QString cancel = qtBulgarian.translate("QPlatformTheme", "Cancel");
    QVERIFY(!cancel.isEmpty() && cancel != QStringLiteral("Cancel"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), cancel);

    QVERIFY(installLanguage(app, QStringLiteral("zh_TW")));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 6), QStringLiteral("6 個節點"));

    // English replaces the rest, with its plural forms.
    QVERIFY(installLanguage(app, QStringLiteral("en")));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 1), QStringLiteral("1 corner"));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 6), QStringLiteral("6 corners"));
    QCOMPARE(QCoreApplication::translate("QPlatformTheme", "Cancel"), QStringLiteral("Cancel"));

    // A language Furrow does not speak falls back to English.
    QVERIFY(!installLanguage(app, QStringLiteral("tlh")));
    QCOMPARE(FieldPainter::tr("%n corner(s)", nullptr, 1), QStringLiteral("1 corner"));
    QVERIFY(english != QStringLiteral("6 ъгъла"));
}

void PreferencesTest::cleanupTestCase() { QSettings().clear(); }

QTEST_MAIN(PreferencesTest)
#include "preferences_test.moc"
