// Validation of a GraphDiff against a mesh graph, without changing it. The checks follow
// the application order of PROTOCOL.md: every element a later part of the diff refers
// to must exist after the earlier parts (removals, then additions), which is decided
// from the graph plus small per-diff sets, so a diff costs time proportional to its own
// size.

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "viewer/world/mesh_graph.h"
#include "viewer/world/open_hash_table.h"

namespace nb::viewer {

namespace {

// A set of 64-bit keys for per-diff bookkeeping; stores key + 1, so 0 marks a free position.
class KeySet {
public:
    explicit KeySet(std::size_t expected = 0) { _table.reserve(expected, hashOf); }
    // Uses `storage`'s memory for its table (a buffer kept between the chunks of an update,
    // whose pages are mapped already); release() hands it back.
    KeySet(std::size_t expected, std::vector<std::uint64_t>&& storage)
        : _table(std::move(storage)) {
        _table.reserve(expected, hashOf);
    }
    std::vector<std::uint64_t> release() { return _table.release(); }
    bool contains(std::uint64_t key) const {
        if (_table.size() == 0) {
            return false;
        }
        const std::uint64_t stored = key + 1;
        return _table.find(mixHash(key), [stored](std::uint64_t s) { return s == stored; }) !=
               nullptr;
    }
    // Returns false when the key was present already.
    bool insert(std::uint64_t key) {
        const std::uint64_t stored = key + 1;
        return _table.insertUnique(
            mixHash(key), stored, [stored](std::uint64_t s) { return s == stored; }, hashOf);
    }
    std::size_t size() const { return _table.size(); }

private:
    struct Traits {
        static constexpr std::size_t kMaxLoadPercent = 50;
        static std::uint64_t empty() { return 0; }
        static bool isEmpty(std::uint64_t stored) { return stored == 0; }
        static bool isTombstone(std::uint64_t) { return false; }  // never erased
    };
    static std::uint64_t hashOf(std::uint64_t stored) { return mixHash(stored - 1); }

    OpenHashTable<std::uint64_t, Traits> _table;
};

// A map from 32-bit ids to an index, for the vertices added by a diff. A block without
// listed ids is the range first_id, first_id + 1, ...: it needs no table (on these sizes
// the table's fresh pages cost more than everything else the check does).
class IdToIndex {
public:
    explicit IdToIndex(const VertexBlockView& block) : _first(block.firstId) {
        if (!block.ids.empty()) {
            // Sized by the vertices: a block with more ids than positions is refused later.
            _listed = true;
            _table.reserve(std::min(block.ids.size(), block.count()), hashOf);
        } else {
            _rangeSize = block.count();
        }
    }
    bool insert(std::uint32_t id, std::uint32_t index) {
        if (!_listed)
            return true;  // the ids of a range are distinct
        return _table.insertUnique(
            mixHash(id), Entry{id, index, true}, [id](const Entry& e) { return e.id == id; },
            hashOf);
    }
    std::uint32_t find(std::uint32_t id) const {
        if (!_listed) {
            const std::uint32_t offset = id - _first;  // wraps to a huge value below first
            return offset < _rangeSize ? offset : kNoSlot;
        }
        const Entry* e =
            _table.find(mixHash(id), [id](const Entry& entry) { return entry.id == id; });
        return e ? e->index : kNoSlot;
    }

private:
    struct Entry {
        std::uint32_t id = 0;
        std::uint32_t index = 0;
        bool used = false;
    };
    struct Traits {
        static constexpr std::size_t kMaxLoadPercent = 50;
        static Entry empty() { return {}; }
        static bool isEmpty(const Entry& e) { return !e.used; }
        static bool isTombstone(const Entry&) { return false; }  // never erased
    };
    static std::uint64_t hashOf(const Entry& e) { return mixHash(e.id); }

