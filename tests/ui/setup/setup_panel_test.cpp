// SPDX-License-Identifier: GPL-3.0-or-later
// SetupPanel: every control typed into or chosen writes the document's Machine or
// PlanSettings (through the undo stack, a typed spin box being one step); a change of the
// document (undo, another project, the field) shows in the controls; an invalid value shows
// core's reason, worded by ProblemText, beside its control and gives the document nothing
// (no plan started); every control is named for assistive technology by its label and the
// Tab key walks down the panel; presets apply in one step and are saved, renamed and
// deleted through the panel.
#include "geometry/vec2.h"
#include "model/field.h"
#include "model/presets.h"
#include "setup/preset_store.h"
#include "setup/setup_panel.h"
#include "text/problem_text.h"
#include "widgets/project_document.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QSpinBox>
#include <QStandardPaths>
#include <QScrollArea>
#include <QScrollBar>
#include <QWheelEvent>
#include <QTest>
#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <memory>

using namespace furrow;

namespace {

Project exampleProject()
{
    Project project;
    project.field = shiehHexagonField();
    return project;
}

// The machine's number of a parameter named as in files (the test's own table).
double *machineNumber(Machine &m, const QString &parameter)
{
    if (parameter == "tractor_length_m") return &m.tractorLength;
    if (parameter == "tractor_width_m") return &m.tractorWidth;
    if (parameter == "turning_radius_m") return &m.turningRadius;
    if (parameter == "gear_shift_time_s") return &m.gearShiftTime;
    if (parameter == "unworked_setup_time_s") return &m.unworkedSetUpTime;
    if (parameter == "implement_width_m") return &m.implementWidth;
    if (parameter == "pass_spacing_m") return &m.passSpacing;
    if (parameter == "implement_offset_m") return &m.implementOffset;
    if (parameter == "kinematic_length_m") return &m.kinematicLength;
    if (parameter == "forward_speed_mps") return &m.forwardSpeed;
    if (parameter == "reverse_speed_mps") return &m.reverseSpeed;
    if (parameter == "turning_speed_mps") return &m.turningSpeed;
    return nullptr;
}

bool isSpeed(const QString &parameter) { return parameter.endsWith(QLatin1String("_mps")); }

// Types `text` over a spin box's value, as a user does after selecting it, and finishes.
void typeInto(QAbstractSpinBox *spinBox, const QString &text, bool finish = true)
{
    spinBox->selectAll();
    QTest::keyClicks(spinBox, text);
    if (finish)
        QTest::keyClick(spinBox, Qt::Key_Return);
}

void choose(QComboBox *combo, int value)
{
    const int index = combo->findData(value);
    QVERIFY(index >= 0);
    combo->setCurrentIndex(index);
}

// What a spin box shows of a value: rounded to its decimals.
bool shows(const QDoubleSpinBox *spinBox, double value)
{
    return std::abs(spinBox->value() - value) < 0.5 * std::pow(10.0, -spinBox->decimals());
}

QString reasonFor(const Problems &problems, const std::string &subject)
{
    QStringList messages;
    for (const Problem &problem : problems)
        if (problem.subject == subject)
            messages.append(ProblemText::message(problem));
    return messages.join(QLatin1Char('\n'));
}

bool isInput(const QWidget *widget)
{
    return qobject_cast<const QAbstractSpinBox *>(widget) || qobject_cast<const QComboBox *>(widget)
        || qobject_cast<const QAbstractButton *>(widget);
}

// The panel's controls, the spin boxes' inner line edits not counted.
QList<QWidget *> inputs(const SetupPanel &panel)
{
    QList<QWidget *> found;
    for (QWidget *widget : panel.findChildren<QWidget *>())
        if (isInput(widget))
            found.append(widget);
    return found;
}

QWidget *inputOf(QWidget *widget)
{
    while (widget && !isInput(widget))
        widget = widget->parentWidget();
    return widget;
}

bool waitForPlan(const ProjectDocument &document)
{
    return QTest::qWaitFor([&document] { return !document.isPlanning(); }, 60'000);
}

// A document with the example field and a panel on it; the planner is idle at the end.
struct Fixture {
    ProjectDocument document;
    std::unique_ptr<SetupPanel> panel;

    explicit Fixture(Project project = exampleProject())
    {
        document.setProject(std::move(project), QString());
        panel = std::make_unique<SetupPanel>(&document);
    }
    ~Fixture()
    {
        panel.reset();
        waitForPlan(document);
    }
    template <typename T>
    T *find(const QString &objectName) const
    {
        T *widget = panel->findChild<T *>(objectName);
        if (!widget)
            qWarning("no control %s", qPrintable(objectName));
        return widget;
    }
    int steps() const { return document.undoStack()->count(); }
};

} // namespace

class SetupPanelTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();

    void typedMachineNumberIsWritten_data();
    void typedMachineNumberIsWritten();
    void trailedHitchNeedsKinematicLength();
    void turnSpeedsFollowUntilSetApart();
    void planSettingsAreWritten();
    void controlsReadTheDocumentBack();
    void undoShowsThePreviousValue();
    void typedEditIsOneUndoStep();
    void invalidValueShowsReasonAndPlansNothing_data();
    void invalidValueShowsReasonAndPlansNothing();
    void invalidHeadlandWidthPlansNothing();
    void automaticHeadlandShowsThePlansWidth();
    void fieldWithFewerCornersFlagsStartNode();
    void everyControlIsNamedByItsLabel();
    void boundaryControlsWriteAndShowTheSettings();
    void cellDirectionsAreChosenAndUndone();
    void tabWalksDownThePanel();
    void wheelScrollsPastControls();
    void builtInPresetAppliesInOneStep();
    void presetsAreSavedRenamedAndDeleted();
    void badPresetNamesAreRefused();
};

void SetupPanelTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-setup"));
}

void SetupPanelTest::init()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    QSettings().clear();
}

void SetupPanelTest::typedMachineNumberIsWritten_data()
{
    QTest::addColumn<QString>("objectName");
    QTest::addColumn<QString>("parameter");
    QTest::addColumn<QString>("typed");
    QTest::addColumn<double>("shown"); // in the unit of the spin box
    QTest::newRow("tractor length") << "tractorLength" << "tractor_length_m" << "4.125" << 4.125;
    QTest::newRow("tractor width") << "tractorWidth" << "tractor_width_m" << "1.75" << 1.75;
    QTest::newRow("turning radius") << "turningRadius" << "turning_radius_m" << "2.6" << 2.6;
    QTest::newRow("gear-shift time") << "gearShiftTime" << "gear_shift_time_s" << "7.5" << 7.5;
    QTest::newRow("set-up time per unworked place") << "unworkedSetUpTime" << "unworked_setup_time_s" << "90" << 90.0;
    QTest::newRow("implement width") << "implementWidth" << "implement_width_m" << "3.6" << 3.6;
    QTest::newRow("pass spacing") << "passSpacing" << "pass_spacing_m" << "2.8" << 2.8;
    QTest::newRow("implement offset") << "implementOffset" << "implement_offset_m" << "0.95" << 0.95;
    QTest::newRow("forward speed") << "forwardSpeed" << "forward_speed_mps" << "7.25" << 7.25;
    QTest::newRow("reverse speed") << "reverseSpeed" << "reverse_speed_mps" << "2.5" << 2.5;
    QTest::newRow("turning speed") << "turningSpeed" << "turning_speed_mps" << "4" << 4.0;
}

void SetupPanelTest::typedMachineNumberIsWritten()
{
    QFETCH(QString, objectName);
    QFETCH(QString, parameter);
    QFETCH(QString, typed);
    QFETCH(double, shown);
    Fixture f;
    auto *spinBox = f.find<QDoubleSpinBox>(objectName);
    QVERIFY(spinBox);
    QCOMPARE(f.panel->control(parameter), spinBox);
    QVERIFY(!spinBox->suffix().trimmed().isEmpty()); // a unit on every field
    typeInto(spinBox, typed);

    Machine expected;
    *machineNumber(expected, parameter) = isSpeed(parameter) ? fromKmh(shown) : shown;
    Machine actual = f.document.machine();
    QCOMPARE(*machineNumber(actual, parameter), *machineNumber(expected, parameter));
    QVERIFY(f.document.machine() == expected);
    QCOMPARE(f.steps(), 1);
    QVERIFY(f.panel->reasonText(parameter).isEmpty());
}

void SetupPanelTest::trailedHitchNeedsKinematicLength()
{
    Fixture f;
    auto *hitch = f.find<QComboBox>(QStringLiteral("hitch"));
    auto *kinematic = f.find<QDoubleSpinBox>(QStringLiteral("kinematicLength"));
    QVERIFY(hitch && kinematic);
    QVERIFY(!kinematic->isEnabled()); // a mounted implement has none
    QSignalSpy started(&f.document, &ProjectDocument::planStarted);

    choose(hitch, int(Hitch::Trailed));
    QVERIFY(kinematic->isEnabled());
    Machine trailed = f.document.machine();
    trailed.hitch = Hitch::Trailed;
    const QString reason = reasonFor(validate(trailed), "kinematic_length_m");
    QVERIFY(!reason.isEmpty());
    QCOMPARE(f.panel->reasonText(QStringLiteral("kinematic_length_m")), reason);
    QCOMPARE(f.document.machine().hitch, Hitch::Mounted);
    QCOMPARE(started.count(), 0);

    typeInto(kinematic, QStringLiteral("2.5"));
    QCOMPARE(f.document.machine().hitch, Hitch::Trailed);
    QCOMPARE(f.document.machine().kinematicLength, 2.5);
    QVERIFY(f.panel->reasonText(QStringLiteral("kinematic_length_m")).isEmpty());
    QVERIFY(started.count() > 0);
}

void SetupPanelTest::turnSpeedsFollowUntilSetApart()
{
    Fixture f;
    auto *curve = f.find<QDoubleSpinBox>(QStringLiteral("curveSpeed"));
    auto *curveSame = f.find<QCheckBox>(QStringLiteral("curveSpeedSame"));
    auto *straight = f.find<QDoubleSpinBox>(QStringLiteral("straightSpeed"));
    auto *straightSame = f.find<QCheckBox>(QStringLiteral("straightSpeedSame"));
    auto *turning = f.find<QDoubleSpinBox>(QStringLiteral("turningSpeed"));
    QVERIFY(curve && curveSame && straight && straightSame && turning);
    QVERIFY(curveSame->isChecked() && !curve->isEnabled());
    QVERIFY(straightSame->isChecked() && !straight->isEnabled());
    QVERIFY(shows(curve, toKmh(Machine().turningSpeed)));
    QVERIFY(shows(straight, toKmh(Machine().forwardSpeed)));

    // While the same, the curve speed follows the turning speed.
    typeInto(turning, QStringLiteral("3"));
    QVERIFY(shows(curve, 3.0));
    QVERIFY(!f.document.machine().curveSpeed);

    curveSame->click();
    QVERIFY(curve->isEnabled());
    typeInto(curve, QStringLiteral("3.5"));
    QCOMPARE(f.document.machine().curveSpeed.value_or(-1.0), fromKmh(3.5));
    straightSame->click();
    typeInto(straight, QStringLiteral("6.5"));
    QCOMPARE(f.document.machine().straightSpeed.value_or(-1.0), fromKmh(6.5));
    QCOMPARE(f.document.machine().effectiveCurveSpeed(), fromKmh(3.5));

    straightSame->click();
    QVERIFY(!f.document.machine().straightSpeed);
    QVERIFY(f.document.machine().curveSpeed);
}

