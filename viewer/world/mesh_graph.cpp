#include "viewer/world/mesh_graph.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace nb::viewer {

namespace {

// Grows a vector's capacity geometrically, so that many small additions stay amortized
// O(1) while one large block allocates exactly once. Doubling copies and first-touches
// less than smaller factors when a big graph arrives in chunks; shrinkToFit() gives the
// reserve back at the end of such a load.
template <class T>
void growFor(std::vector<T>& v, std::size_t needed) {
    if (needed > v.capacity()) {
        v.reserve(std::max(needed, 2 * v.capacity()));
    }
}

constexpr std::uint8_t kNewElementState = kStateAlive | kStateVisible;

}  // namespace

std::size_t MeshGraph::Elements::memoryBytes() const {
    return ids.capacity() * sizeof(std::uint32_t) + states.capacity() +
           colors.capacity() * sizeof(std::uint32_t) + sizes.capacity() * sizeof(float) +
           freeSlots.capacity() * sizeof(Slot) + index.memoryBytes() + labels.memoryBytes();
}

std::size_t MeshGraph::memoryBytes() const {
    std::size_t bytes =
        sizeof(*this) + _vertices.memoryBytes() + _edges.memoryBytes() + _faces.memoryBytes();
    bytes += _positions.capacity() * sizeof(double) + _exact.memoryBytes();
    bytes += _edgeEndpoints.capacity() * sizeof(std::uint32_t) + _edgePairs.memoryBytes();
    bytes += (_faceFirstTriangle.capacity() + _faceTriangleCount.capacity() +
              _triangles.capacity() + _triangleFaces.capacity() + _freeTriangles.capacity()) *
             sizeof(std::uint32_t);
    bytes +=
        (_vertexFirstEdge.capacity() + _edgeNext.capacity() + _edgeFaces.capacity()) * sizeof(Slot);
    bytes += _edgeExtraFaces.size() * (sizeof(std::pair<Slot, Slot>) + 2 * sizeof(void*)) +
             _edgeExtraFaces.bucket_count() * sizeof(void*);
    bytes += _journal.memoryBytes();
    return bytes;
}

MeshGraph::Elements& MeshGraph::elements(ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return _vertices;
        case ElementKind::Edge:
            return _edges;
        case ElementKind::Face:
            return _faces;
    }
    return _vertices;
}

const MeshGraph::Elements& MeshGraph::elements(ElementKind kind) const {
    return const_cast<MeshGraph*>(this)->elements(kind);
}

std::uint64_t MeshGraph::pairHash(Slot a, Slot b) {
    if (a > b) {
        std::swap(a, b);
    }
    return mixHash((std::uint64_t(a) << 32) | b);
}

Slot MeshGraph::findId(const Elements& e, std::uint32_t id) const {
    if (e.identity) {
        const Slot s = id - e.identityBase;  // wraps to a huge value below the base
        return s < e.ids.size() && e.ids[s] == id && (e.states[s] & kStateAlive) ? s : kNoSlot;
    }
    return e.index.find(idHash(id), [&](Slot s) { return e.ids[s] == id; });
}

void MeshGraph::reserveElements(Elements& e, std::size_t count) {
    growFor(e.ids, count);
    growFor(e.states, count);
    if (!e.identity) {
        e.index.reserve(count, [&](Slot s) { return idHash(e.ids[s]); });
    }
}

void MeshGraph::leaveIdentity(Elements& e) {
    e.identity = false;
    e.index.reserve(e.alive + 1, [&](Slot s) { return idHash(e.ids[s]); });
    // Dead slots were not listed as free while the slot was the id: list them now, the
    // lowest on top.
    e.freeSlots.clear();
    for (Slot s = Slot(e.ids.size()); s-- > 0;) {
        if (e.states[s] & kStateAlive) {
            e.index.insert(idHash(e.ids[s]), s, [&](Slot t) { return idHash(e.ids[t]); });
        } else {
            e.freeSlots.push_back(s);
        }
    }
}

Slot MeshGraph::vertexSlot(VertexId id) const {
    return findId(_vertices, id.value);
}
Slot MeshGraph::edgeSlot(EdgeId id) const {
    return findId(_edges, id.value);
}
Slot MeshGraph::faceSlot(FaceId id) const {
    return findId(_faces, id.value);
}
Slot MeshGraph::slotOf(ElementKind kind, std::uint32_t id) const {
    return findId(elements(kind), id);
}

Slot MeshGraph::edgeBetween(Slot a, Slot b) const {
    if (!(_vertices.states[a] & _vertices.states[b] & kStateHadEdge)) {
        return kNoSlot;
    }
    return _edgePairs.find(pairHash(a, b), [&](Slot s) {
        const Slot u = _edgeEndpoints[2 * s], v = _edgeEndpoints[2 * s + 1];
        return (u == a && v == b) || (u == b && v == a);
    });
}

