// SPDX-License-Identifier: GPL-3.0-or-later
#include "charts/charts_panel.h"

#include "text/problem_text.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QtCharts/QBarCategoryAxis>
#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QHorizontalStackedBarSeries>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <QAction>
#include <QComboBox>
#include <QCursor>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QGraphicsTextItem>
#include <QHBoxLayout>
#include <QImage>
#include <QImageWriter>
#include <QLabel>
#include <QLocale>
#include <QPainter>
#include <QPushButton>
#include <QStandardPaths>
#include <QSvgGenerator>
#include <QTabWidget>
#include <QToolTip>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <functional>

namespace furrow {

namespace {

// Trendafilov's range of alpha on the turn charts, with a grid line every 10 degrees.
constexpr double kFirstAngle = 20.0; // [deg]
constexpr double kLastAngle = 90.0;  // [deg]
constexpr int kAngleTicks = 8;
// The pass-end chart shows the whole range of a signed headland angle, a line every 30 degrees.
constexpr double kLargestAngle = 90.0; // [deg]
constexpr int kSignedAngleTicks = 7;
// Room above the largest value, so that a curve at the top is not drawn on the frame.
constexpr double kHeadroom = 1.05;

constexpr qreal kMainLine = 2.5;      // [px] the figures of the chart
constexpr qreal kWideLine = 6.0;      // [px] a figure that another one covers
constexpr qreal kReferenceLine = 1.5; // [px] Shieh's turns, whole-pass headlands
constexpr qreal kPointSize = 9.0;     // [px] a pass end
constexpr int kNoteMargin = 8;        // [px] around the note under a chart
constexpr int kChartMargin = 8;       // [px] the chart's own margins
constexpr int kPageMargin = 4;        // [px] around a tab's controls
// A chart smaller than this cannot show its axes and legend; the dock scrolls or grows.
constexpr QSize kSmallestChart(320, 240); // [px]

// A raster export is at least this big, and twice the screen's resolution for print.
constexpr QSize kSmallestExport(900, 600); // [px]
constexpr qreal kRasterScale = 2.0;

// The unit a series' values are in, kept on the series for the hover text.
constexpr char kUnitProperty[] = "furrowUnit";
// What the hover text calls a series, when not its legend name.
constexpr char kHoverNameProperty[] = "furrowHoverName";
enum class Unit { Metres, Seconds };

QColor turnColour(ChartTurn turn)
{
    const bool right = turn.side == TurnSide::Right;
    // Left and right of one of Trendafilov's turns: a dark and a light shade of one hue.
    switch (turn.type) {
    case TurnType::OblongPear: return right ? QColor(0x6f, 0xa8, 0xdc) : QColor(0x1f, 0x4e, 0x9a);
    case TurnType::Eight: return right ? QColor(0xe8, 0x8b, 0x7f) : QColor(0xa8, 0x2a, 0x1e);
    case TurnType::ShortenedPear: return right ? QColor(0x81, 0xc7, 0x84) : QColor(0x1b, 0x6e, 0x20);
    case TurnType::U: return QColor(0x6a, 0x1b, 0x9a);
    case TurnType::Reverse: return QColor(0xef, 0x6c, 0x00);
    case TurnType::Figure8: return QColor(0x00, 0x83, 0x8f);
    case TurnType::Omega: return QColor(0x79, 0x55, 0x48);
    case TurnType::L: return QColor(0x9e, 0x9d, 0x24);
    case TurnType::Delta: return QColor(0xad, 0x14, 0x57);
    case TurnType::Alpha: return QColor(0x28, 0x35, 0x93);
    case TurnType::OuterCorner: return QColor(0x61, 0x61, 0x61);
    case TurnType::Keyhole: return QColor(0x00, 0x69, 0x5c);
    }
    return Qt::darkGray;
}

QColor barColour(const TimeBar &bar)
{
    switch (bar.kind) {
    case TimeBar::Kind::Work: return QColor(0x54, 0x6e, 0x7a);
    case TimeBar::Kind::Turns: return turnColour({bar.type, TurnSide::Any});
    case TimeBar::Kind::Reversing: return QColor(0xf9, 0xa8, 0x25);
    case TimeBar::Kind::GearShifts: return QColor(0x9e, 0x9e, 0x9e);
    case TimeBar::Kind::Transits: return QColor(0x95, 0x75, 0xcd);
    }
    return Qt::darkGray;
}

QString seriesKey(TurnFigure figure, ChartTurn turn)
{
    return QStringLiteral("%1:%2:%3").arg(QLatin1String(name(figure)), QLatin1String(name(turn.type)),
                                          QLatin1String(name(turn.side)));
}

// A range from 0 that holds every point, with round ticks.
void fitFromZero(QValueAxis *axis, double largest)
{
    axis->setRange(0.0, largest > 0.0 ? largest * kHeadroom : 1.0);
    axis->applyNiceNumbers();
}

QString valueWithUnit(double value, Unit unit, const QLocale &locale)
{
    return unit == Unit::Seconds ? ChartsPanel::tr("%1 s").arg(locale.toString(value, 'f', 1))
                                 : ChartsPanel::tr("%1 m").arg(locale.toString(value, 'f', 2));
}

} // namespace

/// One tab: the chart, the note under it, the value line and the save button.
struct ChartsPanel::Page {
    QWidget *widget {nullptr};
    QChartView *view {nullptr};
    QChart *chart {nullptr};
    QGraphicsTextItem *note {nullptr};
    QLabel *value {nullptr};
    QPushButton *save {nullptr};
    QHBoxLayout *top {nullptr};        ///< the row above the chart
    QValueAxis *x {nullptr};
    QValueAxis *y {nullptr};           ///< the value axis; on the time budget, horizontal
    QBarCategoryAxis *categories {nullptr};
};

ChartsPanel::ChartsPanel(ProjectDocument *document, QWidget *parent)
    : QWidget(parent), document_(document), tabs_(new QTabWidget(this)), saveAction_(new QAction(tr("Save &Chart…"), this))
{
    tabs_->setObjectName(QStringLiteral("chartTabs"));
    saveAction_->setObjectName(QStringLiteral("actionSaveChart"));
    saveAction_->setStatusTip(tr("Save the chart shown as a PNG image or an SVG drawing"));
    connect(saveAction_, &QAction::triggered, this, &ChartsPanel::chooseFileAndSave);

    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(tabs_);

    buildPage(TurnLengths, tr("Turn lengths"));
    buildPage(HeadlandWidths, tr("Headland widths"));
    buildPage(TurnTimes, tr("Turn times"));
    buildPage(PassEnds, tr("Pass ends"));
    buildPage(TimeBudget, tr("Time budget"));

    // The TurnLengths tab shows one of Trendafilov's six turns at a time, as his Fig. 2a-f.
    turnCombo_ = new QComboBox(pages_[TurnLengths]->widget);
    turnCombo_->setObjectName(QStringLiteral("chartTurnCombo"));
    for (const ChartTurn &turn : trendafilovTurns())
        turnCombo_->addItem(turnLabel(turn));
    auto *turnLabelWidget = new QLabel(tr("&Turn:"), pages_[TurnLengths]->widget);
    turnLabelWidget->setBuddy(turnCombo_);
    turnCombo_->setAccessibleName(tr("Turn:"));
    pages_[TurnLengths]->top->insertWidget(0, turnLabelWidget);
    pages_[TurnLengths]->top->insertWidget(1, turnCombo_, 1);
    setTabOrder(turnCombo_, pages_[TurnLengths]->save);
    connect(turnCombo_, &QComboBox::currentIndexChanged, this, &ChartsPanel::rebuildLengthChart);

    connect(document_, &ProjectDocument::machineChanged, this, &ChartsPanel::rebuildTurnCharts);
    connect(document_, &ProjectDocument::planReady, this, &ChartsPanel::rebuildPlanCharts);
    connect(document_, &ProjectDocument::planFailed, this, &ChartsPanel::rebuildPlanCharts);
    connect(document_, &ProjectDocument::projectReplaced, this, &ChartsPanel::rebuildPlanCharts);
    rebuildTurnCharts();
    rebuildPlanCharts();
}

ChartsPanel::~ChartsPanel() = default;

void ChartsPanel::buildPage(int tab, const QString &title)
{
    auto page = std::make_unique<Page>();
    page->widget = new QWidget(tabs_);
    page->chart = new QChart();
    page->chart->setMargins(QMargins(kChartMargin, kChartMargin, kChartMargin, kChartMargin));
    page->view = new QChartView(page->chart, page->widget); // owns the chart
    page->view->setObjectName(QStringLiteral("chartView%1").arg(tab));
    page->view->setRenderHint(QPainter::Antialiasing);
    page->view->setAccessibleName(title);
    page->view->setMinimumSize(kSmallestChart);
    page->note = new QGraphicsTextItem(page->chart);
    page->note->setDefaultTextColor(page->chart->titleBrush().color());
    page->value = new QLabel(page->widget);
    page->value->setObjectName(QStringLiteral("chartValue%1").arg(tab));
    page->value->setTextFormat(Qt::PlainText);
    page->value->setTextInteractionFlags(Qt::TextSelectableByMouse);
    page->value->setWordWrap(true);
    page->save = new QPushButton(tr("Save Chart…"), page->widget);
    page->save->setObjectName(QStringLiteral("saveChartButton%1").arg(tab));
    page->save->setAccessibleName(tr("Save Chart…"));
    page->save->setToolTip(tr("Save this chart as a PNG image or an SVG drawing"));
    connect(page->save, &QPushButton::clicked, this, [this, tab] {
        setCurrentTab(tab);
        chooseFileAndSave();
    });

    page->top = new QHBoxLayout;
    page->top->addStretch(1);
    page->top->addWidget(page->save);
    auto *layout = new QVBoxLayout(page->widget);
    layout->setContentsMargins(kPageMargin, kPageMargin, kPageMargin, kPageMargin);
    layout->addLayout(page->top);
    layout->addWidget(page->view, 1);
    layout->addWidget(page->value);

    // The axes stay; only the series change.
    QChart *chart = page->chart;
    if (tab == TimeBudget) {
        page->categories = new QBarCategoryAxis(chart);
        page->y = new QValueAxis(chart);
        page->y->setTitleText(tr("Time [s]"));
        page->y->setLabelFormat(QStringLiteral("%.0f"));
        chart->addAxis(page->y, Qt::AlignBottom);
        chart->addAxis(page->categories, Qt::AlignLeft);
        chart->legend()->hide(); // the bars are named on their axis
    } else {
        page->x = new QValueAxis(chart);
        page->y = new QValueAxis(chart);
        chart->addAxis(page->x, Qt::AlignBottom);
        chart->addAxis(page->y, Qt::AlignLeft);
        chart->legend()->setAlignment(Qt::AlignRight);
        chart->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);
    }
    if (tab == PassEnds) {
        page->x->setTitleText(tr("Pass"));
        page->x->setLabelFormat(QStringLiteral("%d"));
        page->y->setTitleText(tr("α [°]"));
        page->y->setRange(-kLargestAngle, kLargestAngle);
        page->y->setTickCount(kSignedAngleTicks);
        page->y->setLabelFormat(QStringLiteral("%.0f"));
    } else if (page->x) {
        page->x->setTitleText(tr("α [°]"));
        page->x->setRange(kFirstAngle, kLastAngle);
        page->x->setTickCount(kAngleTicks);
        page->x->setLabelFormat(QStringLiteral("%.0f"));
        page->y->setLabelFormat(QStringLiteral("%g"));
        page->y->setTitleText(tab == TurnTimes ? tr("Time [s]")
                              : tab == HeadlandWidths ? tr("Headland width [m]")
                                                      : tr("Length [m]"));
    }
    connect(chart, &QGraphicsWidget::geometryChanged, this, [this, tab] { placeNote(tab); });

