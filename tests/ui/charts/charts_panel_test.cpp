// SPDX-License-Identifier: GPL-3.0-or-later
// ChartsPanel: every point of the turn charts is the turn library's value at that alpha
// (buildTurn, computed here directly) for two machines, the curves stop exactly where the
// library has no turn and the note says why; the plan charts hold the plan's alpha at
// every pass end and bars that add up to its total time; hovering shows a value; saved
// PNG and SVG files can be read back.
#include "charts/charts_panel.h"

#include "model/presets.h"
#include "text/problem_text.h"
#include "turns/turn_catalogue.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QtCharts/QBarSet>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QHorizontalStackedBarSeries>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <map>
#include <set>

using namespace furrow;

namespace {

constexpr double kTolerance = 1e-9; // [m], [s]: the series hold the library's numbers unchanged
constexpr int kPlanTimeout = 60'000; // [ms]

// A trailed unit whose drawbar is longer than its turning radius: no shortened pear-shaped
// turn at all (R < l_a), oblong pear-shaped turns only at small alpha, and no U turn (s < 2R).
Machine longDrawbarMachine()
{
    Machine m = trendafilovPreset().machine;
    m.name = "long drawbar";
    m.implementWidth = 6.0;
    m.passSpacing = 6.0;
    m.kinematicLength = 5.0;
    m.turningRadius = 4.5;
    return m;
}

// Slanted ends at both sides, so that the pass ends meet the headland at different angles.
Project slantedProject()
{
    Project project;
    project.name = "slanted";
    project.field.name = "slanted";
    project.field.boundary = {{0.0, 0.0}, {160.0, 0.0}, {130.0, 90.0}, {25.0, 80.0}};
    const Preset preset = trendafilovPreset();
    project.machine = preset.machine;
    project.settings = preset.settings;
    project.settings.policy = TurnPolicy::Fastest;
    return project;
}

struct SeriesKey {
    TurnFigure figure;
    ChartTurn turn;
};

// "length:oblong_pear:left#1" -> the figure and the turn (the runs after the first have #n).
std::optional<SeriesKey> parseKey(const QString &objectName)
{
    const QStringList parts = objectName.section(QLatin1Char('#'), 0, 0).split(QLatin1Char(':'));
    if (parts.size() != 3)
        return std::nullopt;
    const auto figure = parseTurnFigure(parts[0].toStdString());
    const auto type = parseTurnType(parts[1].toStdString());
    const auto side = parseTurnSide(parts[2].toStdString());
    if (!figure || !type || !side)
        return std::nullopt;
    return SeriesKey {*figure, {*type, *side}};
}

Expected<Turn, Problem> libraryTurn(ChartTurn turn, const Machine &machine, double alphaDegrees)
{
    return buildTurn(turn.type, machine, radians(alphaDegrees), turn.side == TurnSide::Any ? TurnSide::Left : turn.side);
}

QAbstractSeries *findSeries(QChart *chart, const QString &objectName)
{
    for (QAbstractSeries *series : chart->series())
        if (series->objectName() == objectName)
            return series;
    return nullptr;
}

// Moves the mouse onto a point of a series, from outside the plot so that it enters.
void hover(QChartView *view, QAbstractSeries *series, const QPointF &value)
{
    QTest::mouseMove(view->viewport(), QPoint(2, 2));
    const QPointF scene = view->chart()->mapToScene(view->chart()->mapToPosition(value, series));
    QTest::mouseMove(view->viewport(), view->mapFromScene(scene));
}

} // namespace

class ChartsPanelTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();

    void turnChartsHoldTheLibrarysValues_data();
    void turnChartsHoldTheLibrarysValues();
    void turnChartsFollowTheMachine();
    void planChartsHoldThePlan();
    void hoverShowsTheValue();
    void savesReadablePngAndSvg();
    void savingSaysWhyItFailed();
    void controlsAreNamed();
};

void ChartsPanelTest::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-charts"));
}

void ChartsPanelTest::init()
{
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
    QSettings().clear();
}

