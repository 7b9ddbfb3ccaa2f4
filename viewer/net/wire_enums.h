#pragma once
// The viewer's enums and their protocol values, converted here and nowhere else (private to
// viewer/net). The viewer numbers EntityKind, ElementKind and LogLevel from 0, as libnbclient's public
// enums do (nb/element_kind.h, nb/log_level.h; tests/viewer/enum_numbering_test.cpp checks
// that they agree); the wire numbers them from 1, after *_UNSPECIFIED = 0. ErrorCode has
// the wire's numbers (the client reports a different set of failures, nb/error.h).

#include <optional>

#include "nubuck/v1/common.pb.h"
#include "nubuck/v1/envelope.pb.h"
#include "nubuck/v1/ui.pb.h"
#include "viewer/world/log_model.h"
#include "viewer/world/world_types.h"

namespace nb::viewer::net::wire {

inline nubuck::v1::EntityKind toWire(EntityKind kind) {
    switch (kind) {
        case EntityKind::Mesh:
            return nubuck::v1::ENTITY_KIND_MESH;
        case EntityKind::Text:
            return nubuck::v1::ENTITY_KIND_TEXT;
        case EntityKind::TransformGizmo:
            return nubuck::v1::ENTITY_KIND_TRANSFORM_GIZMO;
    }
    return nubuck::v1::ENTITY_KIND_UNSPECIFIED;
}

inline nubuck::v1::ElementKind toWire(ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return nubuck::v1::ELEMENT_KIND_VERTEX;
        case ElementKind::Edge:
            return nubuck::v1::ELEMENT_KIND_EDGE;
        case ElementKind::Face:
            return nubuck::v1::ELEMENT_KIND_FACE;
    }
    return nubuck::v1::ELEMENT_KIND_UNSPECIFIED;
}

/// The kind of a wire value; nothing for ELEMENT_KIND_UNSPECIFIED and unknown values.
inline std::optional<ElementKind> elementKindFromWire(int kind) {
    switch (kind) {
        case nubuck::v1::ELEMENT_KIND_VERTEX:
            return ElementKind::Vertex;
        case nubuck::v1::ELEMENT_KIND_EDGE:
            return ElementKind::Edge;
        case nubuck::v1::ELEMENT_KIND_FACE:
            return ElementKind::Face;
        default:
            return std::nullopt;
    }
}

/// The level of a wire value; LOG_LEVEL_UNSPECIFIED reads as Info (ui.proto), unknown
/// values as nothing.
inline std::optional<LogLevel> logLevelFromWire(int level) {
    switch (level) {
        case nubuck::v1::LOG_LEVEL_UNSPECIFIED:
        case nubuck::v1::LOG_LEVEL_INFO:
            return LogLevel::Info;
        case nubuck::v1::LOG_LEVEL_DEBUG:
            return LogLevel::Debug;
        case nubuck::v1::LOG_LEVEL_WARNING:
            return LogLevel::Warning;
        case nubuck::v1::LOG_LEVEL_ERROR:
            return LogLevel::Error;
        default:
            return std::nullopt;
    }
}

// ErrorCode mirrors the wire value for value, so the conversion is a cast, checked here.
static_assert(int(ErrorCode::Malformed) == nubuck::v1::ERROR_CODE_MALFORMED);
static_assert(int(ErrorCode::NoHandshake) == nubuck::v1::ERROR_CODE_NO_HANDSHAKE);
static_assert(int(ErrorCode::Version) == nubuck::v1::ERROR_CODE_VERSION);
static_assert(int(ErrorCode::UnknownId) == nubuck::v1::ERROR_CODE_UNKNOWN_ID);
static_assert(int(ErrorCode::DuplicateId) == nubuck::v1::ERROR_CODE_DUPLICATE_ID);
static_assert(int(ErrorCode::OutOfRange) == nubuck::v1::ERROR_CODE_OUT_OF_RANGE);
static_assert(int(ErrorCode::NotFinite) == nubuck::v1::ERROR_CODE_NOT_FINITE);
static_assert(int(ErrorCode::CountMismatch) == nubuck::v1::ERROR_CODE_COUNT_MISMATCH);
static_assert(int(ErrorCode::FrameTooLarge) == nubuck::v1::ERROR_CODE_FRAME_TOO_LARGE);
static_assert(int(ErrorCode::NotAllowed) == nubuck::v1::ERROR_CODE_NOT_ALLOWED);
static_assert(int(ErrorCode::Unsupported) == nubuck::v1::ERROR_CODE_UNSUPPORTED);
static_assert(int(ErrorCode::Internal) == nubuck::v1::ERROR_CODE_INTERNAL);
static_assert(nubuck::v1::ErrorCode_MAX == nubuck::v1::ERROR_CODE_INTERNAL,
              "a new wire ErrorCode needs its viewer ErrorCode");

inline nubuck::v1::ErrorCode toWire(ErrorCode code) {
    return nubuck::v1::ErrorCode(int(code));
}

}  // namespace nb::viewer::net::wire
