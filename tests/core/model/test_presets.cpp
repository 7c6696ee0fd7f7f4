// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/names.h"
#include "model/presets.h"

#include <QTest>

using namespace furrow;

class TestPresets : public QObject {
    Q_OBJECT

private slots:
    void shiehIsFig10();
    void trendafilovIsTheWorkedExample();
    void findByNameOrKey();
    void namesRoundTrip();
};

void TestPresets::shiehIsFig10()
{
    // Shieh (1993), Fig. 10, in mm and mm/s.
    const Machine m = shiehPreset().machine;
    QCOMPARE(shiehPreset().name, std::string("Shieh 1993 (Fig. 10)"));
    QCOMPARE(m.tractorLength * 1000, 3000.0);
    QCOMPARE(m.tractorWidth * 1000, 1000.0);
    QCOMPARE(m.forwardSpeed * 1000, 900.0);
    QCOMPARE(m.reverseSpeed * 1000, 500.0);
    QCOMPARE(m.turningSpeed * 1000, 600.0);
    QCOMPARE(m.gearShiftTime, 5.0);
    QCOMPARE(m.turningRadius * 1000, 1400.0);
    QCOMPARE(m.passSpacing * 1000, 3000.0);
    QCOMPARE(m.implementWidth * 1000, 3000.0);
    QCOMPARE(m.implementOffset * 1000, 600.0);
    QCOMPARE(m.hitch, Hitch::Mounted);
    QCOMPARE(m.effectiveCurveSpeed(), m.turningSpeed);
    QCOMPARE(m.effectiveStraightSpeed(), m.forwardSpeed);
    QCOMPARE(shiehPreset().settings.method, Method::Continuous);
    QCOMPARE(*shiehPreset().settings.bandWidth, 21.0);
}

void TestPresets::trendafilovIsTheWorkedExample()
{
    const Machine m = trendafilovPreset().machine;
    QCOMPARE(m.implementWidth, 3.6);
    QCOMPARE(m.kinematicLength, 3.0);
    QCOMPARE(m.turningRadius, 3.7);
    QCOMPARE(m.hitch, Hitch::Trailed);
    QVERIFY(std::abs(toKmh(m.effectiveCurveSpeed()) - 3.0) < 1e-12);
    QVERIFY(std::abs(toKmh(m.effectiveStraightSpeed()) - 7.0) < 1e-12);
}

void TestPresets::findByNameOrKey()
{
    QVERIFY(findPreset("Shieh 1993 (Fig. 10)"));
    QVERIFY(findPreset("shieh1993"));
    QVERIFY(findPreset("TRENDAFILOV2018"));
    QVERIFY(!findPreset("nonsense"));
}

void TestPresets::namesRoundTrip()
{
    for (auto value : {ReturnTurns::Any, ReturnTurns::U, ReturnTurns::Reverse, ReturnTurns::Figure8, ReturnTurns::Omega,
                       ReturnTurns::OblongPear, ReturnTurns::ShortenedPear, ReturnTurns::Eight})
        QCOMPARE(parseReturnTurns(name(value)), std::optional<ReturnTurns>(value));
    for (auto value : {ZoneMethod::Gathering, ZoneMethod::Casting, ZoneMethod::Sequencing})
        QCOMPARE(parseZoneMethod(name(value)), std::optional<ZoneMethod>(value));
    QCOMPARE(parseMethod("return"), std::optional<Method>(Method::Return));
    QVERIFY(!parseMethod("Return "));
    QCOMPARE(allowedContinuousTurns(), std::string("any, l, delta, alpha"));
}

QTEST_APPLESS_MAIN(TestPresets)
#include "test_presets.moc"
