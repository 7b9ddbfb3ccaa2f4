/// \file
/// nb::LogStream: stream-style logging, sent as one message when the stream ends.
/// \ingroup session
#pragma once

#include <sstream>
#include <string>

#include "nb/log_level.h"

namespace nb {

/// \addtogroup session
/// @{

class Session;

/// Collects `<<` output and sends it as one log message when destroyed:
///
///     session.logStream() << "hull has " << n << " faces (100%)";
///
/// The text is sent verbatim (a `%` is just a character). Expects the session to
/// outlive the stream; use it on the session's thread.
class LogStream {
public:
    /// A stream that logs to `session` at `level`; Session::logStream makes one.
    LogStream(Session& session, LogLevel level);
    /// Takes over `other`'s text; `other` then sends nothing.
    LogStream(LogStream&& other) noexcept;
    LogStream(const LogStream&) = delete;
    LogStream& operator=(const LogStream&) = delete;
    LogStream& operator=(LogStream&&) = delete;
    /// Sends the collected text as one log message.
    ~LogStream();

    /// Appends `value` as `std::ostream` prints it.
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

/// @}

}  // namespace nb
