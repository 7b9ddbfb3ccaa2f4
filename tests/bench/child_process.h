#pragma once
// Small process helpers shared by the benchmark program and the robustness tests: unique
// temporary directories for ipc endpoints, starting programs with posix_spawn (never
// fork() in a process that already runs ZeroMQ threads), waiting with a deadline, kill -9,
// and the resident memory of a process.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace nb::harness {

// A fresh directory under $TMPDIR (or /tmp), removed with everything in it on destruction.
// Short paths on purpose: ipc:// endpoints are limited to about 100 characters.
class TempDir {
public:
    TempDir() {
        const char* base = std::getenv("TMPDIR");
        std::string pattern = std::string(base && *base ? base : "/tmp") + "/nbh-XXXXXX";
        std::vector<char> buffer(pattern.begin(), pattern.end());
        buffer.push_back('\0');
        if (::mkdtemp(buffer.data()) == nullptr) {
            std::perror("mkdtemp");
            std::abort();
        }
        _path = buffer.data();
    }
    ~TempDir() {
        std::error_code ignored;
        std::filesystem::remove_all(_path, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::string& path() const { return _path; }
    // "ipc://<dir>/<name>".
    std::string ipc(const std::string& name) const { return "ipc://" + _path + "/" + name; }

private:
    std::string _path;
};

// Children still running, so a SIGINT/SIGTERM of this process (Ctrl-C, a test timeout)
// takes them along instead of leaving orphans. Only async-signal-safe calls touch it.
namespace detail {
inline constexpr int kMaxChildren = 64;
inline std::atomic<pid_t> gChildren[kMaxChildren];

inline void onTerminate(int sig) {
    for (auto& child : gChildren) {
        const pid_t pid = child.load();
        if (pid > 0)
            ::kill(pid, SIGKILL);
    }
    ::_exit(128 + sig);
}

inline void track(pid_t pid) {
    static const bool installed = [] {
        struct sigaction action {};
        action.sa_handler = onTerminate;
        sigemptyset(&action.sa_mask);
        ::sigaction(SIGINT, &action, nullptr);
        ::sigaction(SIGTERM, &action, nullptr);
        return true;
    }();
    (void)installed;
    for (auto& child : gChildren) {
        pid_t empty = 0;
        if (child.compare_exchange_strong(empty, pid))
            return;
    }
}

inline void untrack(pid_t pid) {
    for (auto& child : gChildren) {
        pid_t expected = pid;
        if (child.compare_exchange_strong(expected, 0))
            return;
    }
}
}  // namespace detail

// A child process started with posix_spawn. The destructor kills (SIGKILL) and reaps a
// child that is still running, so a failing test never leaves processes behind.
class ChildProcess {
public:
    ChildProcess() = default;
    ~ChildProcess() { killAndWait(); }
    ChildProcess(ChildProcess&& other) noexcept : _pid(other._pid), _status(other._status) {
        other._pid = -1;
    }
    ChildProcess& operator=(ChildProcess&& other) noexcept {
        if (this != &other) {
            killAndWait();
            _pid = other._pid;
            _status = other._status;
            other._pid = -1;
        }
        return *this;
    }
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // Starts `argv[0]` (a path) with the arguments and this process's environment plus
    // `extraEnv` ("NAME=value"). Returns nothing (and prints why) when spawning fails.
    static std::optional<ChildProcess> spawn(const std::vector<std::string>& argv,
                                             const std::vector<std::string>& extraEnv = {}) {
        std::vector<char*> args;
        for (const std::string& a : argv)
            args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        std::vector<std::string> envStrings;
        for (char** e = environ; *e != nullptr; ++e)
            envStrings.emplace_back(*e);
        for (const std::string& e : extraEnv)
            envStrings.push_back(e);
        std::vector<char*> env;
        for (const std::string& e : envStrings)
            env.push_back(const_cast<char*>(e.c_str()));
        env.push_back(nullptr);
        pid_t pid = -1;
        const int rc = ::posix_spawn(&pid, args[0], nullptr, nullptr, args.data(), env.data());
        if (rc != 0) {
            std::fprintf(stderr, "cannot start %s: %s\n", argv[0].c_str(), std::strerror(rc));
            return std::nullopt;
        }
        detail::track(pid);
        ChildProcess child;
        child._pid = pid;
        return child;
    }

    pid_t pid() const { return _pid; }
    bool running() {
        if (_pid <= 0)
            return false;
        int status = 0;
        const pid_t r = ::waitpid(_pid, &status, WNOHANG);
        if (r == _pid) {
            detail::untrack(_pid);
            _status = status;
            _pid = -1;
            return false;
        }
        return r == 0;
    }

    // Waits up to `timeout` for the child to end; returns its wait status, or nothing on
    // timeout (the child keeps running).
    std::optional<int> waitFor(std::chrono::milliseconds timeout) {
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        while (running()) {
            if (std::chrono::steady_clock::now() >= deadline)
                return std::nullopt;
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
        return _status;
    }

    void signal(int sig) const {
        if (_pid > 0)
            ::kill(_pid, sig);
    }

    void killAndWait() {
        if (_pid > 0) {
            ::kill(_pid, SIGKILL);
            int status = 0;
            ::waitpid(_pid, &status, 0);
            detail::untrack(_pid);
            _status = status;
            _pid = -1;
        }
    }

    // The wait status of an ended child (see waitFor()).
    int status() const { return _status; }

private:
    pid_t _pid = -1;
    int _status = 0;
};

// True when the wait status says "exited with code 0".
inline bool exitedCleanly(int status) {
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// A wait status in words: "exited with status 1", "killed by signal 6 (Aborted)".
inline std::string describeWaitStatus(int status) {
    if (WIFEXITED(status))
        return "exited with status " + std::to_string(WEXITSTATUS(status));
    if (WIFSIGNALED(status))
        return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
               ::strsignal(WTERMSIG(status)) + ")";
    return "wait status " + std::to_string(status);
}

// VmRSS of `pid` in bytes (from /proc/<pid>/status), or nothing when it cannot be read.
inline std::optional<std::uint64_t> residentBytes(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("VmRSS:", 0) == 0) {
            return std::strtoull(line.c_str() + 6, nullptr, 10) * 1024ull;
        }
    }
    return std::nullopt;
}

// The path of the running executable (for spawning ourselves in a helper mode).
inline std::string selfExecutable() {
    std::error_code ec;
    return std::filesystem::read_symlink("/proc/self/exe", ec).string();
}

}  // namespace nb::harness
