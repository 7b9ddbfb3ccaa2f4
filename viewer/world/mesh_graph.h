#pragma once
// The graph of one mesh: vertices, edges and faces in dense slot arrays, addressed by the
// client's element ids through compact indices (plain arithmetic while the ids follow the
// slots, as a client's dense ids do; an open-addressing hash table otherwise). Graph
// diffs are validated against the current state first and applied only when valid, so a
// bad diff changes nothing; applying costs time proportional to the diff, not to the mesh
// (a one-vertex move on a million-vertex mesh touches one slot and one journal entry).
//
// The renderer reads the flat arrays directly: positions (double xyz per vertex slot),
// edge endpoints (two vertex slots per edge slot), a fan triangulation of every face
// (three vertex slots per triangle), per-slot state bits and optional colours/sizes.
// Removed elements leave dead slots (state bit kAlive cleared; a dead edge's endpoints
// and a dead triangle's corners are slot 0, degenerate) that later additions reuse.
// changesSince() tells which slot ranges changed after a revision.
//
// Incidence (edges around a vertex, faces at an edge) is only needed to cascade removals;
// it is built on the first removal and maintained from then on, so meshes that are only
// ever added to and moved (most large ones) do not pay its memory.

#include <cstdint>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <glm/vec3.hpp>

#include "viewer/world/graph_diff.h"
#include "viewer/world/mesh_changes.h"
#include "viewer/world/slot_hash_table.h"
#include "viewer/world/text_column.h"
#include "viewer/world/world_types.h"

namespace nb::viewer {

// Bits of the per-slot state arrays.
enum ElementStateBits : std::uint8_t {
    kStateAlive = 1,
    kStateVisible = 2,  // default set
    kStateMasked = 4,
    kStateSelected = 8,
    kStateOwnColor = 16,  // colors()[slot] is valid; otherwise the mesh default applies
    kStateOwnSize = 32,   // sizes()[slot] is valid; otherwise the mesh default applies
    // Vertices only: an edge was added at this vertex since it was added (removing the
    // edge leaves the bit set). Edge lookups between vertices without it need no hashing,
    // which makes the faces of a large graph arriving in chunks cheap to check.
    kStateHadEdge = 64,
};

// What validate() learned about a diff that apply() can use to allocate exactly.
struct DiffPlan {
    std::uint64_t implicitEdges = 0;  // edges the added faces create
    // Per entry of added_faces.vertex_ids: the edge to the next cycle vertex is new, so
    // apply() need not look it up.
    std::vector<bool> newEdgeAt;
    // Memory of validate()'s set of new edges, kept by a plan that is reused for the
    // chunks of one update: a fresh table per chunk cost more in page faults than the
    // checks themselves.
    std::vector<std::uint64_t> pairScratch;
};

class MeshGraph {
public:
    MeshGraph() = default;
    MeshGraph(const MeshGraph&) = delete;
    MeshGraph& operator=(const MeshGraph&) = delete;
    MeshGraph(MeshGraph&&) = default;
    MeshGraph& operator=(MeshGraph&&) = default;

    // --- Diffs -------------------------------------------------------------------------

    // Checks `diff` against the current graph without changing it. The error's field is
    // relative to the GraphDiff message, e.g. "added_faces.vertex_ids[7]".
    CommandResult validate(const GraphDiffView& diff, DiffPlan* plan = nullptr) const;
    // Applies a diff that validate() accepted (with the plan it filled, if any). Every
    // change is stamped with `revision`.
    void apply(const GraphDiffView& diff, std::uint64_t revision, const DiffPlan* plan = nullptr);

    // Direct edits for viewer-side tools (vertex editor, animations). Expects valid slots.
    void setPosition(Slot vertex, double x, double y, double z, std::uint64_t revision);
    void setColor(ElementKind kind, Slot slot, Rgba color, std::uint64_t revision);
    void setSize(ElementKind kind, Slot slot, float size, std::uint64_t revision);
    void setSelected(Slot vertex, bool selected, std::uint64_t revision);
    // Replaces every position p by p * scale + offset (exact text is left to the caller).
    void transformPositions(const double scale[3], const double offset[3], std::uint64_t revision);
    void setExact(Slot vertex, std::string_view joinedXyz, std::uint64_t revision);
    void clear(std::uint64_t revision);

    // --- Lookup ------------------------------------------------------------------------

    Slot vertexSlot(VertexId id) const;
    Slot edgeSlot(EdgeId id) const;
    Slot faceSlot(FaceId id) const;
    // The slot of element `id` of `kind`, or kNoSlot.
    Slot slotOf(ElementKind kind, std::uint32_t id) const;
    // The edge joining two vertex slots (either direction), or kNoSlot.
    Slot edgeBetween(Slot a, Slot b) const;

    std::size_t vertexCount() const { return _vertices.alive; }
    std::size_t edgeCount() const { return _edges.alive; }
    std::size_t faceCount() const { return _faces.alive; }
    std::size_t liveTriangleCount() const { return _liveTriangles; }