void ChartsPanelTest::turnChartsHoldTheLibrarysValues_data()
{
    QTest::addColumn<QString>("machineName");
    QTest::newRow("Trendafilov 2018") << QStringLiteral("trendafilov");
    QTest::newRow("long drawbar") << QStringLiteral("long");
}

void ChartsPanelTest::turnChartsHoldTheLibrarysValues()
{
    QFETCH(QString, machineName);
    const Machine machine = machineName == QLatin1String("long") ? longDrawbarMachine() : trendafilovPreset().machine;
    ProjectDocument document;
    document.editMachine(machine, QStringLiteral("Machine"));
    ChartsPanel panel(&document);

    struct Expectation { int tab; std::vector<TurnFigure> figures; bool withShieh; };
    const Expectation expectations[] = {
        {ChartsPanel::TurnLengths, {TurnFigure::Length, TurnFigure::CurvedLength, TurnFigure::StraightLength}, true},
        {ChartsPanel::HeadlandWidths, {TurnFigure::HeadlandDepth, TurnFigure::HeadlandWidth}, false},
        {ChartsPanel::TurnTimes, {TurnFigure::Time}, true},
    };
    const std::vector<double> angles = chartAngles();
    QCOMPARE(angles.front(), 20.0);
    QCOMPARE(angles.back(), 90.0);
    int points = 0;
    int stops = 0;
    for (const Expectation &expectation : expectations) {
        // The length chart shows one of the six turns at a time: go through them all.
        const int choices = expectation.tab == ChartsPanel::TurnLengths ? int(trendafilovTurns().size()) : 1;
        for (int choice = 0; choice < choices; ++choice) {
            if (expectation.tab == ChartsPanel::TurnLengths)
                panel.setLengthTurn(choice);
            std::vector<ChartTurn> turns;
            if (expectation.tab == ChartsPanel::TurnLengths)
                turns.push_back(trendafilovTurns()[std::size_t(choice)]);
            else
                turns = trendafilovTurns();
            if (expectation.withShieh)
                turns.insert(turns.end(), shiehTurns().begin(), shiehTurns().end());

            QChart *chart = panel.chart(expectation.tab);
            QVERIFY(chart);
            // Which angles each (figure, turn) is drawn at, over all its runs.
            std::map<QString, std::set<double>> drawn;
            for (QAbstractSeries *abstract : chart->series()) {
                auto *series = qobject_cast<QLineSeries *>(abstract);
                QVERIFY(series);
                const auto key = parseKey(series->objectName());
                QVERIFY2(key, qPrintable(series->objectName()));
                for (const QPointF &point : series->points()) {
                    const Expected<Turn, Problem> turn = libraryTurn(key->turn, machine, point.x());
                    QVERIFY2(turn.ok(), qPrintable(series->objectName()));
                    QVERIFY2(std::abs(point.y() - figureOf(*turn, key->figure)) < kTolerance,
                             qPrintable(QStringLiteral("%1 at %2").arg(series->objectName()).arg(point.x())));
                    // Every point is on the chart's axes.
                    auto *y = qobject_cast<QValueAxis *>(chart->axes(Qt::Vertical, series).value(0));
                    QVERIFY(y);
                    QVERIFY(point.y() >= y->min() && point.y() <= y->max());
                    drawn[series->objectName().section(QLatin1Char('#'), 0, 0)].insert(point.x());
                    ++points;
                }
            }
            // Each curve is drawn at exactly the sample angles where the library has the turn;
            // where it has none at some, the note says why in ProblemText's words.
            for (const ChartTurn &turn : turns) {
                // The problem told is where the curve stops: at a sample next to one with a
                // turn, or the first when there is none at all.
                std::optional<Problem> problem;
                std::set<double> exists;
                std::vector<bool> ok;
                for (const double alpha : angles)
                    ok.push_back(libraryTurn(turn, machine, alpha).ok());
                bool problemAtLimit = false;
                for (std::size_t i = 0; i < angles.size(); ++i) {
                    if (ok[i]) {
                        exists.insert(angles[i]);
                        continue;
                    }
                    const bool atLimit = (i > 0 && ok[i - 1]) || (i + 1 < ok.size() && ok[i + 1]);
                    if (!problem || (atLimit && !problemAtLimit)) {
                        problem = libraryTurn(turn, machine, angles[i]).error();
                        problemAtLimit = atLimit;
                    }
                }
                for (const TurnFigure figure : expectation.figures) {
                    if (!expectation.withShieh || std::find(trendafilovTurns().begin(), trendafilovTurns().end(), turn)
                                                      != trendafilovTurns().end()
                        || figure == expectation.figures.front()) {
                        const QString key = QStringLiteral("%1:%2:%3").arg(QLatin1String(name(figure)),
                                                                          QLatin1String(name(turn.type)),
                                                                          QLatin1String(name(turn.side)));
                        QVERIFY2(drawn[key] == exists, qPrintable(key));
                    }
                }
                const QString label = ChartsPanel::turnLabel(turn);
                if (problem) {
                    ++stops;
                    QVERIFY2(panel.noteText(expectation.tab).contains(label), qPrintable(panel.noteText(expectation.tab)));
                    const QString why = ProblemText::message(*problem);
                    QVERIFY2(panel.noteText(expectation.tab).contains(why), qPrintable(why));
                } else {
                    QVERIFY2(!panel.noteText(expectation.tab).contains(label + QLatin1Char(':')), qPrintable(label));
                }
            }
        }
    }
    QVERIFY(points > 1000);
    // Both machines have turns that stop: U needs s >= 2R for both.
    QVERIFY(stops > 0);
}