std::string_view MeshGraph::label(ElementKind kind, Slot slot) const {
    return elements(kind).labels.get(slot);
}

std::size_t MeshGraph::labelCount(ElementKind kind) const {
    return elements(kind).labels.count();
}

Slot MeshGraph::allocate(Elements& e, std::uint32_t id) {
    if (e.identity) {
        if (e.ids.empty()) {
            e.identityBase = id;
        }
        const Slot own = id - e.identityBase;  // wraps to a huge value below the base
        if (own < e.ids.size() && !(e.states[own] & kStateAlive)) {
            // The id comes back (removed, now added again): it gets its own slot back.
            e.states[own] = kNewElementState;
            ++e.alive;
            return own;
        }
        if (own != e.ids.size()) {
            leaveIdentity(e);
        }
    }
    Slot slot;
    if (!e.freeSlots.empty()) {
        slot = e.freeSlots.back();
        e.freeSlots.pop_back();
        e.states[slot] = kNewElementState;
    } else {
        slot = Slot(e.ids.size());
        growFor(e.ids, e.ids.size() + 1);
        growFor(e.states, e.states.size() + 1);
        e.ids.push_back(id);
        e.states.push_back(kNewElementState);
        if (!e.colors.empty()) {
            e.colors.push_back(0);
        }
        if (!e.sizes.empty()) {
            e.sizes.push_back(0);
        }
    }
    e.ids[slot] = id;
    if (!e.identity) {
        e.index.insert(idHash(id), slot, [&](Slot s) { return idHash(e.ids[s]); });
    }
    ++e.alive;
    return slot;
}

void MeshGraph::release(Elements& e, Slot slot) {
    // While the slot is the id (identity), the id alone takes it again: not listed free.
    if (!e.identity) {
        e.index.erase(idHash(e.ids[slot]), slot);
        e.freeSlots.push_back(slot);
    }
    e.states[slot] = 0;
    e.labels.clear(slot);
    --e.alive;
}

void MeshGraph::mark(ChangeJournal::Target target, Slot slot, std::uint8_t bits) {
    _journal.record(_applyRevision, target, slot, slot + 1, bits);
}

void MeshGraph::markTopology() {
    _journal.recordTopology(_applyRevision);
    _orientationStale = true;
}

// --- Surface --------------------------------------------------------------------------

std::uint64_t MeshGraph::sideHash(Slot from, Slot to) {
    return mixHash((std::uint64_t(from) << 32) | to);
}

void MeshGraph::addFaceSides(std::span<const Slot> cycle, bool add) {
    std::uint64_t sum = 0;
    for (std::size_t k = 0; k < cycle.size(); ++k) {
        sum += sideHash(cycle[k], cycle[(k + 1) % cycle.size()]);
    }
    _faceSideSum = add ? _faceSideSum + sum : _faceSideSum - sum;
}

void MeshGraph::positionsMoved() {
    if (_triangleFaces.size() <= kOrientationRecheckTriangles) {
        _orientationStale = true;
    }
}

double MeshGraph::typicalEdgeLength() const {
    const std::uint32_t slots = edgeSlotCount();
    const std::uint32_t stride = std::max<std::uint32_t>(1, slots / 1024);
    double sum = 0.0;
    std::size_t count = 0;
    for (std::uint32_t e = 0; e < slots; e += stride) {
        if (!(_edges.states[e] & kStateAlive))
            continue;
        sum += glm::length(position(_edgeEndpoints[2 * e]) - position(_edgeEndpoints[2 * e + 1]));
        ++count;
    }
    return count ? sum / double(count) : 0.0;
}

int MeshGraph::orientation() const {
    if (!_orientationStale) {
        return _orientation;
    }
    _orientationStale = false;
    _orientation = 0;
    if (_liveTriangles == 0) {
        return 0;
    }
    // Six times the signed volume: the sum of det(p0, p1, p2) over the triangles, taken
    // relative to one corner so that far-off meshes keep their precision. Dead triangles
    // are three times slot 0 and add nothing.
    glm::dvec3 origin(0.0);
    for (std::size_t t = 0; t < _triangleFaces.size(); ++t) {
        if (_triangleFaces[t] != kNoSlot) {
            origin = position(_triangles[3 * t]);
            break;
        }
    }
    double volume = 0.0;
    double magnitude = 0.0;
    for (std::size_t t = 0; t < _triangleFaces.size(); ++t) {
        const glm::dvec3 a = position(_triangles[3 * t]) - origin;
        const glm::dvec3 b = position(_triangles[3 * t + 1]) - origin;
        const glm::dvec3 c = position(_triangles[3 * t + 2]) - origin;
        const double det = glm::dot(a, glm::cross(b, c));
        volume += det;
        magnitude += std::abs(det);
    }
    // A flat surface (both sides of a polygon) sums to rounding noise.
    if (std::abs(volume) > 1e-9 * magnitude) {
        _orientation = volume > 0.0 ? 1 : -1;
    }
    return _orientation;
}

