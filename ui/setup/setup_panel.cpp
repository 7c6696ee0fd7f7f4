// SPDX-License-Identifier: GPL-3.0-or-later
#include "setup/setup_panel.h"

#include "geometry/vec2.h"
#include "setup/preset_store.h"
#include "text/problem_text.h"
#include "widgets/project_document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QInputDialog>
#include <QLabel>
#include <QMessageBox>
#include <QPalette>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

// Shieh's screen takes millimetres; speeds are read in km/h, times in seconds.
constexpr int kLengthDecimals = 3;
constexpr int kSpeedDecimals = 2;
constexpr int kTimeDecimals = 1;
constexpr int kAngleDecimals = 2;
constexpr double kLengthStep = 0.1;  // [m]
constexpr double kSpeedStep = 0.5;   // [km/h]
constexpr double kTimeStep = 1.0;    // [s]
constexpr double kAngleStep = 1.0;   // [deg]
constexpr double kFullTurn = 360.0;  // [deg]
// A spin box reaches ten times core's limit, so that a value past the limit (a unit
// mistake) can still be typed and core's reason for refusing it be shown.
constexpr double kSpinBoxHeadroom = 10.0;
// Zones offered at most; a project file may hold more, and then they are all shown.
constexpr int kMaximumZoneCount = 12;
// The reason for an invalid value: red, as form errors conventionally are.
const QColor kReasonColour(0xb0, 0x00, 0x20);

int roleIndex(const QComboBox *combo, int value) { return combo->findData(value); }

template <typename E>
void selectData(QComboBox *combo, E value)
{
    const int index = roleIndex(combo, int(value));
    if (index >= 0 && index != combo->currentIndex())
        combo->setCurrentIndex(index);
}

template <typename E>
E currentData(const QComboBox *combo)
{
    return E(combo->currentData().toInt());
}

// Sets a spin box unless it already shows the value as rounded, so that a spin box being
// typed into ("2." is 2) keeps its text and cursor when the document answers an edit.
void showValue(QDoubleSpinBox *spinBox, double value)
{
    const double resolution = 0.5 * std::pow(10.0, -spinBox->decimals());
    if (std::abs(spinBox->value() - value) < resolution)
        return;
    const QSignalBlocker blocker(spinBox);
    spinBox->setValue(value);
}

void showValue(QSpinBox *spinBox, int value)
{
    if (spinBox->value() == value)
        return;
    const QSignalBlocker blocker(spinBox);
    spinBox->setValue(value);
}

void showChecked(QCheckBox *checkBox, bool checked)
{
    const QSignalBlocker blocker(checkBox);
    checkBox->setChecked(checked);
}

// Only a field core accepts can say how many corners the start node may count.
const Field *fieldForChecks(const Field &field) { return hasErrors(validate(field)) ? nullptr : &field; }

} // namespace

SetupPanel::SetupPanel(ProjectDocument *document, QWidget *parent)
    : QWidget(parent), document_(document), presets_(new PresetStore(this))
{
    setObjectName(QStringLiteral("setupPanel"));
    namePrompt_ = [this](const QString &title, const QString &label, const QString &initial) -> std::optional<QString> {
        bool ok = false;
        const QString text = QInputDialog::getText(this, title, label, QLineEdit::Normal, initial, &ok);
        if (!ok)
            return std::nullopt;
        return text;
    };
    confirmation_ = [this](const QString &title, const QString &question) {
        return QMessageBox::question(this, title, question) == QMessageBox::Yes;
    };

    auto *content = new QWidget;
    content->setObjectName(QStringLiteral("setupContent"));
    auto *column = new QVBoxLayout(content);
    otherProblems_ = new QLabel;
    otherProblems_->setObjectName(QStringLiteral("otherProblems"));
    otherProblems_->setWordWrap(true);
    otherProblems_->setVisible(false);
    QPalette reasonPalette = otherProblems_->palette();
    reasonPalette.setColor(QPalette::WindowText, kReasonColour);
    otherProblems_->setPalette(reasonPalette);
    column->addWidget(otherProblems_);

    auto group = [column](const QString &objectName, const QString &title) {
        auto *box = new QGroupBox(title);
        box->setObjectName(objectName);
        column->addWidget(box);
        return box;
    };
    // In the order of Fig. 10, which is also the tab order.
    buildTractor(group(QStringLiteral("tractorGroup"), tr("Tractor")));
    buildImplement(group(QStringLiteral("implementGroup"), tr("Implement")));
    buildSpeeds(group(QStringLiteral("speedsGroup"), tr("Speeds")));
    buildPlan(group(QStringLiteral("planGroup"), tr("Plan")));
    buildTurns(group(QStringLiteral("turnsGroup"), tr("Turns")));
    buildDirection(group(QStringLiteral("directionGroup"), tr("Direction")));
    buildPresets(group(QStringLiteral("presetsGroup"), tr("Presets")));
    column->addStretch();

    auto *scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("setupScrollArea"));
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    // Tab goes to the first control, not to the scroll area; it scrolls to follow focus.
    scroll->setFocusPolicy(Qt::NoFocus);
    scroll->setWidget(content);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(scroll);
    // The wheel scrolls the panel; it changes a spin box or a list only once the user has
    // clicked or tabbed into it (else scrolling past a control changed the machine).
    for (QWidget *control : content->findChildren<QWidget *>()) {
        if (!qobject_cast<QAbstractSpinBox *>(control) && !qobject_cast<QComboBox *>(control))
            continue;
        control->setFocusPolicy(Qt::StrongFocus);
        control->installEventFilter(this);
    }

    connect(document_, &ProjectDocument::machineChanged, this, &SetupPanel::readMachine);
    connect(document_, &ProjectDocument::settingsChanged, this, &SetupPanel::readSettings);
    connect(document_, &ProjectDocument::fieldChanged, this, &SetupPanel::readField);
    connect(document_, &ProjectDocument::planReady, this, &SetupPanel::showAutomaticWidths);
    // Zones hidden in the last project are not remembered for this one.
    connect(document_, &ProjectDocument::projectReplaced, this, [this] {
        for (const Row &row : zoneRows_) {
            auto *combo = static_cast<QComboBox *>(row.control);
            const QSignalBlocker blocker(combo);
            selectData(combo, ZoneMethod::Sequencing);
        }
    });
    connect(presets_, &PresetStore::changed, this, [this] { fillPresets(preset_->currentText()); });

    readField();
    readMachine();
    readSettings();
    fillPresets();
}