    tabs_->addTab(page->widget, title);
    pages_.push_back(std::move(page));
}

QChart *ChartsPanel::chart(int tab) const
{
    return tab >= 0 && tab < int(pages_.size()) ? pages_[std::size_t(tab)]->chart : nullptr;
}

QChartView *ChartsPanel::chartView(int tab) const
{
    return tab >= 0 && tab < int(pages_.size()) ? pages_[std::size_t(tab)]->view : nullptr;
}

int ChartsPanel::currentTab() const { return tabs_->currentIndex(); }

void ChartsPanel::setCurrentTab(int tab) { tabs_->setCurrentIndex(tab); }

int ChartsPanel::lengthTurn() const { return turnCombo_->currentIndex(); }

void ChartsPanel::setLengthTurn(int index) { turnCombo_->setCurrentIndex(index); }

QString ChartsPanel::noteText(int tab) const
{
    return tab >= 0 && tab < int(pages_.size()) ? pages_[std::size_t(tab)]->note->toPlainText() : QString();
}

QString ChartsPanel::valueText(int tab) const
{
    return tab >= 0 && tab < int(pages_.size()) ? pages_[std::size_t(tab)]->value->text() : QString();
}

QString ChartsPanel::turnLabel(ChartTurn turn)
{
    // The one wording of the turns (ProblemText), with the side where it is another turn.
    const QString name = ProblemText::turnName(furrow::name(turn.type));
    switch (turn.side) {
    case TurnSide::Left: return tr("%1, left").arg(name);
    case TurnSide::Right: return tr("%1, right").arg(name);
    case TurnSide::Any: break;
    }
    return name;
}