void SetupPanelTest::planSettingsAreWritten()
{
    Fixture f;
    auto *method = f.find<QComboBox>(QStringLiteral("method"));
    auto *headland = f.find<QDoubleSpinBox>(QStringLiteral("headlandWidth"));
    auto *headlandAuto = f.find<QCheckBox>(QStringLiteral("headlandWidthAuto"));
    auto *band = f.find<QDoubleSpinBox>(QStringLiteral("bandWidth"));
    auto *bandAuto = f.find<QCheckBox>(QStringLiteral("bandWidthAuto"));
    auto *zoneCount = f.find<QSpinBox>(QStringLiteral("zoneCount"));
    auto *startNode = f.find<QSpinBox>(QStringLiteral("startNode"));
    auto *cover = f.find<QCheckBox>(QStringLiteral("coverRemainder"));
    auto *continuous = f.find<QComboBox>(QStringLiteral("continuousTurns"));
    auto *returning = f.find<QComboBox>(QStringLiteral("returnTurns"));
    auto *policy = f.find<QComboBox>(QStringLiteral("policy"));
    auto *direction = f.find<QComboBox>(QStringLiteral("direction"));
    auto *angle = f.find<QDoubleSpinBox>(QStringLiteral("directionAngle"));
    QVERIFY(method && headland && headlandAuto && band && bandAuto && zoneCount && startNode && cover && continuous
            && returning && policy && direction && angle);

    // Continuous: the band is the method's width, the headland's is disabled.
    QVERIFY(bandAuto->isEnabled() && !headlandAuto->isEnabled() && !headland->isEnabled());
    bandAuto->click();
    QVERIFY(band->isEnabled());
    typeInto(band, QStringLiteral("21"));
    QCOMPARE(f.document.settings().bandWidth.value_or(-1.0), 21.0);

    // The keyboard works a combo box.
    method->setFocus();
    QTest::keyClick(method, Qt::Key_Down);
    QCOMPARE(f.document.settings().method, Method::Return);
    QVERIFY(headlandAuto->isEnabled() && !bandAuto->isEnabled() && !band->isEnabled());
    headlandAuto->click();
    typeInto(headland, QStringLiteral("12.5"));
    QCOMPARE(f.document.settings().headlandWidth.value_or(-1.0), 12.5);
    headlandAuto->click();
    QVERIFY(!f.document.settings().headlandWidth);

    typeInto(zoneCount, QStringLiteral("3"));
    QCOMPARE(f.document.settings().zones.size(), std::size_t(3));
    QVERIFY(f.panel->zoneControl(3)->isVisibleTo(f.panel.get()));
    QVERIFY(!f.panel->zoneControl(4)->isVisibleTo(f.panel.get()));
    choose(f.panel->zoneControl(2), int(ZoneMethod::Gathering));
    choose(f.panel->zoneControl(3), int(ZoneMethod::Casting));
    QVERIFY((f.document.settings().zones
             == std::vector<ZoneMethod> {ZoneMethod::Sequencing, ZoneMethod::Gathering, ZoneMethod::Casting}));

    // Typing "12" passes through "1": the zones shown again keep their methods.
    typeInto(zoneCount, QStringLiteral("12"));
    QCOMPARE(f.document.settings().zones.size(), std::size_t(12));
    QCOMPARE(f.document.settings().zones[1], ZoneMethod::Gathering);
    QCOMPARE(f.document.settings().zones[2], ZoneMethod::Casting);
    QCOMPARE(f.document.settings().zones[11], ZoneMethod::Sequencing);
    typeInto(zoneCount, QStringLiteral("3"));
    QVERIFY((f.document.settings().zones
             == std::vector<ZoneMethod> {ZoneMethod::Sequencing, ZoneMethod::Gathering, ZoneMethod::Casting}));

    QCOMPARE(startNode->maximum(), int(shiehHexagonField().boundary.size()));
    typeInto(startNode, QStringLiteral("4"));
    QCOMPARE(f.document.settings().startNode, 4);

    const bool cover0 = f.document.settings().coverRemainder;
    cover->click();
    QCOMPARE(f.document.settings().coverRemainder, !cover0);

    choose(continuous, int(ContinuousTurns::Alpha));
    QCOMPARE(f.document.settings().continuousTurns, ContinuousTurns::Alpha);
    choose(returning, int(ReturnTurns::Eight));
    QCOMPARE(f.document.settings().returnTurns, ReturnTurns::Eight);
    choose(policy, int(TurnPolicy::Fastest));
    QCOMPARE(f.document.settings().policy, TurnPolicy::Fastest);

    QVERIFY(!angle->isEnabled());
    choose(direction, int(DrivingDirection::Mode::Angle));
    QVERIFY(angle->isEnabled());
    typeInto(angle, QStringLiteral("30"));
    QCOMPARE(f.document.settings().direction.mode, DrivingDirection::Mode::Angle);
    QCOMPARE(f.document.settings().direction.angle, radians(30.0));
    choose(direction, int(DrivingDirection::Mode::Auto));
    QCOMPARE(f.document.settings().direction.mode, DrivingDirection::Mode::Auto);
    QVERIFY(!f.panel->hasInvalidValues());
}

