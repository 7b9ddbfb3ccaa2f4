#include "viewer/core/lecture_trace.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace nb::viewer {

std::unique_ptr<LectureTrace> LectureTrace::open(const std::string& path, std::string* error) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0) {
        *error = "cannot write the lecture trace " + path + ": " + std::strerror(errno);
        return nullptr;
    }
    return std::unique_ptr<LectureTrace>(new LectureTrace(fd));
}

LectureTrace::~LectureTrace() {
    ::close(_fd);
}

void LectureTrace::record(std::uint64_t sequence, std::chrono::steady_clock::time_point at) {
    char line[48];
    const long long ns =
        std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch()).count();
    const int n = std::snprintf(line, sizeof line, "%llu %lld\n",
                                static_cast<unsigned long long>(sequence), ns);
    // A diagnostic: a failed write (disk full) loses the line, never the lecture.
    [[maybe_unused]] const ssize_t written = ::write(_fd, line, std::size_t(n));
}

}  // namespace nb::viewer
