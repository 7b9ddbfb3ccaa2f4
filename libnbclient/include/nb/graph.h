/// \file
/// nb::Graph: the vertices, edges and faces of one mesh, with change tracking.
/// \ingroup graph
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "nb/color.h"
#include "nb/exact_point3.h"
#include "nb/ids.h"
#include "nb/result.h"
#include "nb/vec3.h"

namespace nb {

/// \addtogroup graph
/// @{

namespace detail {
class GraphAccess;
}

/// A graph as the viewer shows it: vertices with positions, edges, and faces given as
/// vertex cycles, counter-clockwise seen from outside (the half-edge convention: each
/// directed edge u->v belongs to at most one face, the one on its left). Element ids are
/// typed, stable and never reused by the graph itself (new ids count up from 0; the
/// `insert...` calls place an element at an id you choose, for mirroring other ids).
///
/// Edges: `addFace` creates the missing edges of its cycle, in cycle order, exactly as
/// the viewer does for a face block (PROTOCOL.md "Implicit edges"); `addEdge` adds edges
/// no face implies. Each vertex keeps its incident edges in a rotation order
/// (insertion order, or the order given to `setRotation`); `addFacesFromRotation` traces
/// the faces of that rotation system.
///
/// Positions: a double `Vec3` for drawing and, optionally, an exact `ExactPoint3`.
/// Per element: colour (unset = the mesh default), size (vertices and edges), visible,
/// masked, label.
///
/// Change tracking: every mutation is recorded per element, so `Session::updateMesh`
/// sends only what changed since the graph was last sent, in time proportional to the
/// number of changes (an unchanged graph sends nothing). Copies start with their own
/// tracking; a session sending a copy compares it with what it sent before.
///
/// Bad arguments (unknown ids, NaN/infinite positions, faces naming missing vertices)
/// throw `nb::Exception` from the plain calls and return an error from the `try...`
/// calls; the graph is unchanged in both cases (the API's one error policy, see
/// nb::Session: a graph has no session, so its error handler is nb::throwError). Every
/// mutation that can fail has both forms; the queries expect their element to exist and
/// throw otherwise.
///
/// Thread-safety: a value type. Not synchronized: use one graph from one thread at a
/// time (a session reads it, and marks its changes as sent, only during the `updateMesh`
/// call).
class Graph {
public:
    /// An empty graph.
    Graph();
    /// A copy of `other`'s elements with its own change tracking (a session compares it with what
    /// it sent).
    Graph(const Graph& other);
    /// Copies `other`'s elements; change tracking starts anew.
    Graph& operator=(const Graph& other);
    /// Takes over `other`'s elements and change tracking.
    Graph(Graph&& other) noexcept;
    /// Takes over `other`'s elements and change tracking.
    Graph& operator=(Graph&& other) noexcept;
    /// Destroys the graph (the viewer keeps what was sent).
    ~Graph();

    /// Removes every element; ids start again at 0. The next update resets the mesh.
    void clear();

    // --- vertices -------------------------------------------------------------------
    /// Adds a vertex at a double position; throws nb::Exception when it is not finite.
    VertexId addVertex(const Vec3& position);
    /// Adds a vertex at an exact position (its drawing position is derived from it).
    VertexId addVertex(const ExactPoint3& position);
    /// Like addVertex, returning the error instead of throwing.
    Result<VertexId> tryAddVertex(const Vec3& position);
    /// Like addVertex, returning the error instead of throwing.
    Result<VertexId> tryAddVertex(const ExactPoint3& position);
    /// Adds a vertex at a chosen id. Expects the id unused; storage grows to the largest id.
    void insertVertex(VertexId id, const Vec3& position);
    /// Adds a vertex with an exact position at a chosen id; expects the id unused.
    void insertVertex(VertexId id, const ExactPoint3& position);
    /// Like insertVertex, returning the error instead of throwing.
    Result<void> tryInsertVertex(VertexId id, const Vec3& position);
    /// Like insertVertex, returning the error instead of throwing.
    Result<void> tryInsertVertex(VertexId id, const ExactPoint3& position);
    /// Removes the vertex and its incident edges and faces.
    void removeVertex(VertexId vertex);
    /// Like removeVertex, returning the error instead of throwing.
    Result<void> tryRemoveVertex(VertexId vertex);

    /// True when the vertex exists.
    bool contains(VertexId vertex) const;
    /// The number of live vertices.
    std::size_t vertexCount() const { return _vertexCount; }
    /// All live vertex ids, ascending.
    std::vector<VertexId> vertices() const;
    /// One past the largest vertex id ever used (ids below may be unused).
    std::uint32_t vertexIdBound() const { return static_cast<std::uint32_t>(_vPos.size()); }

