// nb::LogStream: stream-style logging, sent as one message when the stream ends.
#pragma once

#include <sstream>
#include <string>

#include "nb/log_level.h"

namespace nb {

class Session;

/// Collects `<<` output and sends it as one log message when destroyed:
///
///     session.logStream() << "hull has " << n << " faces (100%)";
///
/// The text is sent verbatim (a `%` is just a character). Expects the session to
/// outlive the stream; use it on the session's thread.
class LogStream {
public:
    LogStream(Session& session, LogLevel level);
    LogStream(LogStream&& other) noexcept;
    LogStream(const LogStream&) = delete;
    LogStream& operator=(const LogStream&) = delete;
    LogStream& operator=(LogStream&&) = delete;
    ~LogStream();

    template <class T>
    LogStream& operator<<(const T& value) {
        _stream << value;
        return *this;
    }

private:
    Session* _session;
    LogLevel _level;
    std::ostringstream _stream;
};

}  // namespace nb
