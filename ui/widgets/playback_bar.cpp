// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/playback_bar.h"

#include "widgets/field_view.h"

#include <QAction>
#include <QComboBox>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QShortcut>
#include <QSlider>
#include <QStyle>
#include <QTimer>
#include <QToolButton>

#include <algorithm>
#include <cmath>

namespace furrow {

namespace {

constexpr double kSpeeds[] = {1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0, 1000.0};
constexpr double kDefaultSpeed = 50.0;
constexpr double kMillisecondsPerSecond = 1000.0;
constexpr int kSecondsPerMinute = 60;
constexpr int kSecondsPerHour = 3600;

} // namespace

PlaybackBar::PlaybackBar(FieldView *view, QWidget *parent)
    : QWidget(parent), view_(view), playAction_(new QAction(this)), playButton_(new QToolButton(this)),
      speed_(new QComboBox(this)), scrubber_(new QSlider(Qt::Horizontal, this)), elapsed_(new QLabel(this)),
      activity_(new QLabel(this)), timer_(new QTimer(this))
{
    setObjectName(QStringLiteral("playbackBar"));
    playAction_->setObjectName(QStringLiteral("playAction"));
    playAction_->setCheckable(true);
    playAction_->setText(tr("Play"));
    playAction_->setToolTip(tr("Play the plan (Space)"));
    playAction_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    playButton_->setObjectName(QStringLiteral("playButton"));
    playButton_->setDefaultAction(playAction_);
    playButton_->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    playButton_->setFocusPolicy(Qt::StrongFocus);
    playButton_->setAccessibleName(playAction_->text());

    auto *speedLabel = new QLabel(tr("&Speed"), this);
    speedLabel->setBuddy(speed_);
    speed_->setObjectName(QStringLiteral("playbackSpeed"));
    speed_->setAccessibleName(tr("Speed"));
    const QLocale locale;
    for (const double factor : kSpeeds)
        speed_->addItem(tr("%1×").arg(locale.toString(factor)), factor);
    setSpeed(kDefaultSpeed);

    scrubber_->setObjectName(QStringLiteral("playbackScrubber"));
    scrubber_->setAccessibleName(tr("Time in the plan"));
    scrubber_->setSingleStep(1);
    scrubber_->setPageStep(kScrubberPageSteps);
    scrubber_->setFocusPolicy(Qt::StrongFocus);
    scrubber_->setMinimumWidth(120);
    elapsed_->setObjectName(QStringLiteral("playbackElapsed"));
    elapsed_->setAccessibleName(tr("Elapsed time"));
    activity_->setObjectName(QStringLiteral("playbackActivity"));
    activity_->setAccessibleName(tr("What the tractor does"));
    activity_->setWordWrap(true);
    // On a line of its own under the controls, as wide as the view: the bar never makes the
    // window's docks narrower than they ask, and long activities (Bulgarian) stay readable.
    activity_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    activity_->setMinimumWidth(0);

    auto *layout = new QGridLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->setVerticalSpacing(0);
    layout->addWidget(playButton_, 0, 0);
    layout->addWidget(speedLabel, 0, 1);
    layout->addWidget(speed_, 0, 2);
    layout->addWidget(scrubber_, 0, 3);
    layout->addWidget(elapsed_, 0, 4);
    layout->setColumnStretch(3, 1);
    layout->addWidget(activity_, 1, 0, 1, 5);
    setTabOrder(playButton_, speed_);
    setTabOrder(speed_, scrubber_);

    // Space plays or pauses wherever the focus is inside the bar.
    auto *space = new QShortcut(QKeySequence(Qt::Key_Space), this);
    space->setContext(Qt::WidgetWithChildrenShortcut);
    connect(space, &QShortcut::activated, this, &PlaybackBar::togglePlaying);

    timer_->setInterval(kTickMilliseconds);
    connect(timer_, &QTimer::timeout, this, &PlaybackBar::onTick);
    connect(playAction_, &QAction::toggled, this, &PlaybackBar::setPlaying);
    connect(scrubber_, &QSlider::valueChanged, this, [this](int value) {
        if (!settingScrubber_)
            setTime(value * kScrubberStep);
    });
    connect(view_, &FieldView::pathChanged, this, &PlaybackBar::onPathChanged);
    onPathChanged();
}

bool PlaybackBar::isPlaying() const { return timer_->isActive(); }

double PlaybackBar::speed() const { return speed_->currentData().toDouble(); }

void PlaybackBar::setSpeed(double factor)
{
    int best = 0;
    for (int i = 1; i < speed_->count(); ++i)
        if (std::abs(speed_->itemData(i).toDouble() - factor) < std::abs(speed_->itemData(best).toDouble() - factor))
            best = i;
    speed_->setCurrentIndex(best);
}

QString PlaybackBar::clockText(double seconds)
{
    const qint64 whole = qint64(std::floor(std::max(0.0, seconds)));
    const qint64 hours = whole / kSecondsPerHour;
    const qint64 minutes = whole % kSecondsPerHour / kSecondsPerMinute;
    const qint64 rest = whole % kSecondsPerMinute;
    if (hours > 0)
        return QStringLiteral("%1:%2:%3").arg(hours).arg(minutes, 2, 10, QLatin1Char('0')).arg(rest, 2, 10, QLatin1Char('0'));
    return QStringLiteral("%1:%2").arg(minutes).arg(rest, 2, 10, QLatin1Char('0'));
}

QString PlaybackBar::elapsedText() const { return elapsed_->text(); }

QString PlaybackBar::activityText() const { return activity_->text(); }

void PlaybackBar::onPathChanged()
{
    duration_ = view_->pathOverlay().timeline().totalTime();
    settingScrubber_ = true;
    scrubber_->setRange(0, int(std::ceil(duration_ / kScrubberStep)));
    settingScrubber_ = false;
    const bool any = duration_ > 0.0;
    playAction_->setEnabled(any);
    scrubber_->setEnabled(any);
    if (!any)
        setPlaying(false);
    // Keep the moment when the plan is re-made (an edit), within the new plan's time.
    time_ = std::clamp(time_, 0.0, duration_);
    showTime();
}

void PlaybackBar::setTime(double seconds)
{
    if (!std::isfinite(seconds))
        return;
    const double clamped = std::clamp(seconds, 0.0, duration_);
    const bool changed = clamped != time_;
    time_ = clamped;
    showTime();
    if (changed)
        emit timeChanged(time_);
}

void PlaybackBar::showTime()
{
    settingScrubber_ = true;
    scrubber_->setValue(int(std::lround(time_ / kScrubberStep)));
    settingScrubber_ = false;
    elapsed_->setText(tr("%1 of %2").arg(clockText(time_), clockText(duration_)));
    activity_->setText(duration_ > 0.0 ? view_->pathOverlay().activityText(time_) : tr("No plan to play"));
    activity_->setToolTip(activity_->text());
    if (isVisible() && duration_ > 0.0)
        view_->setPlaybackTime(time_);
}

void PlaybackBar::setPlaying(bool playing)
{
    playing = playing && duration_ > 0.0;
    if (playing == isPlaying()) {
        playAction_->setChecked(playing);
        return;
    }
    if (playing) {
        // At the end, play starts again from the beginning.
        if (time_ >= duration_)
            setTime(0.0);
        clock_.start();
        timer_->start();
    } else {
        timer_->stop();
    }
    {
        const QSignalBlocker blocker(playAction_);
        playAction_->setChecked(playing);
    }
    playAction_->setText(playing ? tr("Pause") : tr("Play"));
    playAction_->setToolTip(playing ? tr("Pause the plan (Space)") : tr("Play the plan (Space)"));
    playAction_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    playButton_->setAccessibleName(playAction_->text());
    emit playingChanged(playing);
}

void PlaybackBar::togglePlaying() { setPlaying(!isPlaying()); }

void PlaybackBar::onTick()
{
    // The real time since the last tick, so a late tick does not slow the plan down.
    const double elapsed = double(clock_.restart()) / kMillisecondsPerSecond;
    setTime(time_ + elapsed * speed());
    if (time_ >= duration_)
        setPlaying(false);
}

void PlaybackBar::showEvent(QShowEvent *event)
{
    QWidget::showEvent(event);
    showTime();
}

void PlaybackBar::hideEvent(QHideEvent *event)
{
    setPlaying(false);
    view_->clearPlaybackTime();
    QWidget::hideEvent(event);
}

} // namespace furrow