// --- Additions ------------------------------------------------------------------------

Slot MeshGraph::addVertex(std::uint32_t id, const double* xyz) {
    const Slot slot = allocate(_vertices, id);
    if (std::size_t(slot) * 3 + 3 > _positions.size()) {
        growFor(_positions, std::size_t(slot) * 3 + 3);
        _positions.resize(std::size_t(slot) * 3 + 3);
    }
    std::copy(xyz, xyz + 3, _positions.begin() + std::ptrdiff_t(slot) * 3);
    if (_hasIncidence && slot >= _vertexFirstEdge.size()) {
        _vertexFirstEdge.resize(std::size_t(slot) + 1, kNoSlot);
    }
    if (_hasIncidence) {
        _vertexFirstEdge[slot] = kNoSlot;
    }
    mark(ChangeJournal::Target::Vertex, slot, kChangedPosition | kChangedState);
    return slot;
}

Slot MeshGraph::addEdge(std::uint32_t id, Slot a, Slot b) {
    const Slot slot = allocate(_edges, id);
    if (std::size_t(slot) * 2 + 2 > _edgeEndpoints.size()) {
        growFor(_edgeEndpoints, std::size_t(slot) * 2 + 2);
        _edgeEndpoints.resize(std::size_t(slot) * 2 + 2);
    }
    _edgeEndpoints[2 * slot] = a;
    _edgeEndpoints[2 * slot + 1] = b;
    _edgeSideSum += sideHash(a, b) + sideHash(b, a);
    _vertices.states[a] |= kStateHadEdge;
    _vertices.states[b] |= kStateHadEdge;
    _edgePairs.insert(pairHash(a, b), slot, [&](Slot s) {
        return pairHash(_edgeEndpoints[2 * s], _edgeEndpoints[2 * s + 1]);
    });
    if (_hasIncidence) {
        if (std::size_t(slot) * 2 + 2 > _edgeNext.size()) {
            _edgeNext.resize(std::size_t(slot) * 2 + 2, kNoSlot);
            _edgeFaces.resize(std::size_t(slot) * 2 + 2, kNoSlot);
        }
        _edgeFaces[2 * slot] = _edgeFaces[2 * slot + 1] = kNoSlot;
        linkEdge(slot);
    }
    mark(ChangeJournal::Target::Edge, slot, kChangedPosition | kChangedState);
    return slot;
}

void MeshGraph::addFace(std::uint32_t id, std::span<const Slot> cycle) {
    const Slot slot = allocate(_faces, id);
    if (slot >= _faceFirstTriangle.size()) {
        growFor(_faceFirstTriangle, std::size_t(slot) + 1);
        growFor(_faceTriangleCount, std::size_t(slot) + 1);
        _faceFirstTriangle.resize(std::size_t(slot) + 1);
        _faceTriangleCount.resize(std::size_t(slot) + 1);
    }
    const std::uint32_t count = std::uint32_t(cycle.size() - 2);
    std::uint32_t first;
    if (count == 1 && !_freeTriangles.empty()) {
        first = _freeTriangles.back();
        _freeTriangles.pop_back();
    } else {
        first = std::uint32_t(_triangleFaces.size());
        growFor(_triangles, _triangles.size() + 3 * std::size_t(count));
        growFor(_triangleFaces, _triangleFaces.size() + count);
        _triangles.resize(_triangles.size() + 3 * std::size_t(count));
        _triangleFaces.resize(_triangleFaces.size() + count);
    }
    for (std::uint32_t t = 0; t < count; ++t) {
        std::uint32_t* tri = &_triangles[3 * std::size_t(first + t)];
        tri[0] = cycle[0];
        tri[1] = cycle[t + 1];
        tri[2] = cycle[t + 2];
        _triangleFaces[first + t] = slot;
    }
    _faceFirstTriangle[slot] = first;
    _faceTriangleCount[slot] = count;
    _liveTriangles += count;
    addFaceSides(cycle, true);
    if (_hasIncidence) {
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            addEdgeFace(edgeBetween(cycle[k], cycle[(k + 1) % cycle.size()]), slot);
        }
    }
    _journal.record(_applyRevision, ChangeJournal::Target::Triangle, first, first + count,
                    kChangedPosition | kChangedState);
}

void MeshGraph::faceCycle(Slot face, std::vector<Slot>& out) const {
    out.clear();
    const std::uint32_t first = _faceFirstTriangle[face];
    const std::uint32_t count = _faceTriangleCount[face];
    if (count == 0) {
        return;
    }
    out.push_back(_triangles[3 * std::size_t(first)]);
    out.push_back(_triangles[3 * std::size_t(first) + 1]);
    for (std::uint32_t t = 0; t < count; ++t) {
        out.push_back(_triangles[3 * std::size_t(first + t) + 2]);
    }
}

