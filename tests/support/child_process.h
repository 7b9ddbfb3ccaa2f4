// ChildProcess: a real program started by a test (the viewer, a sample, a client), with
// its output captured in a file, stopped politely or killed on demand, and always reaped.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace nb::testsupport {

class ChildProcess {
public:
    ChildProcess() = default;
    /// Starts `program` with `arguments`; `environment` entries ("NAME=value") are added to
    /// the test's own environment. Output (stdout and stderr) goes to `logPath`. Throws
    /// std::runtime_error when the program cannot be started.
    ChildProcess(const std::string& program, const std::vector<std::string>& arguments,
                 const std::string& logPath, const std::vector<std::string>& environment = {});
    ~ChildProcess();
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&& other) noexcept;
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    pid_t pid() const { return _pid; }
    bool running();
    /// Waits for the exit; returns the exit code (128 + signal when killed), or nullopt on
    /// timeout (the process keeps running).
    std::optional<int> wait(std::chrono::milliseconds timeout);
    /// SIGTERM, then SIGKILL after `grace`; returns the exit code.
    int stop(std::chrono::milliseconds grace = std::chrono::milliseconds{5000});
    /// SIGKILL at once (a crash, as far as peers can tell).
    void kill9();
    /// What the process wrote so far.
    std::string output() const;

private:
    pid_t _pid = -1;
    std::optional<int> _exitCode;
    std::string _logPath;
};

/// A fresh private directory under $TMPDIR, removed with everything in it on destruction.
class TempDir {
public:
    TempDir();
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    const std::string& path() const { return _path; }
    /// An ipc:// endpoint inside the directory.
    std::string endpoint(const std::string& name = "viewer") const {
        return "ipc://" + _path + "/" + name;
    }

private:
    std::string _path;
};

/// The value of an environment variable the test runner sets (see NUBUCK_TEST_ENVIRONMENT);
/// throws when it is missing, so a misconfigured run fails loudly.
std::string requiredEnv(const char* name);

/// Starts the real viewer headless on `endpoint`, without the operator host unless asked,
/// with `extraArguments` after the others (e.g. {"--token", "secret"}).
ChildProcess startViewer(const TempDir& dir, const std::string& endpoint,
                         bool withOperators = false,
                         const std::vector<std::string>& extraArguments = {});

}  // namespace nb::testsupport
