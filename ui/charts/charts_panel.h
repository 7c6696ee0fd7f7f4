// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include "charts/turn_chart_data.h"

#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QAbstractSeries;
class QAction;
class QChart;
class QChartView;
class QComboBox;
class QGraphicsTextItem;
class QLabel;
class QLocale;
class QPainter;
class QTabWidget;

namespace furrow {

class ProjectDocument;

/// The charts of the current machine and plan, one tab each (Trendafilov 2018, Fig. 2 and
/// 3, and the plan's figures):
/// - TurnLengths: for one of Trendafilov's six turns (chosen in "chartTurnCombo") the total,
///   curved and straight length against alpha, with Shieh's U, reverse, figure-8 and omega
///   at the same machine as reference lines;
/// - HeadlandWidths: the headland each of the six needs, E and k * B, against alpha;
/// - TurnTimes: the six turns' and Shieh's four turns' time against alpha;
/// - PassEnds: the plan's alpha at every pass end against the pass number, a series per
///   turn chosen there;
/// - TimeBudget: where the plan's time goes (work, the turns by type, reversing, gear
///   shifts, transits).
///
/// Every series comes from core (the turn catalogue, the plan, timeBudget()) through
/// turn_chart_data.h; nothing is recomputed here. The turn charts follow machineChanged, the
/// plan charts planReady. Where a turn does not exist the curve stops and the note under
/// the chart says why. Hovering a curve, point or bar shows its value (tooltip and the line
/// under the chart, valueText()).
class ChartsPanel : public QWidget {
    Q_OBJECT

public:
    enum Tab { TurnLengths, HeadlandWidths, TurnTimes, PassEnds, TimeBudget, TabCount };

    explicit ChartsPanel(ProjectDocument *document, QWidget *parent = nullptr);
    ~ChartsPanel() override;

    /// The chart of a tab, for the report; null for a tab that does not exist.
    QChart *chart(int tab) const;
    QChartView *chartView(int tab) const;
    int currentTab() const;
    void setCurrentTab(int tab);

    /// Which of trendafilovTurns() the TurnLengths tab shows.
    int lengthTurn() const;
    void setLengthTurn(int index);

    /// Saves a tab's chart: SVG when `path` ends in ".svg", otherwise a raster image in the
    /// format of its suffix (PNG when there is none that Qt knows). On failure returns false
    /// and, with `error`, why.
    bool saveChart(int tab, const QString &path, QString *error = nullptr);
    /// Draws a tab's chart into `target` (the report's page, an image).
    void renderChart(int tab, QPainter *painter, const QRectF &target);

    /// The note under a tab's chart: why curves stop, what the dashed lines are, why the
    /// chart is empty; empty when there is nothing to say.
    QString noteText(int tab) const;
    /// The value last hovered on a tab's chart, or the result of saving it.
    QString valueText(int tab) const;

    /// Saves the current tab's chart to a file the user chooses.
    QAction *saveChartAction() const { return saveAction_; }

    /// "oblong pear-shaped turn, left", "U turn": a turn named for people.
    static QString turnLabel(ChartTurn turn);
    /// "Work", "U turn", "Reversing", ...: a bar of the time chart named for people.
    static QString barLabel(const TimeBar &bar);

private:
    struct Page;

    void buildPage(int tab, const QString &title);
    void rebuildTurnCharts();
    void rebuildLengthChart();
    void rebuildHeadlandChart();
    void rebuildTimeChart();
    void rebuildPlanCharts();
    void rebuildPassEndChart(const Plan *plan);
    void rebuildTimeBudgetChart(const Plan *plan);
    void clearChart(int tab);
    void setNote(int tab, const QString &note);
    void setNote(int tab, const QString &note, const std::vector<std::pair<ChartTurn, TurnCurve>> &curves);
    void placeNote(int tab);
    void showValue(int tab, const QString &text);
    void chooseFileAndSave();
    void watchHover(int tab, QAbstractSeries *series);
    QString curveNotes(const std::vector<std::pair<ChartTurn, TurnCurve>> &curves) const;

    ProjectDocument *document_;
    QTabWidget *tabs_;
    QComboBox *turnCombo_ {nullptr};
    QAction *saveAction_;
    std::vector<std::unique_ptr<Page>> pages_;
    std::vector<TurnSamples> trendafilov_; ///< the six turns at chartAngles()
    std::vector<TurnSamples> shieh_;       ///< Shieh's four at chartAngles()
};

} // namespace furrow
