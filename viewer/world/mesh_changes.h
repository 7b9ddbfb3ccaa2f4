#pragma once
// Change tracking of one mesh, so the renderer uploads only what changed. Every change
// gets a revision number from the world's one increasing counter; a consumer remembers
// the revision it last read and asks the mesh for the changes since.

#include <cstdint>
#include <vector>

#include "viewer/world/world_types.h"

namespace nb::viewer {

// What changed on an element (bits of MeshChanges::*Bits and journal entries).
enum ChangeBits : std::uint8_t {
    kChangedPosition = 1,  // vertex positions (or, for triangles/edges, their slot indices)
    kChangedColor = 2,
    kChangedSize = 4,
    kChangedState = 8,  // visible / masked / selected / alive bits
    kChangedLabel = 16,
    kChangedExact = 32,
};

// Half-open range [begin, end) of dense slots (vertices, edges) or of triangle indices.
struct SlotRange {
    std::uint32_t begin = 0;
    std::uint32_t end = 0;
    friend bool operator==(const SlotRange&, const SlotRange&) = default;
};

// The changes of a mesh after some revision.
struct MeshChanges {
    std::uint64_t revision = 0;  // the mesh's current revision: pass it next time
    bool full = false;           // re-read everything (new mesh, reset, compaction, overflow)
    bool topology = false;       // elements were added or removed: array sizes may differ
    bool properties = false;     // MeshProperties changed
    // Ranges are sorted, disjoint and coalesced. Slot ranges may extend past the old
    // array sizes (new elements); they never extend past the current sizes.
    std::vector<SlotRange> vertices;
    std::vector<SlotRange> edges;
    std::vector<SlotRange> triangles;
    std::uint8_t vertexBits = 0;
    std::uint8_t edgeBits = 0;
    std::uint8_t triangleBits = 0;  // kChangedPosition = indices changed; kChangedColor...
    bool any() const {
        return full || topology || properties || !vertices.empty() || !edges.empty() ||
               !triangles.empty();
    }
};

// A bounded journal of changed slot ranges. When it would grow past its bound it
// collapses into "everything changed" (consumers behind that point re-read fully), so
// its memory stays small however long a mesh lives.
class ChangeJournal {
public:
    enum class Target : std::uint8_t { Vertex = 0, Edge = 1, Triangle = 2 };

    void record(std::uint64_t revision, Target target, std::uint32_t begin, std::uint32_t end,
                std::uint8_t bits);
    void recordFull(std::uint64_t revision);
    void recordTopology(std::uint64_t revision) { _topologyRevision = revision; }

    // Fills the element parts of `out` (not `properties`, not `revision`).
    void collect(std::uint64_t since, MeshChanges& out) const;

    std::uint64_t fullRevision() const { return _fullRevision; }
    std::size_t memoryBytes() const { return _entries.capacity() * sizeof(Entry); }

    static constexpr std::size_t kMaxEntries = 4096;

private:
    struct Entry {
        std::uint64_t revision;
        std::uint32_t begin;
        std::uint32_t end;
        Target target;
        std::uint8_t bits;
    };
    std::vector<Entry> _entries;
    std::uint64_t _fullRevision = 0;
    std::uint64_t _topologyRevision = 0;
};

}  // namespace nb::viewer