    // --- Flat arrays (slot-indexed; sizes are the slot counts including dead slots) -----

    std::uint32_t vertexSlotCount() const { return std::uint32_t(_vertices.ids.size()); }
    std::uint32_t edgeSlotCount() const { return std::uint32_t(_edges.ids.size()); }
    std::uint32_t faceSlotCount() const { return std::uint32_t(_faces.ids.size()); }
    std::uint32_t triangleCount() const { return std::uint32_t(_triangleFaces.size()); }

    std::span<const double> positions() const { return _positions; }  // xyz per vertex slot
    glm::dvec3 position(Slot vertex) const {
        return {_positions[3 * vertex], _positions[3 * vertex + 1], _positions[3 * vertex + 2]};
    }
    std::span<const std::uint32_t> vertexIds() const { return _vertices.ids; }
    std::span<const std::uint8_t> vertexStates() const { return _vertices.states; }
    // Empty until some vertex gets its own colour; then one 0xRRGGBBAA per slot, valid
    // where kStateOwnColor is set.
    std::span<const std::uint32_t> vertexColors() const { return _vertices.colors; }
    std::span<const float> vertexSizes() const { return _vertices.sizes; }
    // Live vertices with kStateSelected (kept by setSelected, removals and clear()).
    std::size_t selectedVertexCount() const { return _selectedVertices; }

    std::span<const std::uint32_t> edgeEndpoints() const { return _edgeEndpoints; }  // 2/slot
    std::span<const std::uint32_t> edgeIds() const { return _edges.ids; }
    std::span<const std::uint8_t> edgeStates() const { return _edges.states; }
    std::span<const std::uint32_t> edgeColors() const { return _edges.colors; }
    std::span<const float> edgeSizes() const { return _edges.sizes; }

    std::span<const std::uint32_t> faceIds() const { return _faces.ids; }
    std::span<const std::uint8_t> faceStates() const { return _faces.states; }
    std::span<const std::uint32_t> faceColors() const { return _faces.colors; }
    // The fan triangulation: face f owns triangles [faceFirstTriangle[f],
    // faceFirstTriangle[f] + faceTriangleCount[f]), each three vertex slots in triangles().
    std::span<const std::uint32_t> faceFirstTriangle() const { return _faceFirstTriangle; }
    std::span<const std::uint32_t> faceTriangleCount() const { return _faceTriangleCount; }
    std::span<const std::uint32_t> triangles() const { return _triangles; }
    // The face slot of every triangle; kNoSlot for dead triangles.
    std::span<const std::uint32_t> triangleFaces() const { return _triangleFaces; }

    // The vertex cycle of a face as vertex slots (cleared first).
    void faceCycle(Slot face, std::vector<Slot>& out) const;
    // Exact coordinates of a vertex: "x\ny\nz" rationals, or empty when it has none.
    std::string_view exact(Slot vertex) const { return _exact.get(vertex); }
    bool hasExact() const { return !_exact.empty(); }
    std::string_view label(ElementKind kind, Slot slot) const;
    // Elements of a kind that have a label.
    std::size_t labelCount(ElementKind kind) const;

    // --- Surface -----------------------------------------------------------------------

    // Whether the faces form closed, consistently oriented surfaces: every live edge
    // borders exactly two faces, which run along it in opposite directions. Kept in O(1)
    // per added or removed element through two sums of hashed directed edges (one over the
    // faces' sides, one over both directions of every edge), which agree exactly when each
    // edge is used once each way; a false "closed" needs a 64-bit hash collision.
    bool isClosedSurface() const { return _faces.alive > 0 && _faceSideSum == _edgeSideSum; }
    // Live faces whose visible flag is cleared (a closed surface with one is open to view).
    std::size_t hiddenFaceCount() const { return _hiddenFaces; }
    // For a closed surface, the sign of the volume it encloses: +1 when the faces run
    // counter-clockwise seen from outside, -1 when it is inside out, 0 when flat or
    // empty. Computed in O(triangles) when asked after the faces changed or, on meshes of
    // at most kOrientationRecheckTriangles triangles, after vertices moved; a larger mesh
    // whose vertices move keeps its sign (turning a big surface inside out takes moving
    // almost all of it), and a mirroring transformPositions() flips it.
    int orientation() const;
    // The mean length of up to about 1024 of the live edges, spread evenly over the slots
    // (0 without edges): how far apart the mesh's elements typically are.
    double typicalEdgeLength() const;
    static constexpr std::size_t kOrientationRecheckTriangles = 1u << 16;

    // --- Change tracking -----------------------------------------------------------------

    // The revision of the last change of this graph.
    std::uint64_t revision() const { return _revision; }
    void changesSince(std::uint64_t since, MeshChanges& out) const { _journal.collect(since, out); }

