#include "viewer/ui/step_controls.h"

#include "viewer/core/viewer_core.h"

#include <QAction>
#include <QKeySequence>
#include <QLabel>

namespace nb::viewer::ui {

StepControls::StepControls(ViewerCore& core, QWidget* parent)
    : QToolBar(tr("Stepping"), parent), _core(core) {
    setObjectName(QStringLiteral("stepControls"));
    auto add = [this](const QString& text, const QString& name, QKeySequence key,
                      const QString& tip, StepMode mode) {
        QAction* action = addAction(text, this, [this, mode] { grant(mode); });
        action->setObjectName(name);
        action->setShortcut(key);
        // The render view has the focus most of the time; the window catches the key.
        action->setShortcutContext(Qt::WindowShortcut);
        const QString withKey = tr("%1 (%2)").arg(tip, key.toString(QKeySequence::NativeText));
        action->setToolTip(withKey);
        action->setStatusTip(withKey);
        return action;
    };
    _step = add(tr("Step"), QStringLiteral("actionStep"), QKeySequence(Qt::Key_F10),
                tr("Go on to the next checkpoint"), StepMode::Step);
    _nextPhase = add(tr("Next Phase"), QStringLiteral("actionNextPhase"), QKeySequence(Qt::Key_F11),
                     tr("Go on until a checkpoint of another phase"), StepMode::NextPhase);
    _run = add(tr("Run"), QStringLiteral("actionRun"), QKeySequence(Qt::Key_F5),
               tr("Stop pausing this client until it reconnects"), StepMode::Run);
    _abort = add(tr("Abort"), QStringLiteral("actionAbort"), QKeySequence(Qt::SHIFT | Qt::Key_F5),
                 tr("Ask the algorithm to stop"), StepMode::Abort);
    addSeparator();
    _status = new QLabel(this);
    _status->setObjectName(QStringLiteral("stepStatus"));
    _status->setTextFormat(Qt::PlainText);
    addWidget(_status);
    refresh();
}

void StepControls::refresh() {
    const std::vector<StepCheckpointInfo>& waiting = _core.pendingCheckpoints();
    const bool any = !waiting.empty();
    for (QAction* action : {_step, _nextPhase, _run, _abort}) {
        action->setEnabled(any);
    }
    // In the past, Step goes forward through the history.
    _step->setEnabled(any || (_pastStep && _core.history().shownPosition()));
    if (!any) {
        _status->clear();
        return;
    }
    show();  // and it stays, so the buttons do not jump away between steps
    const StepCheckpointInfo& oldest = waiting.front();
    QString client = tr("session %1").arg(oldest.session.value);
    for (const SessionInfo& session : _core.sessions()) {
        if (session.session == oldest.session) {
            client = QString::fromStdString(session.clientName);
        }
    }
    QString text = tr("%1 waits at step %2").arg(client, QString::number(oldest.stepIndex));
    if (!oldest.phase.empty()) {
        text += tr(" of %1").arg(QString::fromStdString(oldest.phase));
    }
    if (!oldest.description.empty()) {
        text += QStringLiteral(" \u2014 ") + QString::fromStdString(oldest.description);
    }
    if (waiting.size() > 1) {
        text += tr(" (%n more waiting)", nullptr, int(waiting.size() - 1));
    }
    _status->setText(text);
}

void StepControls::grant(StepMode mode) {
    if (mode == StepMode::Step && _pastStep && _core.history().shownPosition()) {
        _pastStep();
        return;
    }
    const std::vector<StepCheckpointInfo>& waiting = _core.pendingCheckpoints();
    if (waiting.empty()) {
        return;
    }
    const StepCheckpointInfo oldest = waiting.front();
    std::string error;
    if (!_core.sendEvent(StepPermissionEvent{oldest.session, oldest.checkpoint, mode}, &error)) {
        _core.logMessage(LogLevel::Error, "cannot answer the checkpoint: " + error);
    }
    refresh();
}

}  // namespace nb::viewer::ui