void ChartsPanelTest::turnChartsFollowTheMachine()
{
    ProjectDocument document;
    document.editMachine(trendafilovPreset().machine, QStringLiteral("Machine"));
    ChartsPanel panel(&document);
    panel.setLengthTurn(4); // shortened pear-shaped, left
    const QString key = QStringLiteral("length:shortened_pear:left");
    auto *before = qobject_cast<QLineSeries *>(findSeries(panel.chart(ChartsPanel::TurnLengths), key));
    QVERIFY(before);
    QCOMPARE(before->count(), int(chartAngles().size()));
    const QList<QPointF> points = before->points(); // the series is replaced with the machine

    // The long drawbar has no shortened pear-shaped turn: the curve is gone and the note says why.
    document.editMachine(longDrawbarMachine(), QStringLiteral("Machine"));
    QVERIFY(!findSeries(panel.chart(ChartsPanel::TurnLengths), key));
    const Expected<Turn, Problem> none = libraryTurn({TurnType::ShortenedPear, TurnSide::Left}, longDrawbarMachine(), 60.0);
    QVERIFY(!none.ok());
    QVERIFY(panel.noteText(ChartsPanel::TurnLengths).contains(ProblemText::message(none.error())));

    // The oblong pear-shaped turn exists only at small alpha for it: the note says from where not.
    panel.setLengthTurn(0);
    double lastOblong = 0.0;
    for (const double alpha : chartAngles())
        if (libraryTurn({TurnType::OblongPear, TurnSide::Left}, longDrawbarMachine(), alpha).ok())
            lastOblong = alpha;
    QVERIFY(lastOblong > 20.0 && lastOblong < 90.0);
    const QString above = QStringLiteral("%1: none above α = %2°: ")
                              .arg(ChartsPanel::turnLabel({TurnType::OblongPear, TurnSide::Left}))
                              .arg(lastOblong);
    QVERIFY2(panel.noteText(ChartsPanel::TurnLengths).contains(above), qPrintable(panel.noteText(ChartsPanel::TurnLengths)));
    panel.setLengthTurn(4);

    // Undo brings the machine, and the curve, back.
    document.undoStack()->undo();
    auto *after = qobject_cast<QLineSeries *>(findSeries(panel.chart(ChartsPanel::TurnLengths), key));
    QVERIFY(after);
    QCOMPARE(after->points(), points);
}