    // Bytes allocated by this graph (capacities, not sizes).
    std::size_t memoryBytes() const;

private:
    struct Elements {
        std::vector<std::uint32_t> ids;
        std::vector<std::uint8_t> states;
        std::vector<std::uint32_t> colors;  // lazy
        std::vector<float> sizes;           // lazy
        std::vector<Slot> freeSlots;        // empty while `identity`
        // Id -> slot. While every slot s holds id identityBase + s (clients number their
        // elements densely; a removed id that comes back gets its slot back), the lookup
        // is arithmetic and the hash table stays empty; the first element that breaks the
        // pattern moves every live slot into the hash table.
        bool identity = true;
        std::uint32_t identityBase = 0;
        SlotHashTable index;
        TextColumn labels;
        std::size_t alive = 0;
        std::size_t memoryBytes() const;
    };

    class Validation;  // graph_diff_check.cpp

    Elements& elements(ElementKind kind);
    const Elements& elements(ElementKind kind) const;
    static std::uint64_t idHash(std::uint32_t id) { return mixHash(id); }
    static std::uint64_t pairHash(Slot a, Slot b);
    Slot findId(const Elements& e, std::uint32_t id) const;
    // Makes room for `count` live elements in e's arrays and index.
    void reserveElements(Elements& e, std::size_t count);
    // Makes room in the flat arrays for what a whole update adds (its first chunk's hint).
    void reserveForUpdate(const UpdateTotalsView& totals);
    static constexpr std::size_t kMaxReserveHint = std::size_t(1) << 24;
    void leaveIdentity(Elements& e);
    Slot allocate(Elements& e, std::uint32_t id);
    void release(Elements& e, Slot slot);

    Slot addVertex(std::uint32_t id, const double* xyz);
    Slot addEdge(std::uint32_t id, Slot a, Slot b);
    void addFace(std::uint32_t id, std::span<const Slot> cycle);
    void removeFace(Slot face);
    void removeEdge(Slot edge);
    void removeVertex(Slot vertex);
    // The steps of apply(), in its order.
    void applyRemovals(const GraphDiffView& diff);
    void applyAddedVertices(const VertexBlockView& added);
    void reserveAddedEdges(const GraphDiffView& diff, const DiffPlan* plan);
    void applyAddedEdges(const EdgeBlockView& added);
    void applyAddedFaces(const FaceBlockView& added, const DiffPlan* plan);
    void applyMoves(const VertexMovesView& moves);
    void applyAttributes(const GraphDiffView& diff, std::uint64_t revision);
    void applyFlags(const FlagAttributeView& flags, std::uint64_t revision);
    // Journals a changed state or label of a vertex, an edge or (its triangles) a face.
    void markElementChanged(ElementKind kind, Slot slot, std::uint8_t bits, std::uint64_t revision);
    // Compacts the triangles and gives back spare capacity when they call for it.
    void tidyAfterApply(const GraphDiffView& diff, std::size_t added);
    void buildIncidence();
    void linkEdge(Slot edge);
    void unlinkEdge(Slot edge);
    void addEdgeFace(Slot edge, Slot face);
    void removeEdgeFace(Slot edge, Slot face);
    void compactTriangles();
    // Gives back the spare capacity that geometric growth left after a bulk load.
    void shrinkToFit();
    void mark(ChangeJournal::Target target, Slot slot, std::uint8_t bits);
    void markTopology();
    static std::uint64_t sideHash(Slot from, Slot to);
    void addFaceSides(std::span<const Slot> cycle, bool add);
    void positionsMoved();

    Elements _vertices;
    Elements _edges;
    Elements _faces;
    std::vector<double> _positions;
    TextColumn _exact;
    std::vector<std::uint32_t> _edgeEndpoints;
    SlotHashTable _edgePairs;  // unordered endpoint pair -> edge slot
    std::vector<std::uint32_t> _faceFirstTriangle;
    std::vector<std::uint32_t> _faceTriangleCount;
    std::vector<std::uint32_t> _triangles;
    std::vector<std::uint32_t> _triangleFaces;
    std::vector<std::uint32_t> _freeTriangles;  // single dead triangles, reused by triangles
    std::size_t _liveTriangles = 0;
    std::size_t _selectedVertices = 0;

    // Incidence, built on the first removal (see the class comment).
    bool _hasIncidence = false;
    std::vector<Slot> _vertexFirstEdge;  // per vertex slot
    std::vector<Slot> _edgeNext;         // per edge slot: next edge around endpoint 0 and 1
    std::vector<Slot> _edgeFaces;        // per edge slot: up to two faces
    std::unordered_multimap<Slot, Slot> _edgeExtraFaces;  // faces beyond two (non-manifold)

    // See isClosedSurface() and orientation().
    std::uint64_t _faceSideSum = 0;
    std::uint64_t _edgeSideSum = 0;
    std::size_t _hiddenFaces = 0;
    mutable int _orientation = 0;
    mutable bool _orientationStale = true;

    ChangeJournal _journal;
    std::uint64_t _revision = 0;
    std::uint64_t _applyRevision = 0;   // stamp of the change being applied
    std::size_t _addedSinceShrink = 0;  // elements added since the last shrinkToFit()
    std::size_t _hintedEdges = 0;       // edges the current update will have (its hint)
};

}  // namespace nb::viewer
