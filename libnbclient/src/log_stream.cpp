// nb::LogStream.
#include "nb/log_stream.h"

#include "nb/session.h"

namespace nb {

LogStream::LogStream(Session& session, LogLevel level) : _session(&session), _level(level) {}

LogStream::LogStream(LogStream&& other) noexcept
    : _session(other._session), _level(other._level), _stream(std::move(other._stream)) {
    other._session = nullptr;
}

LogStream::~LogStream() {
    if (_session)
        _session->log(_stream.str(), _level);
}

}  // namespace nb