    /// The drawing position; expects the vertex to exist.
    Vec3 position(VertexId vertex) const;
    /// The exact position, or nothing if the vertex has only a double position.
    std::optional<ExactPoint3> exactPosition(VertexId vertex) const;
    /// True when the vertex has an exact position.
    bool hasExactPosition(VertexId vertex) const;
    /// Sets a double position; the vertex no longer has an exact one.
    void setPosition(VertexId vertex, const Vec3& position);
    /// Sets an exact position; the drawing position is derived from it.
    void setPosition(VertexId vertex, const ExactPoint3& position);
    /// Like setPosition, returning the error instead of throwing.
    Result<void> trySetPosition(VertexId vertex, const Vec3& position);
    /// Like setPosition, returning the error instead of throwing.
    Result<void> trySetPosition(VertexId vertex, const ExactPoint3& position);
    /// Sets the double positions of all vertices at once (a deforming surface): `xyz`
    /// holds x, y, z for every id below vertexIdBound(), in id order, so
    /// 3 * vertexIdBound() values; the values at unused ids are ignored. As with
    /// setPosition, the vertices lose their exact positions. Expects the size to match and
    /// the live vertices' values to be finite (throws nb::Exception otherwise, leaving the
    /// graph unchanged). O(vertexIdBound()); the next update sends every live vertex as
    /// moved, as one dense block when the ids are contiguous.
    void setPositions(std::span<const double> xyz);
    /// Like setPositions, returning the error instead of throwing.
    Result<void> trySetPositions(std::span<const double> xyz);

    // --- edges ----------------------------------------------------------------------
    /// Adds the edge {u, v}. Expects both vertices to exist, u != v and no edge {u, v}.
    EdgeId addEdge(VertexId u, VertexId v);
    /// Like addEdge, returning the error instead of throwing.
    Result<EdgeId> tryAddEdge(VertexId u, VertexId v);
    /// Adds the edge {u, v} at a chosen id; expects the id unused (as addEdge otherwise).
    void insertEdge(EdgeId id, VertexId u, VertexId v);
    /// Like insertEdge, returning the error instead of throwing.
    Result<void> tryInsertEdge(EdgeId id, VertexId u, VertexId v);
    /// Removes the edge and the faces using it.
    void removeEdge(EdgeId edge);
    /// Like removeEdge, returning the error instead of throwing.
    Result<void> tryRemoveEdge(EdgeId edge);

    /// True when the edge exists.
    bool contains(EdgeId edge) const;
    /// The number of live edges.
    std::size_t edgeCount() const { return _edgeCount; }
    /// All live edge ids, ascending.
    std::vector<EdgeId> edges() const;
    /// One past the largest edge id ever used.
    std::uint32_t edgeIdBound() const { return static_cast<std::uint32_t>(_eEnds.size()); }
    /// The endpoints in the order the edge was created.
    std::array<VertexId, 2> endpoints(EdgeId edge) const;
    /// The edge {u, v} (either direction), if it exists.
    std::optional<EdgeId> findEdge(VertexId u, VertexId v) const;
    /// The vertex's edges in rotation order.
    std::span<const EdgeId> incidentEdges(VertexId vertex) const;
    /// Reorders the vertex's edges to `ccwNeighbours` (counter-clockwise seen from
    /// outside). Expects exactly the vertex's current neighbours, each once.
    void setRotation(VertexId vertex, std::span<const VertexId> ccwNeighbours);
    /// Like setRotation, returning the error instead of throwing.
    Result<void> trySetRotation(VertexId vertex, std::span<const VertexId> ccwNeighbours);
    /// Traces the faces of the rotation system (next of u->v is v->w, w the neighbour
    /// before u in v's counter-clockwise rotation) for every directed edge that has no
    /// face yet, skipping masked edges and cycles shorter than 3. Returns the new faces
    /// (for a plane graph the outer face is among them).
    std::vector<FaceId> addFacesFromRotation();

    // --- faces ----------------------------------------------------------------------
    /// Adds a face with this vertex cycle (counter-clockwise seen from outside), creating
    /// the missing edges in cycle order. Expects >= 3 existing vertices, no vertex twice,
    /// and no directed edge of the cycle already used by another face.
    FaceId addFace(std::span<const VertexId> cycle);
    /// addFace for a cycle written in place: `graph.addFace({a, b, c})`.
    FaceId addFace(std::initializer_list<VertexId> cycle);
    /// Like addFace, returning the error instead of throwing.
    Result<FaceId> tryAddFace(std::span<const VertexId> cycle);
    /// Adds a face at a chosen id; expects the id unused (as addFace otherwise).
    void insertFace(FaceId id, std::span<const VertexId> cycle);
    /// Like insertFace, returning the error instead of throwing.
    Result<void> tryInsertFace(FaceId id, std::span<const VertexId> cycle);
    /// Removes the face; its edges stay.
    void removeFace(FaceId face);
    /// Like removeFace, returning the error instead of throwing.
    Result<void> tryRemoveFace(FaceId face);