// --- Incidence ------------------------------------------------------------------------

void MeshGraph::linkEdge(Slot edge) {
    for (int k = 0; k < 2; ++k) {
        const Slot v = _edgeEndpoints[2 * edge + k];
        _edgeNext[2 * edge + k] = _vertexFirstEdge[v];
        _vertexFirstEdge[v] = edge;
    }
}

void MeshGraph::unlinkEdge(Slot edge) {
    for (int k = 0; k < 2; ++k) {
        const Slot v = _edgeEndpoints[2 * edge + k];
        Slot* link = &_vertexFirstEdge[v];
        while (*link != edge && *link != kNoSlot) {
            const Slot cur = *link;
            link = &_edgeNext[2 * cur + (_edgeEndpoints[2 * cur] == v ? 0 : 1)];
        }
        if (*link == edge) {
            *link = _edgeNext[2 * edge + k];
        }
    }
}

void MeshGraph::addEdgeFace(Slot edge, Slot face) {
    if (edge == kNoSlot) {
        return;
    }
    if (_edgeFaces[2 * edge] == kNoSlot) {
        _edgeFaces[2 * edge] = face;
    } else if (_edgeFaces[2 * edge + 1] == kNoSlot) {
        _edgeFaces[2 * edge + 1] = face;
    } else {
        _edgeExtraFaces.emplace(edge, face);
    }
}

void MeshGraph::removeEdgeFace(Slot edge, Slot face) {
    if (edge == kNoSlot) {
        return;
    }
    for (int k = 0; k < 2; ++k) {
        if (_edgeFaces[2 * edge + k] == face) {
            _edgeFaces[2 * edge + k] = kNoSlot;
            // Keep the two inline places filled first, so lookups rarely touch the map.
            auto extra = _edgeExtraFaces.find(edge);
            if (extra != _edgeExtraFaces.end()) {
                _edgeFaces[2 * edge + k] = extra->second;
                _edgeExtraFaces.erase(extra);
            }
            return;
        }
    }
    auto [begin, end] = _edgeExtraFaces.equal_range(edge);
    for (auto it = begin; it != end; ++it) {
        if (it->second == face) {
            _edgeExtraFaces.erase(it);
            return;
        }
    }
}

void MeshGraph::buildIncidence() {
    _vertexFirstEdge.assign(_vertices.ids.size(), kNoSlot);
    _edgeNext.assign(_edges.ids.size() * 2, kNoSlot);
    _edgeFaces.assign(_edges.ids.size() * 2, kNoSlot);
    _edgeExtraFaces.clear();
    for (Slot e = 0; e < _edges.ids.size(); ++e) {
        if (_edges.states[e] & kStateAlive) {
            linkEdge(e);
        }
    }
    _hasIncidence = true;
    std::vector<Slot> cycle;
    for (Slot f = 0; f < _faces.ids.size(); ++f) {
        if (!(_faces.states[f] & kStateAlive)) {
            continue;
        }
        faceCycle(f, cycle);
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            addEdgeFace(edgeBetween(cycle[k], cycle[(k + 1) % cycle.size()]), f);
        }
    }
}

// --- Removals -------------------------------------------------------------------------

void MeshGraph::removeFace(Slot face) {
    if (!(_faces.states[face] & kStateAlive)) {
        return;
    }
    std::vector<Slot> cycle;
    faceCycle(face, cycle);
    addFaceSides(cycle, false);
    if (!(_faces.states[face] & kStateVisible)) {
        --_hiddenFaces;
    }
    if (_hasIncidence) {
        for (std::size_t k = 0; k < cycle.size(); ++k) {
            removeEdgeFace(edgeBetween(cycle[k], cycle[(k + 1) % cycle.size()]), face);
        }
    }
    const std::uint32_t first = _faceFirstTriangle[face];
    const std::uint32_t count = _faceTriangleCount[face];
    for (std::uint32_t t = first; t < first + count; ++t) {
        _triangles[3 * std::size_t(t)] = _triangles[3 * std::size_t(t) + 1] =
            _triangles[3 * std::size_t(t) + 2] = 0;
        _triangleFaces[t] = kNoSlot;
    }
    if (count == 1) {
        _freeTriangles.push_back(first);
    }
    _liveTriangles -= count;
    _faceFirstTriangle[face] = 0;
    _faceTriangleCount[face] = 0;
    release(_faces, face);
    _journal.record(_applyRevision, ChangeJournal::Target::Triangle, first, first + count,
                    kChangedPosition | kChangedState);
}

