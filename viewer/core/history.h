#pragma once
// The viewer's history: every change the world applied, grouped into steps, so the view
// can show any earlier step while the clients go on (the timeline, Shift+F10 / F10).
//
// A step ends where a client reached a step checkpoint (labelled with its phase and
// description); while no connected client steps, changes are grouped by time instead
// (a step per 100 ms of changes). Position p is the world after the first p steps of the
// history; position 0 is where the history starts (the empty world, or the oldest step
// kept once the memory cap dropped older ones).
//
// The history is a journal of the live world: each change is stored once, encoded as the
// lecture stream encodes it (O(change)), and keyframes (snapshots of the whole world)
// are taken whenever the changes since the last one have grown as large as the world.
// Showing position p loads the nearest keyframe at or before p into a separate world and
// applies the changes after it; from a position before p it only applies the changes in
// between. So memory stays within about twice the changes received, and a seek costs at
// most one world's worth of snapshot plus one world's worth of changes.
//
// The past world is read-only for everything but the history. All methods on the
// world's thread.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "viewer/world/animation_spec.h"
#include "viewer/world/world.h"

namespace nb::viewer {

// One step of the history.
struct HistoryStep {
    enum class Kind : std::uint8_t { Checkpoint, Time };
    Kind kind = Kind::Time;
    std::string client;  // of the checkpoint; empty for time steps
    std::string phase;
    std::string description;
    std::uint32_t stepIndex = 0;
    std::uint32_t checkpoint = 0;
    std::chrono::steady_clock::time_point closedAt;
    std::size_t changes = 0;  // world changes in the step
    std::size_t bytes = 0;    // their encoded size
};

// What one step did to one mesh (ids of its elements).
struct MeshStepChanges {
    bool created = false;    // the mesh itself came in the step
    bool destroyed = false;  // or went
    bool reset = false;      // its whole graph was replaced
    std::vector<std::uint32_t> addedVertices, addedEdges, addedFaces;
    std::vector<std::uint32_t> removedVertices, removedEdges, removedFaces;
    std::vector<std::uint32_t> movedVertices;
    // Elements whose colour, size, flags or label changed, per kind.
    std::vector<std::uint32_t> changedVertices, changedEdges, changedFaces;
    bool propertiesChanged = false;
};

// One entry of an element's history.
struct ElementEvent {
    enum class What : std::uint8_t { Created, Moved, Changed, Removed };
    std::size_t position = 0;  // the step
    What what = What::Created;
};
const char* elementEventName(ElementEvent::What what);

struct HistoryStats {
    std::size_t changeBytes = 0;    // encoded changes held
    std::size_t inverseBytes = 0;   // the steps' inverses held
    std::size_t keyframeBytes = 0;  // snapshots held
    std::size_t keyframes = 0;
    std::size_t droppedSteps = 0;   // by the memory cap, since the start
    std::size_t receivedBytes = 0;  // every change ever recorded
    std::size_t stepsUndone = 0;    // steps taken back through their inverse
    std::size_t memoryBytes() const { return changeBytes + inverseBytes + keyframeBytes; }
};

class History {
public:
    // Records every change of `live` from now on (as a journal of it).
    explicit History(World& live);
    ~History();
    History(const History&) = delete;
    History& operator=(const History&) = delete;

    // Where messages go (the oldest steps were dropped, a seek failed).
    void setLog(std::function<void(const std::string&)> log);
    // The memory the history may hold (changes and keyframes); the oldest steps are
    // dropped beyond it. Takes effect with the next step. 0 turns the history off (and
    // forgets it); a cap again starts it afresh from the live world as it is.
    void setMemoryCap(std::size_t bytes);
    std::size_t memoryCap() const;
    bool recording() const;
    // The step duration of clients that do not step.
    void setTimeStep(std::chrono::milliseconds step);

