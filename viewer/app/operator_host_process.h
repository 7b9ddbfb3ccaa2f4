#pragma once

#include <QString>

#include <chrono>
#include <memory>
#include <string>

class QProcess;

namespace nb::viewer {

class ViewerCore;

/// Runs the built-in operator host `nubuck-operators` (an ordinary client) against the
/// viewer's endpoint and restarts it a second after it dies, at most five times a
/// minute, so a crashing host cannot spin; each exit and the giving up are logged. The
/// program defaults to `nubuck-operators` next to the running executable. Lives on the
/// Qt main thread (QProcess signals).
class OperatorHostProcess {
public:
    OperatorHostProcess(ViewerCore& core, std::string endpoint, QString program = {});
    ~OperatorHostProcess();
    OperatorHostProcess(const OperatorHostProcess&) = delete;
    OperatorHostProcess& operator=(const OperatorHostProcess&) = delete;

    /// Starts the host; logs a warning when the program is missing.
    void start();
    /// Terminates the host (killed after 2 s) and stops restarting it. Idempotent.
    void stop();

    /// The running host's process id, or 0.
    qint64 processId() const;
    /// How often the host was started (the first start included).
    int starts() const { return _starts; }

private:
    void finished(int code);

    ViewerCore& _core;
    std::string _endpoint;
    QString _program;
    std::unique_ptr<QProcess> _process;
    bool _stopping = false;
    int _restarts = 0;
    int _starts = 0;
    std::chrono::steady_clock::time_point _windowStart;
};

}  // namespace nb::viewer
