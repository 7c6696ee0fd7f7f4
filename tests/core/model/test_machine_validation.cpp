// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/field.h"
#include "model/machine.h"
#include "model/plan_settings.h"
#include "model/presets.h"
#include "text/problem_text.h"

#include <QTest>

#include <functional>
#include <limits>

using namespace furrow;

Q_DECLARE_METATYPE(furrow::ProblemCode)
using MachineEdit = std::function<void(Machine &)>;
Q_DECLARE_METATYPE(MachineEdit)

class TestMachineValidation : public QObject {
    Q_OBJECT

private slots:
    void presetsAreValid();
    void badMachines_data();
    void badMachines();
    void everyProblemIsReported();
    void badSettings();
    void messagesInKmh();
};

void TestMachineValidation::presetsAreValid()
{
    for (const Preset &preset : presets()) {
        QVERIFY2(validate(preset.machine).empty(), preset.name.c_str());
        QVERIFY2(validate(preset.settings, nullptr).empty(), preset.name.c_str());
    }
}

void TestMachineValidation::badMachines_data()
{
    QTest::addColumn<MachineEdit>("edit");
    QTest::addColumn<furrow::ProblemCode>("code");
    QTest::addColumn<QString>("subject");
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    using C = ProblemCode;
    auto row = [](const char *name, MachineEdit edit, ProblemCode code, const char *subject) {
        QTest::newRow(name) << edit << code << QString::fromLatin1(subject);
    };
    row("radius zero", [](Machine &m) { m.turningRadius = 0; }, C::ParameterNotPositive, "turning_radius_m");
    row("radius negative", [](Machine &m) { m.turningRadius = -1.4; }, C::ParameterNotPositive, "turning_radius_m");
    row("radius NaN", [=](Machine &m) { m.turningRadius = nan; }, C::ParameterNotFinite, "turning_radius_m");
    row("radius in mm", [](Machine &m) { m.turningRadius = 1400; }, C::ParameterTooLarge, "turning_radius_m");
    row("implement width zero", [](Machine &m) { m.implementWidth = 0; m.passSpacing = 0.1; }, C::ParameterNotPositive, "implement_width_m");
    row("implement width infinite", [=](Machine &m) { m.implementWidth = inf; }, C::ParameterNotFinite, "implement_width_m");
    row("spacing wider than implement", [](Machine &m) { m.passSpacing = 3.2; }, C::SpacingWiderThanImplement, "pass_spacing_m");
    row("spacing zero", [](Machine &m) { m.passSpacing = 0; }, C::ParameterNotPositive, "pass_spacing_m");
    row("forward speed zero", [](Machine &m) { m.forwardSpeed = 0; }, C::ParameterNotPositive, "forward_speed_mps");
    row("forward speed absurd", [](Machine &m) { m.forwardSpeed = 900; }, C::ParameterTooLarge, "forward_speed_mps");
    row("reverse speed negative", [](Machine &m) { m.reverseSpeed = -0.5; }, C::ParameterNotPositive, "reverse_speed_mps");
    row("turning speed NaN", [=](Machine &m) { m.turningSpeed = nan; }, C::ParameterNotFinite, "turning_speed_mps");
    row("gear shift negative", [](Machine &m) { m.gearShiftTime = -5; }, C::ParameterNegative, "gear_shift_time_s");
    row("tractor length zero", [](Machine &m) { m.tractorLength = 0; }, C::ParameterNotPositive, "tractor_length_m");
    row("tractor width NaN", [=](Machine &m) { m.tractorWidth = nan; }, C::ParameterNotFinite, "tractor_width_m");
    row("implement offset negative", [](Machine &m) { m.implementOffset = -0.6; }, C::ParameterNegative, "implement_offset_m");
    row("kinematic length negative", [](Machine &m) { m.kinematicLength = -3; }, C::ParameterNegative, "kinematic_length_m");
    row("trailed without kinematic length", [](Machine &m) { m.hitch = Hitch::Trailed; m.kinematicLength = 0; },
        C::TrailedWithoutKinematicLength, "kinematic_length_m");
    row("curve speed zero", [](Machine &m) { m.curveSpeed = 0.0; }, C::ParameterNotPositive, "curve_speed_mps");
    row("straight speed NaN", [=](Machine &m) { m.straightSpeed = nan; }, C::ParameterNotFinite, "straight_speed_mps");
}

void TestMachineValidation::badMachines()
{
    QFETCH(MachineEdit, edit);
    QFETCH(furrow::ProblemCode, code);
    QFETCH(QString, subject);
    Machine machine = shiehPreset().machine;
    edit(machine);
    const Problems problems = validate(machine);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, code);
    QCOMPARE(QString::fromStdString(problems.front().subject), subject);
}

void TestMachineValidation::everyProblemIsReported()
{
    Machine machine;
    machine.turningRadius = -1;
    machine.forwardSpeed = 0;
    machine.passSpacing = 5;
    const Problems problems = validate(machine);
    QCOMPARE(problems.size(), std::size_t(3));
}

void TestMachineValidation::badSettings()
{
    const Field hexagon = shiehHexagonField();
    PlanSettings settings;
    QVERIFY(validate(settings, &hexagon).empty());
    settings.startNode = 7;
    Problems problems = validate(settings, &hexagon);
    QCOMPARE(problems.size(), std::size_t(1));
    QCOMPARE(problems.front().code, ProblemCode::StartNodeOutOfRange);
    QVERIFY(ProblemText::message(problems.front()).contains(QLatin1String("only 6 corners")));
    settings.startNode = 1;
    settings.headlandWidth = -12.0;
    settings.zones.clear();
    problems = validate(settings, &hexagon);
    QCOMPARE(problems.size(), std::size_t(2));
    QCOMPARE(problems[0].code, ProblemCode::ParameterNotPositive);
    QCOMPARE(problems[0].subject, std::string("headland_width_m"));
    QCOMPARE(problems[1].code, ProblemCode::ZonesEmpty);
}

void TestMachineValidation::messagesInKmh()
{
    QLocale::setDefault(QLocale::c());
    Machine machine;
    machine.forwardSpeed = -fromKmh(3.24);
    const QString text = ProblemText::message(validate(machine).front());
    QVERIFY2(text.contains(QLatin1String("-3.24 km/h")), qPrintable(text));
    QVERIFY(text.contains(QLatin1String("forward (working) speed")));
    machine = Machine();
    machine.passSpacing = 3.5;
    const QString spacing = ProblemText::message(validate(machine).front());
    QVERIFY2(spacing.contains(QLatin1String("3.5 m")) && spacing.contains(QLatin1String("3 m")), qPrintable(spacing));
}

QTEST_APPLESS_MAIN(TestMachineValidation)
#include "test_machine_validation.moc"
