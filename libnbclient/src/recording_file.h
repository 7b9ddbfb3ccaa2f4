// The recording file (nb/recording.h): a text header, then one record per sent message.
//
//   "NUBUCK-RECORDING 1\n" <client name> "\n"
//   per message: u64 microseconds since the session started (little endian),
//                u32 length, the message body (a serialized Envelope without session
//                and sequence number, which the replaying session stamps anew)
#pragma once

#include <chrono>
#include <cstdint>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "nb/error.h"
#include "nb/result.h"

namespace nb::detail {

class RecordingWriter {
public:
    /// Creates (truncates) `path`; an error names it.
    static Result<std::unique_ptr<RecordingWriter>> create(const std::string& path,
                                                           const std::string& clientName);
    /// Appends one message, stamped with the time since create(). Thread-safe.
    void write(std::string_view body);

private:
    std::ofstream _file;
    std::mutex _mutex;
    std::chrono::steady_clock::time_point _start;
};

struct RecordedMessage {
    std::chrono::microseconds at{0};
    std::string body;
};

class RecordingReader {
public:
    static Result<RecordingReader> open(const std::string& path);
    const std::string& clientName() const { return _clientName; }
    /// The next message; nullopt at the end; an error for a cut or corrupt record.
    Result<std::optional<RecordedMessage>> next();

private:
    std::string _path;
    std::ifstream _file;
    std::string _clientName;
    std::size_t _index = 0;
    std::int64_t _lastAt = 0;
};

}  // namespace nb::detail