void SetupPanelTest::controlsReadTheDocumentBack()
{
    Fixture f;
    Project project = exampleProject();
    const Preset preset = trendafilovPreset();
    project.machine = preset.machine;
    project.settings = preset.settings;
    project.settings.zones = {ZoneMethod::Casting, ZoneMethod::Gathering};
    project.settings.startNode = 3;
    project.settings.headlandWidth = 17.25;
    project.settings.bandWidth = 9.5;
    project.settings.returnTurns = ReturnTurns::OblongPear;
    project.settings.direction = {DrivingDirection::Mode::Angle, radians(-45.0)};
    project.settings.coverRemainder = false;
    f.document.setProject(project, QString());

    const Machine &m = project.machine;
    for (const char *parameter : {"tractor_length_m", "tractor_width_m", "turning_radius_m", "gear_shift_time_s",
                                     "implement_width_m", "pass_spacing_m", "implement_offset_m", "kinematic_length_m",
                                     "forward_speed_mps", "reverse_speed_mps", "turning_speed_mps"}) {
        auto *spinBox = qobject_cast<QDoubleSpinBox *>(f.panel->control(parameter));
        QVERIFY2(spinBox, parameter);
        Machine copy = m;
        const double value = *machineNumber(copy, parameter);
        QVERIFY2(shows(spinBox, isSpeed(parameter) ? toKmh(value) : value), parameter);
    }
    QCOMPARE(f.find<QComboBox>(QStringLiteral("hitch"))->currentData().toInt(), int(Hitch::Trailed));
    QVERIFY(f.find<QDoubleSpinBox>(QStringLiteral("kinematicLength"))->isEnabled());
    QVERIFY(!f.find<QCheckBox>(QStringLiteral("curveSpeedSame"))->isChecked());
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("curveSpeed")), 3.0));
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("straightSpeed")), 7.0));
    QCOMPARE(f.find<QComboBox>(QStringLiteral("method"))->currentData().toInt(), int(Method::Return));
    QVERIFY(!f.find<QCheckBox>(QStringLiteral("headlandWidthAuto"))->isChecked());
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("headlandWidth")), 17.25));
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("bandWidth")), 9.5));
    QCOMPARE(f.find<QSpinBox>(QStringLiteral("zoneCount"))->value(), 2);
    QCOMPARE(f.panel->zoneControl(1)->currentData().toInt(), int(ZoneMethod::Casting));
    QCOMPARE(f.panel->zoneControl(2)->currentData().toInt(), int(ZoneMethod::Gathering));
    QVERIFY(!f.panel->zoneControl(3)->isVisibleTo(f.panel.get()));
    QCOMPARE(f.find<QSpinBox>(QStringLiteral("startNode"))->value(), 3);
    QVERIFY(!f.find<QCheckBox>(QStringLiteral("coverRemainder"))->isChecked());
    QCOMPARE(f.find<QComboBox>(QStringLiteral("returnTurns"))->currentData().toInt(), int(ReturnTurns::OblongPear));
    QCOMPARE(f.find<QComboBox>(QStringLiteral("policy"))->currentData().toInt(), int(TurnPolicy::Fastest));
    QCOMPARE(f.find<QComboBox>(QStringLiteral("direction"))->currentData().toInt(), int(DrivingDirection::Mode::Angle));
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("directionAngle")), -45.0));
    // Reading back is no edit.
    QCOMPARE(f.steps(), 0);
    QVERIFY(f.document.machine() == project.machine);
    QVERIFY(f.document.settings() == project.settings);
}

void SetupPanelTest::undoShowsThePreviousValue()
{
    Fixture f;
    auto *radius = f.find<QDoubleSpinBox>(QStringLiteral("turningRadius"));
    auto *zones = f.find<QSpinBox>(QStringLiteral("zoneCount"));
    typeInto(radius, QStringLiteral("2.25"));
    typeInto(zones, QStringLiteral("2"));
    QCOMPARE(f.steps(), 2);

    f.document.undoStack()->undo();
    QCOMPARE(zones->value(), 1);
    QVERIFY(!f.panel->zoneControl(2)->isVisibleTo(f.panel.get()));
    f.document.undoStack()->undo();
    QVERIFY(shows(radius, Machine().turningRadius));
    f.document.undoStack()->redo();
    QVERIFY(shows(radius, 2.25));
    // Showing the document's values is not an edit of it.
    QCOMPARE(f.document.undoStack()->index(), 1);
    QCOMPARE(f.steps(), 2);
}

