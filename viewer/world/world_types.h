#pragma once
// Value types shared by the viewer's world, its models and the layers above: typed ids,
// colours, error codes. Plain C++ (no protobuf, no Qt, no GL).

#include <compare>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>

namespace nb::viewer {

// A client process, identified by the random 64-bit number it chose (Hello.client_instance).
// Survives reconnects, so entities stay keyed by it.
struct ClientInstance {
    std::uint64_t value = 0;
    friend auto operator<=>(const ClientInstance&, const ClientInstance&) = default;
};

// One connection of a client, numbered by the viewer (Welcome.session). 0 = none.
struct SessionId {
    std::uint32_t value = 0;
    friend auto operator<=>(const SessionId&, const SessionId&) = default;
    explicit operator bool() const { return value != 0; }
};

// Numbered from 0 like libnbclient's nb::EntityKind and nb::ElementKind
// (tests/viewer/enum_numbering_test.cpp); viewer/net/wire_enums.h converts them to the wire.
enum class EntityKind : std::uint8_t { Mesh, Text, TransformGizmo };
enum class ElementKind : std::uint8_t { Vertex, Edge, Face };

// A mesh in the world: the creating client's instance plus the client-chosen id.
struct MeshKey {
    ClientInstance owner;
    std::uint32_t id = 0;
    friend auto operator<=>(const MeshKey&, const MeshKey&) = default;
};

struct TextKey {
    ClientInstance owner;
    std::uint32_t id = 0;
    friend auto operator<=>(const TextKey&, const TextKey&) = default;
};

struct EntityKey {
    EntityKind kind = EntityKind::Mesh;
    ClientInstance owner;
    std::uint32_t id = 0;
    friend auto operator<=>(const EntityKey&, const EntityKey&) = default;
    static EntityKey mesh(MeshKey key) { return {EntityKind::Mesh, key.owner, key.id}; }
    static EntityKey text(TextKey key) { return {EntityKind::Text, key.owner, key.id}; }
};

// Client-chosen element ids (unique per kind within one mesh).
struct VertexId {
    std::uint32_t value = 0;
    friend auto operator<=>(const VertexId&, const VertexId&) = default;
};
struct EdgeId {
    std::uint32_t value = 0;
    friend auto operator<=>(const EdgeId&, const EdgeId&) = default;
};
struct FaceId {
    std::uint32_t value = 0;
    friend auto operator<=>(const FaceId&, const FaceId&) = default;
};

// A dense storage slot of a mesh element (index into the flat arrays). Slots of removed
// elements are reused; ids map to slots through the mesh's indices.
using Slot = std::uint32_t;
inline constexpr Slot kNoSlot = 0xFFFFFFFFu;

// A colour packed as 0xRRGGBBAA (the wire's attribute format).
struct Rgba {
    std::uint32_t packed = 0xFFFFFFFFu;
    friend auto operator<=>(const Rgba&, const Rgba&) = default;
    static Rgba fromFloats(float r, float g, float b, float a);
    float r() const { return float((packed >> 24) & 0xFF) / 255.0f; }
    float g() const { return float((packed >> 16) & 0xFF) / 255.0f; }
    float b() const { return float((packed >> 8) & 0xFF) / 255.0f; }
    float a() const { return float(packed & 0xFF) / 255.0f; }
};

// Why a command was rejected; mirrors protocol v1's ErrorCode values (0 is the wire's
// ERROR_CODE_UNSPECIFIED; viewer/net/wire_enums.h checks the values).
enum class ErrorCode : std::uint8_t {
    Malformed = 1,
    NoHandshake = 2,
    Version = 3,
    UnknownId = 4,
    DuplicateId = 5,
    OutOfRange = 6,
    NotFinite = 7,
    CountMismatch = 8,
    FrameTooLarge = 9,
    NotAllowed = 10,
    Unsupported = 11,
    Internal = 12,
};

const char* errorCodeName(ErrorCode code);

// A rejected command: the code, the path of the offending field relative to the message
// body (e.g. "added_faces.vertex_ids[7]"; the net layer prefixes the body's name), and a
// sentence for humans.
struct CommandError {
    ErrorCode code = ErrorCode::Internal;
    std::string field;
    std::string message;
};

// Result of a command: empty = applied, otherwise the error and the world is unchanged.
using CommandResult = std::optional<CommandError>;

}  // namespace nb::viewer

template <>
struct std::hash<nb::viewer::MeshKey> {
    std::size_t operator()(const nb::viewer::MeshKey& key) const noexcept {
        return std::hash<std::uint64_t>()(key.owner.value * 0x9E3779B97F4A7C15ull ^ key.id);
    }
};
template <>
struct std::hash<nb::viewer::TextKey> {
    std::size_t operator()(const nb::viewer::TextKey& key) const noexcept {
        return std::hash<std::uint64_t>()(key.owner.value * 0x9E3779B97F4A7C15ull ^ key.id);
    }
};
template <>
struct std::hash<nb::viewer::ClientInstance> {
    std::size_t operator()(const nb::viewer::ClientInstance& c) const noexcept {
        return std::hash<std::uint64_t>()(c.value);
    }
};
template <>
struct std::hash<nb::viewer::SessionId> {
    std::size_t operator()(const nb::viewer::SessionId& s) const noexcept {
        return std::hash<std::uint32_t>()(s.value);
    }
};