QString ChartsPanel::barLabel(const TimeBar &bar)
{
    switch (bar.kind) {
    case TimeBar::Kind::Work: return tr("Work");
    case TimeBar::Kind::Turns: return ProblemText::turnName(name(bar.type));
    case TimeBar::Kind::Reversing: return tr("Reversing");
    case TimeBar::Kind::GearShifts: return tr("Gear shifts");
    case TimeBar::Kind::Transits: return tr("Transits");
    }
    return QString();
}

void ChartsPanel::clearChart(int tab)
{
    Page &page = *pages_[std::size_t(tab)];
    page.chart->removeAllSeries(); // the chart deletes them
    page.value->clear();
}

void ChartsPanel::setNote(int tab, const QString &note, const std::vector<std::pair<ChartTurn, TurnCurve>> &curves)
{
    // The chart's own note, then where its curves stop and why.
    const QString stops = curveNotes(curves);
    setNote(tab, stops.isEmpty() ? note : note + QLatin1Char('\n') + stops);
}

void ChartsPanel::setNote(int tab, const QString &note)
{
    pages_[std::size_t(tab)]->note->setPlainText(note);
    placeNote(tab);
}

void ChartsPanel::placeNote(int tab)
{
    // The note sits under the axes inside the chart, so that it is saved with it.
    Page &page = *pages_[std::size_t(tab)];
    const QSizeF size = page.chart->size();
    page.note->setTextWidth(std::max(1.0, size.width() - 2.0 * kNoteMargin));
    const bool empty = page.note->toPlainText().isEmpty();
    const qreal height = empty ? 0.0 : page.note->boundingRect().height();
    page.chart->setMargins(QMargins(kChartMargin, kChartMargin, kChartMargin,
                                    kChartMargin + int(std::ceil(height))));
    page.note->setPos(kNoteMargin, size.height() - height - kNoteMargin / 2.0);
    page.note->setVisible(!empty);
}

