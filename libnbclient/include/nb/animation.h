/// \file
/// nb::Animation: blends element attributes to target values over time.
/// \ingroup animations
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

/// \addtogroup animations
/// @{

/// Which attribute a track blends.
enum class AnimatedProperty : std::uint8_t { Position, Color, Size };
/// How elements travel to their targets: in a fixed time, at a velocity, or accelerating.
enum class Timing : std::uint8_t { FixedTime, Velocity, Acceleration };
/// When an animation ends: when every element arrived, after a time, or when stopped.
enum class PlayMode : std::uint8_t { UntilDone, For, UntilEvent };

/// One property of some elements of one mesh, with a target per element (3 numbers per
/// position, 4 per colour, 1 per size).
struct AnimationTrack {
    /// The mesh whose elements move.
    MeshId mesh{};
    /// The mesh's owner; 0 means this session.
    ClientInstance owner = 0;
    /// Vertices, edges or faces.
    ElementKind kind = ElementKind::Vertex;
    /// The elements' ids (VertexId / EdgeId / FaceId values).
    std::vector<std::uint32_t> ids{};
    /// The attribute blended.
    AnimatedProperty property = AnimatedProperty::Position;
    /// The targets, element after element.
    std::vector<double> targets{};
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
    /// Moves `vertices[i]` to `targets[i]`; expects spans of equal size.
    Animation& moveVertices(MeshId mesh, std::span<const VertexId> vertices,
                            std::span<const Vec3> targets);
    /// Blends the vertices' colours to `targets`; expects spans of equal size.
    Animation& blendColors(MeshId mesh, std::span<const VertexId> vertices,
                           std::span<const Color> targets);
    /// Blends the edges' colours to `targets`; expects spans of equal size.
    Animation& blendColors(MeshId mesh, std::span<const EdgeId> edges,
                           std::span<const Color> targets);
    /// Blends the faces' colours to `targets`; expects spans of equal size.
    Animation& blendColors(MeshId mesh, std::span<const FaceId> faces,
                           std::span<const Color> targets);
    /// Blends the vertices' diameters to `targets`; expects spans of equal size.
    Animation& blendSizes(MeshId mesh, std::span<const VertexId> vertices,
                          std::span<const float> targets);
    /// Blends the edges' widths to `targets`; expects spans of equal size.
    Animation& blendSizes(MeshId mesh, std::span<const EdgeId> edges,
                          std::span<const float> targets);
    /// Appends a track built by hand.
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

    /// The tracks, in the order added.
    const std::vector<AnimationTrack>& tracks() const { return _tracks; }
    /// The timing chosen (FixedTime by default).
    Timing timing() const { return _timing; }
    /// The duration of FixedTime timing, in seconds.
    double durationSecs() const { return _durationSecs; }
    /// The speed of Velocity timing, in world units per second.
    double velocityValue() const { return _velocity; }
    /// The acceleration of Acceleration timing, in world units per second squared.
    double accelerationValue() const { return _acceleration; }
    /// When the animation ends.
    PlayMode playMode() const { return _playMode; }
    /// How long a PlayMode::For animation plays, in seconds.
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

/// A point in an algorithm where the user may pause (see Session::tryStep).
/// \ingroup stepping
struct StepCheckpoint {
    /// The phase the algorithm is in (e.g. "sweep"); Next Phase runs to the next other one.
    std::string phase{};
    /// What the next step does, shown in the Stepping toolbar.
    std::string description{};
    /// The step's number within its phase, shown in the Stepping toolbar.
    std::uint32_t stepIndex = 0;
};

/// @}

}  // namespace nb
