#include "viewer/world/world_types.h"

#include <algorithm>
#include <cmath>

namespace nb::viewer {

namespace {
std::uint32_t channel(float v) {
    const float clamped = std::clamp(std::isfinite(v) ? v : 0.0f, 0.0f, 1.0f);
    return std::uint32_t(std::lround(clamped * 255.0f));
}
}  // namespace

Rgba Rgba::fromFloats(float r, float g, float b, float a) {
    return Rgba{(channel(r) << 24) | (channel(g) << 16) | (channel(b) << 8) | channel(a)};
}

const char* errorCodeName(ErrorCode code) {
    switch (code) {
        case ErrorCode::Malformed:
            return "malformed";
        case ErrorCode::NoHandshake:
            return "no handshake";
        case ErrorCode::Version:
            return "version";
        case ErrorCode::UnknownId:
            return "unknown id";
        case ErrorCode::DuplicateId:
            return "duplicate id";
        case ErrorCode::OutOfRange:
            return "out of range";
        case ErrorCode::NotFinite:
            return "not finite";
        case ErrorCode::CountMismatch:
            return "count mismatch";
        case ErrorCode::FrameTooLarge:
            return "frame too large";
        case ErrorCode::NotAllowed:
            return "not allowed";
        case ErrorCode::Unsupported:
            return "unsupported";
        case ErrorCode::Internal:
            return "internal";
    }
    return "unknown";
}

}  // namespace nb::viewer
