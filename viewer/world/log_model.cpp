#include "viewer/world/log_model.h"

#include <algorithm>

namespace nb::viewer {

const char* logLevelName(LogLevel level) {
    switch (level) {
        case LogLevel::Debug:
            return "debug";
        case LogLevel::Info:
            return "info";
        case LogLevel::Warning:
            return "warning";
        case LogLevel::Error:
            return "error";
    }
    return "info";
}

const LogEntry& LogModel::append(LogLevel level, SessionId session, std::string source,
                                 std::string text) {
    if (_entries.size() >= _capacity && !_entries.empty()) {
        _entries.pop_front();
    }
    LogEntry entry;
    entry.sequence = ++_lastSequence;
    entry.time = std::chrono::system_clock::now();
    entry.level = level;
    entry.session = session;
    entry.source = std::move(source);
    entry.text = std::move(text);
    _entries.push_back(std::move(entry));
    return _entries.back();
}

std::deque<LogEntry>::const_iterator LogModel::after(std::uint64_t sequence) const {
    return std::upper_bound(_entries.begin(), _entries.end(), sequence,
                            [](std::uint64_t s, const LogEntry& e) { return s < e.sequence; });
}

}  // namespace nb::viewer
