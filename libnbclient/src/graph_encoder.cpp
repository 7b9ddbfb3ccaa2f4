// Graph deltas to GraphDiff chunks (the only place that writes graph protobufs).
#include "graph_encoder.h"

#include <algorithm>
#include <unordered_map>
#include <utility>

#include "graph_access.h"
#include "proto_convert.h"
#include "nubuck/v1/envelope.pb.h"

namespace nb::detail {

namespace {

namespace pb = nubuck::v1;
using A = GraphAccess;

constexpr std::size_t kEnvelopeOverhead = 32;

// Attributes are kept per kind index, which is nb::ElementKind's value.
pb::ElementKind wireKind(int kind) {
    return toProto(static_cast<ElementKind>(kind));
}

// A set of ids: a bitmap when dense, a hash map when sparse. Values: 0 absent.
class IdMarks {
public:
    IdMarks(std::size_t expected, std::uint32_t bound)
        : _dense(expected > bound / 32), _bits(_dense ? bound : 0, 0) {}
    std::uint8_t get(std::uint32_t id) const {
        if (_dense)
            return id < _bits.size() ? _bits[id] : 0;
        auto it = _map.find(id);
        return it == _map.end() ? 0 : it->second;
    }
    void set(std::uint32_t id, std::uint8_t value) {
        if (_dense) {
            _bits[id] = value;
        } else {
            _map[id] = value;
        }
    }

private:
    bool _dense;
    std::vector<std::uint8_t> _bits;
    std::unordered_map<std::uint32_t, std::uint8_t> _map;
};

void putIds(google::protobuf::RepeatedField<std::uint32_t>* ids, std::uint32_t* firstId,
            const std::vector<std::uint32_t>& list) {
    bool contiguous = true;
    for (std::size_t i = 1; i < list.size() && contiguous; ++i) {
        contiguous = list[i] == list[0] + i;
    }
    if (contiguous) {
        *firstId = list.empty() ? 0 : list[0];
    } else {
        *firstId = 0;
        ids->Add(list.begin(), list.end());
    }
}

// Writes GraphDiff chunks: blocks are filled element by element and flushed into a new
// chunk before the running size passes the target, or when a block's exactness changes
// (a block carries exact values for all its vertices or for none).
class ChunkWriter {
public:
    ChunkWriter(std::uint32_t mesh, std::uint32_t update, std::size_t target,
                const pb::UpdateTotals& totals, bool denseMoves)
        : _mesh(mesh), _update(update), _target(target), _totals(totals), _denseMoves(denseMoves) {
        begin();
    }

    pb::GraphDiff& diff() { return *_diff; }
    void reserve(std::size_t bytes) {
        if (_bytes + bytes > _target && _bytes > kEnvelopeOverhead) {
            flush();
            begin();
        }
        _bytes += bytes;
    }
    // The face block's implicit edge counter for this chunk.
    bool haveImplicit = false;
    std::uint32_t nextImplicit = 0;

    void addVertex(const Graph& g, std::uint32_t id) {
        const ExactPoint3* exact = A::exact(g, id);
        int mode = exact ? 1 : 0;
        std::size_t bytes = 29 + (exact ? exactBytes(*exact) : 0);
        if (_vertexMode >= 0 && _vertexMode != mode) {
            flush();
            begin();
        }
        reserve(bytes);
        _vertexMode = mode;
        _vertexIds.push_back(id);
        const Vec3& p = A::position(g, id);
        auto* block = _diff->mutable_added_vertices();
        block->add_positions(p.x);
        block->add_positions(p.y);
        block->add_positions(p.z);
        if (exact) {
            for (const Rational* r : {&exact->x, &exact->y, &exact->z}) {
                block->add_exact()->set_value(r->text());
            }
        }
    }

    // `accounted`: the caller reserved the bytes already (edges inside a face's budget).
    void addEdge(const Graph& g, std::uint32_t id, bool accounted = false) {
        if (!accounted)
            reserve(15);
        auto ends = A::ends(g, id);
        _edgeIds.push_back(id);
        auto* block = _diff->mutable_added_edges();
        block->add_endpoints(ends[0].value());
        block->add_endpoints(ends[1].value());
    }

