// ChildProcess: a real program started by a test or by the benchmark program (the
// viewer, a sample, a client, a helper mode of the program itself), with its output
// captured in a file or shared with ours, stopped politely or killed on demand, and
// always reaped. Programs start with posix_spawn (never fork() in a process that already
// runs ZeroMQ threads); a SIGINT or SIGTERM of this process (Ctrl-C, a timeout) takes the
// children still running along instead of leaving orphans.
#pragma once

#include <chrono>
#include <cstdint>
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
    /// Starts `argv[0]` (a path) with the rest of `argv`, its output shared with this
    /// process's; `environment` as above. Returns nothing (and prints why) when the
    /// program cannot be started. Such a process still running at destruction is killed
    /// at once (SIGKILL), not stopped politely.
    static std::optional<ChildProcess> spawn(const std::vector<std::string>& argv,
                                             const std::vector<std::string>& environment = {});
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
    /// SIGKILL at once (a crash, as far as peers can tell), then reaps it.
    void kill9();
    /// Sends `sig` to a running process.
    void signal(int sig) const;
    /// What the process wrote so far.
    std::string output() const;

private:
    // Starts the program; `logPath` empty = output shared with ours. Returns the error.
    int start(const std::vector<std::string>& argv, const std::vector<std::string>& environment);
    // Ends a process still running when the object goes: politely (stop()) or at once.
    void end();

    pid_t _pid = -1;
    std::optional<int> _exitCode;
    std::string _logPath;
    bool _killAtEnd = false;  // spawn(): SIGKILL at once, as helpers need no goodbye
};

/// An exit code of wait() in words: "exited with status 1", "killed by signal 6 (Aborted)".
std::string describeExitCode(int exitCode);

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

/// VmRSS of `pid` in bytes (from /proc/<pid>/status), or nothing when it cannot be read.
std::optional<std::uint64_t> residentBytes(pid_t pid);

/// The path of the running executable (for starting ourselves in a helper mode).
std::string selfExecutable();

}  // namespace nb::testsupport
