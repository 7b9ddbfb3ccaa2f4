#pragma once
// Runs client animations on the world: blends vertex positions, element colours and
// sizes from their values at the start to the targets (fixed time, constant velocity or
// constant acceleration), loops or stops as the play mode says, and when an animation
// ends writes the targets as the graph's values (as a GraphDiff would). Also tracks the
// barriers (WaitForAnimations) and reports which are satisfied.

#include <chrono>
#include <cstdint>
#include <vector>

#include "viewer/world/animation_spec.h"
#include "viewer/world/world.h"

namespace nb::viewer {

class Animator {
public:
    using Clock = std::chrono::steady_clock;

    // Validates `spec` against the world (meshes and element ids exist, the id is not
    // running for this session) and starts it at `now`. Error fields are relative to the
    // Animation message ("tracks[0].ids[3]").
    CommandResult start(AnimationSpec spec, World& world, Clock::time_point now);
    // Ends an animation at once (targets applied). UnknownId when it is not running.
    CommandResult stop(SessionId session, std::uint32_t animation, World& world);
    void addBarrier(AnimationBarrier barrier);
    // Ends at once (targets applied) the running animations that `session`'s barriers wait
    // for, as if their time had passed; the next advance() reports the barriers.
    void finishWaitedFor(SessionId session, World& world);
    // Drops a session's barriers (its client is gone); its animations run to the end.
    void removeSession(SessionId session);

    // Advances every animation to `now`; returns the barriers that became satisfied.
    std::vector<AnimationBarrier> advance(World& world, Clock::time_point now);

    const std::vector<AnimationSpec>& animations() const { return _specs; }
    bool running() const { return !_running.empty(); }

private:
    struct Element {
        std::uint32_t id;
        double start[4];
        double target[4];
        double durationSecs;  // for this element (velocity/acceleration timing)
    };
    struct Track {
        MeshKey mesh;
        ElementKind kind;
        AnimatedProperty property;
        std::vector<Element> elements;
    };
    struct Running {
        SessionId session;
        std::uint32_t animation;
        AnimationSpec spec;
        std::vector<Track> tracks;
        Clock::time_point started;
    };

    // Writes the blend at `elapsedSecs`; returns true when the animation is over.
    bool step(Running& r, World& world, double elapsedSecs);
    void finish(Running& r, World& world);
    // Finishes and drops every running animation for which `ends(running)` is true.
    template <class Ends>
    void finishWhere(World& world, Ends&& ends);
    void refreshSpecs();
    bool isRunning(SessionId session, std::uint32_t animation) const;
    bool satisfied(const AnimationBarrier& barrier) const;

    std::vector<Running> _running;
    std::vector<AnimationSpec> _specs;  // the specs of the running animations
    std::vector<AnimationBarrier> _barriers;
    std::vector<AnimationBarrier> _ready;  // satisfied outside advance() (stop, start)
};

}  // namespace nb::viewer
