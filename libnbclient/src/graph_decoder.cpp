// GraphDiff -> nb::Graph with the viewer's rules. Used for snapshot replies and by the
// round-trip tests (the same rules the viewer implements from PROTOCOL.md).
#include <algorithm>
#include <cmath>
#include <string>

#include "graph_access.h"
#include "graph_encoder.h"
#include "proto_convert.h"
#include "nubuck/v1/graph.pb.h"

namespace nb::detail {

namespace {

namespace pb = nubuck::v1;
using A = GraphAccess;

Error fieldError(ErrorCode code, std::string field, std::string message) {
    return Error{code, std::move(message), "graph_diff." + std::move(field), 0};
}

std::string at(const char* name, std::size_t i) {
    return std::string(name) + "[" + std::to_string(i) + "]";
}

// Reads an id list given as first_id + count or as explicit ids.
template <class Block>
Result<std::vector<std::uint32_t>> blockIds(const Block& block, std::size_t count,
                                            const char* name) {
    std::vector<std::uint32_t> ids;
    if (block.ids_size() > 0) {
        if (static_cast<std::size_t>(block.ids_size()) != count) {
            return fieldError(ErrorCode::InvalidArgument, std::string(name) + ".ids",
                              "has " + std::to_string(block.ids_size()) + " ids for " +
                                  std::to_string(count) + " elements");
        }
        ids.assign(block.ids().begin(), block.ids().end());
    } else {
        for (std::size_t i = 0; i < count; ++i)
            ids.push_back(block.first_id() + i);
    }
    return ids;
}

// The attribute index of a wire kind (nb::ElementKind's value), -1 for none.
int kindIndex(pb::ElementKind kind) {
    const std::optional<ElementKind> k = fromProto(kind);
    return k ? static_cast<int>(*k) : -1;
}

bool aliveKind(const Graph& g, int kind, std::uint32_t id) {
    return kind == 0   ? A::vertexAlive(g, id)
           : kind == 1 ? A::edgeAlive(g, id)
                       : A::faceAlive(g, id);
}

// Reads the exact coordinates of element i. Three empty texts mean "no exact value" (a
// block mixing exact and double-only vertices, e.g. in a snapshot); returns false then.
Result<bool> readExact(const google::protobuf::RepeatedPtrField<pb::Rational>& exact, std::size_t i,
                       const std::string& field, ExactPoint3& out) {
    const std::string* text[3];
    for (int c = 0; c < 3; ++c)
        text[c] = &exact[static_cast<int>(3 * i + c)].value();
    if (text[0]->empty() && text[1]->empty() && text[2]->empty())
        return false;
    Rational* coords[3] = {&out.x, &out.y, &out.z};
    for (int c = 0; c < 3; ++c) {
        auto r = Rational::parse(*text[c]);
        if (!r) {
            return fieldError(ErrorCode::InvalidArgument, at(field.c_str(), 3 * i + c),
                              r.error().message);
        }
        *coords[c] = r.value();
    }
    return true;
}

// Step 1: removed faces, edges and vertices, in that order.
Result<void> applyRemovals(Graph& g, const pb::GraphDiff& diff) {
    for (int i = 0; i < diff.removed_faces_size(); ++i) {
        FaceId f{diff.removed_faces(i)};
        if (!g.contains(f))
            return fieldError(ErrorCode::UnknownId, at("removed_faces", i),
                              "face " + std::to_string(f.value()) + " does not exist");
        g.removeFace(f);
    }
    for (int i = 0; i < diff.removed_edges_size(); ++i) {
        EdgeId e{diff.removed_edges(i)};
        if (!g.contains(e))
            return fieldError(ErrorCode::UnknownId, at("removed_edges", i),
                              "edge " + std::to_string(e.value()) + " does not exist");
        g.removeEdge(e);
    }
    for (int i = 0; i < diff.removed_vertices_size(); ++i) {
        VertexId v{diff.removed_vertices(i)};
        if (!g.contains(v)) {
            return fieldError(ErrorCode::UnknownId, at("removed_vertices", i),
                              "vertex " + std::to_string(v.value()) + " does not exist");
        }
        g.removeVertex(v);
    }
    return {};
}

// A dense block above every id so far, without exact text: checked and added in one pass.
Result<void> addDenseVertices(Graph& g, const pb::VertexBlock& vb, std::size_t vCount) {
    const std::span<const double> xyz(vb.positions().data(), 3 * vCount);
    for (std::size_t k = 0; k < xyz.size(); ++k) {
        if (!std::isfinite(xyz[k])) {
            return fieldError(ErrorCode::NotFinite, at("added_vertices.positions", 3 * (k / 3)),
                              "position is NaN or infinite");
        }
    }
    A::appendVertices(g, vb.first_id(), xyz);
    return {};
}

// Any other vertex block: vertex by vertex, at the ids it names, exact when it says so.
Result<void> addVerticesOneByOne(Graph& g, const pb::VertexBlock& vb, std::size_t vCount) {
    auto vIds = blockIds(vb, vCount, "added_vertices");
    if (!vIds)
        return vIds.error();
    if (vCount > 0) {
        // Room for the block at once (a snapshot holds whole meshes), unless its ids are
        // far sparser than its count: those grow as they come.
        const std::size_t bound = std::size_t{*std::max_element(vIds->begin(), vIds->end())} + 1;
        if (bound <= std::size_t{g.vertexIdBound()} + 2 * vCount + 1024)
            A::reserveVertices(g, bound, vCount);
    }
    for (std::size_t i = 0; i < vCount; ++i) {
        Vec3 p{vb.positions(3 * i), vb.positions(3 * i + 1), vb.positions(3 * i + 2)};
        if (!p.isFinite()) {
            return fieldError(ErrorCode::NotFinite, at("added_vertices.positions", 3 * i),
                              "position is NaN or infinite");
        }
        VertexId id{(*vIds)[i]};
        if (g.contains(id)) {
            return fieldError(ErrorCode::DuplicateId, at("added_vertices.ids", i),
                              "vertex " + std::to_string(id.value()) + " exists");
        }
        ExactPoint3 e;
        auto hasExact = vb.exact_size() > 0 ? readExact(vb.exact(), i, "added_vertices.exact", e)
                                            : Result<bool>(false);
        if (!hasExact)
            return hasExact.error();
        if (hasExact.value()) {
            g.insertVertex(id, e);
        } else {
            g.insertVertex(id, p);
        }
    }
    return {};
}

// Step 2: the added vertices.
Result<void> applyAddedVertices(Graph& g, const pb::GraphDiff& diff) {
    const auto& vb = diff.added_vertices();
    if (vb.positions_size() % 3 != 0) {
        return fieldError(ErrorCode::InvalidArgument, "added_vertices.positions",
                          "is not a multiple of 3");
    }
    std::size_t vCount = vb.positions_size() / 3;
    if (vb.exact_size() != 0 && static_cast<std::size_t>(vb.exact_size()) != 3 * vCount) {
        return fieldError(ErrorCode::InvalidArgument, "added_vertices.exact",
                          "must be empty or 3 per vertex");
    }
    // A dense block above every id so far and without exact text (a snapshot of a point
    // set, a first upload) is checked and added in one pass; anything else vertex by vertex.
    const bool dense = vCount > 0 && vb.ids_size() == 0 && vb.exact_size() == 0 &&
                       vb.first_id() >= g.vertexIdBound() &&
                       std::uint64_t{vb.first_id()} + vCount < 0xffffffffull;
    if (dense)
        return addDenseVertices(g, vb, vCount);
    return addVerticesOneByOne(g, vb, vCount);
}

// Step 3: the added edges.
Result<void> applyAddedEdges(Graph& g, const pb::GraphDiff& diff) {
    const auto& eb = diff.added_edges();
    if (eb.endpoints_size() % 2 != 0) {
        return fieldError(ErrorCode::InvalidArgument, "added_edges.endpoints",
                          "is not a multiple of 2");
    }
    std::size_t eCount = eb.endpoints_size() / 2;
    auto eIds = blockIds(eb, eCount, "added_edges");
    if (!eIds)
        return eIds.error();
    for (std::size_t i = 0; i < eCount; ++i) {
        VertexId u{eb.endpoints(2 * i)}, v{eb.endpoints(2 * i + 1)};
        EdgeId id{(*eIds)[i]};
        for (VertexId w : {u, v}) {
            if (!g.contains(w)) {
                return fieldError(ErrorCode::UnknownId, at("added_edges.endpoints", 2 * i),
                                  "vertex " + std::to_string(w.value()) + " does not exist");
            }
        }
        if (g.contains(id) || u == v || g.findEdge(u, v)) {
            return fieldError(
                ErrorCode::DuplicateId, at("added_edges.ids", i),
                "edge " + std::to_string(id.value()) + " exists, is a loop, or duplicates an edge");
        }
        g.insertEdge(id, u, v);
    }
    return {};
}

// Step 4: the added faces, with their implicit edges (PROTOCOL.md "Implicit edges").
Result<void> applyAddedFaces(Graph& g, const pb::GraphDiff& diff) {
    const auto& fb = diff.added_faces();
    std::size_t fCount = 0;
    if (fb.uniform_size() > 0) {
        if (fb.vertex_ids_size() % fb.uniform_size() != 0) {
            return fieldError(ErrorCode::InvalidArgument, "added_faces.vertex_ids",
                              "is not a multiple of uniform_size");
        }
        fCount = fb.vertex_ids_size() / fb.uniform_size();
    } else {
        std::size_t total = 0;
        for (std::uint32_t s : fb.sizes())
            total += s;
        if (total != static_cast<std::size_t>(fb.vertex_ids_size())) {
            return fieldError(ErrorCode::InvalidArgument, "added_faces.sizes",
                              "sizes do not add up to vertex_ids");
        }
        fCount = fb.sizes_size();
    }
    auto fIds = blockIds(fb, fCount, "added_faces");
    if (!fIds)
        return fIds.error();
    std::uint32_t nextImplicit = fb.first_implicit_edge_id();
    std::size_t offset = 0;
    std::vector<VertexId> cycle;
    for (std::size_t i = 0; i < fCount; ++i) {
        std::size_t size = fb.uniform_size() > 0 ? fb.uniform_size() : fb.sizes(i);
        cycle.clear();
        for (std::size_t j = 0; j < size; ++j)
            cycle.emplace_back(fb.vertex_ids(offset + j));
        for (std::size_t j = 0; j < size; ++j) {
            if (!g.contains(cycle[j])) {
                return fieldError(ErrorCode::UnknownId, at("added_faces.vertex_ids", offset + j),
                                  "vertex " + std::to_string(cycle[j].value()) + " does not exist");
            }
        }
        // Implicit edges first, in cycle order, then the face finds them.
        for (std::size_t j = 0; j < size && size >= 3; ++j) {
            VertexId u = cycle[j], v = cycle[(j + 1) % size];
            if (u != v && !g.findEdge(u, v)) {
                if (g.contains(EdgeId{nextImplicit})) {
                    return fieldError(ErrorCode::DuplicateId, "added_faces.first_implicit_edge_id",
                                      "implicit edge " + std::to_string(nextImplicit) + " exists");
                }
                g.insertEdge(EdgeId{nextImplicit++}, u, v);
            }
        }
        try {
            g.insertFace(FaceId{(*fIds)[i]}, cycle);
        } catch (const Exception& e) {
            return fieldError(e.error().code, at("added_faces.vertex_ids", offset),
                              e.error().message);
        }
        offset += size;
    }
    return {};
}

// Step 5: the moved vertices (sparse, or a dense block of protocol 1.1).
Result<void> applyMoves(Graph& g, const pb::GraphDiff& diff) {
    const auto& mv = diff.moved_vertices();
    // A dense block (protocol 1.1) lists no ids: they are first_id, first_id + 1, ...
    const bool denseMoves = mv.ids_size() == 0 && mv.positions_size() > 0;
    const int moves = denseMoves ? mv.positions_size() / 3 : mv.ids_size();
    if (mv.positions_size() != 3 * moves ||
        (mv.exact_size() != 0 && mv.exact_size() != 3 * moves)) {
        return fieldError(ErrorCode::InvalidArgument, "moved_vertices",
                          "needs 3 positions (and 0 or 3 exact values) per id");
    }
    if (denseMoves && std::uint64_t(mv.first_id()) + std::uint64_t(moves) - 1 > 0xFFFFFFFFull) {
        return fieldError(ErrorCode::InvalidArgument, "moved_vertices.first_id",
                          "ids first_id + count overflow 32 bits");
    }
    for (int i = 0; i < moves; ++i) {
        VertexId id{denseMoves ? mv.first_id() + std::uint32_t(i) : mv.ids(i)};
        if (!g.contains(id))
            return fieldError(ErrorCode::UnknownId, at("moved_vertices.ids", i),
                              "vertex " + std::to_string(id.value()) + " does not exist");
        Vec3 p{mv.positions(3 * i), mv.positions(3 * i + 1), mv.positions(3 * i + 2)};
        if (!p.isFinite())
            return fieldError(ErrorCode::NotFinite, at("moved_vertices.positions", 3 * i),
                              "position is NaN or infinite");
        ExactPoint3 e;
        auto hasExact = mv.exact_size() > 0 ? readExact(mv.exact(), i, "moved_vertices.exact", e)
                                            : Result<bool>(false);
        if (!hasExact)
            return hasExact.error();
        if (hasExact.value()) {
            g.setPosition(id, e);
        } else {
            g.setPosition(id, p);
        }
    }
    return {};
}

// Step 6: the attribute blocks: colours, sizes, flags, labels.
Result<void> applyColors(Graph& g, const pb::GraphDiff& diff) {
    for (int a = 0; a < diff.colors_size(); ++a) {
        const auto& attr = diff.colors(a);
        int k = kindIndex(attr.kind());
        std::string field = at("colors", a);
        if (k < 0 || attr.ids_size() != attr.rgba_size()) {
            return fieldError(ErrorCode::InvalidArgument, field, "bad kind or count");
        }
        for (int i = 0; i < attr.ids_size(); ++i) {
            std::uint32_t id = attr.ids(i);
            if (!aliveKind(g, k, id))
                return fieldError(ErrorCode::UnknownId, field + ".ids[" + std::to_string(i) + "]",
                                  "element " + std::to_string(id) + " does not exist");
            if (k == 0)
                A::setVertexRgba(g, id, attr.rgba(i));
            if (k == 1)
                A::setEdgeRgba(g, id, attr.rgba(i));
            if (k == 2)
                A::setFaceRgba(g, id, attr.rgba(i));
        }
    }
    return {};
}

Result<void> applySizes(Graph& g, const pb::GraphDiff& diff) {
    for (int a = 0; a < diff.sizes_size(); ++a) {
        const auto& attr = diff.sizes(a);
        int k = kindIndex(attr.kind());
        std::string field = at("sizes", a);
        if (k < 0 || k > 1 || attr.ids_size() != attr.values_size()) {
            return fieldError(ErrorCode::InvalidArgument, field, "bad kind or count");
        }
        for (int i = 0; i < attr.ids_size(); ++i) {
            std::uint32_t id = attr.ids(i);
            float value = attr.values(i);
            if (!aliveKind(g, k, id))
                return fieldError(ErrorCode::UnknownId, field,
                                  "element " + std::to_string(id) + " does not exist");
            if (!std::isfinite(value) || value < 0)
                return fieldError(ErrorCode::NotFinite, field, "size must be finite and >= 0");
            if (k == 0)
                g.setSize(VertexId{id}, value);
            if (k == 1)
                g.setSize(EdgeId{id}, value);
        }
    }
    return {};
}

Result<void> applyFlags(Graph& g, const pb::GraphDiff& diff) {
    for (int a = 0; a < diff.flags_size(); ++a) {
        const auto& attr = diff.flags(a);
        int k = kindIndex(attr.kind());
        std::string field = at("flags", a);
        if (k < 0 ||
            (attr.flag() != pb::ELEMENT_FLAG_VISIBLE && attr.flag() != pb::ELEMENT_FLAG_MASKED)) {
            return fieldError(ErrorCode::InvalidArgument, field, "bad kind or flag");
        }
        bool visibleFlag = attr.flag() == pb::ELEMENT_FLAG_VISIBLE;
        for (int pass = 0; pass < 2; ++pass) {
            const auto& ids = pass == 0 ? attr.set_ids() : attr.cleared_ids();
            for (std::uint32_t id : ids) {
                if (!aliveKind(g, k, id))
                    return fieldError(ErrorCode::UnknownId, field,
                                      "element " + std::to_string(id) + " does not exist");
                bool on = pass == 0;
                if (k == 0)
                    visibleFlag ? g.setVisible(VertexId{id}, on) : g.setMasked(VertexId{id}, on);
                if (k == 1)
                    visibleFlag ? g.setVisible(EdgeId{id}, on) : g.setMasked(EdgeId{id}, on);
                if (k == 2)
                    visibleFlag ? g.setVisible(FaceId{id}, on) : g.setMasked(FaceId{id}, on);
            }
        }
    }
    return {};
}

Result<void> applyLabels(Graph& g, const pb::GraphDiff& diff) {
    for (int a = 0; a < diff.labels_size(); ++a) {
        const auto& attr = diff.labels(a);
        int k = kindIndex(attr.kind());
        std::string field = at("labels", a);
        if (k < 0 || attr.ids_size() != attr.labels_size()) {
            return fieldError(ErrorCode::InvalidArgument, field, "bad kind or count");
        }
        for (int i = 0; i < attr.ids_size(); ++i) {
            std::uint32_t id = attr.ids(i);
            if (!aliveKind(g, k, id))
                return fieldError(ErrorCode::UnknownId, field,
                                  "element " + std::to_string(id) + " does not exist");
            if (k == 0)
                g.setLabel(VertexId{id}, attr.labels(i));
            if (k == 1)
                g.setLabel(EdgeId{id}, attr.labels(i));
            if (k == 2)
                g.setLabel(FaceId{id}, attr.labels(i));
        }
    }
    return {};
}

// The steps in the order the viewer applies them; the first error stops.
Result<void> applyTo(Graph& g, const pb::GraphDiff& diff) {
    if (diff.reset())
        g.clear();
    using Step = Result<void> (*)(Graph&, const pb::GraphDiff&);
    for (Step step : {applyRemovals, applyAddedVertices, applyAddedEdges, applyAddedFaces,
                      applyMoves, applyColors, applySizes, applyFlags, applyLabels}) {
        if (auto r = step(g, diff); !r)
            return r;
    }
    return {};
}

}  // namespace

Result<void> applyGraphDiff(Graph& graph, const pb::GraphDiff& diff) {
    // All or nothing: work on a copy.
    Graph work(graph);
    try {
        if (auto r = applyTo(work, diff); !r)
            return r;
    } catch (const Exception& e) {
        return Error{e.error().code, e.error().message, "graph_diff", 0};
    }
    graph = std::move(work);
    return {};
}

}  // namespace nb::detail