    void addFace(std::span<const VertexId> cycle, std::uint32_t id) {
        _faceIds.push_back(id);
        _faceSizes.push_back(static_cast<std::uint32_t>(cycle.size()));
        auto* block = _diff->mutable_added_faces();
        for (VertexId v : cycle)
            block->add_vertex_ids(v.value());
    }

    void addMove(const Graph& g, std::uint32_t id) {
        const ExactPoint3* exact = A::exact(g, id);
        int mode = exact ? 1 : 0;
        if (_moveMode >= 0 && _moveMode != mode) {
            flush();
            begin();
        }
        reserve(29 + (exact ? exactBytes(*exact) : 0));
        _moveMode = mode;
        auto* moves = _diff->mutable_moved_vertices();
        _moveIds.push_back(id);
        const Vec3& p = A::position(g, id);
        moves->add_positions(p.x);
        moves->add_positions(p.y);
        moves->add_positions(p.z);
        if (exact) {
            for (const Rational* r : {&exact->x, &exact->y, &exact->z}) {
                moves->add_exact()->set_value(r->text());
            }
        }
    }

    void flush() {
        if (_bytes == kEnvelopeOverhead && !_diff->reset())
            return;
        if (!_vertexIds.empty()) {
            auto* b = _diff->mutable_added_vertices();
            std::uint32_t first = 0;
            putIds(b->mutable_ids(), &first, _vertexIds);
            b->set_first_id(first);
        }
        if (!_edgeIds.empty()) {
            auto* b = _diff->mutable_added_edges();
            std::uint32_t first = 0;
            putIds(b->mutable_ids(), &first, _edgeIds);
            b->set_first_id(first);
        }
        if (!_moveIds.empty()) {
            auto* m = _diff->mutable_moved_vertices();
            std::uint32_t first = 0;
            if (_denseMoves && _moveIds.size() >= kDenseMovesMinVertices) {
                putIds(m->mutable_ids(), &first, _moveIds);
                m->set_first_id(first);
            } else {
                m->mutable_ids()->Add(_moveIds.begin(), _moveIds.end());
            }
        }
        if (!_faceIds.empty()) {
            auto* b = _diff->mutable_added_faces();
            std::uint32_t first = 0;
            putIds(b->mutable_ids(), &first, _faceIds);
            b->set_first_id(first);
            bool uniform = true;
            for (std::uint32_t s : _faceSizes)
                uniform = uniform && s == _faceSizes[0];
            if (uniform) {
                b->set_uniform_size(_faceSizes[0]);
            } else {
                b->mutable_sizes()->Add(_faceSizes.begin(), _faceSizes.end());
            }
            if (haveImplicit)
                b->set_first_implicit_edge_id(_firstImplicit);
        }
        // A chunk is serialized as soon as the next one exists (then more follow), so only
        // one chunk is ever held as a message beside the encoded bytes.
        serializeHeld(true);
        _held = std::move(_envelope);
        _holding = true;
    }

    /// Changes whenever a new chunk starts (attribute messages are per chunk).
    std::uint64_t generation() const { return _generation; }

    void setFirstImplicit(std::uint32_t id) {
        haveImplicit = true;
        _firstImplicit = id;
        nextImplicit = id;
    }

    std::vector<std::string> finish() {
        flush();
        serializeHeld(false);
        return std::move(_out);
    }

private:
    void serializeHeld(bool moreFollows) {
        if (!_holding)
            return;
        _held.mutable_graph_diff()->set_more_follows(moreFollows);
        // The first of several chunks tells the viewer what the whole update adds.
        if (moreFollows && _out.empty())
            *_held.mutable_graph_diff()->mutable_totals() = _totals;
        _out.emplace_back();
        _held.SerializeToString(&_out.back());
        _held.Clear();
        _holding = false;
    }

    static std::size_t exactBytes(const ExactPoint3& e) {
        return e.x.text().size() + e.y.text().size() + e.z.text().size() + 12;
    }