void ChartsPanelTest::planChartsHoldThePlan()
{
    ProjectDocument document;
    ChartsPanel panel(&document);
    QCOMPARE(panel.noteText(ChartsPanel::PassEnds), QStringLiteral("No plan yet."));
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    document.setProject(slantedProject(), QString());
    QVERIFY(ready.wait(kPlanTimeout));
    const std::shared_ptr<const Plan> plan = document.plan();
    QVERIFY(plan);

    // Alpha at every pass end: the plan's turns there, each in the series of its turn.
    std::multiset<std::pair<int, double>> expected;
    std::map<std::pair<int, double>, std::string> turnAt;
    for (const PlanTurn &turn : plan->turns) {
        if (turn.pass < 0)
            continue;
        expected.insert({turn.pass + 1, degrees(turn.angle)});
        const bool sided = turn.type == TurnType::OblongPear || turn.type == TurnType::ShortenedPear
                           || turn.type == TurnType::Eight;
        turnAt[{turn.pass + 1, degrees(turn.angle)}] =
            std::string(name(turn.type)) + ":" + name(sided ? turn.side : TurnSide::Any);
    }
    QVERIFY(expected.size() > 10);
    std::multiset<std::pair<int, double>> shown;
    QChart *ends = panel.chart(ChartsPanel::PassEnds);
    for (QAbstractSeries *abstract : ends->series()) {
        auto *series = qobject_cast<QScatterSeries *>(abstract);
        QVERIFY(series);
        for (const QPointF &point : series->points()) {
            const std::pair<int, double> at {qRound(point.x()), point.y()};
            shown.insert(at);
            QCOMPARE(series->objectName().toStdString(), turnAt[at]);
        }
        // Named for people as the statistics name the turns.
        QVERIFY(series->name().startsWith(ProblemText::turnName(series->objectName().section(':', 0, 0).toStdString())));
    }
    QVERIFY(shown == expected);
    // The signed angle of the slanted ends: both signs, within the axis.
    auto *y = qobject_cast<QValueAxis *>(ends->axes(Qt::Vertical).value(0));
    QVERIFY(y);
    QCOMPARE(y->min(), -90.0);
    QCOMPARE(y->max(), 90.0);
    QCOMPARE(y->titleText(), QStringLiteral("α [°]"));

    // Where the time goes: the bars add up to the plan's total time.
    QChart *budget = panel.chart(ChartsPanel::TimeBudget);
    QCOMPARE(budget->series().size(), 1);
    auto *bars = qobject_cast<QHorizontalStackedBarSeries *>(budget->series().front());
    QVERIFY(bars);
    double sum = 0.0;
    QStringList labels;
    for (QBarSet *set : bars->barSets()) {
        int nonZero = 0;
        for (int i = 0; i < set->count(); ++i) {
            sum += set->at(i);
            nonZero += set->at(i) != 0.0 ? 1 : 0;
        }
        QVERIFY(nonZero <= 1); // one bar per set
        labels << set->label();
    }
    QVERIFY(std::abs(sum - plan->statistics.totalTime) < 1e-6 * plan->statistics.totalTime);
    QVERIFY(labels.contains(QStringLiteral("Work")));
    QVERIFY(labels.contains(QStringLiteral("Reversing")));
    QVERIFY(labels.contains(QStringLiteral("Gear shifts")));
    QVERIFY(labels.contains(QStringLiteral("Transits")));
    for (const auto &[type, count] : plan->statistics.turns)
        QVERIFY2(labels.contains(ProblemText::turnName(type)), type.c_str());
    QVERIFY(panel.noteText(ChartsPanel::TimeBudget).contains(
        StatisticsPanel::durationText(plan->statistics.totalTime, QLocale())));
}

