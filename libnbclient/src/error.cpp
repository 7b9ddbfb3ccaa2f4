// nb::Error and nb::Exception.
#include "nb/error.h"

#include <utility>

namespace nb {

const char* toString(ErrorCode code) {
    switch (code) {
        case ErrorCode::InvalidArgument:
            return "invalid argument";
        case ErrorCode::UnknownId:
            return "unknown id";
        case ErrorCode::DuplicateId:
            return "duplicate id";
        case ErrorCode::NotFinite:
            return "not finite";
        case ErrorCode::FrameTooLarge:
            return "frame too large";
        case ErrorCode::NotConnected:
            return "not connected";
        case ErrorCode::Timeout:
            return "timeout";
        case ErrorCode::Refused:
            return "refused";
        case ErrorCode::ViewerError:
            return "viewer error";
        case ErrorCode::SpawnFailed:
            return "spawn failed";
        case ErrorCode::Protocol:
            return "protocol error";
        case ErrorCode::Closed:
            return "closed";
        case ErrorCode::Internal:
            return "internal error";
    }
    return "unknown error";
}

std::string Error::describe() const {
    std::string text = toString(code);
    text += ": ";
    text += message;
    if (!field.empty())
        text += " (at " + field + ")";
    if (offendingSeq != 0)
        text += " [frame " + std::to_string(offendingSeq) + "]";
    return text;
}

Exception::Exception(Error error)
    : std::runtime_error(error.describe()), _error(std::move(error)) {}

void throwError(const Error& error) {
    throw Exception(error);
}

}  // namespace nb
