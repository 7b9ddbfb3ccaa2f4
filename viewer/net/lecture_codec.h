#pragma once
// The lecture stream's codec (proto/nubuck/v1/lecture.proto, PROTOCOL.md "Lectures").
// The presenter's LectureEncoder is the world's journal: every change the world applies
// becomes one numbered LectureUpdate frame, in O(change). A student's LectureDecoder
// checks each frame and applies it to its own world, which becomes an exact copy (same
// ids, same owners, same world hash). Snapshots carry the world after a sequence number.

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "viewer/world/host_requests.h"
#include "viewer/world/world.h"
#include "viewer/world/world_journal.h"

namespace nb::viewer::net {

using LecturePointer = PointerState;

class LectureEncoder final : public WorldJournal {
public:
    // `lecture`: this run's random number. Reads `world` for direct graph edits.
    LectureEncoder(std::uint64_t lecture, const World& world);
    ~LectureEncoder() override;

    std::uint64_t lecture() const { return _lecture; }
    // The number of the last update made (0 before the first).
    std::uint64_t sequence() const { return _sequence; }
    // Takes the frames made since the last call, oldest first (direct graph edits that
    // are still pending are encoded first).
    std::vector<std::string> takeUpdates();
    std::size_t pendingCount() const { return _updates.size(); }

    void camera(const CameraState& camera);
    void pointer(const LecturePointer& pointer);
    // A heartbeat frame: the current sequence, nothing changed (not numbered itself).
    std::string heartbeat() const;
    // The world after update sequence() (call after takeUpdates()).
    std::string snapshot(const std::optional<CameraState>& camera,
                         const std::string& presenter) const;

    // --- WorldJournal ---
    CommandResult createMesh(MeshKey mesh, const MeshPropertiesUpdate& properties) override;
    CommandResult createText(TextKey text, const TextPropertiesUpdate& properties) override;
    CommandResult destroyEntity(EntityKey entity) override;
    CommandResult setMeshProperties(MeshKey mesh, const MeshPropertiesUpdate& properties) override;
    CommandResult setTextProperties(TextKey text, const TextPropertiesUpdate& properties) override;
    CommandResult applyTransformation(MeshKey mesh) override;
    CommandResult applyGraphDiff(MeshKey mesh, const GraphDiffView& diff) override;
    void clientChanged(ClientInstance client, const std::string& name, bool connected) override;
    void clientEntitiesRemoved(ClientInstance client) override;
    void graphEdited(MeshKey mesh, std::uint64_t revision) override;
    void beforeGraphChange() override { flushEdits(); }
    void worldCleared() override;

private:
    class Impl;
    // Encodes the slots that direct edits changed (positions, colours, sizes of live
    // elements) as graph diffs, before anything else changes the graphs.
    void flushEdits();
    std::uint64_t _lecture;
    std::uint64_t _sequence = 0;
    const World& _world;
    std::vector<std::string> _updates;
    std::vector<std::pair<MeshKey, std::uint64_t>> _edited;  // mesh, first edit revision
    std::unique_ptr<Impl> _impl;
};

// The world after a snapshot, from a student's point of view.
struct LectureSnapshotInfo {
    std::uint64_t lecture = 0;
    std::uint64_t sequence = 0;
    std::uint64_t request = 0;
    std::optional<CameraState> camera;
    std::string presenter;
    std::optional<LecturePointer> pointer;  // the presenter's cursor, when the snapshot has it
};

struct LectureUpdateHeader {
    std::uint64_t lecture = 0;
    std::uint64_t sequence = 0;
    bool heartbeat = false;  // not a change: `sequence` is the presenter's last one
};

// What an applied update meant besides world changes.
struct LectureSideEffects {
    std::optional<CameraState> camera;
    std::optional<LecturePointer> pointer;
};

class LectureDecoder {
public:
    LectureDecoder();
    ~LectureDecoder();
    LectureDecoder(const LectureDecoder&) = delete;
    LectureDecoder& operator=(const LectureDecoder&) = delete;

    // A snapshot request frame; the reply echoes `request`.
    static std::string snapshotRequest(std::uint64_t request);
    // Reads a snapshot request; returns its number, or nothing for garbage.
    static std::optional<std::uint64_t> parseSnapshotRequest(std::span<const std::uint8_t> frame);
    // A refusal in place of a snapshot (e.g. "the relay is resyncing").
    static std::string refusedSnapshot(std::uint64_t request, const std::string& reason);

    // Parses an update frame. Malformed frames are an error and change nothing.
    CommandResult parseUpdate(std::span<const std::uint8_t> frame, LectureUpdateHeader* header);
    // Applies the last parsed update to `world`. An error leaves the world unchanged by it
    // (the student then resyncs).
    CommandResult applyUpdate(World& world, LectureSideEffects* effects);
    // Gives the last parsed update's world change (a command or a graph diff) to
    // `target`; updates of other kinds (clients, camera, pointer) are ignored.
    CommandResult dispatchWorldChange(WorldCommands& target);

    // Replaces everything in `world` by the snapshot. A snapshot that does not parse or is
    // refused is an error and leaves `world` as it was; one whose content does not apply or
    // does not give its world hash is an error and leaves `world` empty (never half of it).
    CommandResult applySnapshot(std::span<const std::uint8_t> frame, World& world,
                                LectureSnapshotInfo* info);

private:
    class Impl;
    std::unique_ptr<Impl> _impl;
};

// The snapshot of `world` after update `sequence` of `lecture` (a relay's copy).
std::string encodeLectureSnapshot(const World& world, std::uint64_t lecture, std::uint64_t sequence,
                                  std::uint64_t request, const std::optional<CameraState>& camera,
                                  const std::string& presenter,
                                  const std::optional<LecturePointer>& pointer = std::nullopt);

}  // namespace nb::viewer::net