void ChartsPanel::showValue(int tab, const QString &text)
{
    Page &page = *pages_[std::size_t(tab)];
    page.value->setText(text);
    if (page.view->isVisible())
        QToolTip::showText(QCursor::pos(), text, page.view);
}

void ChartsPanel::watchHover(int tab, QAbstractSeries *series)
{
    if (auto *scatter = qobject_cast<QScatterSeries *>(series)) {
        // The scatter series reports the point under the cursor.
        connect(scatter, &QXYSeries::hovered, this, [this, tab, scatter](const QPointF &point, bool state) {
            if (!state)
                return;
            const QLocale locale;
            showValue(tab, tr("Pass %1: α = %2° (%3)")
                               .arg(locale.toString(qRound(point.x())), locale.toString(point.y(), 'f', 1),
                                    scatter->name()));
        });
        return;
    }
    auto *line = qobject_cast<QLineSeries *>(series);
    if (!line)
        return;
    connect(line, &QXYSeries::hovered, this, [this, tab, line](const QPointF &point, bool state) {
        if (!state)
            return;
        // The line reports where the cursor is on it: show the nearest sample.
        const QList<QPointF> points = line->points();
        if (points.isEmpty())
            return;
        const auto nearest = std::min_element(points.begin(), points.end(), [&point](const QPointF &a, const QPointF &b) {
            return std::abs(a.x() - point.x()) < std::abs(b.x() - point.x());
        });
        const QLocale locale;
        const Unit unit = Unit(line->property(kUnitProperty).toInt());
        const QString hoverName = line->property(kHoverNameProperty).toString();
        showValue(tab, tr("%1: %2 at α = %3°")
                           .arg(hoverName.isEmpty() ? line->name() : hoverName, valueWithUnit(nearest->y(), unit, locale),
                                locale.toString(nearest->x(), 'f', 0)));
    });
}