    OpenHashTable<Entry, Traits> _table;
    bool _listed = false;
    std::uint32_t _first = 0;
    std::size_t _rangeSize = 0;
};

// The ids a block adds: a block without listed ids adds the range first_id, first_id + 1,
// ..., which needs no set (its ids are distinct, and contains() may answer for the whole
// range at once, as every check that asks runs after the block's own); listed ids go in
// a KeySet.
class AddedIds {
public:
    AddedIds(std::uint32_t firstId, std::span<const std::uint32_t> ids, std::size_t count)
        : _first(firstId), _range(ids.empty() ? count : 0), _listed(ids.empty() ? 0 : count) {}
    bool contains(std::uint32_t id) const {
        return _range > 0 ? std::uint32_t(id - _first) < _range : _listed.contains(id);
    }
    // Returns false when the id was added already.
    bool insert(std::uint32_t id) { return _range > 0 || _listed.insert(id); }

private:
    std::uint32_t _first;
    std::size_t _range;  // > 0: the block's ids are this range
    KeySet _listed;
};

std::string indexed(const char* path, std::size_t i) {
    return std::string(path) + "[" + std::to_string(i) + "]";
}

const char* kindName(ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return "vertex";
        case ElementKind::Edge:
            return "edge";
        case ElementKind::Face:
            return "face";
    }
    return "element";
}

// "p" or "p/q": optional sign, decimal digits, q without sign and not zero.
bool isRational(std::string_view text) {
    std::size_t i = 0;
    if (i < text.size() && (text[i] == '-' || text[i] == '+'))
        ++i;
    const std::size_t numStart = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9')
        ++i;
    if (i == numStart)
        return false;
    if (i == text.size())
        return true;
    if (text[i] != '/')
        return false;
    ++i;
    const std::size_t denStart = i;
    bool nonZero = false;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
        nonZero = nonZero || text[i] != '0';
        ++i;
    }
    return i == text.size() && i > denStart && nonZero;
}

CommandError error(ErrorCode code, std::string field, std::string message) {
    return CommandError{code, std::move(field), std::move(message)};
}

}  // namespace

class MeshGraph::Validation {
public:
    Validation(const MeshGraph& graph, const GraphDiffView& diff, DiffPlan* plan)
        : _g(graph),
          _d(diff),
          _base(!diff.reset),
          _removedFaces(diff.removedFaces.size()),
          _removedEdges(diff.removedEdges.size()),
          _removedVertices(diff.removedVertices.size()),
          _newVertices(diff.addedVertices),
          _newEdgeIds(diff.addedEdges.firstId, diff.addedEdges.ids, diff.addedEdges.count()),
          _newFaceIds(diff.addedFaces.firstId, diff.addedFaces.ids, diff.addedFaces.count()),
          _newPairs(diff.addedEdges.count() + diff.addedFaces.vertexIds.size() / 2,
                    plan ? std::move(plan->pairScratch) : std::vector<std::uint64_t>()),
          _plan(plan) {}

    // Gives the pair set's memory back to the plan, for the next chunk.
    ~Validation() {
        if (_plan)
            _plan->pairScratch = _newPairs.release();
    }

    CommandResult run() {
        if (auto e = checkRemovals())
            return e;
        if (auto e = checkAddedVertices())
            return e;
        if (auto e = checkAddedEdges())
            return e;
        if (auto e = checkAddedFaces())
            return e;
        if (auto e = checkMoves())
            return e;
        if (auto e = checkAttributes())
            return e;
        return std::nullopt;
    }

    std::uint64_t implicitEdges() const { return _implicitCount; }

private:
    // --- The state after removals --------------------------------------------------------

