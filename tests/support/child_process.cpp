#include "child_process.h"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace nb::testsupport {

namespace {

int exitCodeOf(int status) {
    if (WIFEXITED(status))
        return WEXITSTATUS(status);
    if (WIFSIGNALED(status))
        return 128 + WTERMSIG(status);
    return -1;
}

// Children still running, so a SIGINT/SIGTERM of this process takes them along. Only
// async-signal-safe calls touch it.
constexpr int kMaxTracked = 256;
std::atomic<pid_t> gChildren[kMaxTracked];

void onTerminate(int sig) {
    for (auto& child : gChildren) {
        const pid_t pid = child.load();
        if (pid > 0)
            ::kill(pid, SIGKILL);
    }
    ::_exit(128 + sig);
}

void track(pid_t pid) {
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

void untrack(pid_t pid) {
    for (auto& child : gChildren) {
        pid_t expected = pid;
        if (child.compare_exchange_strong(expected, 0))
            return;
    }
}

}  // namespace

int ChildProcess::start(const std::vector<std::string>& arguments,
                        const std::vector<std::string>& environment) {
    std::vector<std::string> argStorage = arguments;
    std::vector<char*> argv;
    for (std::string& a : argStorage)
        argv.push_back(a.data());
    argv.push_back(nullptr);

    std::vector<std::string> envStorage;
    for (char** e = environ; *e; ++e)
        envStorage.emplace_back(*e);
    envStorage.insert(envStorage.end(), environment.begin(), environment.end());
    std::vector<char*> envp;
    for (std::string& e : envStorage)
        envp.push_back(e.data());
    envp.push_back(nullptr);

    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (!_logPath.empty()) {
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, _logPath.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    }
    const int rc = posix_spawn(&_pid, argv[0], &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        _pid = -1;
        return rc;
    }
    track(_pid);
    return 0;
}

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& arguments,
                           const std::string& logPath, const std::vector<std::string>& environment)
    : _logPath(logPath) {
    std::vector<std::string> argv{program};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    if (const int rc = start(argv, environment); rc != 0)
        throw std::runtime_error("cannot start " + program + ": " + std::strerror(rc));
}

std::optional<ChildProcess> ChildProcess::spawn(const std::vector<std::string>& argv,
                                                const std::vector<std::string>& environment) {
    ChildProcess child;
    child._killAtEnd = true;
    if (const int rc = child.start(argv, environment); rc != 0) {
        std::fprintf(stderr, "cannot start %s: %s\n", argv[0].c_str(), std::strerror(rc));
        return std::nullopt;
    }
    return child;
}

ChildProcess::~ChildProcess() {
    end();
}

void ChildProcess::end() {
    if (_pid > 0 && !_exitCode) {
        if (_killAtEnd)
            kill9();
        else
            stop(std::chrono::milliseconds{2000});
    }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : _pid(other._pid),
      _exitCode(other._exitCode),
      _logPath(std::move(other._logPath)),
      _killAtEnd(other._killAtEnd) {
    other._pid = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        end();
        _pid = other._pid;
        _exitCode = other._exitCode;
        _logPath = std::move(other._logPath);
        _killAtEnd = other._killAtEnd;
        other._pid = -1;
    }
    return *this;
}

bool ChildProcess::running() {
    return _pid > 0 && !wait(std::chrono::milliseconds{0});
}

std::optional<int> ChildProcess::wait(std::chrono::milliseconds timeout) {
    if (_exitCode || _pid <= 0)
        return _exitCode;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        int status = 0;
        const pid_t r = ::waitpid(_pid, &status, WNOHANG);
        if (r == _pid) {
            untrack(_pid);
            _exitCode = exitCodeOf(status);
            return _exitCode;
        }
        if (r < 0 && errno != EINTR) {
            _exitCode = -1;
            return _exitCode;
        }
        if (std::chrono::steady_clock::now() >= deadline)
            return std::nullopt;
        std::this_thread::sleep_for(std::chrono::milliseconds{10});
    }
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
    if (_pid <= 0)
        return -1;
    if (!_exitCode) {
        ::kill(_pid, SIGTERM);
        if (!wait(grace)) {
            ::kill(_pid, SIGKILL);
            wait(std::chrono::milliseconds{10000});
        }
    }
    return _exitCode.value_or(-1);
}

void ChildProcess::signal(int sig) const {
    if (_pid > 0 && !_exitCode)
        ::kill(_pid, sig);
}

void ChildProcess::kill9() {
    if (_pid > 0 && !_exitCode) {
        ::kill(_pid, SIGKILL);
        wait(std::chrono::milliseconds{10000});
    }
}

std::string ChildProcess::output() const {
    if (_logPath.empty())
        return {};
    std::ifstream in(_logPath);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string describeExitCode(int exitCode) {
    if (exitCode > 128)
        return "killed by signal " + std::to_string(exitCode - 128) + " (" +
               ::strsignal(exitCode - 128) + ")";
    return "exited with status " + std::to_string(exitCode);
}

// Short paths on purpose: ipc:// endpoints are limited to about 100 characters.
TempDir::TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/nubuck-test-XXXXXX";
    if (!::mkdtemp(pattern.data()))
        throw std::runtime_error("mkdtemp failed: " + std::string(std::strerror(errno)));
    _path = pattern;
}

TempDir::~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(_path, ignored);
}

std::string requiredEnv(const char* name) {
    const char* value = std::getenv(name);
    if (!value || !*value)
        throw std::runtime_error(std::string(name) + " is not set; run the tests through ctest");
    return value;
}

ChildProcess startViewer(const TempDir& dir, const std::string& endpoint, bool withOperators,
                         const std::vector<std::string>& extraArguments) {
    std::vector<std::string> args{"--headless", "--listen", endpoint};
    if (!withOperators)
        args.emplace_back("--no-operators");
    args.insert(args.end(), extraArguments.begin(), extraArguments.end());
    // One log per viewer, named after the endpoint's last part ("viewer" by default).
    const std::string name = endpoint.substr(endpoint.find_last_of('/') + 1);
    return ChildProcess(requiredEnv("NUBUCK_VIEWER_BINARY"), args,
                        dir.path() + "/" + (name.empty() ? "viewer" : name) + ".log");
}

std::optional<std::uint64_t> residentBytes(pid_t pid) {
    std::ifstream in("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("VmRSS:", 0) == 0)
            return std::strtoull(line.c_str() + 6, nullptr, 10) * 1024ull;
    }
    return std::nullopt;
}

std::string selfExecutable() {
    std::error_code ec;
    return std::filesystem::read_symlink("/proc/self/exe", ec).string();
}

}  // namespace nb::testsupport
