#include "viewer/ui/core_event_pump.h"

#include "viewer/core/viewer_core.h"

#include <QSocketNotifier>
#include <QTimer>

namespace nb::viewer::ui {

CoreEventPump::CoreEventPump(ViewerCore& core, QObject* parent) : QObject(parent), _core(core) {
    if (const int fd = _core.pollFd(); fd >= 0) {
        _notifier = new QSocketNotifier(fd, QSocketNotifier::Read, this);
        connect(_notifier, &QSocketNotifier::activated, this, [this] { _core.processIncoming(); });
    }
    _timer = new QTimer(this);
    _timer->setInterval(50);
    connect(_timer, &QTimer::timeout, this,
            [this] { _core.tick(std::chrono::steady_clock::now()); });
    _timer->start();
}

CoreEventPump::~CoreEventPump() = default;

}  // namespace nb::viewer::ui
