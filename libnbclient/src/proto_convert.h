// Conversions of shared value types and enums between nb and protobuf, used by the encoders
// and decoders only; each enum is converted here and nowhere else. nb's enums count from 0,
// the wire's from 1 after *_UNSPECIFIED = 0 (the viewer's match nb's; see
// tests/viewer/enum_numbering_test.cpp).
#pragma once

#include "nb/camera.h"
#include "nb/color.h"
#include "nb/element_kind.h"
#include "nb/error.h"
#include "nb/log_level.h"
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"
#include "nb/vec3.h"
#include "nubuck/v1/envelope.pb.h"
#include "nubuck/v1/ui.pb.h"

#include <optional>

namespace nb::detail {

void toProto(const Vec3& v, nubuck::v1::Vec3* out);
Vec3 fromProto(const nubuck::v1::Vec3& v);
void toProto(const Color& c, nubuck::v1::Color* out);
Color fromProto(const nubuck::v1::Color& c);
void toProto(const MeshProperties& p, nubuck::v1::MeshProperties* out);
MeshProperties fromProto(const nubuck::v1::MeshProperties& p);
void toProto(const TextProperties& p, nubuck::v1::TextProperties* out);
TextProperties fromProto(const nubuck::v1::TextProperties& p);
void toProto(const Camera& c, nubuck::v1::Camera* out);
Camera fromProto(const nubuck::v1::Camera& c);

inline nubuck::v1::ElementKind toProto(ElementKind kind) {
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

/// Nothing for ELEMENT_KIND_UNSPECIFIED and unknown values.
inline std::optional<ElementKind> fromProto(nubuck::v1::ElementKind kind) {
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

inline nubuck::v1::LogLevel toProto(LogLevel level) {
    switch (level) {
        case LogLevel::Debug:
            return nubuck::v1::LOG_LEVEL_DEBUG;
        case LogLevel::Info:
            return nubuck::v1::LOG_LEVEL_INFO;
        case LogLevel::Warning:
            return nubuck::v1::LOG_LEVEL_WARNING;
        case LogLevel::Error:
            return nubuck::v1::LOG_LEVEL_ERROR;
    }
    return nubuck::v1::LOG_LEVEL_UNSPECIFIED;
}

/// The client's failure for a viewer's rejection: the wire names more reasons than a
/// client can act on, so the rest are ViewerError.
inline ErrorCode fromProto(nubuck::v1::ErrorCode code) {
    switch (code) {
        case nubuck::v1::ERROR_CODE_UNKNOWN_ID:
            return ErrorCode::UnknownId;
        case nubuck::v1::ERROR_CODE_DUPLICATE_ID:
            return ErrorCode::DuplicateId;
        case nubuck::v1::ERROR_CODE_NOT_FINITE:
            return ErrorCode::NotFinite;
        case nubuck::v1::ERROR_CODE_FRAME_TOO_LARGE:
            return ErrorCode::FrameTooLarge;
        case nubuck::v1::ERROR_CODE_VERSION:
            return ErrorCode::Refused;
        default:
            return ErrorCode::ViewerError;
    }
}

}  // namespace nb::detail
