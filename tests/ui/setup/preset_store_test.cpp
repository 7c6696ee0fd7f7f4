// SPDX-License-Identifier: GPL-3.0-or-later
// PresetStore: the built-in presets are core's and cannot be renamed or deleted; the
// user's presets survive a restart (a new store reading QSettings) with every value,
// whatever their names hold; an entry that cannot be read is skipped and left alone.
#include "geometry/vec2.h"
#include "model/presets.h"
#include "setup/preset_store.h"

#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

using namespace furrow;

namespace {

// A machine and settings unlike the defaults in every value a preset keeps.
NamedPreset unusualPreset(const QString &name)
{
    NamedPreset preset;
    preset.name = name;
    Machine &m = preset.machine;
    m.name = "Deep plough";
    m.tractorLength = 4.25;
    m.tractorWidth = 2.125;
    m.forwardSpeed = fromKmh(8.5);
    m.reverseSpeed = fromKmh(2.5);
    m.turningSpeed = fromKmh(4.0);
    m.gearShiftTime = 3.5;
    m.turningRadius = 4.5;
    m.implementWidth = 4.0;
    m.passSpacing = 3.8;
    m.implementOffset = 1.25;
    m.hitch = Hitch::Trailed;
    m.kinematicLength = 2.75;
    m.curveSpeed = fromKmh(3.5);
    m.straightSpeed = fromKmh(6.5);
    PlanSettings &s = preset.settings;
    s.method = Method::Return;
    s.headlandWidth = 14.5;
    s.bandWidth = std::nullopt;
    s.zones = {ZoneMethod::Gathering, ZoneMethod::Casting, ZoneMethod::Sequencing};
    s.startNode = 7; // more corners than the least field has
    s.continuousTurns = ContinuousTurns::Delta;
    s.returnTurns = ReturnTurns::ShortenedPear;
    s.policy = TurnPolicy::Fastest;
    s.direction.mode = DrivingDirection::Mode::Angle;
    s.direction.angle = radians(37.5);
    s.coverRemainder = false;
    return preset;
}

QStringList userNames(const PresetStore &store)
{
    QStringList names;
    for (const NamedPreset &preset : store.presets())
        if (!preset.builtIn)
            names.append(preset.name);
    return names;
}

} // namespace

class PresetStoreTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();

    void offersCoresBuiltInPresets();
    void savedPresetSurvivesRestart_data();
    void savedPresetSurvivesRestart();
    void refusesBadNames_data();
    void refusesBadNames();
    void savingAgainReplaces();
    void renameKeepsValuesAndRefusesTakenNames();
    void builtInsCannotBeRenamedOrDeleted();
    void deleteRemovesFromSettings();
    void unreadableEntryIsSkippedAndKept();
};

void PresetStoreTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-preset-store"));
}

void PresetStoreTest::init() { QSettings().clear(); }

void PresetStoreTest::offersCoresBuiltInPresets()
{
    const PresetStore store;
    const std::vector<Preset> core = presets();
    QCOMPARE(store.presets().size(), core.size());
    for (std::size_t i = 0; i < core.size(); ++i) {
        const NamedPreset &preset = store.presets()[i];
        QCOMPARE(preset.name, QString::fromStdString(core[i].name));
        QVERIFY(preset.builtIn);
        QVERIFY(preset.machine == core[i].machine);
        QVERIFY(preset.settings == core[i].settings);
    }
}

void PresetStoreTest::savedPresetSurvivesRestart_data()
{
    QTest::addColumn<QString>("name");
    QTest::newRow("plain") << QStringLiteral("Deep plough");
    QTest::newRow("slashes, as QSettings groups") << QStringLiteral("Field 3/4 \\ north");
    QTest::newRow("percent and equals") << QStringLiteral("100% = good; [x]");
    QTest::newRow("not Latin") << QStringLiteral("犁 Ω-turns, Plovdiv Пловдив");
}

void PresetStoreTest::savedPresetSurvivesRestart()
{
    QFETCH(QString, name);
    const NamedPreset saved = unusualPreset(name);
    {
        PresetStore store;
        QSignalSpy changed(&store, &PresetStore::changed);
        QVERIFY(store.save(name, saved.machine, saved.settings));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(userNames(store), QStringList {name});
    }
    const PresetStore restarted;
    const NamedPreset *read = restarted.find(name);
    QVERIFY(read);
    QVERIFY(!read->builtIn);
    QVERIFY(read->machine == saved.machine);
    QVERIFY(read->settings == saved.settings);
    QVERIFY(!restarted.isBuiltIn(name));
}

void PresetStoreTest::refusesBadNames_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QString>("problem");
    QTest::newRow("empty") << QString() << "Give the preset a name.";
    QTest::newRow("blank") << QStringLiteral("   ") << "Give the preset a name.";
    QTest::newRow("built-in") << QStringLiteral("Trendafilov 2018")
                              << "“Trendafilov 2018” is the name of a built-in preset; choose another name.";
    QTest::newRow("built-in key, other case") << QStringLiteral(" SHIEH1993 ")
                                              << "“SHIEH1993” is the name of a built-in preset; choose another name.";
}

