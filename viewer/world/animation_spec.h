#pragma once
// Animations, barriers, step checkpoints and vertex editors as the viewer keeps them
// (viewer-side copies of the protocol's messages).

#include <cstdint>
#include <string>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

enum class AnimatedProperty : std::uint8_t { Position = 1, Color = 2, Size = 3 };
enum class AnimationTiming : std::uint8_t { FixedTime = 1, Velocity = 2, Acceleration = 3 };
enum class AnimationPlayMode : std::uint8_t { UntilDone = 1, For = 2, UntilEvent = 3 };

struct AnimationTrack {
    MeshKey mesh;
    ElementKind kind = ElementKind::Vertex;
    std::vector<std::uint32_t> ids;
    AnimatedProperty property = AnimatedProperty::Position;
    std::vector<double> targets;  // 3 (position), 4 (colour) or 1 (size) per id
};

struct AnimationSpec {
    SessionId session;
    std::uint32_t animation = 0;
    std::vector<AnimationTrack> tracks;
    AnimationTiming timing = AnimationTiming::FixedTime;
    double durationSecs = 0;
    double velocity = 0;
    double acceleration = 0;
    AnimationPlayMode playMode = AnimationPlayMode::UntilDone;
    double playForSecs = 0;
};

struct AnimationBarrier {
    SessionId session;
    std::uint32_t barrier = 0;
    std::vector<std::uint32_t> animations;  // empty = all of the session's
};

struct StepCheckpointInfo {
    SessionId session;
    std::uint32_t checkpoint = 0;
    std::string phase;
    std::string description;
    std::uint32_t stepIndex = 0;
    bool wait = false;
};

struct VertexEditorSpec {
    SessionId session;  // the client that enabled it; receives VertexEdited
    MeshKey mesh;
    bool enabled = false;
    std::uint32_t axisFlags = 0;  // bit 0 x, bit 1 y, bit 2 z; 0 = all axes
    // Acts only in edit mode on a selected mesh; the viewer keeps its vertex selection.
    bool editModeOnly = false;
};

}  // namespace nb::viewer
