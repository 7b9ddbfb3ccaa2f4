#include "viewer/ui/timeline_bar.h"

#include "viewer/core/viewer_core.h"
#include "viewer/ui/timeline_strip.h"

#include <QAction>
#include <QHBoxLayout>
#include <QLabel>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

namespace nb::viewer::ui {

TimelineBar::TimelineBar(ViewerCore& core, QWidget* parent) : QWidget(parent), _core(core) {
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    auto add = [&](const QString& text, const QString& name, const QString& tip, QKeySequence key,
                   auto slot) {
        auto* action = new QAction(text, this);
        action->setObjectName(name);
        action->setToolTip(
            key.isEmpty() ? tip : tr("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText)));
        if (!key.isEmpty()) {
            action->setShortcut(key);
            // The render view has the focus most of the time; the window catches the key.
            action->setShortcutContext(Qt::WindowShortcut);
        }
        connect(action, &QAction::triggered, this, slot);
        addAction(action);
        auto* button = new QToolButton(this);
        button->setDefaultAction(action);
        buttons->addWidget(button);
        return action;
    };
    _start = add(tr("Start"), QStringLiteral("actionHistoryStart"), tr("Show the oldest step kept"),
                 {}, [this] { jumpToStart(); });
    _stepBack = add(tr("Step Back"), QStringLiteral("actionStepBack"), tr("Show the step before"),
                    QKeySequence(Qt::SHIFT | Qt::Key_F10), [this] { stepBack(); });
    _stepForward = add(tr("Step Forward"), QStringLiteral("actionStepForward"),
                       tr("Show the step after (F10 does this too while the past is shown)"), {},
                       [this] { stepForward(); });
    _live = add(tr("Live"), QStringLiteral("actionBackToLive"),
                tr("Back to live: show the world as it is now"), {}, [this] { backToLive(); });
    _label = new QLabel(this);
    _label->setObjectName(QStringLiteral("timelinePosition"));
    _label->setTextFormat(Qt::PlainText);
    buttons->addWidget(_label, 1);

    _strip = new TimelineStrip(_core.history(), this);
    _strip->setObjectName(QStringLiteral("timelineStrip"));
    connect(_strip, &TimelineStrip::positionChosen, this, [this](std::size_t p) { show(p); });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 2, 4, 2);
    layout->addLayout(buttons);
    layout->addWidget(_strip);

    _playTimer = new QTimer(this);
    _playTimer->setInterval(16);
    connect(_playTimer, &QTimer::timeout, this, &TimelineBar::playFrame);

    _timer = new QTimer(this);
    _timer->setInterval(250);
    connect(_timer, &QTimer::timeout, this, &TimelineBar::refresh);
    _timer->start();
    refresh();
}

bool TimelineBar::show(std::size_t position) {
    stopPlaying();
    History& history = _core.history();
    bool ok = true;
    if (position >= history.lastPosition() && !history.hasOpenChanges()) {
        history.showLive();  // the newest step is the live world
    } else {
        ok = history.show(position);
    }
    changed();
    return ok;
}

bool TimelineBar::stepBack() {
    const History& history = _core.history();
    std::size_t from = history.lastPosition();
    if (const auto shown = shownPosition()) {
        from = *shown;
    } else if (history.hasOpenChanges()) {
        from = history.lastPosition() + 1;  // the live world is beyond the newest step
    }
    if (from <= history.firstPosition()) {
        return false;
    }
    stopPlaying();
    const bool ok = _core.history().show(from - 1);
    changed();
    return ok;
}

bool TimelineBar::stepForward() {
    const auto shown = shownPosition();
    if (!shown) {
        return false;
    }
    if (_playing) {
        return show(*_playing);  // the step playing: at its end at once
    }
    const std::size_t next = *shown + 1;
    if (next > _core.history().lastPosition() ||
        _core.history().stepDuration(next) == std::chrono::microseconds(0)) {
        return show(next);
    }
    if (!_core.history().showPlaying(next, std::chrono::microseconds(0))) {
        changed();
        return false;
    }
    _playing = next;
    _playStart = std::chrono::steady_clock::now();
    _playTimer->start();
    changed();
    return true;
}

std::optional<std::size_t> TimelineBar::playingPosition() const {
    return _playing;
}

void TimelineBar::playFrame() {
    if (!_playing) {
        return;
    }
    const std::size_t position = *_playing;
    const auto elapsed = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - _playStart);
    if (shownPosition() != position || elapsed >= _core.history().stepDuration(position)) {
        show(position);  // the end (or the history moved on): the step itself
        return;
    }
    if (!_core.history().showPlaying(position, elapsed)) {
        stopPlaying();
    }
    changed();
    emit shownChanged();  // the same step, another frame of it
}

void TimelineBar::stopPlaying() {
    _playing.reset();
    _playTimer->stop();
}

void TimelineBar::jumpToStart() {
    stopPlaying();
    _core.history().show(_core.history().firstPosition());
    changed();
}

void TimelineBar::backToLive() {
    stopPlaying();
    _core.history().showLive();
    changed();
}

std::optional<std::size_t> TimelineBar::shownPosition() const {
    return _core.history().shownPosition();
}

QString TimelineBar::bannerText() const {
    const auto shown = shownPosition();
    if (!shown) {
        return {};
    }
    return tr("Showing the past: %1 of %2. The world is read-only; clients go on at the live "
              "end. Press Live to return.")
        .arg(_strip->describe(*shown), QString::number(_core.history().lastPosition()));
}

void TimelineBar::refresh() {
    const History& history = _core.history();
    const auto shown = shownPosition();
    const bool past = shown.has_value();
    _stepForward->setEnabled(past);
    _live->setEnabled(past);
    _stepBack->setEnabled(history.lastPosition() > history.firstPosition() &&
                          (!past || *shown > history.firstPosition()));
    _start->setEnabled(_stepBack->isEnabled());
    if (past) {
        _label->setText(_strip->describe(*shown));
    } else {
        _label->setText(tr("live, %n step(s)", nullptr, int(history.lastPosition())));
    }
    if (history.lastPosition() != _seenLast || shown != _seenShown) {
        _seenLast = history.lastPosition();
        _strip->update();
    }
    if (shown != _seenShown) {
        _seenShown = shown;
        emit shownChanged();  // also when the memory cap dropped the step shown
    }
}

void TimelineBar::changed() {
    refresh();
}

}  // namespace nb::viewer::ui