SetupPanel::~SetupPanel() = default;

bool SetupPanel::eventFilter(QObject *watched, QEvent *event)
{
    auto *control = qobject_cast<QWidget *>(watched);
    if (event->type() == QEvent::Wheel && control && !control->hasFocus()) {
        if (auto *scroll = findChild<QScrollArea *>(QStringLiteral("setupScrollArea")))
            QCoreApplication::sendEvent(scroll->verticalScrollBar(), event);
        return true;
    }
    return QWidget::eventFilter(watched, event);
}

// --- Building the form ----------------------------------------------------------------

QDoubleSpinBox *SetupPanel::makeSpinBox(const QString &objectName, Quantity quantity, double maximum)
{
    auto *spinBox = new QDoubleSpinBox;
    spinBox->setObjectName(objectName);
    spinBox->setKeyboardTracking(true);
    spinBox->setMinimum(0.0);
    switch (quantity) {
    case Quantity::Length:
        spinBox->setDecimals(kLengthDecimals);
        spinBox->setSingleStep(kLengthStep);
        spinBox->setSuffix(tr(" m"));
        break;
    case Quantity::Speed:
        spinBox->setDecimals(kSpeedDecimals);
        spinBox->setSingleStep(kSpeedStep);
        spinBox->setSuffix(tr(" km/h"));
        break;
    case Quantity::Time:
        spinBox->setDecimals(kTimeDecimals);
        spinBox->setSingleStep(kTimeStep);
        spinBox->setSuffix(tr(" s"));
        break;
    }
    spinBox->setMaximum(kSpinBoxHeadroom * maximum);
    endSessionOnFinish(spinBox);
    return spinBox;
}

int SetupPanel::fittingWidth() const
{
    const auto *scroll = findChild<QScrollArea *>(QStringLiteral("setupScrollArea"));
    if (!scroll || !scroll->widget())
        return sizeHint().width();
    return scroll->widget()->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width()
        + 2 * scroll->frameWidth();
}

void SetupPanel::endSessionOnFinish(QDoubleSpinBox *spinBox)
{
    connect(spinBox, &QDoubleSpinBox::editingFinished, document_, &ProjectDocument::endEditSession);
}

void SetupPanel::endSessionOnFinish(QSpinBox *spinBox)
{
    connect(spinBox, &QSpinBox::editingFinished, document_, &ProjectDocument::endEditSession);
}

SetupPanel::Row &SetupPanel::addRow(QFormLayout *form, const std::string &parameter, const QString &labelText,
                                    QWidget *control, QWidget *companion)
{
    Row row;
    row.form = form;
    row.control = control;
    row.companion = companion;
    row.reason = new QLabel;
    row.reason->setObjectName(control->objectName() + QStringLiteral("Reason"));
    row.reason->setWordWrap(true);
    row.reason->setVisible(false);
    QPalette palette = row.reason->palette();
    palette.setColor(QPalette::WindowText, kReasonColour);
    row.reason->setPalette(palette);

    auto *fieldColumn = new QVBoxLayout;
    auto *line = new QHBoxLayout;
    line->addWidget(control, 1);
    if (companion)
        line->addWidget(companion);
    fieldColumn->addLayout(line);
    fieldColumn->addWidget(row.reason);
    if (labelText.isEmpty()) {
        form->addRow(fieldColumn);
    } else {
        row.label = new QLabel(labelText);
        row.label->setObjectName(control->objectName() + QStringLiteral("Label"));
        row.label->setBuddy(control);
        control->setAccessibleName(labelText);
        // A row too wide for the dock (long Bulgarian labels) puts its field under the
        // label, rather than the panel growing a horizontal scroll bar. The label does not
        // wrap: QFormLayout sizes a row by its label's one-line height and clipped the
        // wrapped lines.
        form->setRowWrapPolicy(QFormLayout::WrapLongRows);
        form->addRow(row.label, fieldColumn);
    }
    rowOrder_.push_back(parameter);
    return rows_[parameter] = row;
}

void SetupPanel::addMachineNumber(QFormLayout *form, const std::string &parameter, double Machine::*member,
                                  Quantity quantity, const QString &objectName, const QString &labelText,
                                  const QString &undoText)
{
    const double limit = quantity == Quantity::Speed ? toKmh(kMaximumSpeed)
                       : quantity == Quantity::Time  ? kMaximumGearShiftTime
                                                     : kMaximumMachineDimension;
    QDoubleSpinBox *spinBox = makeSpinBox(objectName, quantity, limit);
    machineNumbers_.push_back({parameter, member, quantity, undoText, spinBox});
    addRow(form, parameter, labelText, spinBox);
    const QString mergeKey = QStringLiteral("machine/") + QString::fromStdString(parameter);
    connect(spinBox, &QDoubleSpinBox::valueChanged, this, [this, member, quantity, undoText, mergeKey](double value) {
        machine_.*member = quantity == Quantity::Speed ? fromKmh(value) : value;
        commitMachine(undoText, mergeKey);
    });
}