void ChartsPanel::rebuildTurnCharts()
{
    const Machine &machine = document_->machine();
    const std::vector<double> angles = chartAngles();
    trendafilov_.clear();
    shieh_.clear();
    for (const ChartTurn &turn : trendafilovTurns())
        trendafilov_.push_back(sampleTurn(turn, machine, angles));
    for (const ChartTurn &turn : shiehTurns())
        shieh_.push_back(sampleTurn(turn, machine, angles));
    rebuildLengthChart();
    rebuildHeadlandChart();
    rebuildTimeChart();
}

QString ChartsPanel::curveNotes(const std::vector<std::pair<ChartTurn, TurnCurve>> &curves) const
{
    const QLocale locale;
    QStringList notes;
    QList<ChartTurn> told;
    for (const auto &[turn, curve] : curves) {
        if (!curve.problem || told.contains(turn))
            continue;
        told.append(turn);
        const QString why = ProblemText::message(*curve.problem);
        if (!curve.exists) {
            notes << tr("%1: none for this machine: %2").arg(turnLabel(turn), why);
            continue;
        }
        // Where the curve ends: its last point below the problem, or its first above it.
        const double first = curve.runs.first().first().x();
        const double last = curve.runs.last().last().x();
        if (curve.problemAngle > last)
            notes << tr("%1: none above α = %2°: %3").arg(turnLabel(turn), locale.toString(last, 'f', 0), why);
        else if (curve.problemAngle < first)
            notes << tr("%1: none below α = %2°: %3").arg(turnLabel(turn), locale.toString(first, 'f', 0), why);
        else
            notes << tr("%1: none at α = %2°: %3")
                         .arg(turnLabel(turn), locale.toString(curve.problemAngle, 'f', 0), why);
    }
    return notes.join(QLatin1Char('\n'));
}

namespace {

// Adds a figure's runs to a chart as lines of one look; only the first run is in the legend.
double addCurve(QChart *chart, QValueAxis *x, QValueAxis *y, const TurnCurve &curve, const QString &name,
                const QString &key, const QPen &pen, Unit unit, bool inLegend,
                const std::function<void(QAbstractSeries *)> &watch, const QString &hoverName = QString())
{
    double largest = 0.0;
    int run = 0;
    for (const QList<QPointF> &points : curve.runs) {
        auto *series = new QLineSeries();
        series->setName(name);
        series->setObjectName(run == 0 ? key : QStringLiteral("%1#%2").arg(key).arg(run));
        series->setProperty(kUnitProperty, int(unit));
        series->setProperty(kHoverNameProperty, hoverName);
        series->setPen(pen);
        series->replace(points);
        chart->addSeries(series); // the chart owns it
        series->attachAxis(x);
        series->attachAxis(y);
        if (run > 0 || !inLegend)
            for (QLegendMarker *marker : chart->legend()->markers(series))
                marker->setVisible(false);
        for (const QPointF &point : points)
            largest = std::max(largest, point.y());
        watch(series);
        ++run;
    }
    return largest;
}

QPen linePen(const QColor &colour, qreal width, Qt::PenStyle style)
{
    QPen pen(colour, width, style);
    pen.setCapStyle(Qt::FlatCap);
    return pen;
}

} // namespace

