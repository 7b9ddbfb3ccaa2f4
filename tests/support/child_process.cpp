#include "child_process.h"

#include <cerrno>
#include <csignal>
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

}  // namespace

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& arguments,
                           const std::string& logPath, const std::vector<std::string>& environment)
    : _logPath(logPath) {
    std::vector<std::string> argStorage{program};
    argStorage.insert(argStorage.end(), arguments.begin(), arguments.end());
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
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    const int rc = posix_spawn(&_pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        _pid = -1;
        throw std::runtime_error("cannot start " + program + ": " + std::strerror(rc));
    }
}

ChildProcess::~ChildProcess() {
    if (_pid > 0 && !_exitCode)
        stop(std::chrono::milliseconds{2000});
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : _pid(other._pid), _exitCode(other._exitCode), _logPath(std::move(other._logPath)) {
    other._pid = -1;
}

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (_pid > 0 && !_exitCode)
            stop(std::chrono::milliseconds{2000});
        _pid = other._pid;
        _exitCode = other._exitCode;
        _logPath = std::move(other._logPath);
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

void ChildProcess::kill9() {
    if (_pid > 0 && !_exitCode) {
        ::kill(_pid, SIGKILL);
        wait(std::chrono::milliseconds{10000});
    }
}

std::string ChildProcess::output() const {
    std::ifstream in(_logPath);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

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

}  // namespace nb::testsupport