void SetupPanelTest::typedEditIsOneUndoStep()
{
    Fixture f;
    auto *radius = f.find<QDoubleSpinBox>(QStringLiteral("turningRadius"));
    auto *width = f.find<QDoubleSpinBox>(QStringLiteral("tractorWidth"));
    typeInto(radius, QStringLiteral("12.75")); // five keystrokes, four values
    QCOMPARE(f.document.machine().turningRadius, 12.75);
    QCOMPARE(f.steps(), 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Change turning radius"));

    // After editing finished, the next typing is a step of its own, even in the same box.
    typeInto(radius, QStringLiteral("2.5"));
    QCOMPARE(f.steps(), 2);
    typeInto(width, QStringLiteral("1.25"));
    QCOMPARE(f.steps(), 3);

    f.document.undoStack()->undo();
    f.document.undoStack()->undo();
    QCOMPARE(f.document.machine().turningRadius, 12.75);
    f.document.undoStack()->undo();
    QCOMPARE(f.document.machine().turningRadius, Machine().turningRadius);
    QVERIFY(shows(radius, Machine().turningRadius));
}

void SetupPanelTest::invalidValueShowsReasonAndPlansNothing_data()
{
    QTest::addColumn<QString>("parameter");
    QTest::addColumn<QString>("typed");
    QTest::addColumn<double>("shown");
    QTest::addColumn<QString>("fixed");
    QTest::newRow("turning radius 0") << "turning_radius_m" << "0" << 0.0 << "1.5";
    QTest::newRow("implement width 0") << "implement_width_m" << "0" << 0.0 << "3.5";
    QTest::newRow("spacing wider than implement") << "pass_spacing_m" << "3.25" << 3.25 << "2.5";
    QTest::newRow("forward speed past the limit") << "forward_speed_mps" << "95" << 95.0 << "8";
    QTest::newRow("gear shift past the limit") << "gear_shift_time_s" << "750" << 750.0 << "4";
    QTest::newRow("tractor length in cm") << "tractor_length_m" << "350" << 350.0 << "3.5";
}

void SetupPanelTest::invalidValueShowsReasonAndPlansNothing()
{
    QFETCH(QString, parameter);
    QFETCH(QString, typed);
    QFETCH(double, shown);
    QFETCH(QString, fixed);
    Fixture f;
    auto *spinBox = qobject_cast<QDoubleSpinBox *>(f.panel->control(parameter));
    QVERIFY(spinBox);
    // Checked as typed: the keystrokes before the last may make a valid value ("9" of
    // "95") that the document takes; the last one makes the invalid value.
    typeInto(spinBox, typed.chopped(1), false);
    const Machine before = f.document.machine();
    const int steps = f.steps();
    QSignalSpy started(&f.document, &ProjectDocument::planStarted);
    QTest::keyClicks(spinBox, typed.right(1));
    QTest::keyClick(spinBox, Qt::Key_Return);

    Machine invalid = before;
    *machineNumber(invalid, parameter) = isSpeed(parameter) ? fromKmh(shown) : shown;
    const QString reason = reasonFor(validate(invalid), parameter.toStdString());
    QVERIFY(!reason.isEmpty());
    QCOMPARE(f.panel->reasonText(parameter), reason);
    auto *label = f.find<QLabel>(spinBox->objectName() + QStringLiteral("Reason"));
    QVERIFY(label && label->isVisibleTo(f.panel.get()));
    QCOMPARE(label->text(), reason);
    QCOMPARE(spinBox->accessibleDescription(), reason);
    // The typed value stays; the document and the plan have none of it.
    QVERIFY(shows(spinBox, shown));
    QVERIFY(f.panel->hasInvalidValues());
    QVERIFY(f.document.machine() == before);
    QVERIFY(!hasErrors(validate(f.document.machine())));
    QCOMPARE(f.steps(), steps);
    QCOMPARE(started.count(), 0);
    QVERIFY(!f.find<QPushButton>(QStringLiteral("savePreset"))->isEnabled());

    typeInto(spinBox, fixed);
    QVERIFY(f.panel->reasonText(parameter).isEmpty());
    QVERIFY(!label->isVisibleTo(f.panel.get()));
    QVERIFY(spinBox->accessibleDescription().isEmpty());
    QVERIFY(!f.panel->hasInvalidValues());
    QCOMPARE(f.steps(), steps + 1);
    QVERIFY(started.count() > 0);
    Machine valid = before;
    *machineNumber(valid, parameter) = isSpeed(parameter) ? fromKmh(fixed.toDouble()) : fixed.toDouble();
    QVERIFY(f.document.machine() == valid);
}

void SetupPanelTest::invalidHeadlandWidthPlansNothing()
{
    Project project = exampleProject();
    project.settings.method = Method::Return;
    project.settings.headlandWidth = 15.0;
    Fixture f(project);
    auto *headland = f.find<QDoubleSpinBox>(QStringLiteral("headlandWidth"));
    QSignalSpy started(&f.document, &ProjectDocument::planStarted);
    typeInto(headland, QStringLiteral("0"));
    PlanSettings invalid = project.settings;
    invalid.headlandWidth = 0.0;
    const QString reason = reasonFor(validate(invalid, &project.field), "headland_width_m");
    QVERIFY(!reason.isEmpty());
    QCOMPARE(f.panel->reasonText(QStringLiteral("headland_width_m")), reason);
    QCOMPARE(f.document.settings().headlandWidth.value_or(-1.0), 15.0);
    QCOMPARE(started.count(), 0);
    // Another setting is not given to the document either while one is invalid.
    choose(f.find<QComboBox>(QStringLiteral("policy")), int(TurnPolicy::Fastest));
    QCOMPARE(f.document.settings().policy, TurnPolicy::Paper);
    QCOMPARE(started.count(), 0);
    // Automatic needs no width: valid again, both go to the document.
    f.find<QCheckBox>(QStringLiteral("headlandWidthAuto"))->click();
    QVERIFY(f.panel->reasonText(QStringLiteral("headland_width_m")).isEmpty());
    QVERIFY(!f.document.settings().headlandWidth);
    QCOMPARE(f.document.settings().policy, TurnPolicy::Fastest);
    QCOMPARE(started.count(), 1);
}

void SetupPanelTest::automaticHeadlandShowsThePlansWidth()
{
    Project project = exampleProject();
    project.settings.method = Method::Return;
    Fixture f(project);
    QVERIFY(waitForPlan(f.document));
    const std::shared_ptr<const Plan> plan = f.document.plan();
    QVERIFY2(plan && f.document.isPlanCurrent(), "the example must plan with an automatic headland");
    QVERIFY(plan->headlandWidth > 0.0);
    auto *headland = f.find<QDoubleSpinBox>(QStringLiteral("headlandWidth"));
    QVERIFY(!headland->isEnabled());
    QVERIFY(shows(headland, plan->headlandWidth));

    // Unticked, the width starts from the one the plan chose.
    f.find<QCheckBox>(QStringLiteral("headlandWidthAuto"))->click();
    QVERIFY(headland->isEnabled());
    QVERIFY(f.document.settings().headlandWidth.has_value());
    QCOMPARE(f.document.settings().headlandWidth.value_or(-1.0), headland->value());
    QVERIFY(shows(headland, plan->headlandWidth));
    QCOMPARE(f.steps(), 1);
}

void SetupPanelTest::fieldWithFewerCornersFlagsStartNode()
{
    Project project = exampleProject();
    project.settings.startNode = 6;
    Fixture f(project);
    QVERIFY(f.panel->reasonText(QStringLiteral("start_node")).isEmpty());
    Field square;
    square.boundary = {{0.0, 0.0}, {100.0, 0.0}, {100.0, 100.0}, {0.0, 100.0}};
    f.document.editField(square, QStringLiteral("Replace field"));
    const QString reason = reasonFor(validate(project.settings, &square), "start_node");
    QVERIFY(!reason.isEmpty());
    QCOMPARE(f.panel->reasonText(QStringLiteral("start_node")), reason);
    auto *startNode = f.find<QSpinBox>(QStringLiteral("startNode"));
    QCOMPARE(startNode->value(), 6);
    typeInto(startNode, QStringLiteral("2"));
    QCOMPARE(f.document.settings().startNode, 2);
    QVERIFY(f.panel->reasonText(QStringLiteral("start_node")).isEmpty());
    QCOMPARE(startNode->maximum(), 4);
}

void SetupPanelTest::everyControlIsNamedByItsLabel()
{
    Fixture f;
    const QList<QWidget *> controls = inputs(*f.panel);
    // 11 machine numbers, 2 turn speeds with their checkboxes, hitch, method, 2 widths with
    // theirs, zone count, zones, start node, remainder, 3 turn choices, direction, angle,
    // the preset and its 4 buttons.
    QVERIFY(controls.size() >= 36);
    const QList<QLabel *> labels = f.panel->findChildren<QLabel *>();
    for (QWidget *control : controls) {
        const auto buddy = std::find_if(labels.begin(), labels.end(),
                                        [control](const QLabel *label) { return label->buddy() == control; });
        QVERIFY2(!control->accessibleName().isEmpty(), qPrintable(control->objectName()));
        if (buddy != labels.end()) {
            QCOMPARE(control->accessibleName(), (*buddy)->text());
        } else {
            auto *button = qobject_cast<QAbstractButton *>(control);
            QVERIFY2(button, qPrintable(control->objectName() + QStringLiteral(" has no label")));
            QCOMPARE(control->accessibleName(), button->text());
        }
        QVERIFY2(control->focusPolicy() & Qt::TabFocus, qPrintable(control->objectName()));
        QVERIFY2(!control->objectName().isEmpty(), qPrintable(control->accessibleName()));
    }
}

void SetupPanelTest::boundaryControlsWriteAndShowTheSettings()
{
    Fixture f;
    auto *boundary = f.find<QComboBox>(QStringLiteral("boundary"));
    auto *margin = f.find<QDoubleSpinBox>(QStringLiteral("boundaryMargin"));
    QVERIFY(boundary && margin);
    QCOMPARE(f.panel->control("boundary"), boundary);
    QCOMPARE(f.panel->control("boundary_margin_m"), margin);
    QCOMPARE(boundary->accessibleName(), QStringLiteral("Field boundary"));
    QCOMPARE(margin->accessibleName(), QStringLiteral("Boundary margin"));
    QCOMPARE(boundary->currentData().toInt(), int(BoundaryKind::Soft));

    // Chosen and typed: one undo step each, the typed margin one step however many keys.
    choose(boundary, int(BoundaryKind::Hard));
    QCOMPARE(f.document.settings().boundary, BoundaryKind::Hard);
    QCOMPARE(f.steps(), 1);
    typeInto(margin, QStringLiteral("1.25"));
    QCOMPARE(f.document.settings().boundaryMargin, 1.25);
    QCOMPARE(f.steps(), 2);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Change boundary margin"));
    f.document.undoStack()->undo();
    QVERIFY(shows(margin, 0.0));
    f.document.undoStack()->undo();
    QCOMPARE(boundary->currentData().toInt(), int(BoundaryKind::Soft));

    // A project's settings are shown, and showing them is no edit.
    Project project = exampleProject();
    project.settings.boundary = BoundaryKind::Hard;
    project.settings.boundaryMargin = 0.75;
    f.document.setProject(project, QString());
    QCOMPARE(boundary->currentData().toInt(), int(BoundaryKind::Hard));
    QVERIFY(shows(margin, 0.75));
    QCOMPARE(f.steps(), 0);
    QVERIFY(f.document.settings() == project.settings);
}

void SetupPanelTest::cellDirectionsAreChosenAndUndone()
{
    Fixture f;
    auto *directions = f.find<QComboBox>(QStringLiteral("cellDirections"));
    QVERIFY(directions);
    QCOMPARE(f.panel->control("cell_directions"), directions);
    QCOMPARE(directions->accessibleName(), QStringLiteral("Cell directions"));
    QCOMPARE(directions->count(), 2);
    QCOMPARE(directions->itemText(0), QStringLiteral("One for the whole field"));
    QCOMPARE(directions->itemText(1), QStringLiteral("One per cell"));
    QVERIFY(directions->toolTip().contains(QLatin1String("convex cells")));
    // Beside the driving direction, in its group.
    QCOMPARE(directions->parentWidget(), f.find<QWidget>(QStringLiteral("directionGroup")));
    // The example is convex: the choice does nothing to it, and is offered all the same.
    QVERIFY(directions->isEnabled());
    QCOMPARE(directions->currentData().toInt(), int(CellDirections::Field));

    // Chosen with the keyboard, as a user does: one undo step, undone and redone.
    f.panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(f.panel.get()));
    directions->setFocus(Qt::TabFocusReason);
    QTest::keyClick(directions, Qt::Key_Down);
    QCOMPARE(directions->currentData().toInt(), int(CellDirections::PerCell));
    QCOMPARE(f.document.settings().cellDirections, CellDirections::PerCell);
    QCOMPARE(f.steps(), 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Change cell directions"));
    f.document.undoStack()->undo();
    QCOMPARE(f.document.settings().cellDirections, CellDirections::Field);
    QCOMPARE(directions->currentData().toInt(), int(CellDirections::Field));
    f.document.undoStack()->redo();
    QCOMPARE(f.document.settings().cellDirections, CellDirections::PerCell);
    QCOMPARE(directions->currentData().toInt(), int(CellDirections::PerCell));
    // Choosing what is already set pushes nothing.
    choose(directions, int(CellDirections::PerCell));
    QCOMPARE(f.steps(), 1);

    // A project's setting is shown, and showing it is no edit.
    Project project = exampleProject();
    project.settings.cellDirections = CellDirections::PerCell;
    f.document.setProject(project, QString());
    QCOMPARE(directions->currentData().toInt(), int(CellDirections::PerCell));
    QCOMPARE(f.steps(), 0);
    QVERIFY(f.document.settings() == project.settings);
}

void SetupPanelTest::tabWalksDownThePanel()
{
    Project project = exampleProject();
    // More zones than the panel offers at first: the last zone's combo box is made after
    // every other control, and must still come in its place.
    constexpr int kManyZones = 14;
    project.settings.zones.assign(kManyZones, ZoneMethod::Casting);
    project.settings.bandWidth = 12.0;
    project.settings.direction.mode = DrivingDirection::Mode::Angle;
    project.machine.curveSpeed = 0.5;
    Fixture f(project);
    QVERIFY(f.panel->zoneControl(kManyZones));
    f.find<QComboBox>(QStringLiteral("preset"))->setCurrentIndex(0);
    f.panel->resize(500, 3000);
    f.panel->show();
    QVERIFY(QTest::qWaitForWindowActive(f.panel.get()));

    // Expected: the controls one can reach, top to bottom, left to right.
    QWidget *content = f.find<QWidget>(QStringLiteral("setupContent"));
    QList<QWidget *> expected;
    for (QWidget *control : inputs(*f.panel))
        if (control->isVisibleTo(f.panel.get()) && control->isEnabled())
            expected.append(control);
    std::sort(expected.begin(), expected.end(), [content](QWidget *a, QWidget *b) {
        const QPoint pa = a->mapTo(content, QPoint(0, a->height() / 2));
        const QPoint pb = b->mapTo(content, QPoint(0, b->height() / 2));
        return pa.y() != pb.y() ? pa.y() < pb.y() : pa.x() < pb.x();
    });
    QVERIFY(expected.size() > 30);
    QVERIFY(expected.contains(f.panel->zoneControl(kManyZones)));

    expected.first()->setFocus(Qt::TabFocusReason);
    QTRY_COMPARE(inputOf(QApplication::focusWidget()), expected.first());
    QList<QWidget *> visited {expected.first()};
    for (int i = 1; i < expected.size(); ++i) {
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Tab);
        visited.append(inputOf(QApplication::focusWidget()));
    }
    QStringList visitedNames;
    QStringList expectedNames;
    for (QWidget *widget : visited)
        visitedNames.append(widget ? widget->objectName() : QStringLiteral("(none)"));
    for (QWidget *widget : expected)
        expectedNames.append(widget->objectName());
    QCOMPARE(visitedNames, expectedNames);
}