    /// True when the face exists.
    bool contains(FaceId face) const;
    /// The number of live faces.
    std::size_t faceCount() const { return _faceCount; }
    /// All live face ids, ascending.
    std::vector<FaceId> faces() const;
    /// One past the largest face id ever used.
    std::uint32_t faceIdBound() const { return static_cast<std::uint32_t>(_fStart.size()); }
    /// The face's vertex cycle; valid until the graph changes.
    std::span<const VertexId> faceVertices(FaceId face) const;
    /// The face whose cycle contains the directed edge from -> to (the face on its left).
    std::optional<FaceId> leftFace(VertexId from, VertexId to) const;

    // --- attributes -----------------------------------------------------------------
    /// Gives the vertex a colour of its own.
    void setColor(VertexId vertex, const Color& color);
    /// Gives the edge a colour of its own.
    void setColor(EdgeId edge, const Color& color);
    /// Gives the face a colour of its own.
    void setColor(FaceId face, const Color& color);
    /// Like setColor, returning the error instead of throwing.
    Result<void> trySetColor(VertexId vertex, const Color& color);
    /// Like setColor, returning the error instead of throwing.
    Result<void> trySetColor(EdgeId edge, const Color& color);
    /// Like setColor, returning the error instead of throwing.
    Result<void> trySetColor(FaceId face, const Color& color);
    /// The vertex's own colour; unset means the mesh's default.
    std::optional<Color> color(VertexId vertex) const;
    /// The edge's own colour; unset means the mesh's default.
    std::optional<Color> color(EdgeId edge) const;
    /// The face's own colour; unset means the mesh's default.
    std::optional<Color> color(FaceId face) const;

    /// Vertex diameter / edge width, in pixels, or in world units when the mesh draws
    /// ElementStyle::Impostors (see MeshProperties); expects finite and >= 0.
    void setSize(VertexId vertex, float size);
    /// Sets the edge's own width (see the vertex overload for units).
    void setSize(EdgeId edge, float size);
    /// Like setSize, returning the error instead of throwing.
    Result<void> trySetSize(VertexId vertex, float size);
    /// Like setSize, returning the error instead of throwing.
    Result<void> trySetSize(EdgeId edge, float size);
    /// The vertex's own diameter; unset means the mesh's default.
    std::optional<float> size(VertexId vertex) const;
    /// The edge's own width; unset means the mesh's default.
    std::optional<float> size(EdgeId edge) const;

    /// Shows or hides the vertex (visible by default).
    void setVisible(VertexId vertex, bool visible);
    /// Shows or hides the edge (visible by default).
    void setVisible(EdgeId edge, bool visible);
    /// Shows or hides the face (visible by default).
    void setVisible(FaceId face, bool visible);
    /// Like setVisible, returning the error instead of throwing.
    Result<void> trySetVisible(VertexId vertex, bool visible);
    /// Like setVisible, returning the error instead of throwing.
    Result<void> trySetVisible(EdgeId edge, bool visible);
    /// Like setVisible, returning the error instead of throwing.
    Result<void> trySetVisible(FaceId face, bool visible);
    /// True unless hidden with setVisible.
    bool isVisible(VertexId vertex) const;
    /// True unless hidden with setVisible.
    bool isVisible(EdgeId edge) const;
    /// True unless hidden with setVisible.
    bool isVisible(FaceId face) const;

    /// Masks or unmasks the vertex (a flag kept and sent with the graph, for the algorithm's own
    /// use).
    void setMasked(VertexId vertex, bool masked);
    /// Masks or unmasks the edge; a masked edge is skipped when face cycles are walked.
    void setMasked(EdgeId edge, bool masked);
    /// Masks or unmasks the face.
    void setMasked(FaceId face, bool masked);
    /// Like setMasked, returning the error instead of throwing.
    Result<void> trySetMasked(VertexId vertex, bool masked);
    /// Like setMasked, returning the error instead of throwing.
    Result<void> trySetMasked(EdgeId edge, bool masked);
    /// Like setMasked, returning the error instead of throwing.
    Result<void> trySetMasked(FaceId face, bool masked);
    /// True when masked.
    bool isMasked(VertexId vertex) const;
    /// True when masked.
    bool isMasked(EdgeId edge) const;
    /// True when masked.
    bool isMasked(FaceId face) const;

