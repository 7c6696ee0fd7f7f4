// SPDX-License-Identifier: GPL-3.0-or-later
// PlaybackBar: the scrubber spans the plan's total time (the statistics' figure), moves the
// tractor on the view to where core's Timeline puts it, shows the elapsed time and the
// activity; play runs the clock forward until the end, Space toggles it, keys move the
// scrubber; every control is named for assistive technology.
#include "model/presets.h"
#include "stats/timeline.h"
#include "widgets/field_view.h"
#include "widgets/playback_bar.h"
#include "widgets/project_document.h"
#include "widgets/statistics_panel.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>
#include <QVBoxLayout>

using namespace furrow;

namespace {

QPointF toQPointF(const Vec2 &p) { return {p.x(), p.y()}; }

double distance(QPointF a, QPointF b) { return std::hypot(a.x() - b.x(), a.y() - b.y()); }

} // namespace

class PlaybackBarTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void init();
    void cleanup();

    void spansThePlansTime();
    void scrubberMovesTheTractor();
    void showsWhatTheTractorDoes();
    void playsUntilTheEnd();
    void spaceTogglesPlay();
    void controlsAreNamed();
    void clockText_data();
    void clockText();

private:
    std::unique_ptr<ProjectDocument> document_;
    std::unique_ptr<QWidget> window_;
    FieldView *view_ {nullptr};
    PlaybackBar *bar_ {nullptr};
    std::shared_ptr<const Plan> plan_;
};

void PlaybackBarTest::initTestCase()
{
    QCoreApplication::setOrganizationName(QStringLiteral("FurrowTests"));
    QCoreApplication::setApplicationName(QStringLiteral("furrow-test-playback-bar"));
    QLocale::setDefault(QLocale(QLocale::English, QLocale::UnitedStates));
}