void SetupPanelTest::wheelScrollsPastControls()
{
    // Scrolling the panel with the wheel over a spin box or a list it has not been clicked
    // into scrolls the panel and changes nothing; once it has focus the wheel steps it.
    Fixture f;
    f.panel->resize(400, 300);
    f.panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(f.panel.get()));
    auto *scroll = f.find<QScrollArea>(QStringLiteral("setupScrollArea"));
    auto *width = f.find<QDoubleSpinBox>(QStringLiteral("implementWidth"));
    auto *hitch = f.find<QComboBox>(QStringLiteral("hitch"));
    QVERIFY(scroll && width && hitch);
    QCOMPARE(width->focusPolicy(), Qt::StrongFocus);
    const auto wheel = [](QWidget *widget, int notches = -1) {
        const QPointF at(widget->width() / 2.0, widget->height() / 2.0);
        QWheelEvent event(at, widget->mapToGlobal(at), QPoint(), QPoint(0, 120 * notches), Qt::NoButton, Qt::NoModifier,
                          Qt::NoScrollPhase, false);
        QApplication::sendEvent(widget, &event);
    };
    const Machine before = f.document.machine();
    const int top = scroll->verticalScrollBar()->value();
    wheel(width);
    wheel(hitch);
    QVERIFY(f.document.machine() == before);
    QCOMPARE(f.steps(), 0);
    QVERIFY(scroll->verticalScrollBar()->value() > top);
    width->setFocus();
    QTRY_VERIFY(width->hasFocus());
    const double shown = width->value();
    wheel(width, 1);
    QCOMPARE(width->value(), shown + width->singleStep());
    QTRY_VERIFY(f.document.machine().implementWidth > before.implementWidth);
    QCOMPARE(f.steps(), 1);
}