QComboBox *SetupPanel::makeComboBox(const QString &objectName)
{
    auto *combo = new QComboBox;
    combo->setObjectName(objectName);
    return combo;
}

QCheckBox *SetupPanel::makeCheckBox(const QString &objectName, const QString &text)
{
    auto *checkBox = new QCheckBox(text);
    checkBox->setObjectName(objectName);
    checkBox->setAccessibleName(text);
    return checkBox;
}

void SetupPanel::buildTractor(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    addMachineNumber(form, "tractor_length_m", &Machine::tractorLength, Quantity::Length,
                     QStringLiteral("tractorLength"), tr("Tractor length"), tr("Change tractor length"));
    addMachineNumber(form, "tractor_width_m", &Machine::tractorWidth, Quantity::Length,
                     QStringLiteral("tractorWidth"), tr("Tractor width"), tr("Change tractor width"));
    addMachineNumber(form, "turning_radius_m", &Machine::turningRadius, Quantity::Length,
                     QStringLiteral("turningRadius"), tr("Turning radius"), tr("Change turning radius"));
    addMachineNumber(form, "gear_shift_time_s", &Machine::gearShiftTime, Quantity::Time,
                     QStringLiteral("gearShiftTime"), tr("Gear-shift time"), tr("Change gear-shift time"));
    // The automatic choices' objective (core's stats/objective.h) counts it per unworked place.
    addMachineNumber(form, "unworked_setup_time_s", &Machine::unworkedSetUpTime, Quantity::Time,
                     QStringLiteral("unworkedSetUpTime"), tr("Set-up time per unworked place"),
                     tr("Change set-up time per unworked place"));
    rows_["unworked_setup_time_s"].control->setToolTip(
        tr("Coming back to one place the plan leaves unworked and setting up to work it: the automatic direction "
           "and headland add it for every such place to the time to work the unworked land"));
}

void SetupPanel::buildImplement(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    addMachineNumber(form, "implement_width_m", &Machine::implementWidth, Quantity::Length,
                     QStringLiteral("implementWidth"), tr("Implement width"), tr("Change implement width"));
    addMachineNumber(form, "pass_spacing_m", &Machine::passSpacing, Quantity::Length,
                     QStringLiteral("passSpacing"), tr("Pass spacing"), tr("Change pass spacing"));
    addMachineNumber(form, "implement_offset_m", &Machine::implementOffset, Quantity::Length,
                     QStringLiteral("implementOffset"), tr("Implement-to-tractor distance"),
                     tr("Change implement-to-tractor distance"));

    hitch_ = makeComboBox(QStringLiteral("hitch"));
    hitch_->addItem(tr("Mounted"), int(Hitch::Mounted));
    hitch_->addItem(tr("Trailed"), int(Hitch::Trailed));
    addRow(form, "hitch", tr("Hitch"), hitch_);
    connect(hitch_, &QComboBox::currentIndexChanged, this, [this] {
        machine_.hitch = currentData<Hitch>(hitch_);
        updateEnabled();
        commitMachine(tr("Change hitch"));
    });

    addMachineNumber(form, "kinematic_length_m", &Machine::kinematicLength, Quantity::Length,
                     QStringLiteral("kinematicLength"), tr("Kinematic length"), tr("Change kinematic length"));
    rows_["kinematic_length_m"].control->setToolTip(
        tr("Trailed units: the distance l_a from the tractor's rear axle to the implement's working point (Trendafilov 2018)."));
}

void SetupPanel::buildSpeeds(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    addMachineNumber(form, "forward_speed_mps", &Machine::forwardSpeed, Quantity::Speed,
                     QStringLiteral("forwardSpeed"), tr("Forward speed"), tr("Change forward speed"));
    addMachineNumber(form, "reverse_speed_mps", &Machine::reverseSpeed, Quantity::Speed,
                     QStringLiteral("reverseSpeed"), tr("Reverse speed"), tr("Change reverse speed"));
    addMachineNumber(form, "turning_speed_mps", &Machine::turningSpeed, Quantity::Speed,
                     QStringLiteral("turningSpeed"), tr("Turning speed"), tr("Change turning speed"));

    // Trendafilov (2018) times a turn's arcs and straights at speeds of their own; unset,
    // they are the turning and the forward speed.
    auto optionalSpeed = [this, form](std::optional<double> Machine::*member, const std::string &parameter,
                                      const QString &objectName, const QString &labelText, const QString &sameText,
                                      const QString &undoText, QDoubleSpinBox *&spinBox, QCheckBox *&same) {
        spinBox = makeSpinBox(objectName, Quantity::Speed, toKmh(kMaximumSpeed));
        same = makeCheckBox(objectName + QStringLiteral("Same"), sameText);
        addRow(form, parameter, labelText, spinBox, same);
        const QString mergeKey = QStringLiteral("machine/") + QString::fromStdString(parameter);
        QDoubleSpinBox *box = spinBox;
        QCheckBox *check = same;
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, member, undoText, mergeKey, check](double value) {
            if (check->isChecked())
                return;
            machine_.*member = fromKmh(value);
            commitMachine(undoText, mergeKey);
        });
        connect(check, &QCheckBox::toggled, this, [this, member, undoText, box](bool checked) {
            if (checked)
                machine_.*member = std::nullopt;
            else
                machine_.*member = fromKmh(box->value());
            updateEnabled();
            commitMachine(undoText);
        });
    };
    optionalSpeed(&Machine::curveSpeed, "curve_speed_mps", QStringLiteral("curveSpeed"), tr("Speed on turn curves"),
                  tr("Same as turning speed"), tr("Change speed on turn curves"), curveSpeed_, curveSame_);
    optionalSpeed(&Machine::straightSpeed, "straight_speed_mps", QStringLiteral("straightSpeed"),
                  tr("Speed on turn straights"), tr("Same as forward speed"), tr("Change speed on turn straights"),
                  straightSpeed_, straightSame_);
}