void ChartsPanel::rebuildLengthChart()
{
    const int tab = TurnLengths;
    Page &page = *pages_[std::size_t(tab)];
    clearChart(tab);
    const int index = std::clamp(turnCombo_->currentIndex(), 0, int(trendafilov_.size()) - 1);
    const TurnSamples &samples = trendafilov_[std::size_t(index)];
    auto watch = [this, tab](QAbstractSeries *series) { watchHover(tab, series); };

    // Trendafilov's Fig. 2: the turn's length and its curved and straight parts.
    struct Figure { TurnFigure figure; QString name; QColor colour; };
    const Figure figures[] = {
        {TurnFigure::Length, tr("total length l_T"), QColor(0x21, 0x21, 0x21)},
        {TurnFigure::CurvedLength, tr("curved part l_c"), QColor(0xc6, 0x28, 0x28)},
        {TurnFigure::StraightLength, tr("straight part l_s"), QColor(0x15, 0x65, 0xc0)},
    };
    std::vector<std::pair<ChartTurn, TurnCurve>> curves;
    double largest = 0.0;
    for (const Figure &figure : figures) {
        TurnCurve curve = turnCurve(samples, figure.figure);
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, curve, figure.name,
                                             seriesKey(figure.figure, samples.turn),
                                             linePen(figure.colour, kMainLine, Qt::SolidLine), Unit::Metres, true, watch));
        curves.emplace_back(samples.turn, std::move(curve));
    }
    // Shieh's pass-end turns at the same machine, for reference.
    for (const TurnSamples &reference : shieh_) {
        TurnCurve curve = turnCurve(reference, TurnFigure::Length);
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, curve, turnLabel(reference.turn),
                                             seriesKey(TurnFigure::Length, reference.turn),
                                             linePen(turnColour(reference.turn), kReferenceLine, Qt::DashLine),
                                             Unit::Metres, true, watch));
        curves.emplace_back(reference.turn, std::move(curve));
    }
    fitFromZero(page.y, largest);
    page.chart->setTitle(tr("Length of the %1").arg(turnLabel(samples.turn)));
    const QString note = tr("Dashed: Shieh's turns at the same machine, total length.");
    setNote(tab, note, curves);
}

void ChartsPanel::rebuildHeadlandChart()
{
    const int tab = HeadlandWidths;
    Page &page = *pages_[std::size_t(tab)];
    clearChart(tab);
    auto watch = [this, tab](QAbstractSeries *series) { watchHover(tab, series); };
    std::vector<std::pair<ChartTurn, TurnCurve>> curves;
    double largest = 0.0;
    for (const TurnSamples &samples : trendafilov_) {
        const QColor colour = turnColour(samples.turn);
        // The oblong pear-shaped turns need the headland of the eight-shaped ones (Trendafilov
        // 2018): drawn wider underneath, they show beside them.
        const qreal penWidth = samples.turn.type == TurnType::OblongPear ? kWideLine : kMainLine;
        TurnCurve depth = turnCurve(samples, TurnFigure::HeadlandDepth);
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, depth, turnLabel(samples.turn),
                                             seriesKey(TurnFigure::HeadlandDepth, samples.turn),
                                             linePen(colour, penWidth, Qt::SolidLine), Unit::Metres, true, watch,
                                             tr("%1, E").arg(turnLabel(samples.turn))));
        const TurnCurve width = turnCurve(samples, TurnFigure::HeadlandWidth);
        // One legend entry per turn: the dashed k·B is told in the note.
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, width,
                                             tr("%1, k·B").arg(turnLabel(samples.turn)),
                                             seriesKey(TurnFigure::HeadlandWidth, samples.turn),
                                             linePen(colour, kReferenceLine, Qt::DashLine), Unit::Metres, false,
                                             watch));
        curves.emplace_back(samples.turn, std::move(depth));
    }
    fitFromZero(page.y, largest);
    page.chart->setTitle(tr("Headland width each turn needs"));
    const QString note = tr("Solid: the least headland width E (Trendafilov 2018, Table 1). Dashed: that headland "
                      "in whole passes, k·B (eq. 1), in the turn's colour.");
    setNote(tab, note, curves);
}

void ChartsPanel::rebuildTimeChart()
{
    const int tab = TurnTimes;
    Page &page = *pages_[std::size_t(tab)];
    clearChart(tab);
    auto watch = [this, tab](QAbstractSeries *series) { watchHover(tab, series); };
    std::vector<std::pair<ChartTurn, TurnCurve>> curves;
    double largest = 0.0;
    for (const TurnSamples &samples : trendafilov_) {
        TurnCurve curve = turnCurve(samples, TurnFigure::Time);
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, curve, turnLabel(samples.turn),
                                             seriesKey(TurnFigure::Time, samples.turn),
                                             linePen(turnColour(samples.turn), kMainLine, Qt::SolidLine),
                                             Unit::Seconds, true, watch));
        curves.emplace_back(samples.turn, std::move(curve));
    }
    for (const TurnSamples &reference : shieh_) {
        TurnCurve curve = turnCurve(reference, TurnFigure::Time);
        largest = std::max(largest, addCurve(page.chart, page.x, page.y, curve, turnLabel(reference.turn),
                                             seriesKey(TurnFigure::Time, reference.turn),
                                             linePen(turnColour(reference.turn), kReferenceLine, Qt::DashLine),
                                             Unit::Seconds, true, watch));
        curves.emplace_back(reference.turn, std::move(curve));
    }
    fitFromZero(page.y, largest);
    const QLocale locale;
    const Machine &m = document_->machine();
    page.chart->setTitle(tr("Time of a turn"));
    const QString note = tr("Curved parts at %1 km/h, straight parts at %2 km/h. Dashed: Shieh's turns at the same machine.")
                       .arg(locale.toString(toKmh(m.effectiveCurveSpeed()), 'f', 1),
                            locale.toString(toKmh(m.effectiveStraightSpeed()), 'f', 1));
    setNote(tab, note, curves);
}

