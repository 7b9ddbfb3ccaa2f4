/// \file
/// The error value of every `try...` call and of the error handler.
/// \ingroup session
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace nb {

/// \addtogroup session
/// @{

/// What kind of failure an nb::Error reports.
enum class ErrorCode {
    InvalidArgument,  ///< a bad argument (e.g. NaN position, empty face)
    UnknownId,        ///< an id that does not exist (mesh, vertex, operator, ...)
    DuplicateId,      ///< an id that already exists
    NotFinite,        ///< NaN or infinity where a finite number is required
    FrameTooLarge,    ///< a message over the frame limit; nothing was sent
    NotConnected,     ///< no viewer answers (yet); state is kept and sent on connect
    Timeout,          ///< a connect or request timeout passed
    Refused,          ///< the viewer refused the handshake (e.g. protocol version)
    ViewerError,      ///< the viewer rejected a message (see `Error::offendingSeq`)
    SpawnFailed,      ///< the viewer binary could not be started
    Protocol,         ///< the peer sent something this client cannot decode
    Closed,           ///< the session is closed
    Internal,         ///< a bug or a system failure (socket error)
};

/// Returns a stable English name of the code, e.g. "unknown id".
const char* toString(ErrorCode code);

/// What went wrong, in words a user can act on. `field` names the offending field when
/// known (e.g. "graph_diff.added_faces.vertex_ids[7]"); `offendingSeq` is set for errors
/// the viewer reports about one of this session's frames.
struct Error {
    /// The kind of failure.
    ErrorCode code = ErrorCode::Internal;
    /// What went wrong, in words a user can act on.
    std::string message{};
    /// The offending field, when known; may be empty.
    std::string field{};
    /// The sequence number of this session's frame the viewer rejected; 0 otherwise.
    std::uint64_t offendingSeq = 0;

    /// "unknown id: vertex 12 does not exist" style text.
    std::string describe() const;
};

/// Thrown by the plain (non-`try`) calls of value types (e.g. `nb::Graph::addFace` naming
/// a missing vertex), by `nb::Result::value()` on an error, and by a session's plain calls
/// when its error handler is `nb::throwError` (see nb::Session, "Errors").
class Exception : public std::runtime_error {
public:
    /// Carries `error`; what() is its describe() text.
    explicit Exception(Error error);
    /// The error thrown.
    const Error& error() const { return _error; }

private:
    Error _error;
};

/// The error handler that throws: `options.errorHandler = nb::throwError;` makes a
/// session's plain calls throw `nb::Exception` like nb::Graph's. Throws `Exception(error)`.
[[noreturn]] void throwError(const Error& error);

/// @}

}  // namespace nb