void SetupPanel::buildPlan(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    zoneForm_ = form;
    method_ = makeComboBox(QStringLiteral("method"));
    method_->addItem(tr("Continuous plowing"), int(Method::Continuous));
    method_->addItem(tr("Return plowing"), int(Method::Return));
    addRow(form, "method", tr("Tillage method"), method_);
    connect(method_, &QComboBox::currentIndexChanged, this, [this] {
        settings_.method = currentData<Method>(method_);
        updateEnabled();
        commitSettings(tr("Change tillage method"));
    });

    // The return method's headland and the continuous method's band: both shown, the one
    // the method does not use disabled; "Automatic" is core's `auto`.
    auto width = [this, form](std::optional<double> PlanSettings::*member, const std::string &parameter,
                              const QString &objectName, const QString &labelText, const QString &undoText,
                              QDoubleSpinBox *&spinBox, QCheckBox *&automatic) {
        spinBox = makeSpinBox(objectName, Quantity::Length, kMaximumFieldExtent);
        automatic = makeCheckBox(objectName + QStringLiteral("Auto"), tr("Automatic"));
        addRow(form, parameter, labelText, spinBox, automatic);
        const QString mergeKey = QStringLiteral("settings/") + QString::fromStdString(parameter);
        QDoubleSpinBox *box = spinBox;
        QCheckBox *check = automatic;
        connect(box, &QDoubleSpinBox::valueChanged, this, [this, member, undoText, mergeKey, check](double value) {
            if (check->isChecked())
                return;
            settings_.*member = value;
            commitSettings(undoText, mergeKey);
        });
        connect(check, &QCheckBox::toggled, this, [this, member, undoText, box](bool checked) {
            // Unticked, the width starts from what the box shows: the width the plan chose.
            if (checked)
                settings_.*member = std::nullopt;
            else
                settings_.*member = box->value();
            updateEnabled();
            commitSettings(undoText);
        });
    };
    width(&PlanSettings::headlandWidth, "headland_width_m", QStringLiteral("headlandWidth"), tr("Headland width"),
          tr("Change headland width"), headlandWidth_, headlandAuto_);
    width(&PlanSettings::bandWidth, "band_width_m", QStringLiteral("bandWidth"), tr("Band width"),
          tr("Change band width"), bandWidth_, bandAuto_);
    headlandAuto_->setAccessibleDescription(tr("The least headland width in which every turn fits"));
    bandAuto_->setAccessibleDescription(tr("Loops all the way in"));

    zoneCount_ = new QSpinBox;
    zoneCount_->setObjectName(QStringLiteral("zoneCount"));
    zoneCount_->setKeyboardTracking(true);
    zoneCount_->setRange(1, kMaximumZoneCount);
    endSessionOnFinish(zoneCount_);
    addRow(form, "zones", tr("Number of zones"), zoneCount_);
    zoneCount_->setToolTip(tr("Strips of equal width parallel to the guiding edge, numbered from it (Shieh 1993)."));
    connect(zoneCount_, &QSpinBox::valueChanged, this, [this](int count) {
        // A zone shown again keeps the method it had: typing "12" over "3" passes through
        // "1" and must not lose zones 2 and 3.
        settings_.zones.clear();
        for (int zone = 1; zone <= count; ++zone)
            settings_.zones.push_back(currentData<ZoneMethod>(zoneControl(zone)));
        readSettingsZones();
        commitSettings(tr("Change number of zones"), QStringLiteral("settings/zones"));
    });
    zoneFormFirstRow_ = form->rowCount();
    while (int(zoneRows_.size()) < kMaximumZoneCount)
        addZoneRow();

    startNode_ = new QSpinBox;
    startNode_->setObjectName(QStringLiteral("startNode"));
    startNode_->setKeyboardTracking(true);
    startNode_->setMinimum(1);
    endSessionOnFinish(startNode_);
    addRow(form, "start_node", tr("Start node"), startNode_);
    startNode_->setToolTip(tr("The field corner where the rotation starts and which edge guides the passes."));
    connect(startNode_, &QSpinBox::valueChanged, this, [this](int node) {
        settings_.startNode = node;
        commitSettings(tr("Change start node"), QStringLiteral("settings/start_node"));
    });

    coverRemainder_ = makeCheckBox(QStringLiteral("coverRemainder"), tr("Work the last strip with an overlapping pass"));
    addRow(form, "cover_remainder", QString(), coverRemainder_);
    connect(coverRemainder_, &QCheckBox::toggled, this, [this](bool checked) {
        settings_.coverRemainder = checked;
        commitSettings(tr("Change working of the last strip"));
    });
}