void ChartsPanel::rebuildPlanCharts()
{
    const std::shared_ptr<const Plan> plan = document_->plan();
    rebuildPassEndChart(plan.get());
    rebuildTimeBudgetChart(plan.get());
    if (plan && !document_->isPlanCurrent() && !document_->isPlanning()) {
        const QString stale = tr("Of the last plan that could be made: the current inputs cannot be planned.");
        for (const int tab : {int(PassEnds), int(TimeBudget)}) {
            const QString note = noteText(tab);
            setNote(tab, note.isEmpty() ? stale : note + QLatin1Char('\n') + stale);
        }
    }
}

void ChartsPanel::rebuildPassEndChart(const Plan *plan)
{
    const int tab = PassEnds;
    Page &page = *pages_[std::size_t(tab)];
    clearChart(tab);
    page.chart->setTitle(tr("Headland angle α at every pass end"));
    if (!plan) {
        page.x->setRange(0.0, 1.0);
        setNote(tab, tr("No plan yet."));
        return;
    }
    const std::vector<PassEndSeries> ends = passEndAngles(*plan);
    for (const PassEndSeries &end : ends) {
        auto *series = new QScatterSeries();
        series->setName(turnLabel(end.turn));
        series->setObjectName(QStringLiteral("%1:%2").arg(QLatin1String(name(end.turn.type)),
                                                          QLatin1String(name(end.turn.side))));
        series->setMarkerSize(kPointSize);
        series->setColor(turnColour(end.turn));
        series->setBorderColor(turnColour(end.turn).darker());
        series->replace(end.points);
        page.chart->addSeries(series);
        series->attachAxis(page.x);
        series->attachAxis(page.y);
        watchHover(tab, series);
    }
    // Whole passes from the first to the last, with room for the markers at the ends.
    page.x->setRange(0.0, double(std::max<std::size_t>(plan->passes.size(), 1)) + 1.0);
    page.x->applyNiceNumbers();
    setNote(tab, ends.empty() ? tr("This plan has no pass ends: its loops turn at corners.")
                              : tr("α is positive when the boundary's corner is on the unit's right as it "
                                   "enters the headland (Trendafilov 2018, Fig. 1)."));
}

void ChartsPanel::rebuildTimeBudgetChart(const Plan *plan)
{
    const int tab = TimeBudget;
    Page &page = *pages_[std::size_t(tab)];
    clearChart(tab);
    page.categories->clear();
    page.chart->setTitle(tr("Where the time goes"));
    if (!plan) {
        setNote(tab, tr("No plan yet."));
        return;
    }
    const QLocale locale;
    const std::vector<TimeBar> bars = timeBars(*plan);
    const double total = plan->statistics.totalTime;
    // The first bar at the top: a horizontal bar axis counts from the bottom.
    const int count = int(bars.size());
    QStringList categories;
    for (int i = count - 1; i >= 0; --i)
        categories << tr("%1: %2").arg(barLabel(bars[std::size_t(i)]),
                                        StatisticsPanel::durationText(bars[std::size_t(i)].seconds, locale));
    page.categories->append(categories);
    // A set per bar, so that each has its own colour; the other places of a set are empty.
    auto *series = new QHorizontalStackedBarSeries();
    series->setObjectName(QStringLiteral("timeBudget"));
    double largest = 0.0;
    for (int i = 0; i < count; ++i) {
        const TimeBar &bar = bars[std::size_t(i)];
        auto *set = new QBarSet(barLabel(bar));
        set->setColor(barColour(bar));
        set->setBorderColor(barColour(bar));
        for (int j = count - 1; j >= 0; --j)
            set->append(j == i ? bar.seconds : 0.0);
        const double seconds = bar.seconds;
        connect(set, &QBarSet::hovered, this, [this, tab, set, seconds, total](bool status, int) {
            if (!status)
                return;
            const QLocale here;
            showValue(tab, tr("%1: %2, %3 of the total time")
                               .arg(set->label(), StatisticsPanel::durationText(seconds, here),
                                    StatisticsPanel::percentText(total > 0.0 ? seconds / total : 0.0, here)));
        });
        series->append(set); // the series owns it
        largest = std::max(largest, bar.seconds);
    }
    page.chart->addSeries(series);
    series->attachAxis(page.categories);
    series->attachAxis(page.y);
    fitFromZero(page.y, largest);
    setNote(tab, tr("Total time %1. Turns are booked by the turn their pieces belong to; reversing and gear "
                    "shifts are shown on their own, whichever manoeuvre they are part of.")
                     .arg(StatisticsPanel::durationText(total, locale)));
}

