#pragma once
// A real viewer process for robustness tests: `nubuck --headless --no-operators --listen
// ipc://<private dir>/v` (NUBUCK_VIEWER_BINARY), plus helpers to connect well-behaved
// libnbclient sessions to it.

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "child_process.h"
#include "nb/session.h"

namespace nb::harness {

using testsupport::ChildProcess;
using testsupport::TempDir;

// The test environment names the binaries; the build's own paths are the fallback, so a
// test started by hand (or with a partial environment) still finds them.
inline std::string viewerBinary() {
    const char* env = std::getenv("NUBUCK_VIEWER_BINARY");
    return env && *env ? env : NB_VIEWER_BINARY;
}

inline std::string binDir() {
    const char* env = std::getenv("NUBUCK_BIN_DIR");
    return env && *env ? env : NB_BIN_DIR;
}

class ViewerProcess {
public:
    explicit ViewerProcess(std::string endpoint) : _endpoint(std::move(endpoint)) {}

    bool start() {
        _process = ChildProcess::spawn(
            {viewerBinary(), "--headless", "--no-operators", "--quiet", "--listen", _endpoint});
        return _process.has_value();
    }
    bool running() { return _process && _process->running(); }
    void kill9() {
        if (_process)
            _process->kill9();
    }
    // SIGTERM, then SIGKILL if it does not end in 5 s. True only when it ended by itself
    // with exit status 0, as the viewer promises for SIGTERM: a crash, an abort (a
    // sanitizer's report) or a non-zero exit on the way out fails the test that stops it.
    // How it ended is in ended() either way.
    bool stop() {
        if (!_process)
            return true;
        _process->signal(SIGTERM);
        if (const std::optional<int> code = _process->wait(std::chrono::milliseconds(5000))) {
            _ended = testsupport::describeExitCode(*code);
            return *code == 0;
        }
        _process->kill9();
        _ended = "still running 5 s after SIGTERM (killed)";
        return false;
    }
    // How the viewer ended in stop(), for failure messages ("exited with status 0", ...).
    const std::string& ended() const { return _ended; }
    const std::string& endpoint() const { return _endpoint; }

private:
    std::string _endpoint;
    std::optional<ChildProcess> _process;
    std::string _ended = "not stopped";
};

// Connects a session; generous timeouts for a loaded two-core machine.
inline nb::Result<nb::Session> connectClient(const std::string& endpoint, const std::string& name,
                                             bool reconnect = true) {
    nb::ConnectOptions options;
    options.endpoint = endpoint;
    options.clientName = name;
    options.connectTimeout = std::chrono::milliseconds(30000);
    options.requestTimeout = std::chrono::milliseconds(30000);
    options.reconnect = reconnect;
    options.errorHandler = [](const nb::Error&) {};
    return nb::Session::tryConnect(options);
}

// Polls `condition` (delivering the session's events meanwhile) until it holds or the
// timeout passes.
template <class Condition>
bool waitUntil(nb::Session& session, Condition condition, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!condition()) {
        if (std::chrono::steady_clock::now() >= deadline)
            return false;
        session.processEvents(std::chrono::milliseconds(20));
    }
    return true;
}

// A small closed mesh (octahedron) the tests send and check.
inline nb::Graph octahedron(double scale = 1.0) {
    nb::Graph g;
    const nb::Vec3 p[6] = {{scale, 0, 0},  {-scale, 0, 0}, {0, scale, 0},
                           {0, -scale, 0}, {0, 0, scale},  {0, 0, -scale}};
    nb::VertexId v[6];
    for (int i = 0; i < 6; ++i)
        v[i] = g.addVertex(p[i]);
    const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                             {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (const auto& f : faces)
        g.addFace({v[f[0]], v[f[1]], v[f[2]]});
    return g;
}

}  // namespace nb::harness