QComboBox *SetupPanel::addZoneRow()
{
    const int zone = int(zoneRows_.size()) + 1;
    QComboBox *combo = makeComboBox(QStringLiteral("zone%1").arg(zone));
    // Shieh's (1993) three ways of working a zone.
    combo->addItem(tr("Gathering"), int(ZoneMethod::Gathering));
    combo->setItemData(0, tr("From the zone's centre outwards"), Qt::ToolTipRole);
    combo->addItem(tr("Casting"), int(ZoneMethod::Casting));
    combo->setItemData(1, tr("From the outside towards the zone's centre"), Qt::ToolTipRole);
    combo->addItem(tr("Sequencing"), int(ZoneMethod::Sequencing));
    combo->setItemData(2, tr("From one side of the zone to the other"), Qt::ToolTipRole);
    // A new zone is sequenced, as core's default zone is.
    selectData(combo, ZoneMethod::Sequencing);
    const QString text = tr("Zone %1").arg(zone);
    Row row;
    row.form = zoneForm_;
    row.control = combo;
    row.label = new QLabel(text);
    row.label->setObjectName(combo->objectName() + QStringLiteral("Label"));
    row.label->setBuddy(combo);
    combo->setAccessibleName(text);
    zoneForm_->insertRow(zoneFormFirstRow_ + zone - 1, row.label, combo);
    zoneRows_.push_back(row);
    connect(combo, &QComboBox::currentIndexChanged, this, [this, zone, combo] {
        if (std::size_t(zone) > settings_.zones.size())
            return;
        settings_.zones[std::size_t(zone - 1)] = currentData<ZoneMethod>(combo);
        commitSettings(tr("Change method of zone %1").arg(zone));
    });
    return combo;
}

void SetupPanel::buildTurns(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    continuousTurns_ = addSettingsChoice<ContinuousTurns>(
        form, "continuous_turns", QStringLiteral("continuousTurns"), tr("Corner turns (continuous)"),
        {{tr("Any"), ContinuousTurns::Any},
         {tr("L turn (leaves the corner unworked)"), ContinuousTurns::L},
         {tr("Δ turn (with reversing)"), ContinuousTurns::Delta},
         {tr("α turn (forward loop)"), ContinuousTurns::Alpha}},
        &PlanSettings::continuousTurns, tr("Change corner turns"));
    returnTurns_ = addSettingsChoice<ReturnTurns>(
        form, "return_turns", QStringLiteral("returnTurns"), tr("Pass-end turns (return)"),
        {{tr("Any"), ReturnTurns::Any},
         {tr("U turn"), ReturnTurns::U},
         {tr("▽ turn (with reversing)"), ReturnTurns::Reverse},
         {tr("Figure-8 turn"), ReturnTurns::Figure8},
         {tr("Ω turn"), ReturnTurns::Omega},
         {tr("Oblong pear-shaped turn (trailed)"), ReturnTurns::OblongPear},
         {tr("Shortened pear-shaped turn (trailed)"), ReturnTurns::ShortenedPear},
         {tr("Eight-shaped turn (trailed)"), ReturnTurns::Eight}},
        &PlanSettings::returnTurns, tr("Change pass-end turns"));
    policy_ = addSettingsChoice<TurnPolicy>(
        form, "policy", QStringLiteral("policy"), tr("Turn choice"),
        {{tr("Shieh's rules"), TurnPolicy::Paper}, {tr("Fastest turn that fits"), TurnPolicy::Fastest}},
        &PlanSettings::policy, tr("Change turn choice"));
    // Issue 9, part 3: whether the turns must keep the whole machine inside the field.
    boundary_ = addSettingsChoice<BoundaryKind>(
        form, "boundary", QStringLiteral("boundary"), tr("Field boundary"),
        {{tr("Hard: the whole machine stays inside"), BoundaryKind::Hard},
         {tr("Soft: passable (a farm road), turns may cross it"), BoundaryKind::Soft}},
        &PlanSettings::boundary, tr("Change field boundary"));
    boundary_->setToolTip(tr("Hard: the tractor's and the implement's outlines never leave the field. "
                             "Soft: only the path is kept inside; the machine may swing over the edge in turns."));
    boundaryMargin_ = makeSpinBox(QStringLiteral("boundaryMargin"), Quantity::Length, kMaximumBoundaryMargin);
    addRow(form, "boundary_margin_m", tr("Boundary margin"), boundaryMargin_);
    boundaryMargin_->setToolTip(tr("A strip along the boundary that the machine keeps clear of."));
    connect(boundaryMargin_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        settings_.boundaryMargin = value;
        commitSettings(tr("Change boundary margin"), QStringLiteral("settings/boundary_margin_m"));
    });
}

template <typename E>
QComboBox *SetupPanel::addSettingsChoice(QFormLayout *form, const std::string &parameter, const QString &objectName,
                                         const QString &label, std::initializer_list<std::pair<QString, E>> items,
                                         E PlanSettings::*member, const QString &undoText)
{
    QComboBox *combo = makeComboBox(objectName);
    for (const auto &[text, value] : items)
        combo->addItem(text, int(value));
    addRow(form, parameter, label, combo);
    connect(combo, &QComboBox::currentIndexChanged, this, [this, combo, member, undoText] {
        settings_.*member = currentData<E>(combo);
        commitSettings(undoText);
    });
    return combo;
}

