// Conversions of shared value types between nb and protobuf, used by the encoders and
// decoders only.
#pragma once

#include "nb/camera.h"
#include "nb/color.h"
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"
#include "nb/vec3.h"
#include "nubuck/v1/envelope.pb.h"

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

}  // namespace nb::detail
