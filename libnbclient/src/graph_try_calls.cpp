// The `try...` forms of the nb::Graph calls whose plain form checks its arguments first
// and throws nb::Exception before it changes anything: one helper turns the throw into
// the returned error, so the two forms cannot disagree.
#include "nb/graph.h"

namespace nb {

namespace {

template <class Call>
Result<void> caught(Call&& call) {
    try {
        call();
        return {};
    } catch (const Exception& e) {
        return e.error();
    }
}

}  // namespace

Result<void> Graph::tryInsertVertex(VertexId id, const Vec3& position) {
    return caught([&] { insertVertex(id, position); });
}
Result<void> Graph::tryInsertVertex(VertexId id, const ExactPoint3& position) {
    return caught([&] { insertVertex(id, position); });
}
Result<void> Graph::tryRemoveVertex(VertexId vertex) {
    return caught([&] { removeVertex(vertex); });
}
Result<void> Graph::tryInsertEdge(EdgeId id, VertexId u, VertexId v) {
    return caught([&] { insertEdge(id, u, v); });
}
Result<void> Graph::tryRemoveEdge(EdgeId edge) {
    return caught([&] { removeEdge(edge); });
}
Result<void> Graph::trySetRotation(VertexId vertex, std::span<const VertexId> ccwNeighbours) {
    return caught([&] { setRotation(vertex, ccwNeighbours); });
}
Result<void> Graph::tryInsertFace(FaceId id, std::span<const VertexId> cycle) {
    return caught([&] { insertFace(id, cycle); });
}
Result<void> Graph::tryRemoveFace(FaceId face) {
    return caught([&] { removeFace(face); });
}

Result<void> Graph::trySetColor(VertexId vertex, const Color& color) {
    return caught([&] { setColor(vertex, color); });
}
Result<void> Graph::trySetColor(EdgeId edge, const Color& color) {
    return caught([&] { setColor(edge, color); });
}
Result<void> Graph::trySetColor(FaceId face, const Color& color) {
    return caught([&] { setColor(face, color); });
}
Result<void> Graph::trySetSize(VertexId vertex, float size) {
    return caught([&] { setSize(vertex, size); });
}
Result<void> Graph::trySetSize(EdgeId edge, float size) {
    return caught([&] { setSize(edge, size); });
}
Result<void> Graph::trySetVisible(VertexId vertex, bool visible) {
    return caught([&] { setVisible(vertex, visible); });
}
Result<void> Graph::trySetVisible(EdgeId edge, bool visible) {
    return caught([&] { setVisible(edge, visible); });
}
Result<void> Graph::trySetVisible(FaceId face, bool visible) {
    return caught([&] { setVisible(face, visible); });
}
Result<void> Graph::trySetMasked(VertexId vertex, bool masked) {
    return caught([&] { setMasked(vertex, masked); });
}
Result<void> Graph::trySetMasked(EdgeId edge, bool masked) {
    return caught([&] { setMasked(edge, masked); });
}
Result<void> Graph::trySetMasked(FaceId face, bool masked) {
    return caught([&] { setMasked(face, masked); });
}
Result<void> Graph::trySetLabel(VertexId vertex, std::string label) {
    return caught([&] { setLabel(vertex, std::move(label)); });
}
Result<void> Graph::trySetLabel(EdgeId edge, std::string label) {
    return caught([&] { setLabel(edge, std::move(label)); });
}
Result<void> Graph::trySetLabel(FaceId face, std::string label) {
    return caught([&] { setLabel(face, std::move(label)); });
}

}  // namespace nb