void PresetStoreTest::refusesBadNames()
{
    QFETCH(QString, name);
    QFETCH(QString, problem);
    PresetStore store;
    QCOMPARE(store.nameProblem(name), problem);
    const NamedPreset preset = unusualPreset(name);
    QVERIFY(!store.save(name, preset.machine, preset.settings));
    QVERIFY(userNames(store).isEmpty());
    QVERIFY(QSettings().childGroups().isEmpty());
    // The built-in preset is unchanged.
    QVERIFY(store.find(QStringLiteral("Trendafilov 2018"))->machine == trendafilovPreset().machine);
}

void PresetStoreTest::savingAgainReplaces()
{
    PresetStore store;
    NamedPreset preset = unusualPreset(QStringLiteral("Mine"));
    QVERIFY(store.save(preset.name, preset.machine, preset.settings));
    preset.machine.turningRadius = 6.25;
    QVERIFY(store.save(QStringLiteral(" Mine "), preset.machine, preset.settings));
    QCOMPARE(userNames(store), QStringList {QStringLiteral("Mine")});
    QCOMPARE(PresetStore().find(QStringLiteral("Mine"))->machine.turningRadius, 6.25);
}

void PresetStoreTest::renameKeepsValuesAndRefusesTakenNames()
{
    PresetStore store;
    const NamedPreset first = unusualPreset(QStringLiteral("First"));
    NamedPreset second = unusualPreset(QStringLiteral("Second"));
    second.settings.startNode = 2;
    QVERIFY(store.save(first.name, first.machine, first.settings));
    QVERIFY(store.save(second.name, second.machine, second.settings));

    QVERIFY(!store.rename(QStringLiteral("First"), QStringLiteral("Second")));
    QVERIFY(!store.rename(QStringLiteral("First"), QStringLiteral("Shieh 1993 (Fig. 10)")));
    QVERIFY(!store.rename(QStringLiteral("First"), QStringLiteral("")));
    QVERIFY(!store.rename(QStringLiteral("Nobody"), QStringLiteral("Third")));
    QCOMPARE(userNames(store), (QStringList {QStringLiteral("First"), QStringLiteral("Second")}));

    QVERIFY(store.rename(QStringLiteral("First"), QStringLiteral("Third")));
    const PresetStore restarted;
    QCOMPARE(userNames(restarted), (QStringList {QStringLiteral("Second"), QStringLiteral("Third")}));
    QVERIFY(restarted.find(QStringLiteral("Third"))->settings == first.settings);
    QVERIFY(restarted.find(QStringLiteral("Third"))->machine == first.machine);
    QCOMPARE(restarted.find(QStringLiteral("Second"))->settings.startNode, 2);
}

void PresetStoreTest::builtInsCannotBeRenamedOrDeleted()
{
    PresetStore store;
    for (const Preset &preset : presets()) {
        const QString name = QString::fromStdString(preset.name);
        QVERIFY(store.isBuiltIn(name));
        QVERIFY(!store.rename(name, QStringLiteral("Renamed")));
        QVERIFY(!store.remove(name));
        QVERIFY(store.find(name));
    }
    QVERIFY(!store.find(QStringLiteral("Renamed")));
    QCOMPARE(store.presets().size(), presets().size());
}

void PresetStoreTest::deleteRemovesFromSettings()
{
    PresetStore store;
    const NamedPreset preset = unusualPreset(QStringLiteral("Gone soon"));
    QVERIFY(store.save(preset.name, preset.machine, preset.settings));
    QSettings settings;
    settings.beginGroup(QStringLiteral("presets"));
    QCOMPARE(settings.childKeys().size(), 1);
    settings.endGroup();

    QVERIFY(store.remove(QStringLiteral("Gone soon")));
    QVERIFY(!store.remove(QStringLiteral("Gone soon")));
    QVERIFY(!store.find(QStringLiteral("Gone soon")));
    settings.sync();
    settings.beginGroup(QStringLiteral("presets"));
    QVERIFY(settings.childKeys().isEmpty());
    QVERIFY(!PresetStore().find(QStringLiteral("Gone soon")));
}

void PresetStoreTest::unreadableEntryIsSkippedAndKept()
{
    {
        QSettings settings;
        settings.beginGroup(QStringLiteral("presets"));
        settings.setValue(QStringLiteral("Broken"), QStringLiteral("{\"schema_version\": 1, \"machine\": "));
        settings.setValue(QStringLiteral("Negative"),
                          QStringLiteral("{\"schema_version\": 1, \"field\": {\"boundary\": [[0,0],[10,0],[0,10]]},"
                                         " \"machine\": {\"turning_radius_m\": -1}}"));
    }
    PresetStore store;
    QVERIFY(userNames(store).isEmpty());
    const NamedPreset preset = unusualPreset(QStringLiteral("Good"));
    QVERIFY(store.save(preset.name, preset.machine, preset.settings));
    QCOMPARE(userNames(store), QStringList {QStringLiteral("Good")});
    QSettings settings;
    settings.beginGroup(QStringLiteral("presets"));
    QVERIFY(settings.contains(QStringLiteral("Broken")));
    QVERIFY(settings.contains(QStringLiteral("Negative")));
}

QTEST_GUILESS_MAIN(PresetStoreTest)
#include "preset_store_test.moc"