    // A client reached a step checkpoint: the changes since the last step become a step.
    void checkpoint(const StepCheckpointInfo& checkpoint, const std::string& client);
    // A session ended: its checkpoints no longer keep time steps from being made.
    void sessionEnded(SessionId session);
    // Whether a connected client has reached a checkpoint (then steps are its checkpoints,
    // not time).
    bool clientsStep() const;
    // Makes a time step when changes are waiting, no connected client steps, and the
    // first of them came a time step ago.
    void tick(std::chrono::steady_clock::time_point now);
    // Ends the current step now, whatever its age (a recording's end, tests).
    void closeStep(std::chrono::steady_clock::time_point now);

    // The viewer advanced its animations at `now`: the changes of the open step so far
    // are taken as one frame seen then, so that stepping forward over the step later
    // plays them at their times (showPlaying) instead of jumping to its end.
    void frame(std::chrono::steady_clock::time_point now);

    // Positions run from firstPosition() (the oldest kept) to lastPosition() (the newest step).
    std::size_t firstPosition() const;
    std::size_t lastPosition() const;
    // The step that ends at `position` (firstPosition() < position <= lastPosition()).
    const HistoryStep& step(std::size_t position) const;
    // Whether the live world has changes after the newest step.
    bool hasOpenChanges() const;

    // Shows the world at `position` (clamped to the kept ones). False with a reason when
    // it could not be rebuilt (the view then stays live).
    bool show(std::size_t position, std::string* error = nullptr);
    // How long the step ending at `position` played: from its first animation frame to its
    // last (0 for a step whose changes came at once).
    std::chrono::microseconds stepDuration(std::size_t position) const;
    // Shows the step ending at `position` `elapsed` into it: the world before the step with
    // the step's frames seen up to that time (a step's animations as they ran); the
    // position shown is `position`. At or beyond stepDuration(position) this is
    // show(position). Called with growing times, each call applies only the frames in
    // between. False with a reason when it could not be rebuilt (the view then stays live).
    bool showPlaying(std::size_t position, std::chrono::microseconds elapsed,
                     std::string* error = nullptr);
    // Shows the live world again.
    void showLive();
    // The position shown, or nothing while the live world is shown.
    std::optional<std::size_t> shownPosition() const;
    // The world shown: the past one while a position is shown, else the live one.
    const World& shownWorld() const;

    HistoryStats stats() const;

    // What the step ending at `position` did, per mesh (decoded from its changes, O(step)).
    std::map<MeshKey, MeshStepChanges> changesOf(std::size_t position) const;
    // When an element was created, moved, changed and removed, over the steps kept,
    // oldest first (O(history): for an inspector, not for every frame). Removals are the
    // ones a diff names, a reset's and the mesh's own, and for an edge or a face also the
    // removal of a vertex it touched (and for a face, of one of its edges): it went along.
    std::vector<ElementEvent> elementHistory(MeshKey mesh, ElementKind kind,
                                             std::uint32_t id) const;

    // The edges and faces that were around vertex `vertex` of `mesh` before the step
    // ending at `position`: those that went along when the step removed the vertex
    // (O(history + mesh): for an inspector). Empty when the vertex was not there.
    struct RemovedAlong {
        std::vector<std::uint32_t> edges, faces;
    };
    RemovedAlong removedAlong(MeshKey mesh, std::uint32_t vertex, std::size_t position) const;

    // Where the elements were that the step ending at `position` removed, named or taken
    // along (a destroyed mesh: all of it), in each mesh's own coordinates, from the world
    // before the step, to draw them ghosted (O(history + meshes changed)).
    struct RemovedGeometry {
        std::vector<double> points;     // xyz per removed vertex
        std::vector<double> segments;   // two xyz per removed edge
        std::vector<double> triangles;  // three xyz per triangle of a removed face
        glm::dvec3 worldPosition{0.0};  // the mesh's placement before the step
        glm::dvec3 worldScale{1.0};
    };
    std::map<MeshKey, RemovedGeometry> removedGeometry(std::size_t position) const;

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

}  // namespace nb::viewer
