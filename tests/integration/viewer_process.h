#pragma once
// Runs the nubuck executable as a child process for a test.

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace nb::test {

// NUBUCK_VIEWER_BINARY, or else bin/nubuck next to this test executable (every
// executable of the build lands in one folder).
inline std::string viewerBinary() {
    if (const char* path = std::getenv("NUBUCK_VIEWER_BINARY"); path && *path) {
        return path;
    }
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("nubuck") : (self.parent_path() / "nubuck").string();
}

class ViewerProcess {
public:
    // Starts `nubuck <args>` with stderr (and stdout) going to `logFile`.
    ViewerProcess(const std::vector<std::string>& args, std::filesystem::path logFile)
        : _log(std::move(logFile)) {
        const std::string binary = viewerBinary();
        _pid = ::fork();
        if (_pid == 0) {
            const int fd = ::open(_log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            if (fd >= 0) {
                ::dup2(fd, 1);
                ::dup2(fd, 2);
            }
            std::vector<char*> argv;
            argv.push_back(const_cast<char*>(binary.c_str()));
            for (const std::string& a : args)
                argv.push_back(const_cast<char*>(a.c_str()));
            argv.push_back(nullptr);
            ::execv(binary.c_str(), argv.data());
            const std::string why = "cannot run " + binary + ": " + std::strerror(errno) + "\n";
            [[maybe_unused]] auto n = ::write(2, why.data(), why.size());
            ::_exit(127);
        }
    }
    ~ViewerProcess() {
        if (_pid > 0 && !_exit) {
            ::kill(_pid, SIGKILL);
            int status;
            ::waitpid(_pid, &status, 0);
        }
    }
    ViewerProcess(const ViewerProcess&) = delete;
    ViewerProcess& operator=(const ViewerProcess&) = delete;

    pid_t pid() const { return _pid; }
    void signal(int sig) { ::kill(_pid, sig); }

    // The exit code, or nothing if it is still running after `timeout` (or died of a signal:
    // then 128 + signal).
    std::optional<int> waitExit(std::chrono::milliseconds timeout) {
        if (_exit)
            return _exit;
        const auto deadline = std::chrono::steady_clock::now() + timeout;
        do {
            int status = 0;
            if (::waitpid(_pid, &status, WNOHANG) == _pid) {
                _exit = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
                return _exit;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        } while (std::chrono::steady_clock::now() < deadline);
        return std::nullopt;
    }

    std::string log() const {
        std::ifstream in(_log);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

private:
    std::filesystem::path _log;
    pid_t _pid = -1;
    std::optional<int> _exit;
};

// Waits until an ipc:// socket file exists (the viewer has bound).
inline bool waitForFile(const std::filesystem::path& path, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!std::filesystem::exists(path)) {
        if (std::chrono::steady_clock::now() > deadline)
            return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return true;
}

}  // namespace nb::test