void SetupPanelTest::builtInPresetAppliesInOneStep()
{
    Fixture f;
    auto *combo = f.find<QComboBox>(QStringLiteral("preset"));
    const Preset preset = trendafilovPreset();
    const QString name = QString::fromStdString(preset.name);
    const int index = combo->findData(name);
    QVERIFY(index >= 0);
    combo->setCurrentIndex(index);
    QVERIFY(!f.find<QPushButton>(QStringLiteral("renamePreset"))->isEnabled());
    QVERIFY(!f.find<QPushButton>(QStringLiteral("deletePreset"))->isEnabled());
    QSignalSpy started(&f.document, &ProjectDocument::planStarted);

    f.find<QPushButton>(QStringLiteral("applyPreset"))->click();
    QVERIFY(f.document.machine() == preset.machine);
    QVERIFY(f.document.settings() == preset.settings);
    QCOMPARE(f.steps(), 1);
    QCOMPARE(f.document.undoStack()->undoText(), QStringLiteral("Apply preset “%1”").arg(name));
    QVERIFY(started.count() >= 1);
    QCOMPARE(f.find<QComboBox>(QStringLiteral("hitch"))->currentData().toInt(), int(Hitch::Trailed));
    QVERIFY(shows(f.find<QDoubleSpinBox>(QStringLiteral("kinematicLength")), preset.machine.kinematicLength));

    f.document.undoStack()->undo();
    QVERIFY(f.document.machine() == Machine());
    QVERIFY(f.document.settings() == PlanSettings());
    QCOMPARE(f.find<QComboBox>(QStringLiteral("hitch"))->currentData().toInt(), int(Hitch::Mounted));
}