    void begin() {
        ++_generation;
        _envelope = pb::Envelope();
        _diff = _envelope.mutable_graph_diff();
        _diff->set_mesh(_mesh);
        _diff->set_update(_update);
        _bytes = kEnvelopeOverhead;
        _vertexIds.clear();
        _edgeIds.clear();
        _faceIds.clear();
        _faceSizes.clear();
        _moveIds.clear();
        _vertexMode = -1;
        _moveMode = -1;
        haveImplicit = false;
    }

    std::uint32_t _mesh, _update;
    std::size_t _target;
    pb::UpdateTotals _totals;
    bool _denseMoves;
    pb::Envelope _envelope;
    pb::GraphDiff* _diff = nullptr;
    std::size_t _bytes = 0;
    std::vector<std::uint32_t> _vertexIds, _edgeIds, _faceIds, _faceSizes, _moveIds;
    int _vertexMode = -1, _moveMode = -1;
    std::uint32_t _firstImplicit = 0;
    std::uint64_t _generation = 0;
    pb::Envelope _held;  // the last flushed chunk, serialized once it is known whether more follow
    bool _holding = false;
    std::vector<std::string> _out;
};

// Edge decisions during encoding.
enum : std::uint8_t { kEdgeNew = 1, kEdgeDeferred = 2, kEdgeSent = 3 };

// The edge {u, v} of a face corner. A graph built face by face numbers its edges in cycle
// order, exactly as the implicit rule does, so the corner's edge is most often the next
// implicit id: checking that one edge's ends first spares the search of u's rotation
// (a graph has at most one edge {u, v}).
std::uint32_t edgeOf(const Graph& g, const ChunkWriter& w, VertexId u, VertexId v) {
    if (w.haveImplicit && w.nextImplicit < g.edgeIdBound() && A::edgeAlive(g, w.nextImplicit)) {
        auto ends = A::ends(g, w.nextImplicit);
        if ((ends[0] == u && ends[1] == v) || (ends[0] == v && ends[1] == u))
            return w.nextImplicit;
    }
    return g.findEdge(u, v)->value();
}

}  // namespace

std::vector<std::string> encodeGraphDelta(const Graph& g, const GraphDelta& d, std::uint32_t mesh,
                                          std::uint32_t update, std::size_t target,
                                          bool denseMoves) {
    pb::UpdateTotals totals;
    totals.set_vertices(std::uint32_t(d.addedVertices.size()));
    totals.set_edges(std::uint32_t(d.addedEdges.size()));
    totals.set_faces(std::uint32_t(d.addedFaces.size()));
    std::uint64_t triangles = 0;
    for (std::uint32_t f : d.addedFaces)
        triangles += A::cycle(g, f).size() - 2;
    totals.set_triangles(std::uint32_t(std::min<std::uint64_t>(triangles, 0xFFFFFFFFu)));
    ChunkWriter w(mesh, update, target, totals, denseMoves);
    if (d.reset)
        w.diff().set_reset(true);

    for (std::uint32_t id : d.removedFaces) {
        w.reserve(5);
        w.diff().add_removed_faces(id);
    }
    for (std::uint32_t id : d.removedEdges) {
        w.reserve(5);
        w.diff().add_removed_edges(id);
    }
    for (std::uint32_t id : d.removedVertices) {
        w.reserve(5);
        w.diff().add_removed_vertices(id);
    }
    for (std::uint32_t id : d.addedVertices)
        w.addVertex(g, id);

    // Added edges used by an added face wait for the face phase, where most become
    // implicit; the rest go out now.
    IdMarks addedFaces(d.addedFaces.size(), g.faceIdBound());
    for (std::uint32_t f : d.addedFaces)
        addedFaces.set(f, 1);
    IdMarks edges(d.addedEdges.size(), g.edgeIdBound());
    for (std::uint32_t e : d.addedEdges) {
        auto faces = A::edgeFaces(g, e);
        bool implied = (faces[0] != kNoFace && addedFaces.get(faces[0])) ||
                       (faces[1] != kNoFace && addedFaces.get(faces[1]));
        if (implied) {
            edges.set(e, kEdgeDeferred);
        } else {
            edges.set(e, kEdgeSent);
            w.addEdge(g, e);
        }
    }

    for (std::uint32_t f : d.addedFaces) {
        auto cycle = A::cycle(g, f);
        // Worst case: the face plus an explicit edge per corner, so the face and the edges
        // it decides land in the same chunk.
        w.reserve(10 + 20 * cycle.size());
        for (std::size_t i = 0; i < cycle.size(); ++i) {
            VertexId u = cycle[i];
            VertexId v = cycle[(i + 1) % cycle.size()];
            std::uint32_t e = edgeOf(g, w, u, v);
            if (edges.get(e) != kEdgeDeferred)
                continue;
            auto ends = A::ends(g, e);
            bool oriented = ends[0] == u && ends[1] == v;
            if (!w.haveImplicit && oriented)
                w.setFirstImplicit(e);
            if (w.haveImplicit && oriented && e == w.nextImplicit) {
                ++w.nextImplicit;
            } else {
                w.addEdge(g, e, true);
            }
            edges.set(e, kEdgeSent);
        }
        w.addFace(cycle, f);
    }

    for (std::uint32_t id : d.movedVertices)
        w.addMove(g, id);

    // Attribute messages are opened per chunk: a long list spreads over several chunks.
    for (int k = 0; k < 3; ++k) {
        pb::ColorAttribute* attr = nullptr;
        std::uint64_t generation = 0;
        for (std::uint32_t id : d.colors[k]) {
            w.reserve(9);
            if (!attr || generation != w.generation()) {
                attr = w.diff().add_colors();
                attr->set_kind(wireKind(k));
                generation = w.generation();
            }
            attr->add_ids(id);
            attr->add_rgba(k == 0   ? A::vertexColor(g, id)
                           : k == 1 ? A::edgeColor(g, id)
                                    : A::faceColor(g, id));
        }
    }
    for (int k = 0; k < 2; ++k) {
        pb::SizeAttribute* attr = nullptr;
        std::uint64_t generation = 0;
        for (std::uint32_t id : d.sizes[k]) {
            w.reserve(9);
            if (!attr || generation != w.generation()) {
                attr = w.diff().add_sizes();
                attr->set_kind(wireKind(k));
                generation = w.generation();
            }
            attr->add_ids(id);
            attr->add_values(k == 0 ? A::vertexSize(g, id) : A::edgeSize(g, id));
        }
    }
    for (int k = 0; k < 3; ++k) {
        pb::FlagAttribute* visible = nullptr;
        pb::FlagAttribute* masked = nullptr;
        std::uint64_t generation = 0;
        for (std::uint32_t id : d.flags[k]) {
            w.reserve(10);
            if (!visible || generation != w.generation()) {
                visible = w.diff().add_flags();
                visible->set_kind(wireKind(k));
                visible->set_flag(pb::ELEMENT_FLAG_VISIBLE);
                masked = w.diff().add_flags();
                masked->set_kind(wireKind(k));
                masked->set_flag(pb::ELEMENT_FLAG_MASKED);
                generation = w.generation();
            }
            std::uint8_t flags = k == 0   ? A::vertexFlags(g, id)
                                 : k == 1 ? A::edgeFlags(g, id)
                                          : A::faceFlags(g, id);
            if (A::visible(flags)) {
                visible->add_set_ids(id);
            } else {
                visible->add_cleared_ids(id);
            }
            if (A::masked(flags)) {
                masked->add_set_ids(id);
            } else {
                masked->add_cleared_ids(id);
            }
        }
    }
    for (int k = 0; k < 3; ++k) {
        pb::LabelAttribute* attr = nullptr;
        std::uint64_t generation = 0;
        for (std::uint32_t id : d.labels[k]) {
            const std::string* label = A::label(g, k, id);
            w.reserve(7 + (label ? label->size() : 0));
            if (!attr || generation != w.generation()) {
                attr = w.diff().add_labels();
                attr->set_kind(wireKind(k));
                generation = w.generation();
            }
            attr->add_ids(id);
            attr->add_labels(label ? *label : std::string());
        }
    }
    return w.finish();
}

}  // namespace nb::detail