void SetupPanel::buildDirection(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    directionMode_ = makeComboBox(QStringLiteral("direction"));
    directionMode_->addItem(tr("Along the guiding edge"), int(DrivingDirection::Mode::GuidingEdge));
    directionMode_->addItem(tr("At an angle"), int(DrivingDirection::Mode::Angle));
    directionMode_->addItem(tr("Automatic (fastest plan)"), int(DrivingDirection::Mode::Auto));
    addRow(form, "direction", tr("Driving direction"), directionMode_);
    connect(directionMode_, &QComboBox::currentIndexChanged, this, [this] {
        settings_.direction.mode = currentData<DrivingDirection::Mode>(directionMode_);
        updateEnabled();
        commitSettings(tr("Change driving direction"));
    });

    directionAngle_ = new QDoubleSpinBox;
    directionAngle_->setObjectName(QStringLiteral("directionAngle"));
    directionAngle_->setKeyboardTracking(true);
    directionAngle_->setDecimals(kAngleDecimals);
    directionAngle_->setSingleStep(kAngleStep);
    directionAngle_->setRange(-kFullTurn, kFullTurn);
    directionAngle_->setSuffix(tr("°"));
    directionAngle_->setToolTip(tr("Counter-clockwise from the field's x axis (east)."));
    endSessionOnFinish(directionAngle_);
    addRow(form, "direction_deg", tr("Angle"), directionAngle_);
    connect(directionAngle_, &QDoubleSpinBox::valueChanged, this, [this](double value) {
        settings_.direction.angle = radians(value);
        commitSettings(tr("Change driving direction"), QStringLiteral("settings/direction_deg"));
    });

    // Issue 11: on a field planned on convex cells, one direction for all of them or each its own.
    // Left enabled on a convex field too: the field may change, and the choice is kept with it.
    cellDirections_ = addSettingsChoice<CellDirections>(
        form, "cell_directions", QStringLiteral("cellDirections"), tr("Cell directions"),
        {{tr("One for the whole field"), CellDirections::Field}, {tr("One per cell"), CellDirections::PerCell}},
        &PlanSettings::cellDirections, tr("Change cell directions"));
    cellDirections_->setToolTip(tr("Fields that are not convex or hold obstacles are planned on convex cells: their "
                                   "passes all run in the plan's direction, or each cell's in the direction that "
                                   "plans it best. A convex field without obstacles is planned whole, and this "
                                   "changes nothing."));
}

void SetupPanel::buildPresets(QGroupBox *box)
{
    auto *form = new QFormLayout(box);
    preset_ = makeComboBox(QStringLiteral("preset"));
    addRow(form, "preset", tr("Preset"), preset_);
    connect(preset_, &QComboBox::currentIndexChanged, this, &SetupPanel::updatePresetButtons);

    auto button = [](const QString &objectName, const QString &text) {
        auto *pushButton = new QPushButton(text);
        pushButton->setObjectName(objectName);
        pushButton->setAccessibleName(text);
        return pushButton;
    };
    applyPreset_ = button(QStringLiteral("applyPreset"), tr("Apply"));
    savePreset_ = button(QStringLiteral("savePreset"), tr("Save As…"));
    renamePreset_ = button(QStringLiteral("renamePreset"), tr("Rename…"));
    deletePreset_ = button(QStringLiteral("deletePreset"), tr("Delete"));
    // Two by two, so that the panel stays narrow in every language.
    auto *buttons = new QGridLayout;
    buttons->addWidget(applyPreset_, 0, 0);
    buttons->addWidget(savePreset_, 0, 1);
    buttons->addWidget(renamePreset_, 1, 0);
    buttons->addWidget(deletePreset_, 1, 1);
    form->addRow(buttons);
    presetStatus_ = new QLabel;
    presetStatus_->setObjectName(QStringLiteral("presetStatus"));
    presetStatus_->setWordWrap(true);
    form->addRow(presetStatus_);

    connect(applyPreset_, &QPushButton::clicked, this, &SetupPanel::applyPreset);
    connect(savePreset_, &QPushButton::clicked, this, &SetupPanel::savePresetAs);
    connect(renamePreset_, &QPushButton::clicked, this, &SetupPanel::renamePreset);
    connect(deletePreset_, &QPushButton::clicked, this, &SetupPanel::deletePreset);
}

void SetupPanel::updateTabOrder()
{
    // Down the panel: rows in order, each control before its checkbox, the zones after
    // their number, the preset buttons last.
    std::vector<QWidget *> chain;
    for (const std::string &parameter : rowOrder_) {
        const Row &row = rows_.at(parameter);
        chain.push_back(row.control);
        if (row.companion)
            chain.push_back(row.companion);
        if (parameter == "zones")
            for (const Row &zone : zoneRows_)
                chain.push_back(zone.control);
    }
    for (QWidget *widget : std::initializer_list<QWidget *> {applyPreset_, savePreset_, renamePreset_, deletePreset_})
        chain.push_back(widget);
    chain.erase(std::remove(chain.begin(), chain.end(), nullptr), chain.end());
    for (std::size_t i = 1; i < chain.size(); ++i)
        QWidget::setTabOrder(chain[i - 1], chain[i]);
}

// --- Edits ----------------------------------------------------------------------------

void SetupPanel::commitMachine(const QString &text, const QString &mergeKey)
{
    showProblems();
    // The speeds that follow another speed show it.
    if (!machine_.curveSpeed)
        showValue(curveSpeed_, toKmh(machine_.effectiveCurveSpeed()));
    if (!machine_.straightSpeed)
        showValue(straightSpeed_, toKmh(machine_.effectiveStraightSpeed()));
    if (machineInvalid_)
        return;
    document_->editMachine(machine_, text, mergeKey);
}

