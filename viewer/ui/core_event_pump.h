#pragma once

#include <QObject>

class QSocketNotifier;
class QTimer;

namespace nb::viewer {
class ViewerCore;
}

namespace nb::viewer::ui {

/// Drives a started ViewerCore from the Qt event loop: its ZeroMQ descriptor wakes the
/// loop to process incoming frames, and a 50 ms timer calls tick() (heartbeats,
/// timeouts, animations; also a safety net for the edge-triggered descriptor). The
/// core must be started before and outlive the pump.
class CoreEventPump : public QObject {
    Q_OBJECT

public:
    explicit CoreEventPump(ViewerCore& core, QObject* parent = nullptr);
    ~CoreEventPump() override;

private:
    ViewerCore& _core;
    QSocketNotifier* _notifier = nullptr;
    QTimer* _timer = nullptr;
};

}  // namespace nb::viewer::ui
