#pragma once

#include <QWidget>

#include <chrono>
#include <cstddef>
#include <optional>

class QAction;
class QLabel;
class QTimer;

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::ui {

class TimelineStrip;

/// The timeline dock's content: Start, Step Back (Shift+F10), Step Forward and Live
/// buttons, the strip of steps (TimelineStrip) and a line naming the step shown. Moves
/// through the core's history (ViewerCore::history()); while a step of the past is shown
/// the world is read-only and clients' changes go on arriving at the live end.
///
/// Step Forward in the past plays the next step's animations as they ran (the frames the
/// history kept with their times, History::showPlaying) before it shows the step's end;
/// pressed again while a step plays, it shows that step's end at once. Step Back, Start,
/// Live and the strip jump at once (a step back shows the start of the step shown).
///
/// Step Forward at the live end does nothing here: the Step action (F10, StepControls)
/// then answers the waiting client. Reaching the live end shows the live world again.
/// The bar refreshes itself on a timer (steps of clients that do not step close on time)
/// and when refresh() is called; shownChanged() follows every change of what is shown.
class TimelineBar : public QWidget {
    Q_OBJECT

public:
    explicit TimelineBar(ViewerCore& core, QWidget* parent = nullptr);

    /// Shows `position` of the history (the live world at the live end). False with the
    /// reason logged when it cannot be rebuilt.
    bool show(std::size_t position);
    bool stepBack();
    /// False at the live end (nothing to step through here).
    bool stepForward();
    /// The step being played by Step Forward, if one is.
    std::optional<std::size_t> playingPosition() const;
    void jumpToStart();
    void backToLive();
    /// The position shown; nothing while live.
    std::optional<std::size_t> shownPosition() const;
    /// What the banner over the view says while the past is shown (empty while live).
    QString bannerText() const;

    QAction* stepBackAction() const { return _stepBack; }
    QAction* stepForwardAction() const { return _stepForward; }
    QAction* startAction() const { return _start; }
    QAction* liveAction() const { return _live; }
    TimelineStrip* strip() const { return _strip; }
    QLabel* positionLabel() const { return _label; }

    /// Reads the history again (new steps) and repaints.
    void refresh();

signals:
    /// What the view shows changed (a step of the past, or live again).
    void shownChanged();

private:
    void changed();
    // The next frame of the step being played; its end shows the step (or the live world).
    void playFrame();
    void stopPlaying();

    ViewerCore& _core;
    TimelineStrip* _strip = nullptr;
    QLabel* _label = nullptr;
    QAction* _start = nullptr;
    QAction* _stepBack = nullptr;
    QAction* _stepForward = nullptr;
    QAction* _live = nullptr;
    QTimer* _timer = nullptr;
    QTimer* _playTimer = nullptr;  // while Step Forward plays a step
    std::optional<std::size_t> _playing;
    std::chrono::steady_clock::time_point _playStart;
    std::size_t _seenLast = 0;
    std::optional<std::size_t> _seenShown;
};

}  // namespace nb::viewer::ui