void MeshGraph::removeEdge(Slot edge) {
    if (!(_edges.states[edge] & kStateAlive)) {
        return;
    }
    std::vector<Slot> faces;
    for (int k = 0; k < 2; ++k) {
        if (_edgeFaces[2 * edge + k] != kNoSlot) {
            faces.push_back(_edgeFaces[2 * edge + k]);
        }
    }
    auto [begin, end] = _edgeExtraFaces.equal_range(edge);
    for (auto it = begin; it != end; ++it) {
        faces.push_back(it->second);
    }
    for (Slot f : faces) {
        removeFace(f);  // ignores faces already removed (a face may use an edge twice)
    }
    unlinkEdge(edge);
    const Slot a = _edgeEndpoints[2 * edge], b = _edgeEndpoints[2 * edge + 1];
    _edgeSideSum -= sideHash(a, b) + sideHash(b, a);
    _edgePairs.erase(pairHash(a, b), edge);
    _edgeEndpoints[2 * edge] = _edgeEndpoints[2 * edge + 1] = 0;
    _edgeFaces[2 * edge] = _edgeFaces[2 * edge + 1] = kNoSlot;
    release(_edges, edge);
    mark(ChangeJournal::Target::Edge, edge, kChangedPosition | kChangedState);
}

void MeshGraph::removeVertex(Slot vertex) {
    if (!(_vertices.states[vertex] & kStateAlive)) {
        return;
    }
    // Every face through the vertex uses one of its edges, so removing the edges removes
    // the faces too.
    while (_vertexFirstEdge[vertex] != kNoSlot) {
        removeEdge(_vertexFirstEdge[vertex]);
    }
    _exact.clear(vertex);
    if (_vertices.states[vertex] & kStateSelected) {
        --_selectedVertices;
    }
    release(_vertices, vertex);
    mark(ChangeJournal::Target::Vertex, vertex, kChangedState);
}

void MeshGraph::compactTriangles() {
    std::vector<std::uint32_t> triangles;
    std::vector<std::uint32_t> triangleFaces;
    triangles.reserve(_liveTriangles * 3);
    triangleFaces.reserve(_liveTriangles);
    for (Slot f = 0; f < _faces.ids.size(); ++f) {
        if (!(_faces.states[f] & kStateAlive)) {
            continue;
        }
        const std::uint32_t first = _faceFirstTriangle[f];
        const std::uint32_t count = _faceTriangleCount[f];
        _faceFirstTriangle[f] = std::uint32_t(triangleFaces.size());
        triangles.insert(triangles.end(), _triangles.begin() + std::ptrdiff_t(first) * 3,
                         _triangles.begin() + std::ptrdiff_t(first + count) * 3);
        triangleFaces.insert(triangleFaces.end(), count, f);
    }
    _triangles.swap(triangles);
    _triangleFaces.swap(triangleFaces);
    _freeTriangles.clear();
    // Triangle indices moved: consumers re-read everything (rare, amortized).
    _journal.recordFull(_applyRevision);
}

// --- Whole-diff application -----------------------------------------------------------

void MeshGraph::clear(std::uint64_t revision) {
    *this = MeshGraph();
    _revision = revision;
    _applyRevision = revision;
    _journal.recordFull(revision);
}

void MeshGraph::reserveForUpdate(const UpdateTotalsView& totals) {
    // Up to a bound, so that a hint alone cannot make the viewer reserve gigabytes; the
    // hash tables are sized by what arrives, as they are written to when reserved.
    auto bounded = [](std::uint32_t n) { return std::min<std::size_t>(n, kMaxReserveHint); };
    const std::size_t vertices = _vertices.alive + bounded(totals.vertices);
    const std::size_t edges = _edges.alive + bounded(totals.edges);
    const std::size_t faces = _faces.alive + bounded(totals.faces);
    const std::size_t triangles = _triangleFaces.size() + bounded(totals.triangles);
    if (totals.vertices > 0) {
        _vertices.ids.reserve(vertices);
        _vertices.states.reserve(vertices);
        _positions.reserve(3 * vertices);
    }
    if (totals.edges > 0) {
        _hintedEdges = edges;
        _edges.ids.reserve(edges);
        _edges.states.reserve(edges);
        _edgeEndpoints.reserve(2 * edges);
    }
    if (totals.faces > 0) {
        _faces.ids.reserve(faces);
        _faces.states.reserve(faces);
        _faceFirstTriangle.reserve(faces);
        _faceTriangleCount.reserve(faces);
    }
    if (totals.triangles > 0) {
        _triangles.reserve(3 * triangles);
        _triangleFaces.reserve(triangles);
    }
}

namespace {

// The exact text of one vertex as the world stores it ("x\ny\nz"), from the diff's three
// columns; nothing when the diff gives none ("", "", "").
bool joinExact(std::span<const std::string_view> exact, std::size_t i, std::string& joined) {
    if (exact.empty() || exact[3 * i].empty()) {
        return false;
    }
    joined.assign(exact[3 * i]);
    joined.push_back('\n');
    joined.append(exact[3 * i + 1]);
    joined.push_back('\n');
    joined.append(exact[3 * i + 2]);
    return true;
}

}  // namespace