    Slot existingVertex(std::uint32_t id) const {
        return _base ? _g.findId(_g._vertices, id) : kNoSlot;
    }
    bool vertexRemains(Slot s) const { return !_removedVertices.contains(s); }
    bool edgeRemains(Slot e) const {
        return !_removedEdges.contains(e) && vertexRemains(_g._edgeEndpoints[2 * e]) &&
               vertexRemains(_g._edgeEndpoints[2 * e + 1]);
    }
    bool faceRemains(Slot f) const {
        if (_removedFaces.contains(f))
            return false;
        if (_removedVertices.size() == 0 && _removedEdges.size() == 0)
            return true;
        _g.faceCycle(f, _cycle);
        for (std::size_t k = 0; k < _cycle.size(); ++k) {
            if (!vertexRemains(_cycle[k]))
                return false;
            const Slot e = _g.edgeBetween(_cycle[k], _cycle[(k + 1) % _cycle.size()]);
            if (e == kNoSlot || _removedEdges.contains(e))
                return false;
        }
        return true;
    }
    Slot remainingEdge(std::uint32_t id) const {
        const Slot e = _base ? _g.findId(_g._edges, id) : kNoSlot;
        return e != kNoSlot && edgeRemains(e) ? e : kNoSlot;
    }
    Slot remainingFace(std::uint32_t id) const {
        const Slot f = _base ? _g.findId(_g._faces, id) : kNoSlot;
        return f != kNoSlot && faceRemains(f) ? f : kNoSlot;
    }

    // A vertex after the additions, as a number unique among old and new vertices:
    // old vertices by slot, new ones after all slots. kNoSlot when it does not exist.
    std::uint32_t vertexRef(std::uint32_t id) const {
        const std::uint32_t added = _newVertices.find(id);
        if (added != kNoSlot)
            return _g.vertexSlotCount() + added;
        const Slot s = existingVertex(id);
        return s != kNoSlot && vertexRemains(s) ? s : kNoSlot;
    }
    static std::uint64_t pairKey(std::uint32_t a, std::uint32_t b) {
        if (a > b)
            std::swap(a, b);
        return (std::uint64_t(a) << 32) | b;
    }
    // Whether an edge joins the two vertex refs after removals (old edges only).
    bool oldEdgeRemainsBetween(std::uint32_t a, std::uint32_t b) const {
        const std::uint32_t n = _g.vertexSlotCount();
        if (a >= n || b >= n)
            return false;  // a new vertex has no old edges
        const Slot e = _g.edgeBetween(a, b);
        return e != kNoSlot && edgeRemains(e);
    }

    bool edgeExistsAfter(std::uint32_t id) const {
        if (_newEdgeIds.contains(id))
            return true;
        if (_implicitCount > 0 && id - _d.addedFaces.firstImplicitEdgeId < _implicitCount) {
            return true;
        }
        return remainingEdge(id) != kNoSlot;
    }
    bool faceExistsAfter(std::uint32_t id) const {
        return _newFaceIds.contains(id) || remainingFace(id) != kNoSlot;
    }
    bool existsAfter(ElementKind kind, std::uint32_t id) const {
        switch (kind) {
            case ElementKind::Vertex:
                return vertexRef(id) != kNoSlot;
            case ElementKind::Edge:
                return edgeExistsAfter(id);
            case ElementKind::Face:
                return faceExistsAfter(id);
        }
        return false;
    }

    // --- Checks ------------------------------------------------------------------------

