// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "planning/plan.h"
#include "widgets/path_overlay.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <memory>

class QLabel;
class QLocale;
class QTreeWidget;
class QTreeWidgetItem;

namespace furrow {

class ProjectDocument;

/// The plan's figures: first Shieh's four (net working path and time, turning path and
/// time), then the totals, the turns by type, and the areas with the unworked parts and
/// why they are left.
///
/// Below the figures, the plan's passes and turns in driving order (objectName
/// "planItems"): selecting one asks the path view to mark it (highlightRequested).
///
/// Only listens to the document. While planning it says so, and when the current inputs
/// cannot be planned it says why; meanwhile it keeps the last good plan's figures, greyed.
class StatisticsPanel : public QWidget {
    Q_OBJECT

public:
    explicit StatisticsPanel(ProjectDocument *document, QWidget *parent = nullptr);

    /// The text shown for a figure: "netLength", "netTime", "turningLength",
    /// "turningTime", "totalTime", "efficiency", "passes", "loops", "headlandWidth",
    /// "reverseLength", "gearShifts", "turns", "turns/<type>" (as in files: "turns/u"),
    /// "fieldArea", "workedArea", "coverage", "doubleWorkedArea", "unworkedArea",
    /// "unworked/<reason>" ("unworked/corner_tip"), and for a plan on convex cells "cells"
    /// ("3 of 4" planned), "cellTransitLength", "cellTransitTime"; empty when the figure is
    /// not shown.
    QString valueText(const QString &key) const;
    /// The label shown beside a figure; empty when it is not shown.
    QString labelText(const QString &key) const;
    /// Every figure shown, in order.
    QStringList keys() const;
    /// The line above the figures: planning, or why planning failed; empty when the
    /// figures are of the current inputs.
    QString statusText() const;
    /// Whether the figures shown are of the current inputs (not greyed).
    bool isShowingCurrentPlan() const { return current_; }
    /// The list of passes and turns; each row's PlanHighlight is in Qt::UserRole + 1.
    QTreeWidget *planItems() const { return items_; }
    /// The passes and turns listed, in driving order.
    QList<PlanHighlight> listedItems() const;

    /// "4,383.6 m (4.38 km)", "812.4 m".
    static QString lengthText(double metres, const QLocale &locale);
    /// "1:21:40 (4,900 s)", "42.5 s".
    static QString durationText(double seconds, const QLocale &locale);
    /// "87.5 %".
    static QString percentText(double ratio, const QLocale &locale);
    /// "Corner tips", named for people.
    static QString unworkedReasonText(UnworkedArea::Reason reason);
    /// What the reason means, in a sentence (the row's tooltip).
    static QString unworkedReasonExplanation(UnworkedArea::Reason reason);
    /// "corner_tip": the key of a reason in keys().
    static QString unworkedReasonKey(UnworkedArea::Reason reason);
    /// Why a turn was chosen, in a sentence.
    static QString turnReasonText(TurnReason reason);
    /// "Turn 3: Ω turn at the end of pass 2", "Turn 7: α turn on loop 1".
    static QString turnTitle(const Plan &plan, int turn);
    /// "Pass 2 of 41".
    static QString passTitle(const Plan &plan, int pass);

public slots:
    /// Selects the row of a pass or a turn (none: clears the selection).
    void selectItem(furrow::PlanHighlight item);

signals:
    /// The user selected a pass or a turn in the list; none when the selection is cleared.
    void highlightRequested(furrow::PlanHighlight item);

private:
    void refresh();
    void fill(const Plan &plan);
    void fillItems(const Plan &plan);
    void onItemSelectionChanged();
    QTreeWidgetItem *addSection(const QString &title);
    QTreeWidgetItem *addRow(QTreeWidgetItem *parent, const QString &key, const QString &label, const QString &value);
    QTreeWidgetItem *find(const QString &key) const;

    ProjectDocument *document_;
    QLabel *status_;
    QTreeWidget *tree_;
    QTreeWidget *items_;
    std::shared_ptr<const Plan> shown_; ///< the plan whose figures the tree holds
    bool current_ {false};
};

} // namespace furrow
