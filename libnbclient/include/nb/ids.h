// Typed ids: a mesh id cannot be passed where a vertex id is expected.
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>

namespace nb {

/// A 32-bit id tagged with what it names. Default-constructed ids are invalid.
/// Entity ids (meshes, texts, operators, ...) are chosen by the session and start at 1;
/// element ids (vertices, edges, faces) are chosen by `nb::Graph` and start at 0.
/// Ids are plain values: copy them freely, from any thread.
template <class Tag>
class Id {
public:
    static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();

    constexpr Id() = default;
    constexpr explicit Id(std::uint32_t value) : _value(value) {}

    constexpr std::uint32_t value() const { return _value; }
    constexpr bool isValid() const { return _value != kInvalid; }

    friend constexpr auto operator<=>(Id, Id) = default;

private:
    std::uint32_t _value = kInvalid;
};

struct MeshTag {};
struct TextTag {};
struct OperatorTag {};
struct WidgetTag {};
struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};
struct AnimationTag {};
struct BarrierTag {};
struct CheckpointTag {};
struct HandlerTag {};

using MeshId = Id<MeshTag>;
using TextId = Id<TextTag>;
using OperatorId = Id<OperatorTag>;
using WidgetId = Id<WidgetTag>;
using VertexId = Id<VertexTag>;
using EdgeId = Id<EdgeTag>;
using FaceId = Id<FaceTag>;
using AnimationId = Id<AnimationTag>;
using BarrierId = Id<BarrierTag>;
using CheckpointId = Id<CheckpointTag>;
using HandlerId = Id<HandlerTag>;

/// A client instance as the viewer knows it (random, non-zero). 0 means "this session".
using ClientInstance = std::uint64_t;

}  // namespace nb

template <class Tag>
struct std::hash<nb::Id<Tag>> {
    std::size_t operator()(nb::Id<Tag> id) const noexcept {
        return std::hash<std::uint32_t>{}(id.value());
    }
};