void ChartsPanel::renderChart(int tab, QPainter *painter, const QRectF &target)
{
    Page &page = *pages_[std::size_t(tab)];
    page.view->scene()->render(painter, target, QRectF(page.chart->pos(), page.chart->size()));
}

bool ChartsPanel::saveChart(int tab, const QString &path, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (tab < 0 || tab >= int(pages_.size()))
        return fail(tr("There is no such chart."));
    Page &page = *pages_[std::size_t(tab)];

    // A chart never shown, or in a small dock, is laid out at a readable size for the file.
    const QSizeF shown = page.chart->size();
    const QSizeF size = shown.expandedTo(QSizeF(kSmallestExport));
    if (size != shown)
        page.chart->resize(size);
    // Margins set since the last paint (the note's room) are laid out on the next event loop
    // pass; the file must have them now.
    page.chart->layout()->activate();
    const QRectF source(page.chart->pos(), size);
    bool saved = false;
    QString why;
    if (QFileInfo(path).suffix().compare(QLatin1String("svg"), Qt::CaseInsensitive) == 0) {
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(size.toSize());
        svg.setViewBox(QRectF(QPointF(0, 0), size));
        svg.setTitle(page.chart->title());
        svg.setDescription(page.note->toPlainText());
        QPainter painter;
        if (painter.begin(&svg)) {
            painter.setRenderHint(QPainter::Antialiasing);
            page.view->scene()->render(&painter, QRectF(QPointF(0, 0), size), source);
            saved = painter.end() && QFileInfo(path).size() > 0;
        }
        if (!saved)
            why = tr("the file cannot be written");
    } else {
        QImage image((size * kRasterScale).toSize(), QImage::Format_ARGB32_Premultiplied);
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        page.view->scene()->render(&painter, QRectF(QPointF(0, 0), size * kRasterScale), source);
        painter.end();
        QImageWriter writer(path);
        if (writer.format().isEmpty() || !QImageWriter::supportedImageFormats().contains(writer.format()))
            writer.setFormat("png");
        saved = writer.write(image);
        if (!saved)
            why = writer.errorString();
    }
    if (size != shown) {
        page.chart->resize(shown);
        page.chart->layout()->activate();
    }
    if (!saved)
        return fail(tr("Could not save the chart to %1: %2").arg(QDir::toNativeSeparators(path), why));
    return true;
}

void ChartsPanel::chooseFileAndSave()
{
    const int tab = currentTab();
    if (tab < 0)
        return;
    const QString png = tr("PNG image (*.png)");
    const QString svg = tr("SVG drawing (*.svg)");
    const QString folder = QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
    const QString suggested = QDir(folder).filePath(tr("chart") + QStringLiteral(".png"));
    QString filter = png;
    QString path = QFileDialog::getSaveFileName(this, tr("Save Chart"), suggested, png + QStringLiteral(";;") + svg,
                                                &filter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += filter == svg ? QStringLiteral(".svg") : QStringLiteral(".png");
    QString error;
    showValue(tab, saveChart(tab, path, &error) ? tr("Saved to %1.").arg(QDir::toNativeSeparators(path)) : error);
}

} // namespace furrow
