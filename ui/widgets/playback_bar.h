// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QWidget>

class QAction;
class QComboBox;
class QLabel;
class QSlider;
class QTimer;
class QToolButton;

namespace furrow {

class FieldView;

/// Plays the plan back on a FieldView: play / pause, the speed (1× to 1000× real time), a
/// scrubber over the plan's whole time (core's Timeline: the statistics' booking, gear
/// shifts included), the elapsed time and what the tractor is doing. The view draws the
/// tractor and the implement's footprint at the bar's time while the bar is shown.
///
/// Keyboard: Space plays or pauses while the bar has the focus; the scrubber takes the
/// arrow keys (one second) and Page Up / Page Down (one minute).
class PlaybackBar : public QWidget {
    Q_OBJECT

public:
    /// The clock's tick while playing. [ms]
    static constexpr int kTickMilliseconds = 40;
    /// The scrubber's step. [s]
    static constexpr double kScrubberStep = 1.0;
    static constexpr int kScrubberPageSteps = 60;

    explicit PlaybackBar(FieldView *view, QWidget *parent = nullptr);

    double time() const { return time_; }         // [s]
    double duration() const { return duration_; } // [s] the plan's total time, 0 without a plan
    bool isPlaying() const;
    /// How many seconds of the plan pass in one real second.
    double speed() const;
    QAction *playAction() const { return playAction_; }
    QString elapsedText() const;
    QString activityText() const;

    /// "1:02:03" (hours, minutes, seconds) or "2:03".
    static QString clockText(double seconds);

public slots:
    void setTime(double seconds);
    void setPlaying(bool playing);
    void togglePlaying();
    /// Speed as one of the offered factors (the nearest one).
    void setSpeed(double factor);

signals:
    void timeChanged(double seconds);
    void playingChanged(bool playing);

protected:
    void showEvent(QShowEvent *event) override;
    void hideEvent(QHideEvent *event) override;

private:
    void onPathChanged();
    void onTick();
    void showTime();

    FieldView *view_;
    QAction *playAction_;
    QToolButton *playButton_;
    QComboBox *speed_;
    QSlider *scrubber_;
    QLabel *elapsed_;
    QLabel *activity_;
    QTimer *timer_;
    QElapsedTimer clock_;
    double time_ {0.0};
    double duration_ {0.0};
    bool settingScrubber_ {false}; ///< guards the scrubber's valueChanged while the bar moves it
};

} // namespace furrow