void MeshGraph::applyRemovals(const GraphDiffView& diff) {
    if ((!diff.removedEdges.empty() || !diff.removedVertices.empty()) && !_hasIncidence) {
        buildIncidence();
    }
    for (std::uint32_t id : diff.removedFaces) {
        if (Slot s = findId(_faces, id); s != kNoSlot) {
            removeFace(s);
        }
    }
    for (std::uint32_t id : diff.removedEdges) {
        if (Slot s = findId(_edges, id); s != kNoSlot) {
            removeEdge(s);
        }
    }
    for (std::uint32_t id : diff.removedVertices) {
        if (Slot s = findId(_vertices, id); s != kNoSlot) {
            removeVertex(s);
        }
    }
}

void MeshGraph::applyAddedVertices(const VertexBlockView& av) {
    const std::size_t nv = av.count();
    if (nv == 0) {
        return;
    }
    // Reserve once for the whole block (exact for a reset, geometric otherwise).
    const std::size_t total = _vertices.alive + nv;
    reserveElements(_vertices, total);
    growFor(_positions, total * 3);
    std::string joined;
    for (std::size_t i = 0; i < nv; ++i) {
        const Slot s = addVertex(av.idAt(i), &av.positions[3 * i]);
        if (joinExact(av.exact, i, joined)) {
            _exact.set(s, joined);
        }
    }
}

void MeshGraph::reserveAddedEdges(const GraphDiffView& diff, const DiffPlan* plan) {
    const std::size_t ne = diff.addedEdges.count();
    const std::size_t nf = diff.addedFaces.count();
    if (ne == 0 && nf == 0) {
        return;
    }
    // The validation counted the implicit edges; without it, guess a closed triangle
    // mesh (1.5 edges per face).
    const std::size_t implicitEdges = plan ? std::size_t(plan->implicitEdges) : (nf * 3) / 2;
    std::size_t expectedEdges = _edges.alive + ne + implicitEdges;
    // The update's hinted total, when this chunk's own edges make it plausible: the
    // edge table is written to when reserved, so a bare hint does not size it.
    const std::size_t hinted =
        std::min(_hintedEdges, _edges.alive + 64 * (ne + implicitEdges) + 4096);
    expectedEdges = std::max(expectedEdges, hinted);
    reserveElements(_edges, expectedEdges);
    growFor(_edgeEndpoints, expectedEdges * 2);
    _edgePairs.reserve(expectedEdges, [&](Slot s) {
        return pairHash(_edgeEndpoints[2 * s], _edgeEndpoints[2 * s + 1]);
    });
}

void MeshGraph::applyAddedEdges(const EdgeBlockView& ae) {
    for (std::size_t i = 0; i < ae.count(); ++i) {
        addEdge(ae.idAt(i), vertexSlot(VertexId{ae.endpoints[2 * i]}),
                vertexSlot(VertexId{ae.endpoints[2 * i + 1]}));
    }
}

void MeshGraph::applyAddedFaces(const FaceBlockView& af, const DiffPlan* plan) {
    const std::size_t nf = af.count();
    if (nf == 0) {
        return;
    }
    const std::size_t total = _faces.alive + nf;
    reserveElements(_faces, total);
    growFor(_faceFirstTriangle, total);
    growFor(_faceTriangleCount, total);
    // Validation guarantees at least three vertices per face.
    const std::size_t triangles = _triangleFaces.size() + af.vertexIds.size() - 2 * nf;
    growFor(_triangles, triangles * 3);
    growFor(_triangleFaces, triangles);
    std::vector<Slot> cycle;
    std::uint32_t implicitId = af.firstImplicitEdgeId;
    std::size_t offset = 0;
    const bool planned = plan && plan->newEdgeAt.size() == af.vertexIds.size();
    for (std::size_t i = 0; i < nf; ++i) {
        const std::size_t n = af.uniformSize > 0 ? af.uniformSize : af.sizes[i];
        cycle.clear();
        for (std::size_t k = 0; k < n; ++k) {
            cycle.push_back(vertexSlot(VertexId{af.vertexIds[offset + k]}));
        }
        for (std::size_t k = 0; k < n; ++k) {
            const Slot a = cycle[k], b = cycle[(k + 1) % n];
            if (planned ? bool(plan->newEdgeAt[offset + k]) : edgeBetween(a, b) == kNoSlot) {
                addEdge(implicitId++, a, b);
            }
        }
        offset += n;
        addFace(af.idAt(i), cycle);
    }
}