void SetupPanel::commitSettings(const QString &text, const QString &mergeKey)
{
    showProblems();
    if (settingsInvalid_)
        return;
    document_->editSettings(settings_, text, mergeKey);
}

void SetupPanel::showProblems()
{
    const Problems machineProblems = validate(machine_);
    const Problems settingsProblems = validate(settings_, fieldForChecks(document_->field()));
    machineInvalid_ = hasErrors(machineProblems);
    settingsInvalid_ = hasErrors(settingsProblems);

    std::map<std::string, QStringList> reasons;
    QStringList other;
    for (const Problems *problems : {&machineProblems, &settingsProblems}) {
        for (const Problem &problem : *problems) {
            if (rows_.count(problem.subject))
                reasons[problem.subject].append(ProblemText::message(problem));
            else
                other.append(ProblemText::message(problem));
        }
    }
    for (auto &[parameter, row] : rows_) {
        const auto found = reasons.find(parameter);
        const QString text = found == reasons.end() ? QString() : found->second.join(QLatin1Char('\n'));
        row.reason->setText(text);
        row.reason->setVisible(!text.isEmpty());
        row.control->setAccessibleDescription(text);
    }
    otherProblems_->setText(other.join(QLatin1Char('\n')));
    otherProblems_->setVisible(!other.isEmpty());
    updatePresetButtons();
}

// --- The document's values into the controls ---------------------------------------------

void SetupPanel::readMachine()
{
    machine_ = document_->machine();
    for (const MachineNumber &number : machineNumbers_) {
        const double value = machine_.*number.member;
        showValue(number.spinBox, number.quantity == Quantity::Speed ? toKmh(value) : value);
    }
    {
        const QSignalBlocker blocker(hitch_);
        selectData(hitch_, machine_.hitch);
    }
    showChecked(curveSame_, !machine_.curveSpeed);
    showValue(curveSpeed_, toKmh(machine_.effectiveCurveSpeed()));
    showChecked(straightSame_, !machine_.straightSpeed);
    showValue(straightSpeed_, toKmh(machine_.effectiveStraightSpeed()));
    updateEnabled();
    showProblems();
}

void SetupPanel::readSettings()
{
    settings_ = document_->settings();
    {
        const QSignalBlocker blocker(method_);
        selectData(method_, settings_.method);
    }
    showChecked(headlandAuto_, !settings_.headlandWidth);
    if (settings_.headlandWidth)
        showValue(headlandWidth_, *settings_.headlandWidth);
    showChecked(bandAuto_, !settings_.bandWidth);
    if (settings_.bandWidth)
        showValue(bandWidth_, *settings_.bandWidth);
    showAutomaticWidths();

    readSettingsZones();
    showStartNode();
    showChecked(coverRemainder_, settings_.coverRemainder);
    for (auto [combo, value] : {std::pair {continuousTurns_, int(settings_.continuousTurns)},
                                std::pair {returnTurns_, int(settings_.returnTurns)},
                                std::pair {policy_, int(settings_.policy)},
                                std::pair {boundary_, int(settings_.boundary)},
                                std::pair {cellDirections_, int(settings_.cellDirections)},
                                std::pair {directionMode_, int(settings_.direction.mode)}}) {
        const QSignalBlocker blocker(combo);
        selectData(combo, value);
    }
    // The angle as a turn of at most 360° either way, as the spin box takes it; one that is
    // not a number (core's reason is shown) as 0.
    const double angle = std::fmod(degrees(settings_.direction.angle), kFullTurn);
    showValue(directionAngle_, std::isfinite(angle) ? angle : 0.0);
    showValue(boundaryMargin_, std::isfinite(settings_.boundaryMargin) ? settings_.boundaryMargin : 0.0);
    updateEnabled();
    showProblems();
}

void SetupPanel::showAutomaticWidths()
{
    // An automatic width shows the width the current plan chose.
    const std::shared_ptr<const Plan> plan = document_->plan();
    if (!plan || !document_->isPlanCurrent() || plan->headlandWidth <= 0.0)
        return;
    if (!settings_.headlandWidth && plan->settings.method == Method::Return)
        showValue(headlandWidth_, plan->headlandWidth);
    if (!settings_.bandWidth && plan->settings.method == Method::Continuous)
        showValue(bandWidth_, plan->headlandWidth);
}

void SetupPanel::readSettingsZones()
{
    const int count = int(settings_.zones.size());
    while (int(zoneRows_.size()) < count)
        addZoneRow();
    {
        const QSignalBlocker blocker(zoneCount_);
        zoneCount_->setMaximum(std::max(kMaximumZoneCount, count));
        zoneCount_->setValue(std::max(count, zoneCount_->minimum()));
    }
    for (std::size_t i = 0; i < zoneRows_.size(); ++i) {
        const Row &row = zoneRows_[i];
        const bool used = int(i) < count;
        zoneForm_->setRowVisible(row.label, used);
        if (used) {
            auto *combo = static_cast<QComboBox *>(row.control);
            const QSignalBlocker blocker(combo);
            selectData(combo, settings_.zones[i]);
        }
    }
    updateTabOrder();
}

void SetupPanel::readField()
{
    showStartNode();
    showProblems();
}

void SetupPanel::showStartNode()
{
    // A start node past the field's corners stays shown (with core's reason) until changed.
    const int corners = int(document_->field().boundary.size());
    {
        const QSignalBlocker blocker(startNode_);
        startNode_->setMaximum(std::max({1, corners, settings_.startNode}));
    }
    showValue(startNode_, settings_.startNode);
}