void PlaybackBarTest::init()
{
    document_ = std::make_unique<ProjectDocument>();
    window_ = std::make_unique<QWidget>();
    view_ = new FieldView(document_.get(), window_.get());
    bar_ = new PlaybackBar(view_, window_.get());
    auto *layout = new QVBoxLayout(window_.get());
    layout->addWidget(view_, 1);
    layout->addWidget(bar_);
    window_->resize(1000, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    QVERIFY(!bar_->playAction()->isEnabled()); // nothing to play yet

    Project project;
    const Preset preset = shiehPreset();
    project.machine = preset.machine;
    project.settings = preset.settings;
    project.settings.method = Method::Return;
    project.settings.returnTurns = ReturnTurns::Reverse;
    project.field.boundary = {{25, 25}, {205, 25}, {205, 145}, {25, 145}};
    document_->setProject(project, QString());
    QVERIFY(QTest::qWaitFor([this] { return !document_->isPlanning(); }, 60'000));
    plan_ = document_->plan();
    QVERIFY(plan_);
}

void PlaybackBarTest::cleanup()
{
    window_.reset();
    document_.reset();
    plan_.reset();
}

void PlaybackBarTest::spansThePlansTime()
{
    QVERIFY(std::abs(bar_->duration() - plan_->statistics.totalTime) <= 1e-6);
    QVERIFY(bar_->playAction()->isEnabled());
    auto *scrubber = bar_->findChild<QSlider *>(QStringLiteral("playbackScrubber"));
    QVERIFY(scrubber);
    QCOMPARE(scrubber->maximum(), int(std::ceil(plan_->statistics.totalTime)));
    // The end of the scrubber is the end of the plan, with its time shown.
    scrubber->setFocus();
    QTest::keyClick(scrubber, Qt::Key_End);
    QVERIFY(std::abs(bar_->time() - plan_->statistics.totalTime) <= 1e-6);
    QVERIFY2(bar_->elapsedText().startsWith(PlaybackBar::clockText(plan_->statistics.totalTime)),
             qPrintable(bar_->elapsedText()));
    view_->repaint();
    QVERIFY(distance(view_->pathPicture().machineAt,
                     view_->viewTransform().toScreen(toQPointF(plan_->pieces.back().end())))
            <= 1e-6);
}

void PlaybackBarTest::scrubberMovesTheTractor()
{
    const Timeline timeline(plan_->pieces, plan_->machine);
    auto *scrubber = bar_->findChild<QSlider *>(QStringLiteral("playbackScrubber"));
    QSignalSpy changed(bar_, &PlaybackBar::timeChanged);
    scrubber->setFocus();
    QTest::keyClick(scrubber, Qt::Key_PageUp);
    QCOMPARE(bar_->time(), PlaybackBar::kScrubberStep * PlaybackBar::kScrubberPageSteps);
    QTest::keyClick(scrubber, Qt::Key_Right);
    const double t = PlaybackBar::kScrubberStep * (PlaybackBar::kScrubberPageSteps + 1);
    QCOMPARE(bar_->time(), t);
    QCOMPARE(changed.count(), 2);
    QCOMPARE(changed.last().at(0).toDouble(), t);
    view_->repaint();
    const QPointF expected = view_->viewTransform().toScreen(toQPointF(timeline.poseAt(t).position));
    QVERIFY(view_->pathPicture().machineDrawn);
    QVERIFY(distance(view_->pathPicture().machineAt, expected) <= 1e-6);
    // The position moves continuously: a step of one second moves it at most a second's drive.
    QPointF before = view_->pathPicture().machineAt;
    double fastest = 0.0;
    for (const Timeline::Entry &entry : timeline.entries())
        fastest = std::max(fastest, entry.speed);
    for (int i = 0; i < 20; ++i) {
        QTest::keyClick(scrubber, Qt::Key_Right);
        view_->repaint();
        const QPointF now = view_->pathPicture().machineAt;
        QVERIFY(distance(now, before) <= fastest * view_->viewTransform().scale() * PlaybackBar::kScrubberStep + 1e-6);
        before = now;
    }
    // Hidden, the tractor goes from the view.
    bar_->hide();
    view_->repaint();
    QVERIFY(!view_->pathPicture().machineDrawn);
}

void PlaybackBarTest::showsWhatTheTractorDoes()
{
    const Timeline timeline(plan_->pieces, plan_->machine);
    // In the middle of a turn, the turn's title; in the middle of a pass, the pass's.
    const PlanTurn &turn = plan_->turns[1];
    const Timeline::Entry &inTurn = timeline.entries()[std::size_t(turn.firstPiece)];
    bar_->setTime(inTurn.moveBegin() + inTurn.duration / 2.0);
    QVERIFY2(bar_->activityText().contains(StatisticsPanel::turnTitle(*plan_, 1)), qPrintable(bar_->activityText()));
    for (std::size_t i = 0; i < plan_->pieces.size(); ++i) {
        if (plan_->pieces[i].kind != PieceKind::Work)
            continue;
        bar_->setTime(timeline.entries()[i].moveBegin() + timeline.entries()[i].duration / 2.0);
        QVERIFY2(bar_->activityText().contains(StatisticsPanel::passTitle(*plan_, plan_->pieces[i].group)),
                 qPrintable(bar_->activityText()));
        break;
    }
    // While the gear is shifted, that.
    for (const Timeline::Entry &entry : timeline.entries()) {
        if (entry.shift <= 0.0)
            continue;
        bar_->setTime(entry.begin + entry.shift / 2.0);
        QVERIFY2(bar_->activityText().startsWith(QStringLiteral("Shifting")), qPrintable(bar_->activityText()));
        break;
    }
    QCOMPARE(bar_->findChild<QLabel *>(QStringLiteral("playbackActivity"))->text(), bar_->activityText());
}

void PlaybackBarTest::playsUntilTheEnd()
{
    QSignalSpy playing(bar_, &PlaybackBar::playingChanged);
    bar_->setSpeed(1000.0);
    QCOMPARE(bar_->speed(), 1000.0);
    bar_->setTime(bar_->duration() - 2.0);
    auto *button = bar_->findChild<QToolButton *>(QStringLiteral("playButton"));
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(bar_->isPlaying());
    QCOMPARE(bar_->playAction()->text(), QStringLiteral("Pause"));
    // It stops by itself at the end, with the tractor at the path's end.
    QTRY_VERIFY_WITH_TIMEOUT(!bar_->isPlaying(), 10'000);
    QCOMPARE(bar_->time(), bar_->duration());
    QCOMPARE(playing.count(), 2);
    QCOMPARE(bar_->playAction()->text(), QStringLiteral("Play"));
    // Play at the end starts again from the beginning, and the clock moves on.
    QTest::mouseClick(button, Qt::LeftButton);
    QVERIFY(bar_->isPlaying());
    QTRY_VERIFY(bar_->time() > 0.0 && bar_->time() < bar_->duration());
    bar_->setPlaying(false);
}

void PlaybackBarTest::spaceTogglesPlay()
{
    auto *scrubber = bar_->findChild<QSlider *>(QStringLiteral("playbackScrubber"));
    scrubber->setFocus();
    QTRY_VERIFY(scrubber->hasFocus());
    QTest::keyClick(scrubber, Qt::Key_Space);
    QVERIFY(bar_->isPlaying());
    QTest::keyClick(scrubber, Qt::Key_Space);
    QVERIFY(!bar_->isPlaying());
    auto *button = bar_->findChild<QToolButton *>(QStringLiteral("playButton"));
    button->setFocus();
    QTest::keyClick(button, Qt::Key_Space);
    QVERIFY(bar_->isPlaying());
    QTest::keyClick(button, Qt::Key_Space);
    QVERIFY(!bar_->isPlaying());
}

void PlaybackBarTest::controlsAreNamed()
{
    auto *speed = bar_->findChild<QComboBox *>(QStringLiteral("playbackSpeed"));
    QVERIFY(speed);
    QLabel *speedLabel = nullptr;
    for (QLabel *label : bar_->findChildren<QLabel *>())
        if (label->buddy() == speed)
            speedLabel = label;
    QVERIFY(speedLabel);
    QCOMPARE(speed->accessibleName(), speedLabel->text().remove(QLatin1Char('&')));
    QCOMPARE(speed->itemText(0), QStringLiteral("1×"));
    for (QWidget *control : {static_cast<QWidget *>(bar_->findChild<QToolButton *>(QStringLiteral("playButton"))),
                             static_cast<QWidget *>(bar_->findChild<QSlider *>(QStringLiteral("playbackScrubber"))),
                             static_cast<QWidget *>(speed)}) {
        QVERIFY(!control->accessibleName().isEmpty());
        QVERIFY(control->focusPolicy() & Qt::TabFocus);
    }
}

void PlaybackBarTest::clockText_data()
{
    QTest::addColumn<double>("seconds");
    QTest::addColumn<QString>("expected");
    QTest::newRow("zero") << 0.0 << "0:00";
    QTest::newRow("seconds") << 42.9 << "0:42";
    QTest::newRow("minutes") << 806.4 << "13:26";
    QTest::newRow("hours") << 4964.2 << "1:22:44";
    QTest::newRow("negative") << -3.0 << "0:00";
}

void PlaybackBarTest::clockText()
{
    QFETCH(double, seconds);
    QFETCH(QString, expected);
    QCOMPARE(PlaybackBar::clockText(seconds), expected);
}

QTEST_MAIN(PlaybackBarTest)
#include "playback_bar_test.moc"