void MeshGraph::applyMoves(const VertexMovesView& mv) {
    std::string joined;
    for (std::size_t i = 0; i < mv.ids.size(); ++i) {
        const Slot s = vertexSlot(VertexId{mv.ids[i]});
        std::copy(&mv.positions[3 * i], &mv.positions[3 * i] + 3,
                  _positions.begin() + std::ptrdiff_t(s) * 3);
        if (joinExact(mv.exact, i, joined)) {
            _exact.set(s, joined);
        } else {
            // A new drawing position without exact text makes the old exact text wrong.
            _exact.clear(s);
        }
        mark(ChangeJournal::Target::Vertex, s, kChangedPosition);
    }
    if (!mv.ids.empty()) {
        positionsMoved();
    }
}

void MeshGraph::markElementChanged(ElementKind kind, Slot s, std::uint8_t bits,
                                   std::uint64_t revision) {
    if (kind == ElementKind::Face) {
        _journal.record(revision, ChangeJournal::Target::Triangle, _faceFirstTriangle[s],
                        _faceFirstTriangle[s] + _faceTriangleCount[s], bits);
    } else {
        mark(kind == ElementKind::Vertex ? ChangeJournal::Target::Vertex
                                         : ChangeJournal::Target::Edge,
             s, bits);
    }
}

void MeshGraph::applyFlags(const FlagAttributeView& fl, std::uint64_t revision) {
    const std::uint8_t bit = fl.flag == ElementFlag::Visible ? kStateVisible : kStateMasked;
    Elements& e = elements(fl.kind);
    auto setBit = [&](std::uint32_t id, bool on) {
        const Slot s = findId(e, id);
        if (fl.kind == ElementKind::Face && bit == kStateVisible &&
            bool(e.states[s] & kStateVisible) != on) {
            _hiddenFaces = on ? _hiddenFaces - 1 : _hiddenFaces + 1;
        }
        e.states[s] = std::uint8_t(on ? (e.states[s] | bit) : (e.states[s] & ~bit));
        markElementChanged(fl.kind, s, kChangedState, revision);
    };
    for (std::uint32_t id : fl.setIds)
        setBit(id, true);
    for (std::uint32_t id : fl.clearedIds)
        setBit(id, false);
}

void MeshGraph::applyAttributes(const GraphDiffView& diff, std::uint64_t revision) {
    auto slotOf = [&](ElementKind kind, std::uint32_t id) { return findId(elements(kind), id); };
    for (const ColorAttributeView& c : diff.colors) {
        for (std::size_t i = 0; i < c.ids.size(); ++i) {
            setColor(c.kind, slotOf(c.kind, c.ids[i]), Rgba{c.rgba[i]}, revision);
        }
    }
    for (const SizeAttributeView& sz : diff.sizes) {
        for (std::size_t i = 0; i < sz.ids.size(); ++i) {
            setSize(sz.kind, slotOf(sz.kind, sz.ids[i]), sz.values[i], revision);
        }
    }
    for (const FlagAttributeView& fl : diff.flags) {
        applyFlags(fl, revision);
    }
    for (const LabelAttributeView& lb : diff.labels) {
        Elements& e = elements(lb.kind);
        for (std::size_t i = 0; i < lb.ids.size(); ++i) {
            const Slot s = findId(e, lb.ids[i]);
            e.labels.set(s, lb.labels[i]);
            markElementChanged(lb.kind, s, kChangedLabel, revision);
        }
    }
}

void MeshGraph::tidyAfterApply(const GraphDiffView& diff, std::size_t added) {
    // Dead multi-triangle runs are never reused; compact when they dominate.
    const std::size_t dead = _triangleFaces.size() - _liveTriangles;
    if (dead > 4096 && dead > _liveTriangles) {
        compactTriangles();
    }
    // At the end of an update that added a good part of the mesh (a bulk load, often in
    // many chunks), drop the growth reserve. Shrinking costs O(mesh), so it waits until
    // the additions since the last shrink pay for it.
    if (!diff.moreFollows) {
        _hintedEdges = 0;
    }
    _addedSinceShrink += added;
    const std::size_t slots = _vertices.ids.size() + _edges.ids.size() + _faces.ids.size();
    if (!diff.moreFollows && _addedSinceShrink > 4096 && _addedSinceShrink * 4 >= slots) {
        shrinkToFit();
    }
}

// The order of PROTOCOL.md ("Applying a diff"): reset, removals (faces, edges, vertices),
// additions (vertices, edges, faces with their implicit edges), moves, attributes.
void MeshGraph::apply(const GraphDiffView& diff, std::uint64_t revision, const DiffPlan* plan) {
    _applyRevision = revision;
    _revision = revision;
    if (diff.reset) {
        clear(revision);
    }
    const bool removes =
        !diff.removedFaces.empty() || !diff.removedEdges.empty() || !diff.removedVertices.empty();
    applyRemovals(diff);

    reserveForUpdate(diff.totals);
    const std::size_t added =
        diff.addedVertices.count() + diff.addedEdges.count() + diff.addedFaces.count();
    applyAddedVertices(diff.addedVertices);
    reserveAddedEdges(diff, plan);
    applyAddedEdges(diff.addedEdges);
    applyAddedFaces(diff.addedFaces, plan);
    if (added > 0 || removes || diff.reset) {
        markTopology();
    }

    applyMoves(diff.movedVertices);
    applyAttributes(diff, revision);
    tidyAfterApply(diff, added);
}