void SetupPanelTest::presetsAreSavedRenamedAndDeleted()
{
    Fixture f;
    QStringList answers {QStringLiteral("Narrow plough"), QStringLiteral("Wide plough")};
    f.panel->setNamePrompt([&answers](const QString &, const QString &, const QString &) -> std::optional<QString> {
        if (answers.isEmpty())
            return std::nullopt;
        return answers.takeFirst();
    });
    bool confirm = false;
    int questions = 0;
    f.panel->setConfirmation([&](const QString &, const QString &) {
        ++questions;
        return confirm;
    });
    typeInto(f.find<QDoubleSpinBox>(QStringLiteral("turningRadius")), QStringLiteral("2.2"));
    const Machine machine = f.document.machine();
    const PlanSettings settings = f.document.settings();
    auto *combo = f.find<QComboBox>(QStringLiteral("preset"));

    f.find<QPushButton>(QStringLiteral("savePreset"))->click();
    QCOMPARE(combo->currentData().toString(), QStringLiteral("Narrow plough"));
    QVERIFY(f.find<QPushButton>(QStringLiteral("renamePreset"))->isEnabled());
    QVERIFY(f.find<QPushButton>(QStringLiteral("deletePreset"))->isEnabled());
    {
        const PresetStore restarted; // as the next start of the program reads them
        const NamedPreset *saved = restarted.find(QStringLiteral("Narrow plough"));
        QVERIFY(saved);
        QVERIFY(saved->machine == machine);
        QVERIFY(saved->settings == settings);
    }

    f.find<QPushButton>(QStringLiteral("renamePreset"))->click();
    QCOMPARE(combo->currentData().toString(), QStringLiteral("Wide plough"));
    QVERIFY(!PresetStore().find(QStringLiteral("Narrow plough")));
    QVERIFY(PresetStore().find(QStringLiteral("Wide plough")));

    // Applying a user preset after another change brings its values back, in one step.
    typeInto(f.find<QDoubleSpinBox>(QStringLiteral("turningRadius")), QStringLiteral("3"));
    const int steps = f.steps();
    f.find<QPushButton>(QStringLiteral("applyPreset"))->click();
    QCOMPARE(f.steps(), steps + 1);
    QCOMPARE(f.document.machine().turningRadius, 2.2);

    f.find<QPushButton>(QStringLiteral("deletePreset"))->click(); // answered no
    QCOMPARE(questions, 1);
    QVERIFY(PresetStore().find(QStringLiteral("Wide plough")));
    confirm = true;
    f.find<QPushButton>(QStringLiteral("deletePreset"))->click();
    QVERIFY(!PresetStore().find(QStringLiteral("Wide plough")));
    QCOMPARE(combo->findData(QStringLiteral("Wide plough")), -1);
    QVERIFY(combo->findData(QString::fromStdString(shiehPreset().name)) >= 0);
}

void SetupPanelTest::badPresetNamesAreRefused()
{
    Fixture f;
    const QString builtIn = QString::fromStdString(shiehPreset().name);
    QString answer = builtIn;
    f.panel->setNamePrompt([&answer](const QString &, const QString &, const QString &) -> std::optional<QString> {
        return answer;
    });
    f.find<QPushButton>(QStringLiteral("savePreset"))->click();
    auto *status = f.find<QLabel>(QStringLiteral("presetStatus"));
    QCOMPARE(status->text(), f.panel->presetStore()->nameProblem(builtIn));
    QVERIFY(!status->text().isEmpty());
    answer = QStringLiteral("  ");
    f.find<QPushButton>(QStringLiteral("savePreset"))->click();
    QCOMPARE(status->text(), f.panel->presetStore()->nameProblem(answer));
    QCOMPARE(PresetStore().presets().size(), presets().size());
    QVERIFY(f.document.machine() == Machine());
}

QTEST_MAIN(SetupPanelTest)
#include "setup_panel_test.moc"