void ChartsPanelTest::hoverShowsTheValue()
{
    ProjectDocument document;
    ChartsPanel panel(&document);
    panel.resize(1000, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    document.setProject(slantedProject(), QString());
    QVERIFY(ready.wait(kPlanTimeout));

    // A curve: the turn's time at the nearest sample, with its unit.
    panel.setCurrentTab(ChartsPanel::TurnTimes);
    QChartView *view = panel.chartView(ChartsPanel::TurnTimes);
    QTRY_VERIFY(view->isVisible());
    auto *series = qobject_cast<QLineSeries *>(findSeries(view->chart(), QStringLiteral("time:eight:right#1")));
    QVERIFY(series);
    // The right eight-shaped turn is the slowest at 60 degrees: no other curve lies on it there.
    const QPointF at = series->at(30); // alpha 60 degrees, in the second run (above the change of form)
    QCOMPARE(at.x(), 60.0);
    QVERIFY(panel.valueText(ChartsPanel::TurnTimes).isEmpty());
    hover(view, series, at);
    QTRY_VERIFY(!panel.valueText(ChartsPanel::TurnTimes).isEmpty());
    const QString text = panel.valueText(ChartsPanel::TurnTimes);
    const Machine &machine = document.machine();
    QStringList near;
    for (const double alpha : {59.0, 60.0, 61.0}) {
        const Expected<Turn, Problem> turn = libraryTurn({TurnType::Eight, TurnSide::Right}, machine, alpha);
        QVERIFY(turn.ok());
        near << QStringLiteral("%1: %2 s at α = %3°")
                    .arg(ChartsPanel::turnLabel({TurnType::Eight, TurnSide::Right}),
                         QLocale().toString(turn->time, 'f', 1), QLocale().toString(alpha, 'f', 0));
    }
    QVERIFY2(near.contains(text), qPrintable(text + QStringLiteral(" not in ") + near.join(QStringLiteral(" | "))));

    // A bar: its time, worded as the statistics word times.
    panel.setCurrentTab(ChartsPanel::TimeBudget);
    QChartView *budgetView = panel.chartView(ChartsPanel::TimeBudget);
    QTRY_VERIFY(budgetView->isVisible());
    auto *bars = qobject_cast<QHorizontalStackedBarSeries *>(budgetView->chart()->series().front());
    QVERIFY(bars);
    const std::vector<TimeBar> expected = timeBars(*document.plan());
    QCOMPARE(bars->count(), int(expected.size()));
    QBarSet *work = bars->barSets().front();
    QCOMPARE(work->label(), QStringLiteral("Work"));
    // The first bar is at the top: the last category of the axis.
    const int category = work->count() - 1;
    hover(budgetView, bars, QPointF(work->at(category) / 2.0, category));
    QTRY_VERIFY(panel.valueText(ChartsPanel::TimeBudget).startsWith(QStringLiteral("Work: ")));
    QVERIFY(panel.valueText(ChartsPanel::TimeBudget)
                .contains(StatisticsPanel::durationText(expected.front().seconds, QLocale())));

    // A pass end: its pass and alpha.
    panel.setCurrentTab(ChartsPanel::PassEnds);
    QChartView *endsView = panel.chartView(ChartsPanel::PassEnds);
    QTRY_VERIFY(endsView->isVisible());
    auto *ends = qobject_cast<QScatterSeries *>(endsView->chart()->series().front());
    QVERIFY(ends);
    const QPointF end = ends->at(0);
    hover(endsView, ends, end);
    QTRY_VERIFY(!panel.valueText(ChartsPanel::PassEnds).isEmpty());
    QCOMPARE(panel.valueText(ChartsPanel::PassEnds),
             QStringLiteral("Pass %1: α = %2° (%3)")
                 .arg(qRound(end.x()))
                 .arg(QLocale().toString(end.y(), 'f', 1), ends->name()));
}

void ChartsPanelTest::savesReadablePngAndSvg()
{
    ProjectDocument document;
    ChartsPanel panel(&document);
    panel.resize(1000, 700);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QSignalSpy ready(&document, &ProjectDocument::planReady);
    document.setProject(slantedProject(), QString());
    QVERIFY(ready.wait(kPlanTimeout));

    QTemporaryDir temporary;
    QVERIFY(temporary.isValid());
    // FURROW_CHART_SAMPLES_DIR keeps the files, to look at the charts.
    const QString keep = qEnvironmentVariable("FURROW_CHART_SAMPLES_DIR");
    const QDir dir(keep.isEmpty() ? temporary.path() : keep);
    for (int tab = 0; tab < ChartsPanel::TabCount; ++tab) {
        panel.setCurrentTab(tab);
        const QString png = dir.filePath(QStringLiteral("chart%1.png").arg(tab));
        const QString svg = dir.filePath(QStringLiteral("chart%1.svg").arg(tab));
        QString error;
        QVERIFY2(panel.saveChart(tab, png, &error), qPrintable(error));
        QVERIFY2(panel.saveChart(tab, svg, &error), qPrintable(error));

        const QImage image(png);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 900 && image.height() >= 600);
        // Drawn, not blank: some pixels are far from the white background.
        int dark = 0;
        for (int y = 0; y < image.height(); y += 4)
            for (int x = 0; x < image.width(); x += 4)
                dark += qGray(image.pixel(x, y)) < 128 ? 1 : 0;
        QVERIFY2(dark > 100, qPrintable(QString::number(dark)));

        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QFile file(svg);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QString content = QString::fromUtf8(file.readAll());
        QVERIFY(content.contains(panel.chart(tab)->title().toHtmlEscaped()));
    }
}