    CommandResult checkRemovalList(std::span<const std::uint32_t> ids, const char* path,
                                   ElementKind kind, KeySet& set) {
        const Elements& e = _g.elements(kind);
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const Slot s = _base ? _g.findId(e, ids[i]) : kNoSlot;
            if (s == kNoSlot) {
                return error(ErrorCode::UnknownId, indexed(path, i),
                             std::string(kindName(kind)) + " " + std::to_string(ids[i]) +
                                 " does not exist in this mesh");
            }
            if (!set.insert(s)) {
                return error(ErrorCode::DuplicateId, indexed(path, i),
                             std::string(kindName(kind)) + " " + std::to_string(ids[i]) +
                                 " is listed twice");
            }
        }
        return std::nullopt;
    }

    CommandResult checkRemovals() {
        if (auto e = checkRemovalList(_d.removedFaces, "removed_faces", ElementKind::Face,
                                      _removedFaces)) {
            return e;
        }
        if (auto e = checkRemovalList(_d.removedEdges, "removed_edges", ElementKind::Edge,
                                      _removedEdges)) {
            return e;
        }
        return checkRemovalList(_d.removedVertices, "removed_vertices", ElementKind::Vertex,
                                _removedVertices);
    }

    CommandResult checkPositions(std::span<const double> positions, const char* path) {
        for (std::size_t i = 0; i < positions.size(); ++i) {
            if (!std::isfinite(positions[i])) {
                return error(ErrorCode::NotFinite, indexed(path, i),
                             "coordinate " + std::to_string(i) + " is not a finite number");
            }
        }
        return std::nullopt;
    }

    CommandResult checkExact(const std::vector<std::string_view>& exact, std::size_t count,
                             const char* path) {
        if (exact.empty())
            return std::nullopt;
        if (exact.size() != 3 * count) {
            return error(ErrorCode::CountMismatch, path,
                         std::to_string(exact.size()) + " exact coordinates for " +
                             std::to_string(count) + " vertices (need 3 per vertex)");
        }
        for (std::size_t i = 0; i < exact.size(); ++i) {
            // Three empty texts: this vertex has no exact coordinates (a block that mixes
            // exact and double-only vertices, e.g. a snapshot).
            const std::size_t first = i - i % 3;
            if (exact[first].empty() && exact[first + 1].empty() && exact[first + 2].empty()) {
                continue;
            }
            if (!isRational(exact[i])) {
                return error(ErrorCode::Malformed, indexed(path, i),
                             "\"" + std::string(exact[i].substr(0, 64)) +
                                 "\" is not a rational \"p\" or \"p/q\"");
            }
        }
        return std::nullopt;
    }

    CommandResult checkAddedVertices() {
        const VertexBlockView& b = _d.addedVertices;
        if (b.positions.size() % 3 != 0) {
            return error(ErrorCode::CountMismatch, "added_vertices.positions",
                         std::to_string(b.positions.size()) + " values are not x, y, z triples");
        }
        const std::size_t n = b.count();
        if (!b.ids.empty() && b.ids.size() != n) {
            return error(
                ErrorCode::CountMismatch, "added_vertices.ids",
                std::to_string(b.ids.size()) + " ids for " + std::to_string(n) + " vertices");
        }
        if (b.ids.empty() && n > 0 && std::uint64_t(b.firstId) + n - 1 > 0xFFFFFFFFull) {
            return error(ErrorCode::OutOfRange, "added_vertices.first_id",
                         "ids first_id + count overflow 32 bits");
        }
        if (auto e = checkPositions(b.positions, "added_vertices.positions"))
            return e;
        if (auto e = checkExact(b.exact, n, "added_vertices.exact"))
            return e;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t id = b.idAt(i);
            auto field = [&] {
                return b.ids.empty() ? std::string("added_vertices.first_id")
                                     : indexed("added_vertices.ids", i);
            };
            const Slot s = existingVertex(id);
            if (s != kNoSlot && vertexRemains(s)) {
                return error(ErrorCode::DuplicateId, field(),
                             "vertex " + std::to_string(id) + " already exists in this mesh");
            }
            if (!_newVertices.insert(id, std::uint32_t(i))) {
                return error(ErrorCode::DuplicateId, field(),
                             "vertex " + std::to_string(id) + " is added twice");
            }
        }
        return std::nullopt;
    }

    CommandResult checkAddedEdges() {
        const EdgeBlockView& b = _d.addedEdges;
        if (b.endpoints.size() % 2 != 0) {
            return error(ErrorCode::CountMismatch, "added_edges.endpoints",
                         std::to_string(b.endpoints.size()) + " endpoints are not pairs");
        }
        const std::size_t n = b.count();
        if (!b.ids.empty() && b.ids.size() != n) {
            return error(ErrorCode::CountMismatch, "added_edges.ids",
                         std::to_string(b.ids.size()) + " ids for " + std::to_string(n) + " edges");
        }
        if (b.ids.empty() && n > 0 && std::uint64_t(b.firstId) + n - 1 > 0xFFFFFFFFull) {
            return error(ErrorCode::OutOfRange, "added_edges.first_id",
                         "ids first_id + count overflow 32 bits");
        }
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t id = b.idAt(i);
            auto idField = [&] {
                return b.ids.empty() ? std::string("added_edges.first_id")
                                     : indexed("added_edges.ids", i);
            };
            std::uint32_t refs[2];
            for (int k = 0; k < 2; ++k) {
                refs[k] = vertexRef(b.endpoints[2 * i + k]);
                if (refs[k] == kNoSlot) {
                    return error(ErrorCode::UnknownId, indexed("added_edges.endpoints", 2 * i + k),
                                 "vertex " + std::to_string(b.endpoints[2 * i + k]) +
                                     " does not exist in this mesh");
                }
            }
            if (refs[0] == refs[1]) {
                return error(ErrorCode::OutOfRange, indexed("added_edges.endpoints", 2 * i + 1),
                             "edge " + std::to_string(id) + " joins vertex " +
                                 std::to_string(b.endpoints[2 * i]) + " to itself");
            }
            if (remainingEdge(id) != kNoSlot) {
                return error(ErrorCode::DuplicateId, idField(),
                             "edge " + std::to_string(id) + " already exists in this mesh");
            }
            if (!_newEdgeIds.insert(id)) {
                return error(ErrorCode::DuplicateId, idField(),
                             "edge " + std::to_string(id) + " is added twice");
            }
            if (oldEdgeRemainsBetween(refs[0], refs[1]) ||
                !_newPairs.insert(pairKey(refs[0], refs[1]))) {
                return error(ErrorCode::DuplicateId, indexed("added_edges.endpoints", 2 * i),
                             "an edge between vertices " + std::to_string(b.endpoints[2 * i]) +
                                 " and " + std::to_string(b.endpoints[2 * i + 1]) +
                                 " exists already");
            }
        }
        return std::nullopt;
    }

    CommandResult checkAddedFaces() {
        const FaceBlockView& b = _d.addedFaces;
        std::size_t n = 0;
        if (b.uniformSize > 0) {
            if (b.uniformSize < 3) {
                return error(ErrorCode::OutOfRange, "added_faces.uniform_size",
                             "faces need at least 3 vertices, uniform_size is " +
                                 std::to_string(b.uniformSize));
            }
            if (b.vertexIds.size() % b.uniformSize != 0) {
                return error(ErrorCode::CountMismatch, "added_faces.vertex_ids",
                             std::to_string(b.vertexIds.size()) +
                                 " vertex ids are not a multiple of uniform_size " +
                                 std::to_string(b.uniformSize));
            }
            n = b.vertexIds.size() / b.uniformSize;
        } else {
            std::uint64_t total = 0;
            for (std::size_t i = 0; i < b.sizes.size(); ++i) {
                if (b.sizes[i] < 3) {
                    return error(
                        ErrorCode::OutOfRange, indexed("added_faces.sizes", i),
                        "face has " + std::to_string(b.sizes[i]) + " vertices, needs at least 3");
                }
                total += b.sizes[i];
            }
            if (total != b.vertexIds.size()) {
                return error(ErrorCode::CountMismatch, "added_faces.sizes",
                             "sizes add up to " + std::to_string(total) + " but " +
                                 std::to_string(b.vertexIds.size()) + " vertex ids were sent");
            }
            n = b.sizes.size();
        }
        if (!b.ids.empty() && b.ids.size() != n) {
            return error(ErrorCode::CountMismatch, "added_faces.ids",
                         std::to_string(b.ids.size()) + " ids for " + std::to_string(n) + " faces");
        }
        if (b.ids.empty() && n > 0 && std::uint64_t(b.firstId) + n - 1 > 0xFFFFFFFFull) {
            return error(ErrorCode::OutOfRange, "added_faces.first_id",
                         "ids first_id + count overflow 32 bits");
        }
        if (_plan)
            _plan->newEdgeAt.assign(b.vertexIds.size(), false);
        std::vector<std::uint32_t> refs;
        std::size_t offset = 0;
        std::uint64_t implicitCount = 0;
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t id = b.idAt(i);
            const std::size_t size = b.uniformSize > 0 ? b.uniformSize : b.sizes[i];
            refs.clear();
            for (std::size_t k = 0; k < size; ++k) {
                const std::uint32_t ref = vertexRef(b.vertexIds[offset + k]);
                if (ref == kNoSlot) {
                    return error(ErrorCode::UnknownId,
                                 indexed("added_faces.vertex_ids", offset + k),
                                 "vertex " + std::to_string(b.vertexIds[offset + k]) +
                                     " does not exist in this mesh");
                }
                refs.push_back(ref);
            }
            for (std::size_t k = 0; k < size; ++k) {
                if (refs[k] == refs[(k + 1) % size]) {
                    const std::size_t at = offset + (k + 1) % size;
                    return error(ErrorCode::OutOfRange, indexed("added_faces.vertex_ids", at),
                                 "face " + std::to_string(id) + " repeats vertex " +
                                     std::to_string(b.vertexIds[at]) + " consecutively");
                }
            }
            auto idField = [&] {
                return b.ids.empty() ? std::string("added_faces.first_id")
                                     : indexed("added_faces.ids", i);
            };
            if (remainingFace(id) != kNoSlot) {
                return error(ErrorCode::DuplicateId, idField(),
                             "face " + std::to_string(id) + " already exists in this mesh");
            }
            if (!_newFaceIds.insert(id)) {
                return error(ErrorCode::DuplicateId, idField(),
                             "face " + std::to_string(id) + " is added twice");
            }
            for (std::size_t k = 0; k < size; ++k) {
                const std::uint32_t a = refs[k], c = refs[(k + 1) % size];
                if (oldEdgeRemainsBetween(a, c) || !_newPairs.insert(pairKey(a, c))) {
                    continue;  // the edge exists (old, explicit, or implied earlier)
                }
                const std::uint64_t edgeId = std::uint64_t(b.firstImplicitEdgeId) + implicitCount;
                if (edgeId > 0xFFFFFFFFull) {
                    return error(ErrorCode::OutOfRange, "added_faces.first_implicit_edge_id",
                                 "implicit edge ids overflow 32 bits");
                }
                if (_newEdgeIds.contains(std::uint32_t(edgeId)) ||
                    remainingEdge(std::uint32_t(edgeId)) != kNoSlot) {
                    return error(ErrorCode::DuplicateId, "added_faces.first_implicit_edge_id",
                                 "implicit edge id " + std::to_string(edgeId) + " (face " +
                                     std::to_string(id) + ") is already used by an edge");
                }
                if (_plan)
                    _plan->newEdgeAt[offset + k] = true;
                ++implicitCount;
            }
            offset += size;
        }
        _implicitCount = implicitCount;
        return std::nullopt;
    }

    CommandResult checkMoves() {
        const VertexMovesView& m = _d.movedVertices;
        if (m.positions.size() != 3 * m.ids.size()) {
            return error(ErrorCode::CountMismatch, "moved_vertices.positions",
                         std::to_string(m.positions.size()) + " coordinates for " +
                             std::to_string(m.ids.size()) + " vertices (need 3 per vertex)");
        }
        if (auto e = checkPositions(m.positions, "moved_vertices.positions"))
            return e;
        if (auto e = checkExact(m.exact, m.ids.size(), "moved_vertices.exact"))
            return e;
        // Ascending ids (a dense block, or a client's sorted list) are distinct without a
        // set, whose fresh table cost more than the check when every vertex moves.
        const bool ascending =
            std::adjacent_find(m.ids.begin(), m.ids.end(), [](std::uint32_t a, std::uint32_t b) {
                return a >= b;
            }) == m.ids.end();
        KeySet seen(ascending ? 0 : m.ids.size());
        for (std::size_t i = 0; i < m.ids.size(); ++i) {
            if (vertexRef(m.ids[i]) == kNoSlot) {
                return error(ErrorCode::UnknownId, indexed("moved_vertices.ids", i),
                             "vertex " + std::to_string(m.ids[i]) + " does not exist in this mesh");
            }
            if (!ascending && !seen.insert(m.ids[i])) {
                return error(ErrorCode::DuplicateId, indexed("moved_vertices.ids", i),
                             "vertex " + std::to_string(m.ids[i]) + " is moved twice");
            }
        }
        return std::nullopt;
    }

    CommandResult checkIds(ElementKind kind, std::span<const std::uint32_t> ids,
                           const std::string& path) {
        for (std::size_t i = 0; i < ids.size(); ++i) {
            if (!existsAfter(kind, ids[i])) {
                return error(ErrorCode::UnknownId, indexed(path.c_str(), i),
                             std::string(kindName(kind)) + " " + std::to_string(ids[i]) +
                                 " does not exist in this mesh");
            }
        }
        return std::nullopt;
    }

    CommandResult checkAttributes() {
        for (std::size_t j = 0; j < _d.colors.size(); ++j) {
            const ColorAttributeView& c = _d.colors[j];
            const std::string base = indexed("colors", j);
            if (c.rgba.size() != c.ids.size()) {
                return error(ErrorCode::CountMismatch, base + ".rgba",
                             std::to_string(c.rgba.size()) + " colours for " +
                                 std::to_string(c.ids.size()) + " ids");
            }
            if (auto e = checkIds(c.kind, c.ids, base + ".ids"))
                return e;
        }
        for (std::size_t j = 0; j < _d.sizes.size(); ++j) {
            const SizeAttributeView& s = _d.sizes[j];
            const std::string base = indexed("sizes", j);
            if (s.kind == ElementKind::Face) {
                return error(ErrorCode::OutOfRange, base + ".kind",
                             "sizes apply to vertices and edges, not faces");
            }
            if (s.values.size() != s.ids.size()) {
                return error(ErrorCode::CountMismatch, base + ".values",
                             std::to_string(s.values.size()) + " sizes for " +
                                 std::to_string(s.ids.size()) + " ids");
            }
            for (std::size_t i = 0; i < s.values.size(); ++i) {
                if (!std::isfinite(s.values[i])) {
                    return error(ErrorCode::NotFinite, indexed((base + ".values").c_str(), i),
                                 "size is not a finite number");
                }
                if (s.values[i] < 0) {
                    return error(ErrorCode::OutOfRange, indexed((base + ".values").c_str(), i),
                                 "size " + std::to_string(s.values[i]) + " is negative");
                }
            }
            if (auto e = checkIds(s.kind, s.ids, base + ".ids"))
                return e;
        }
        for (std::size_t j = 0; j < _d.flags.size(); ++j) {
            const FlagAttributeView& f = _d.flags[j];
            const std::string base = indexed("flags", j);
            if (auto e = checkIds(f.kind, f.setIds, base + ".set_ids"))
                return e;
            if (auto e = checkIds(f.kind, f.clearedIds, base + ".cleared_ids"))
                return e;
        }
        for (std::size_t j = 0; j < _d.labels.size(); ++j) {
            const LabelAttributeView& l = _d.labels[j];
            const std::string base = indexed("labels", j);
            if (l.labels.size() != l.ids.size()) {
                return error(ErrorCode::CountMismatch, base + ".labels",
                             std::to_string(l.labels.size()) + " labels for " +
                                 std::to_string(l.ids.size()) + " ids");
            }
            if (auto e = checkIds(l.kind, l.ids, base + ".ids"))
                return e;
        }
        return std::nullopt;
    }

    const MeshGraph& _g;
    const GraphDiffView& _d;
    bool _base;  // false for a reset: the old graph does not count
    KeySet _removedFaces;
    KeySet _removedEdges;
    KeySet _removedVertices;
    IdToIndex _newVertices;
    AddedIds _newEdgeIds;
    AddedIds _newFaceIds;
    KeySet _newPairs;  // vertex-ref pairs of new edges (explicit and implicit)
    std::uint64_t _implicitCount = 0;
    DiffPlan* _plan;
    mutable std::vector<Slot> _cycle;
};

CommandResult MeshGraph::validate(const GraphDiffView& diff, DiffPlan* plan) const {
    CommandResult result;
    {
        Validation validation(*this, diff, plan);
        result = validation.run();
        if (plan)
            plan->implicitEdges = validation.implicitEdges();
    }
    if (plan && result)
        plan->newEdgeAt.clear();
    return result;
}

}  // namespace nb::viewer
