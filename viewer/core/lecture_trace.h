#pragma once
// A lecture's timing, written as it happens: one line per lecture update, its number and
// the monotonic clock (CLOCK_MONOTONIC, the same for every process on a machine) in
// nanoseconds when the presenter published it or a student applied it:
//
//   <update number> <nanoseconds>\n
//
// `nubuck --lecture-trace FILE` writes it, on a presenter or a student. Comparing the
// presenter's lines with a student's gives each update's time to that student without
// asking the student anything (the benchmark's classroom figures are taken this way).

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

namespace nb::viewer {

class LectureTrace {
public:
    // Creates (or empties) `path`; nullptr with a message naming it when it cannot.
    static std::unique_ptr<LectureTrace> open(const std::string& path, std::string* error);
    ~LectureTrace();
    LectureTrace(const LectureTrace&) = delete;
    LectureTrace& operator=(const LectureTrace&) = delete;

    // Appends one line (one write: lines of two processes never mix).
    void record(std::uint64_t sequence, std::chrono::steady_clock::time_point at);

private:
    explicit LectureTrace(int fd) : _fd(fd) {}
    int _fd;
};

}  // namespace nb::viewer