void ChartsPanelTest::savingSaysWhyItFailed()
{
    ProjectDocument document;
    ChartsPanel panel(&document);
    QTemporaryDir temporary;
    const QString missing = QDir(temporary.path()).filePath(QStringLiteral("no/such/folder/chart.png"));
    QString error;
    QVERIFY(!panel.saveChart(ChartsPanel::TurnLengths, missing, &error));
    QVERIFY(error.contains(QDir::toNativeSeparators(missing)));
    QVERIFY(!panel.saveChart(ChartsPanel::TurnLengths, QDir(temporary.path()).filePath(QStringLiteral("no/chart.svg")),
                             &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!panel.saveChart(ChartsPanel::TabCount, QDir(temporary.path()).filePath(QStringLiteral("x.png")), &error));
}

void ChartsPanelTest::controlsAreNamed()
{
    ProjectDocument document;
    ChartsPanel panel(&document);
    auto *combo = panel.findChild<QComboBox *>(QStringLiteral("chartTurnCombo"));
    QVERIFY(combo);
    QCOMPARE(combo->count(), 6);
    QCOMPARE(combo->accessibleName(), QStringLiteral("Turn:"));
    QCOMPARE(combo->itemText(0), ChartsPanel::turnLabel({TurnType::OblongPear, TurnSide::Left}));
    for (int tab = 0; tab < ChartsPanel::TabCount; ++tab) {
        auto *save = panel.findChild<QWidget *>(QStringLiteral("saveChartButton%1").arg(tab));
        QVERIFY(save);
        QCOMPARE(save->accessibleName(), QStringLiteral("Save Chart…"));
        QVERIFY(panel.chart(tab)->legend());
        QVERIFY(!panel.chart(tab)->title().isEmpty());
    }
    QVERIFY(panel.saveChartAction());
    QCOMPARE(panel.chart(ChartsPanel::TurnLengths)->axes(Qt::Horizontal).value(0)->titleText(), QStringLiteral("α [°]"));
    QCOMPARE(panel.chart(ChartsPanel::TurnLengths)->axes(Qt::Vertical).value(0)->titleText(), QStringLiteral("Length [m]"));
    QCOMPARE(panel.chart(ChartsPanel::HeadlandWidths)->axes(Qt::Vertical).value(0)->titleText(),
             QStringLiteral("Headland width [m]"));
    QCOMPARE(panel.chart(ChartsPanel::TurnTimes)->axes(Qt::Vertical).value(0)->titleText(), QStringLiteral("Time [s]"));
}

QTEST_MAIN(ChartsPanelTest)
#include "charts_panel_test.moc"