void MeshGraph::shrinkToFit() {
    _addedSinceShrink = 0;
    for (Elements* e : {&_vertices, &_edges, &_faces}) {
        e->ids.shrink_to_fit();
        e->states.shrink_to_fit();
        e->colors.shrink_to_fit();
        e->sizes.shrink_to_fit();
        e->freeSlots.shrink_to_fit();
        e->index.shrinkToFit([&](Slot s) { return idHash(e->ids[s]); });
    }
    _positions.shrink_to_fit();
    _edgeEndpoints.shrink_to_fit();
    _edgePairs.shrinkToFit(
        [&](Slot s) { return pairHash(_edgeEndpoints[2 * s], _edgeEndpoints[2 * s + 1]); });
    _faceFirstTriangle.shrink_to_fit();
    _faceTriangleCount.shrink_to_fit();
    _triangles.shrink_to_fit();
    _triangleFaces.shrink_to_fit();
    _freeTriangles.shrink_to_fit();
    _vertexFirstEdge.shrink_to_fit();
    _edgeNext.shrink_to_fit();
    _edgeFaces.shrink_to_fit();
}

// --- Direct edits ---------------------------------------------------------------------

void MeshGraph::setPosition(Slot vertex, double x, double y, double z, std::uint64_t revision) {
    _applyRevision = _revision = revision;
    _positions[3 * std::size_t(vertex)] = x;
    _positions[3 * std::size_t(vertex) + 1] = y;
    _positions[3 * std::size_t(vertex) + 2] = z;
    mark(ChangeJournal::Target::Vertex, vertex, kChangedPosition);
    positionsMoved();
}

void MeshGraph::setExact(Slot vertex, std::string_view joinedXyz, std::uint64_t revision) {
    _applyRevision = _revision = revision;
    _exact.set(vertex, joinedXyz);
    mark(ChangeJournal::Target::Vertex, vertex, kChangedExact);
}

void MeshGraph::setColor(ElementKind kind, Slot slot, Rgba color, std::uint64_t revision) {
    _applyRevision = _revision = revision;
    Elements& e = elements(kind);
    if (e.colors.empty()) {
        e.colors.assign(e.ids.size(), 0);
    }
    e.colors[slot] = color.packed;
    e.states[slot] |= kStateOwnColor;
    markElementChanged(kind, slot, kChangedColor, revision);
}

void MeshGraph::setSize(ElementKind kind, Slot slot, float size, std::uint64_t revision) {
    _applyRevision = _revision = revision;
    Elements& e = elements(kind);
    if (e.sizes.empty()) {
        e.sizes.assign(e.ids.size(), 0.0f);
    }
    e.sizes[slot] = size;
    e.states[slot] |= kStateOwnSize;
    mark(kind == ElementKind::Vertex ? ChangeJournal::Target::Vertex : ChangeJournal::Target::Edge,
         slot, kChangedSize);
}

void MeshGraph::setSelected(Slot vertex, bool selected, std::uint64_t revision) {
    _applyRevision = _revision = revision;
    std::uint8_t& state = _vertices.states[vertex];
    if (bool(state & kStateSelected) != selected) {
        _selectedVertices = selected ? _selectedVertices + 1 : _selectedVertices - 1;
    }
    state = std::uint8_t(selected ? (state | kStateSelected) : (state & ~kStateSelected));
    mark(ChangeJournal::Target::Vertex, vertex, kChangedState);
}

void MeshGraph::transformPositions(const double scale[3], const double offset[3],
                                   std::uint64_t revision) {
    _applyRevision = _revision = revision;
    for (Slot s = 0; s < _vertices.ids.size(); ++s) {
        if (!(_vertices.states[s] & kStateAlive)) {
            continue;
        }
        for (int k = 0; k < 3; ++k) {
            double& p = _positions[3 * std::size_t(s) + k];
            p = p * scale[k] + offset[k];
        }
    }
    if (!_vertices.ids.empty()) {
        _journal.record(revision, ChangeJournal::Target::Vertex, 0,
                        std::uint32_t(_vertices.ids.size()), kChangedPosition);
    }
    // The volume scales by the product of the scales: a mirror turns the surface inside out.
    const double determinant = scale[0] * scale[1] * scale[2];
    if (determinant == 0.0) {
        _orientationStale = true;
    } else if (determinant < 0.0) {
        _orientation = -_orientation;
    }
}

}  // namespace nb::viewer
