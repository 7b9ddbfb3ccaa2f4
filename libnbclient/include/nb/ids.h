/// \file
/// Typed ids: a mesh id cannot be passed where a vertex id is expected.
/// \ingroup graph
#pragma once

#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>

namespace nb {

/// \addtogroup graph
/// @{

/// A 32-bit id tagged with what it names. Default-constructed ids are invalid.
/// Entity ids (meshes, texts, operators, ...) are chosen by the session and start at 1;
/// element ids (vertices, edges, faces) are chosen by `nb::Graph` and start at 0.
/// Ids are plain values: copy them freely, from any thread.
template <class Tag>
class Id {
public:
    /// The value of an invalid (default-constructed) id.
    static constexpr std::uint32_t kInvalid = std::numeric_limits<std::uint32_t>::max();

    /// An invalid id.
    constexpr Id() = default;
    /// The id with this value (as the wire and the viewer's outliner show it).
    constexpr explicit Id(std::uint32_t value) : _value(value) {}

    /// The raw value; `kInvalid` for an invalid id.
    constexpr std::uint32_t value() const { return _value; }
    /// False for a default-constructed id.
    constexpr bool isValid() const { return _value != kInvalid; }

    /// Ids of one kind compare by value (so they can key ordered containers).
    friend constexpr auto operator<=>(Id, Id) = default;

private:
    std::uint32_t _value = kInvalid;
};

/// Tag of ids naming a mesh entity.
struct MeshTag {};
/// Tag of ids naming a text label entity.
struct TextTag {};
/// Tag of ids naming an operator.
struct OperatorTag {};
/// Tag of ids naming a widget of a panel.
struct WidgetTag {};
/// Tag of ids naming a vertex of an nb::Graph.
struct VertexTag {};
/// Tag of ids naming an edge of an nb::Graph.
struct EdgeTag {};
/// Tag of ids naming a face of an nb::Graph.
struct FaceTag {};
/// Tag of ids naming an animation.
struct AnimationTag {};
/// Tag of ids naming an animation barrier.
struct BarrierTag {};
/// Tag of ids naming a step checkpoint.
struct CheckpointTag {};
/// Tag of ids naming an event handler of a session.
struct HandlerTag {};

/// Names a mesh entity.
using MeshId = Id<MeshTag>;
/// Names a text label entity.
using TextId = Id<TextTag>;
/// Names an operator.
using OperatorId = Id<OperatorTag>;
/// Names a widget of a panel.
using WidgetId = Id<WidgetTag>;
/// Names a vertex of an nb::Graph.
using VertexId = Id<VertexTag>;
/// Names an edge of an nb::Graph.
using EdgeId = Id<EdgeTag>;
/// Names a face of an nb::Graph.
using FaceId = Id<FaceTag>;
/// Names an animation.
using AnimationId = Id<AnimationTag>;
/// Names an animation barrier.
using BarrierId = Id<BarrierTag>;
/// Names a step checkpoint.
using CheckpointId = Id<CheckpointTag>;
/// Names an event handler of a session.
using HandlerId = Id<HandlerTag>;

/// A client instance as the viewer knows it (random, non-zero). 0 means "this session".
using ClientInstance = std::uint64_t;

/// @}

}  // namespace nb

/// Ids hash by value, so they can key unordered containers.
template <class Tag>
struct std::hash<nb::Id<Tag>> {
    /// The hash of the id's value.
    std::size_t operator()(nb::Id<Tag> id) const noexcept {
        return std::hash<std::uint32_t>{}(id.value());
    }
};
