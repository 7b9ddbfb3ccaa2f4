// nb::Animation: blends element attributes to target values over time.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nb/color.h"
#include "nb/element_kind.h"
#include "nb/ids.h"
#include "nb/vec3.h"

namespace nb {

enum class AnimatedProperty : std::uint8_t { Position, Color, Size };
enum class Timing : std::uint8_t { FixedTime, Velocity, Acceleration };
enum class PlayMode : std::uint8_t { UntilDone, For, UntilEvent };

/// One property of some elements of one mesh, with a target per element (3 numbers per
/// position, 4 per colour, 1 per size).
struct AnimationTrack {
    MeshId mesh;
    ClientInstance owner = 0;
    ElementKind kind = ElementKind::Vertex;
    std::vector<std::uint32_t> ids;
    AnimatedProperty property = AnimatedProperty::Position;
    std::vector<double> targets;
};

/// An animation: tracks plus timing. When it ends, the targets become the graph's values
/// in the viewer; the session applies them to what it re-sends after a reconnect, and you
/// should set the same values in your `nb::Graph` so later updates agree.
///
///     session.animate(nb::Animation().moveVertices(mesh, ids, targets).fixedTime(0.5));
///
/// A value type; not synchronized.
class Animation {
public:
    Animation& moveVertices(MeshId mesh, std::span<const VertexId> vertices,
                            std::span<const Vec3> targets);
    Animation& blendColors(MeshId mesh, std::span<const VertexId> vertices,
                           std::span<const Color> targets);
    Animation& blendColors(MeshId mesh, std::span<const EdgeId> edges,
                           std::span<const Color> targets);
    Animation& blendColors(MeshId mesh, std::span<const FaceId> faces,
                           std::span<const Color> targets);
    Animation& blendSizes(MeshId mesh, std::span<const VertexId> vertices,
                          std::span<const float> targets);
    Animation& blendSizes(MeshId mesh, std::span<const EdgeId> edges,
                          std::span<const float> targets);
    Animation& addTrack(AnimationTrack track);

    /// Every element arrives after `durationSecs` (the default, 1 s).
    Animation& fixedTime(double durationSecs);
    /// Every element moves at `unitsPerSec`.
    Animation& velocity(double unitsPerSec);
    /// Elements start at rest and accelerate at `unitsPerSecSquared`.
    Animation& acceleration(double unitsPerSecSquared);
    /// Stops after `secs` even if not done.
    Animation& playFor(double secs);
    /// Loops until `Session::stopAnimation`.
    Animation& untilEvent();

    const std::vector<AnimationTrack>& tracks() const { return _tracks; }
    Timing timing() const { return _timing; }
    double durationSecs() const { return _durationSecs; }
    double velocityValue() const { return _velocity; }
    double accelerationValue() const { return _acceleration; }
    PlayMode playMode() const { return _playMode; }
    double playForSecs() const { return _playForSecs; }

private:
    std::vector<AnimationTrack> _tracks;
    Timing _timing = Timing::FixedTime;
    double _durationSecs = 1.0;
    double _velocity = 0.0;
    double _acceleration = 0.0;
    PlayMode _playMode = PlayMode::UntilDone;
    double _playForSecs = 0.0;
};

/// A point in an algorithm where the user may pause (see `Session::step`).
struct StepCheckpoint {
    std::string phase;
    std::string description;
    std::uint32_t stepIndex = 0;
};

}  // namespace nb