void SetupPanel::updateEnabled()
{
    rows_.at("kinematic_length_m").control->setEnabled(currentData<Hitch>(hitch_) == Hitch::Trailed);
    curveSpeed_->setEnabled(!curveSame_->isChecked());
    straightSpeed_->setEnabled(!straightSame_->isChecked());
    const Method method = currentData<Method>(method_);
    headlandAuto_->setEnabled(method == Method::Return);
    headlandWidth_->setEnabled(method == Method::Return && !headlandAuto_->isChecked());
    bandAuto_->setEnabled(method == Method::Continuous);
    bandWidth_->setEnabled(method == Method::Continuous && !bandAuto_->isChecked());
    directionAngle_->setEnabled(currentData<DrivingDirection::Mode>(directionMode_) == DrivingDirection::Mode::Angle);
}

// --- Presets --------------------------------------------------------------------------

void SetupPanel::fillPresets(const QString &select)
{
    {
        const QSignalBlocker blocker(preset_);
        preset_->clear();
        bool separated = false;
        for (const NamedPreset &preset : presets_->presets()) {
            if (!preset.builtIn && !separated) {
                preset_->insertSeparator(preset_->count());
                separated = true;
            }
            preset_->addItem(preset.builtIn ? tr("%1 (built-in)").arg(preset.name) : preset.name, preset.name);
        }
        const int index = preset_->findData(select);
        preset_->setCurrentIndex(std::max(index, 0));
    }
    updatePresetButtons();
}

void SetupPanel::updatePresetButtons()
{
    if (!deletePreset_)
        return; // still building
    const NamedPreset *preset = presets_->find(preset_->currentData().toString());
    applyPreset_->setEnabled(preset != nullptr);
    // A preset holds what is planned; an invalid value shown is not.
    savePreset_->setEnabled(!hasInvalidValues());
    renamePreset_->setEnabled(preset && !preset->builtIn);
    deletePreset_->setEnabled(preset && !preset->builtIn);
}

void SetupPanel::setPresetStatus(const QString &text) { presetStatus_->setText(text); }

void SetupPanel::applyPreset()
{
    const NamedPreset *preset = presets_->find(preset_->currentData().toString());
    if (!preset)
        return;
    const QString name = preset->name;
    PlanSettings settings = preset->settings;
    // The start node is a corner of the field: one this field does not have is not taken.
    if (const Field *field = fieldForChecks(document_->field());
        field && settings.startNode > int(field->boundary.size()))
        settings.startNode = document_->settings().startNode;
    document_->endEditSession();
    document_->editMachineAndSettings(preset->machine, settings, tr("Apply preset “%1”").arg(name));
    setPresetStatus(tr("Applied preset “%1”.").arg(name));
}

void SetupPanel::savePresetAs()
{
    const NamedPreset *current = presets_->find(preset_->currentData().toString());
    const QString initial = current && !current->builtIn ? current->name : QString();
    const std::optional<QString> answer = namePrompt_(tr("Save Preset"), tr("Name of the preset:"), initial);
    if (!answer)
        return;
    const QString name = answer->trimmed();
    if (const QString problem = presets_->nameProblem(name); !problem.isEmpty()) {
        setPresetStatus(problem);
        return;
    }
    if (presets_->find(name)
        && !confirmation_(tr("Replace Preset"), tr("A preset named “%1” exists. Replace it?").arg(name)))
        return;
    presets_->save(name, document_->machine(), document_->settings());
    fillPresets(name);
    setPresetStatus(tr("Saved preset “%1”.").arg(name));
}

void SetupPanel::renamePreset()
{
    const NamedPreset *current = presets_->find(preset_->currentData().toString());
    if (!current || current->builtIn)
        return;
    const QString from = current->name;
    const std::optional<QString> answer = namePrompt_(tr("Rename Preset"), tr("New name of the preset:"), from);
    if (!answer)
        return;
    const QString name = answer->trimmed();
    if (const QString problem = presets_->nameProblem(name); !problem.isEmpty()) {
        setPresetStatus(problem);
        return;
    }
    if (name != from && presets_->find(name)) {
        setPresetStatus(tr("A preset named “%1” exists already; choose another name.").arg(name));
        return;
    }
    presets_->rename(from, name);
    fillPresets(name);
    setPresetStatus(tr("Renamed preset “%1” to “%2”.").arg(from, name));
}

void SetupPanel::deletePreset()
{
    const NamedPreset *current = presets_->find(preset_->currentData().toString());
    if (!current || current->builtIn)
        return;
    const QString name = current->name;
    if (!confirmation_(tr("Delete Preset"), tr("Delete the preset “%1”?").arg(name)))
        return;
    presets_->remove(name);
    fillPresets();
    setPresetStatus(tr("Deleted preset “%1”.").arg(name));
}

// --- Lookups ------------------------------------------------------------------------------

QWidget *SetupPanel::control(const QString &parameter) const
{
    const auto found = rows_.find(parameter.toStdString());
    return found == rows_.end() ? nullptr : found->second.control;
}

QComboBox *SetupPanel::zoneControl(int zone) const
{
    if (zone < 1 || zone > int(zoneRows_.size()))
        return nullptr;
    return static_cast<QComboBox *>(zoneRows_[std::size_t(zone - 1)].control);
}

QString SetupPanel::reasonText(const QString &parameter) const
{
    const auto found = rows_.find(parameter.toStdString());
    return found == rows_.end() ? QString() : found->second.reason->text();
}

} // namespace furrow