    /// Sets the vertex's label, drawn beside it in the view.
    void setLabel(VertexId vertex, std::string label);
    /// Sets the edge's label; "" removes it.
    void setLabel(EdgeId edge, std::string label);
    /// Sets the face's label; "" removes it.
    void setLabel(FaceId face, std::string label);
    /// Like setLabel, returning the error instead of throwing.
    Result<void> trySetLabel(VertexId vertex, std::string label);
    /// Like setLabel, returning the error instead of throwing.
    Result<void> trySetLabel(EdgeId edge, std::string label);
    /// Like setLabel, returning the error instead of throwing.
    Result<void> trySetLabel(FaceId face, std::string label);
    /// The vertex's label; "" when it has none.
    std::string label(VertexId vertex) const;
    /// The edge's label; "" when it has none.
    std::string label(EdgeId edge) const;
    /// The face's label; "" when it has none.
    std::string label(FaceId face) const;

    // --- change tracking ------------------------------------------------------------
    /// Number of elements changed since the graph was last sent (an upper bound).
    std::size_t pendingChangeCount() const;

    /// Same elements, positions, attributes and face cycles (change tracking ignored).
    bool sameContentAs(const Graph& other) const;

private:
    friend class detail::GraphAccess;

    // Per element kind, struct-of-arrays indexed by id; `_xFlags` holds the bits below.
    enum : std::uint8_t {
        kAlive = 1,
        kVisible = 2,
        kMasked = 4,
        kHasColor = 8,
        kHasSize = 16,
    };
    static constexpr std::uint32_t kNone = 0xffffffffu;

    void requireVertex(VertexId vertex, const char* what) const;
    void requireEdge(EdgeId edge, const char* what) const;
    void requireFace(FaceId face, const char* what) const;
    Result<void> checkFace(std::span<const VertexId> cycle, std::optional<FaceId> id) const;
    void placeVertex(std::uint32_t id, const Vec3& position, const ExactPoint3* exact);
    EdgeId placeEdge(std::uint32_t id, VertexId u, VertexId v);
    FaceId placeFace(std::uint32_t id, std::span<const VertexId> cycle);
    void unlinkFace(std::uint32_t face);
    void unlinkEdge(std::uint32_t edge);
    void markVertex(std::uint32_t id, std::uint8_t bits);
    void markEdge(std::uint32_t id, std::uint8_t bits);
    void markFace(std::uint32_t id, std::uint8_t bits);
    void resetTracking();

    // vertices
    std::vector<Vec3> _vPos;
    std::vector<std::uint32_t> _vExact;  // index into _exact, or kNone
    std::vector<ExactPoint3> _exact;
    std::vector<std::uint32_t> _exactFree;
    std::vector<std::uint32_t> _vColor;  // 0xRRGGBBAA
    std::vector<float> _vSize;
    std::vector<std::uint8_t> _vFlags;
    std::vector<std::vector<EdgeId>> _vEdges;  // rotation order
    std::size_t _vertexCount = 0;

    // edges
    std::vector<std::array<VertexId, 2>> _eEnds;
    std::vector<std::array<std::uint32_t, 2>> _eFaces;  // left of ends[0]->ends[1], of reverse
    std::vector<std::uint32_t> _eColor;
    std::vector<float> _eSize;
    std::vector<std::uint8_t> _eFlags;
    std::size_t _edgeCount = 0;

    // faces: cycles live in one pool; removed faces leave holes until compaction
    std::vector<std::uint32_t> _fStart;
    std::vector<std::uint32_t> _fSize;
    std::vector<VertexId> _cyclePool;
    std::size_t _cyclePoolHoles = 0;
    std::vector<std::uint32_t> _fColor;
    std::vector<std::uint8_t> _fFlags;
    std::size_t _faceCount = 0;

    std::array<std::unordered_map<std::uint32_t, std::string>, 3> _labels;  // by ElementKind

    // change tracking (see detail::GraphAccess for the bits); sending the graph
    // (Session::updateMesh, which takes it by non-const reference) consumes the changes
    std::uint64_t _uid = 0;
    std::uint64_t _epoch = 0;
    bool _resetPending = false;
    std::vector<std::uint8_t> _vDirty, _eDirty, _fDirty;
    std::vector<std::uint32_t> _vDirtyList, _eDirtyList, _fDirtyList;
};

/// @}

}  // namespace nb
