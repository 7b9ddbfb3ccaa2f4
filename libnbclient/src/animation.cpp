// nb::Animation builder.
#include "nb/animation.h"

#include <string>
#include <utility>

#include "nb/error.h"

namespace nb {

namespace {

template <class IdT>
std::vector<std::uint32_t> rawIds(std::span<const IdT> ids) {
    std::vector<std::uint32_t> out;
    out.reserve(ids.size());
    for (IdT id : ids)
        out.push_back(id.value());
    return out;
}

void requireSameSize(std::size_t ids, std::size_t targets, const char* what) {
    if (ids != targets) {
        throw Exception(Error{ErrorCode::InvalidArgument,
                              std::string(what) + ": " + std::to_string(ids) + " ids but " +
                                  std::to_string(targets) + " targets",
                              {},
                              0});
    }
}

template <class IdT>
AnimationTrack colorTrack(MeshId mesh, ElementKind kind, std::span<const IdT> ids,
                          std::span<const Color> targets) {
    requireSameSize(ids.size(), targets.size(), "blendColors");
    AnimationTrack t{mesh, 0, kind, rawIds(ids), AnimatedProperty::Color, {}};
    t.targets.reserve(targets.size() * 4);
    for (const Color& c : targets)
        t.targets.insert(t.targets.end(), {c.r, c.g, c.b, c.a});
    return t;
}

template <class IdT>
AnimationTrack sizeTrack(MeshId mesh, ElementKind kind, std::span<const IdT> ids,
                         std::span<const float> targets) {
    requireSameSize(ids.size(), targets.size(), "blendSizes");
    AnimationTrack t{mesh, 0, kind, rawIds(ids), AnimatedProperty::Size, {}};
    t.targets.assign(targets.begin(), targets.end());
    return t;
}

}  // namespace

Animation& Animation::moveVertices(MeshId mesh, std::span<const VertexId> vertices,
                                   std::span<const Vec3> targets) {
    requireSameSize(vertices.size(), targets.size(), "moveVertices");
    AnimationTrack t{mesh, 0, ElementKind::Vertex, rawIds(vertices), AnimatedProperty::Position,
                     {}};
    t.targets.reserve(targets.size() * 3);
    for (const Vec3& p : targets)
        t.targets.insert(t.targets.end(), {p.x, p.y, p.z});
    return addTrack(std::move(t));
}

Animation& Animation::blendColors(MeshId mesh, std::span<const VertexId> vertices,
                                  std::span<const Color> targets) {
    return addTrack(colorTrack(mesh, ElementKind::Vertex, vertices, targets));
}
Animation& Animation::blendColors(MeshId mesh, std::span<const EdgeId> edges,
                                  std::span<const Color> targets) {
    return addTrack(colorTrack(mesh, ElementKind::Edge, edges, targets));
}
Animation& Animation::blendColors(MeshId mesh, std::span<const FaceId> faces,
                                  std::span<const Color> targets) {
    return addTrack(colorTrack(mesh, ElementKind::Face, faces, targets));
}
Animation& Animation::blendSizes(MeshId mesh, std::span<const VertexId> vertices,
                                 std::span<const float> targets) {
    return addTrack(sizeTrack(mesh, ElementKind::Vertex, vertices, targets));
}
Animation& Animation::blendSizes(MeshId mesh, std::span<const EdgeId> edges,
                                 std::span<const float> targets) {
    return addTrack(sizeTrack(mesh, ElementKind::Edge, edges, targets));
}

Animation& Animation::addTrack(AnimationTrack track) {
    _tracks.push_back(std::move(track));
    return *this;
}

Animation& Animation::fixedTime(double durationSecs) {
    _timing = Timing::FixedTime;
    _durationSecs = durationSecs;
    return *this;
}
Animation& Animation::velocity(double unitsPerSec) {
    _timing = Timing::Velocity;
    _velocity = unitsPerSec;
    return *this;
}
Animation& Animation::acceleration(double unitsPerSecSquared) {
    _timing = Timing::Acceleration;
    _acceleration = unitsPerSecSquared;
    return *this;
}
Animation& Animation::playFor(double secs) {
    _playMode = PlayMode::For;
    _playForSecs = secs;
    return *this;
}
Animation& Animation::untilEvent() {
    _playMode = PlayMode::UntilEvent;
    return *this;
}

}  // namespace nb
