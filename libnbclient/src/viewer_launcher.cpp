// Endpoint and viewer-binary resolution, and the detached viewer spawn.
#include "viewer_launcher.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <utility>

#include <zmq.h>

#include "nb/connect_options.h"

namespace nb {

std::string resolveEndpoint(const ConnectOptions& options) {
    if (!options.endpoint.empty())
        return options.endpoint;
    if (const char* env = std::getenv("NUBUCK_VIEWER"); env && *env)
        return env;
    return kDefaultEndpoint;
}

std::string resolveAccessToken(const ConnectOptions& options) {
    if (!options.accessToken.empty())
        return options.accessToken;
    const char* env = std::getenv("NUBUCK_TOKEN");
    return env ? env : "";
}

namespace {

// The key given (the option, else NUBUCK_VIEWER_KEY) and where it came from.
std::pair<std::string, const char*> givenViewerKey(const ConnectOptions& options) {
    if (!options.viewerKey.empty())
        return {options.viewerKey, "ConnectOptions::viewerKey"};
    const char* env = std::getenv("NUBUCK_VIEWER_KEY");
    return {env ? env : "", "NUBUCK_VIEWER_KEY"};
}

}  // namespace

std::optional<Error> detail::viewerKeyProblem(const ConnectOptions& options) {
    const auto [key, from] = givenViewerKey(options);
    if (key.empty() || !resolveViewerKey(options).empty())
        return std::nullopt;
    return Error{ErrorCode::InvalidArgument,
                 std::string(from) + " is not a viewer key: it wants the 64 hex digits (or 40 " +
                     "Z85 characters) the viewer logs as NUBUCK_VIEWER_KEY=..., got " +
                     std::to_string(key.size()) + " characters",
                 "viewerKey", 0};
}

std::string resolveViewerKey(const ConnectOptions& options) {
    const std::string key = givenViewerKey(options).first;
    unsigned char bytes[32];
    if (key.size() == 64 && key.find_first_not_of("0123456789abcdefABCDEF") == std::string::npos) {
        for (int i = 0; i < 32; ++i)
            bytes[i] = static_cast<unsigned char>(std::stoi(key.substr(2 * i, 2), nullptr, 16));
        char z85[41] = {};
        zmq_z85_encode(z85, bytes, 32);
        return z85;
    }
    if (key.size() == 40 && zmq_z85_decode(bytes, key.c_str()) != nullptr)
        return key;
    return "";
}

namespace {

bool isExecutableFile(const std::string& path) {
    struct stat info {};
    return ::stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode) &&
           ::access(path.c_str(), X_OK) == 0;
}

}  // namespace

Result<std::string> resolveViewerBinary(const ConnectOptions& options) {
    auto check = [](const std::string& path, const char* from) -> Result<std::string> {
        if (isExecutableFile(path))
            return path;
        return Error{ErrorCode::SpawnFailed,
                     std::string("the viewer binary \"") + path + "\" (from " + from +
                         ") is not an executable file",
                     {},
                     0};
    };
    if (!options.viewerBinary.empty())
        return check(options.viewerBinary, "ConnectOptions");
    if (const char* env = std::getenv("NUBUCK_VIEWER_BINARY"); env && *env) {
        return check(env, "NUBUCK_VIEWER_BINARY");
    }
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        if (dir.empty())
            continue;
        std::string candidate = dir + "/nubuck";
        if (isExecutableFile(candidate))
            return candidate;
    }
    return Error{ErrorCode::SpawnFailed,
                 "no viewer binary: set ConnectOptions::viewerBinary or NUBUCK_VIEWER_BINARY, "
                 "or put `nubuck` on PATH",
                 {},
                 0};
}

namespace detail {

Result<void> spawnViewer(const std::string& binary, const std::string& endpoint,
                         const std::vector<std::string>& arguments) {
    // Everything the children need is prepared before fork: after fork in a
    // multithreaded process only async-signal-safe calls are allowed.
    std::vector<std::string> args{binary, "--listen", endpoint};
    args.insert(args.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& a : args)
        argv.push_back(a.data());
    argv.push_back(nullptr);
    // The viewer's environment without NUBUCK_RECORD: the recording is this process's.
    std::vector<char*> envp;
    for (char** variable = environ; *variable != nullptr; ++variable) {
        if (std::strncmp(*variable, "NUBUCK_RECORD=", 14) != 0)
            envp.push_back(*variable);
    }
    envp.push_back(nullptr);

    int status[2];
    if (::pipe2(status, O_CLOEXEC) != 0) {
        return Error{ErrorCode::SpawnFailed, std::string("pipe: ") + std::strerror(errno), {}, 0};
    }
    pid_t child = ::fork();
    if (child < 0) {
        ::close(status[0]);
        ::close(status[1]);
        return Error{ErrorCode::SpawnFailed, std::string("fork: ") + std::strerror(errno), {}, 0};
    }
    if (child == 0) {
        ::close(status[0]);
        ::setsid();
        pid_t grandchild = ::fork();
        if (grandchild == 0) {
            int devnull = ::open("/dev/null", O_RDONLY);
            if (devnull >= 0)
                ::dup2(devnull, STDIN_FILENO);
            ::execve(binary.c_str(), argv.data(), envp.data());
            int error = errno;
            [[maybe_unused]] auto n = ::write(status[1], &error, sizeof error);
            ::_exit(127);
        }
        ::_exit(grandchild < 0 ? 1 : 0);
    }
    ::close(status[1]);
    int childStatus = 0;
    ::waitpid(child, &childStatus, 0);
    // The pipe closes on a successful exec (O_CLOEXEC) or carries the exec error.
    int execError = 0;
    ssize_t n = ::read(status[0], &execError, sizeof execError);
    ::close(status[0]);
    if (!WIFEXITED(childStatus) || WEXITSTATUS(childStatus) != 0) {
        return Error{ErrorCode::SpawnFailed, "could not fork the viewer process", {}, 0};
    }
    if (n == static_cast<ssize_t>(sizeof execError)) {
        return Error{ErrorCode::SpawnFailed,
                     "could not start " + binary + ": " + std::strerror(execError),
                     {},
                     0};
    }
    return {};
}

}  // namespace detail

}  // namespace nb
