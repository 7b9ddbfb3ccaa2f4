#include "viewer/app/operator_host_process.h"

#include "viewer/core/viewer_core.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTimer>

namespace nb::viewer {

OperatorHostProcess::OperatorHostProcess(ViewerCore& core, std::string endpoint, QString program)
    : _core(core), _endpoint(std::move(endpoint)), _program(std::move(program)) {
    if (_program.isEmpty()) {
        _program = QCoreApplication::applicationDirPath() + "/nubuck-operators";
    }
}

OperatorHostProcess::~OperatorHostProcess() {
    stop();
}

void OperatorHostProcess::start() {
    if (!QFileInfo(_program).isExecutable()) {
        _core.logMessage(LogLevel::Warning, "operator host " + _program.toStdString() +
                                                " not found: built-in operators are unavailable");
        return;
    }
    _stopping = false;
    _process = std::make_unique<QProcess>();
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert("NUBUCK_VIEWER", QString::fromStdString(_endpoint));
    // A recording the viewer's starter asked for is that client's, not the host's.
    env.remove("NUBUCK_RECORD");
    _process->setProcessEnvironment(env);
    _process->setProgram(_program);
    _process->setProcessChannelMode(QProcess::ForwardedChannels);
    QObject::connect(_process.get(), &QProcess::finished,
                     [this](int code, QProcess::ExitStatus) { finished(code); });
    _windowStart = std::chrono::steady_clock::now();
    ++_starts;
    _process->start();
}

void OperatorHostProcess::finished(int code) {
    if (_stopping) {
        return;
    }
    _core.logMessage(LogLevel::Warning, "operator host exited with status " + std::to_string(code));
    const auto now = std::chrono::steady_clock::now();
    if (now - _windowStart > std::chrono::minutes(1)) {
        _windowStart = now;
        _restarts = 0;
    }
    if (++_restarts > 5) {
        _core.logMessage(LogLevel::Error, "operator host keeps dying; not restarting it");
        return;
    }
    _core.logMessage(LogLevel::Info, "restarting the operator host");
    QTimer::singleShot(1000, _process.get(), [this] {
        if (!_stopping) {
            ++_starts;
            _process->start();
        }
    });
}

void OperatorHostProcess::stop() {
    _stopping = true;
    if (_process && _process->state() != QProcess::NotRunning) {
        _process->terminate();
        if (!_process->waitForFinished(2000)) {
            _process->kill();
            _process->waitForFinished(1000);
        }
    }
}

qint64 OperatorHostProcess::processId() const {
    return _process && _process->state() == QProcess::Running ? _process->processId() : 0;
}

}  // namespace nb::viewer
