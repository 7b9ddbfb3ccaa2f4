#pragma once
// The world's protobuf conversions that the client codec (frame_decoder.cpp,
// frame_encoder.cpp) and the lecture codec (lecture_codec.cpp) share. Private to
// viewer/net: the only viewer folder that sees protobuf types.

#include <vector>

#include "nubuck/v1/envelope.pb.h"
#include "viewer/world/graph_diff.h"
#include "viewer/world/world.h"
#include "viewer/world/world_commands.h"

namespace nb::viewer::net {

namespace wire_in {
// Decoding; errors name the field relative to the message.
CommandResult decodeMeshProperties(const nubuck::v1::MeshProperties& p, MeshPropertiesUpdate& out);
void decodeTextProperties(const nubuck::v1::TextProperties& p, TextPropertiesUpdate& out);
// `out` views into `d`, valid while `d` lives unchanged.
CommandResult decodeGraphDiff(const nubuck::v1::GraphDiff& d, GraphDiffView& out);
// Validates and applies a world body of `env` (create_mesh ... graph_diff) to `world`,
// entities owned by `sender` where the body names no owner; errors carry the body's name.
CommandResult dispatchWorldBody(const nubuck::v1::Envelope& env, ClientInstance sender,
                                WorldCommands& world, GraphDiffView& scratch);
}  // namespace wire_in

namespace wire_out {
void setVec3(nubuck::v1::Vec3* out, const glm::dvec3& v);
void setColor(nubuck::v1::Color* out, const glm::vec4& c);
void encodeMeshProperties(const MeshProperties& p, nubuck::v1::MeshProperties* out);
void encodeTextProperties(const TextProperties& p, nubuck::v1::TextProperties* out);
// `entities` empty = every entity.
void encodeSnapshot(const World& world, const std::vector<EntityKey>& entities,
                    nubuck::v1::Snapshot* out);
}  // namespace wire_out

}  // namespace nb::viewer::net
