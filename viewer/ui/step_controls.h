#pragma once

#include "viewer/world/viewer_event.h"

#include <QToolBar>

#include <functional>

class QAction;
class QLabel;

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::ui {

/// The "Stepping" toolbar: Step (F10), Next Phase (F11), Run (F5) and Abort (Shift+F5),
/// enabled only while a client waits at a step checkpoint (nb::Session::tryStep), and a
/// label naming the client, the checkpoint's phase, step index and description, and how
/// many other clients wait. The buttons answer the oldest waiting checkpoint with
/// Event.step_permission through ViewerCore::sendEvent; after Next Phase and Run the core
/// answers that client's later checkpoints itself (see StepGate).
///
/// refresh() reads ViewerCore::pendingCheckpoints(); the main window calls it whenever a
/// checkpoint arrives or a client leaves. `core` must outlive the toolbar.
class StepControls : public QToolBar {
    Q_OBJECT

public:
    explicit StepControls(ViewerCore& core, QWidget* parent = nullptr);

    QAction* stepAction() const { return _step; }
    QAction* nextPhaseAction() const { return _nextPhase; }
    QAction* runAction() const { return _run; }
    QAction* abortAction() const { return _abort; }
    /// What waits: client, phase, step index, description; empty when nothing waits.
    QLabel* statusLabel() const { return _status; }

    /// Shows the oldest waiting checkpoint, or disables the actions when none waits.
    void refresh();
    /// While the view shows a step of the history, Step (F10) calls `step` instead of
    /// answering a client: it moves one step towards the live end.
    void setPastStep(std::function<bool()> step) { _pastStep = std::move(step); }

private:
    void grant(StepMode mode);

    ViewerCore& _core;
    QAction* _step = nullptr;
    QAction* _nextPhase = nullptr;
    QAction* _run = nullptr;
    QAction* _abort = nullptr;
    QLabel* _status = nullptr;
    std::function<bool()> _pastStep;
};

}  // namespace nb::viewer::ui
