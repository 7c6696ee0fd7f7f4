// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "model/machine.h"
#include "model/plan_settings.h"

#include <QList>
#include <QString>
#include <QWidget>

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace furrow {

class PresetStore;
class ProjectDocument;

/// The machine and plan settings as Shieh's setup screen (1993, Fig. 10) has them, extended
/// to trailed units (Trendafilov 2018), with the built-in and the user's presets.
///
/// Every control writes through the document's undo API (a spin box typed into is one step
/// until it loses focus); the document re-plans. Each value is checked by core's validate()
/// as it is typed: the reason stands in red under the control (and is its accessible
/// description), and while any machine or plan value is invalid the panel keeps showing it
/// but gives the document nothing, so nothing is planned from it. The panel listens to the
/// document and shows its values again after undo, redo or another project.
class SetupPanel : public QWidget {
    Q_OBJECT

public:
    /// Asks for a preset's name: (title, label, initial text); nullopt when cancelled.
    using NamePrompt = std::function<std::optional<QString>(const QString &, const QString &, const QString &)>;
    /// Asks a yes/no question: (title, question); true for yes.
    using Confirmation = std::function<bool(const QString &, const QString &)>;

    explicit SetupPanel(ProjectDocument *document, QWidget *parent = nullptr);

    /// The width at which every row fits without a horizontal scroll bar (in the language
    /// shown), with room for the vertical one. [px]
    int fittingWidth() const;
    ~SetupPanel() override;

    /// The control of a parameter named as in project files: "turning_radius_m", "hitch",
    /// "curve_speed_mps", "method", "headland_width_m", "band_width_m", "zones" (their
    /// number), "start_node", "continuous_turns", "return_turns", "policy",
    /// "cover_remainder", "direction", "direction_deg", "cell_directions"; null for other names.
    QWidget *control(const QString &parameter) const;
    /// The combo box of zone `zone` (1-based), or null.
    QComboBox *zoneControl(int zone) const;
    /// The reason shown under a parameter's control; empty when its value is valid.
    QString reasonText(const QString &parameter) const;
    /// Whether some value shown is invalid (and so not in the document).
    bool hasInvalidValues() const { return machineInvalid_ || settingsInvalid_; }

    /// The presets offered; the panel reads and changes them.
    PresetStore *presetStore() const { return presets_; }
    /// Replace the dialogs that ask for a preset's name or confirm a deletion (tests).
    void setNamePrompt(NamePrompt prompt) { namePrompt_ = std::move(prompt); }
    void setConfirmation(Confirmation confirmation) { confirmation_ = std::move(confirmation); }

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    // A row of the form: its label, the control and the reason under it.
    struct Row {
        QLabel *label {nullptr};
        QWidget *control {nullptr};
        QWidget *companion {nullptr}; ///< a checkbox beside the control ("Automatic")
        QLabel *reason {nullptr};
        QFormLayout *form {nullptr};
    };
    enum class Quantity { Length, Speed, Time };
    // A number of the machine edited by a spin box.
    struct MachineNumber {
        std::string parameter;
        double Machine::*member;
        Quantity quantity;
        QString undoText;
        QDoubleSpinBox *spinBox {nullptr};
    };

    void buildTractor(QGroupBox *box);
    void buildImplement(QGroupBox *box);
    void buildSpeeds(QGroupBox *box);
    void buildPlan(QGroupBox *box);
    void buildTurns(QGroupBox *box);
    void buildDirection(QGroupBox *box);
    void buildPresets(QGroupBox *box);

    QDoubleSpinBox *makeSpinBox(const QString &objectName, Quantity quantity, double maximum);
    Row &addRow(QFormLayout *form, const std::string &parameter, const QString &labelText, QWidget *control,
                QWidget *companion = nullptr);
    void addMachineNumber(QFormLayout *form, const std::string &parameter, double Machine::*member, Quantity quantity,
                          const QString &objectName, const QString &labelText, const QString &undoText);
    QComboBox *makeComboBox(const QString &objectName);
    /// A combo of one PlanSettings choice: its items, its row, and its edit (one undo step).
    template <typename E>
    QComboBox *addSettingsChoice(QFormLayout *form, const std::string &parameter, const QString &objectName,
                                 const QString &label, std::initializer_list<std::pair<QString, E>> items,
                                 E PlanSettings::*member, const QString &undoText);
    QCheckBox *makeCheckBox(const QString &objectName, const QString &text);
    void endSessionOnFinish(QDoubleSpinBox *spinBox);
    void endSessionOnFinish(QSpinBox *spinBox);
    QComboBox *addZoneRow();

    // Checks the shown values and gives the valid ones to the document.
    void commitMachine(const QString &text, const QString &mergeKey = QString());
    void commitSettings(const QString &text, const QString &mergeKey = QString());
    void showProblems();

    // The document's values into the controls (signals blocked).
    void readMachine();
    void readSettings();
    void readSettingsZones();
    void showAutomaticWidths();
    void readField();
    void showStartNode();
    void updateEnabled();
    void updateTabOrder();

    void fillPresets(const QString &select = QString());
    void updatePresetButtons();
    void applyPreset();
    void savePresetAs();
    void renamePreset();
    void deletePreset();
    void setPresetStatus(const QString &text);

    ProjectDocument *document_;
    PresetStore *presets_;
    NamePrompt namePrompt_;
    Confirmation confirmation_;

    // What the controls show: the document's values with the user's edits, valid or not.
    Machine machine_;
    PlanSettings settings_;
    bool machineInvalid_ {false};
    bool settingsInvalid_ {false};

    std::map<std::string, Row> rows_;
    std::vector<std::string> rowOrder_;
    std::vector<MachineNumber> machineNumbers_;
    QLabel *otherProblems_ {nullptr};

    QComboBox *hitch_ {nullptr};
    QDoubleSpinBox *curveSpeed_ {nullptr};
    QCheckBox *curveSame_ {nullptr};
    QDoubleSpinBox *straightSpeed_ {nullptr};
    QCheckBox *straightSame_ {nullptr};
    QComboBox *method_ {nullptr};
    QDoubleSpinBox *headlandWidth_ {nullptr};
    QCheckBox *headlandAuto_ {nullptr};
    QDoubleSpinBox *bandWidth_ {nullptr};
    QCheckBox *bandAuto_ {nullptr};
    QSpinBox *zoneCount_ {nullptr};
    QFormLayout *zoneForm_ {nullptr};
    int zoneFormFirstRow_ {0};
    std::vector<Row> zoneRows_;
    QSpinBox *startNode_ {nullptr};
    QCheckBox *coverRemainder_ {nullptr};
    QComboBox *continuousTurns_ {nullptr};
    QComboBox *returnTurns_ {nullptr};
    QComboBox *policy_ {nullptr};
    QComboBox *boundary_ {nullptr};
    QDoubleSpinBox *boundaryMargin_ {nullptr};
    QComboBox *directionMode_ {nullptr};
    QDoubleSpinBox *directionAngle_ {nullptr};
    QComboBox *cellDirections_ {nullptr};
    QComboBox *preset_ {nullptr};
    QPushButton *applyPreset_ {nullptr};
    QPushButton *savePreset_ {nullptr};
    QPushButton *renamePreset_ {nullptr};
    QPushButton *deletePreset_ {nullptr};
    QLabel *presetStatus_ {nullptr};
};

} // namespace furrow
