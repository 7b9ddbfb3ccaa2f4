#pragma once
// The viewer's log: client LogMessages, rejected messages, connection changes. Bounded
// (the oldest entries are dropped), with an increasing sequence number per entry so a
// log widget can append only what is new.

#include <chrono>
#include <cstdint>
#include <deque>
#include <string>

#include "viewer/world/world_types.h"

namespace nb::viewer {

// Numbered from 0 like libnbclient's nb::LogLevel (tests/viewer/enum_numbering_test.cpp).
enum class LogLevel : std::uint8_t { Debug, Info, Warning, Error };

const char* logLevelName(LogLevel level);

struct LogEntry {
    std::uint64_t sequence = 0;  // 1, 2, 3, ... per viewer run
    std::chrono::system_clock::time_point time;
    LogLevel level = LogLevel::Info;
    SessionId session;   // 0 = the viewer itself
    std::string source;  // client name, or "viewer"
    std::string text;    // verbatim
};

class LogModel {
public:
    explicit LogModel(std::size_t capacity = 10000) : _capacity(capacity) {}

    const LogEntry& append(LogLevel level, SessionId session, std::string source, std::string text);

    const std::deque<LogEntry>& entries() const { return _entries; }
    std::uint64_t lastSequence() const { return _lastSequence; }
    // Entries after `sequence` (those still retained), oldest first.
    std::deque<LogEntry>::const_iterator after(std::uint64_t sequence) const;

private:
    std::size_t _capacity;
    std::deque<LogEntry> _entries;
    std::uint64_t _lastSequence = 0;
};

}  // namespace nb::viewer
