// nb::Graph: element storage, structure and change journal. Attributes are in
// graph_attributes.cpp.
#include "nb/graph.h"

#include <algorithm>
#include <atomic>
#include <new>
#include <string>
#include <utility>

#include "graph_access.h"

namespace nb {

namespace {

std::uint64_t nextGraphUid() {
    static std::atomic<std::uint64_t> counter{0};
    return ++counter;
}

[[noreturn]] void fail(ErrorCode code, std::string message) {
    throw Exception(Error{code, std::move(message), {}, 0});
}

std::string vertexName(VertexId v) {
    return "vertex " + std::to_string(v.value());
}

template <class T>
void growTo(std::vector<T>& v, std::size_t size, const T& value) {
    if (v.size() < size)
        v.resize(size, value);
}

}  // namespace

Graph::Graph() : _uid(nextGraphUid()) {}

Graph::Graph(const Graph& other)
    : _vPos(other._vPos),
      _vExact(other._vExact),
      _exact(other._exact),
      _exactFree(other._exactFree),
      _vColor(other._vColor),
      _vSize(other._vSize),
      _vFlags(other._vFlags),
      _vEdges(other._vEdges),
      _vertexCount(other._vertexCount),
      _eEnds(other._eEnds),
      _eFaces(other._eFaces),
      _eColor(other._eColor),
      _eSize(other._eSize),
      _eFlags(other._eFlags),
      _edgeCount(other._edgeCount),
      _fStart(other._fStart),
      _fSize(other._fSize),
      _cyclePool(other._cyclePool),
      _cyclePoolHoles(other._cyclePoolHoles),
      _fColor(other._fColor),
      _fFlags(other._fFlags),
      _faceCount(other._faceCount),
      _labels(other._labels),
      _uid(nextGraphUid()) {
    // A copy is a new graph: nobody has seen it, so its journal starts clean and a
    // session sending it compares it with what it sent before.
    _vDirty.assign(_vPos.size(), 0);
    _eDirty.assign(_eEnds.size(), 0);
    _fDirty.assign(_fStart.size(), 0);
}

Graph& Graph::operator=(const Graph& other) {
    if (this != &other) {
        Graph copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Graph::Graph(Graph&& other) noexcept
    : _vPos(std::move(other._vPos)),
      _vExact(std::move(other._vExact)),
      _exact(std::move(other._exact)),
      _exactFree(std::move(other._exactFree)),
      _vColor(std::move(other._vColor)),
      _vSize(std::move(other._vSize)),
      _vFlags(std::move(other._vFlags)),
      _vEdges(std::move(other._vEdges)),
      _vertexCount(other._vertexCount),
      _eEnds(std::move(other._eEnds)),
      _eFaces(std::move(other._eFaces)),
      _eColor(std::move(other._eColor)),
      _eSize(std::move(other._eSize)),
      _eFlags(std::move(other._eFlags)),
      _edgeCount(other._edgeCount),
      _fStart(std::move(other._fStart)),
      _fSize(std::move(other._fSize)),
      _cyclePool(std::move(other._cyclePool)),
      _cyclePoolHoles(other._cyclePoolHoles),
      _fColor(std::move(other._fColor)),
      _fFlags(std::move(other._fFlags)),
      _faceCount(other._faceCount),
      _labels(std::move(other._labels)),
      _uid(other._uid),
      _epoch(other._epoch),
      _resetPending(other._resetPending),
      _vDirty(std::move(other._vDirty)),
      _eDirty(std::move(other._eDirty)),
      _fDirty(std::move(other._fDirty)),
      _vDirtyList(std::move(other._vDirtyList)),
      _eDirtyList(std::move(other._eDirtyList)),
      _fDirtyList(std::move(other._fDirtyList)) {
    // The moved-to graph continues the moved-from one (same uid, same journal).
    other.resetTracking();
    other.clear();
    other._uid = nextGraphUid();
    other._resetPending = false;
}

Graph& Graph::operator=(Graph&& other) noexcept {
    if (this != &other) {
        this->~Graph();
        new (this) Graph(std::move(other));
    }
    return *this;
}

Graph::~Graph() = default;

void Graph::resetTracking() {
    _vDirty.assign(_vPos.size(), 0);
    _eDirty.assign(_eEnds.size(), 0);
    _fDirty.assign(_fStart.size(), 0);
    _vDirtyList.clear();
    _eDirtyList.clear();
    _fDirtyList.clear();
}

void Graph::clear() {
    _vPos.clear();
    _vExact.clear();
    _exact.clear();
    _exactFree.clear();
    _vColor.clear();
    _vSize.clear();
    _vFlags.clear();
    _vEdges.clear();
    _vertexCount = 0;
    _eEnds.clear();
    _eFaces.clear();
    _eColor.clear();
    _eSize.clear();
    _eFlags.clear();
    _edgeCount = 0;
    _fStart.clear();
    _fSize.clear();
    _cyclePool.clear();
    _cyclePoolHoles = 0;
    _fColor.clear();
    _fFlags.clear();
    _faceCount = 0;
    for (auto& labels : _labels)
        labels.clear();
    resetTracking();
    ++_epoch;
    _resetPending = true;
}

// --- journal ------------------------------------------------------------------------

namespace {

void mark(std::vector<std::uint8_t>& dirty, std::vector<std::uint32_t>& list, std::uint32_t id,
          std::uint8_t bits) {
    std::uint8_t& d = dirty[id];
    if (!(d & detail::kInList)) {
        d |= detail::kInList;
        list.push_back(id);
    }
    if (bits == detail::kAdded) {
        // Sent whole; a removal recorded before stays (the old element goes first).
        d = static_cast<std::uint8_t>((d & (detail::kInList | detail::kRemoved)) | detail::kAdded);
    } else if (bits == detail::kRemoved) {
        if (d & detail::kAdded) {
            // Added since the last send: the viewer never saw it, or saw the element it
            // replaced (kRemoved stays set for that one).
            d = static_cast<std::uint8_t>(d & (detail::kInList | detail::kRemoved));
        } else {
            d = detail::kInList | detail::kRemoved;
        }
    } else if (!(d & detail::kAdded)) {
        d |= bits;
    }
}

}  // namespace

void Graph::markVertex(std::uint32_t id, std::uint8_t bits) {
    growTo(_vDirty, _vPos.size(), std::uint8_t{0});
    mark(_vDirty, _vDirtyList, id, bits);
}
void Graph::markEdge(std::uint32_t id, std::uint8_t bits) {
    growTo(_eDirty, _eEnds.size(), std::uint8_t{0});
    mark(_eDirty, _eDirtyList, id, bits);
}
void Graph::markFace(std::uint32_t id, std::uint8_t bits) {
    growTo(_fDirty, _fStart.size(), std::uint8_t{0});
    mark(_fDirty, _fDirtyList, id, bits);
}

std::size_t Graph::pendingChangeCount() const {
    return _vDirtyList.size() + _eDirtyList.size() + _fDirtyList.size() + (_resetPending ? 1 : 0);
}

void detail::GraphAccess::consumeChanges(Graph& g) {
    for (std::uint32_t id : g._vDirtyList)
        g._vDirty[id] = 0;
    for (std::uint32_t id : g._eDirtyList)
        g._eDirty[id] = 0;
    for (std::uint32_t id : g._fDirtyList)
        g._fDirty[id] = 0;
    g._vDirtyList.clear();
    g._eDirtyList.clear();
    g._fDirtyList.clear();
    ++g._epoch;
    g._resetPending = false;
}

// --- checks -------------------------------------------------------------------------

void Graph::requireVertex(VertexId vertex, const char* what) const {
    if (!contains(vertex)) {
        fail(ErrorCode::UnknownId,
             std::string(what) + ": " + vertexName(vertex) + " does not exist");
    }
}
void Graph::requireEdge(EdgeId edge, const char* what) const {
    if (!contains(edge)) {
        fail(ErrorCode::UnknownId,
             std::string(what) + ": edge " + std::to_string(edge.value()) + " does not exist");
    }
}
void Graph::requireFace(FaceId face, const char* what) const {
    if (!contains(face)) {
        fail(ErrorCode::UnknownId,
             std::string(what) + ": face " + std::to_string(face.value()) + " does not exist");
    }
}

bool Graph::contains(VertexId v) const {
    return v.value() < _vFlags.size() && (_vFlags[v.value()] & kAlive);
}
bool Graph::contains(EdgeId e) const {
    return e.value() < _eFlags.size() && (_eFlags[e.value()] & kAlive);
}
bool Graph::contains(FaceId f) const {
    return f.value() < _fFlags.size() && (_fFlags[f.value()] & kAlive);
}

namespace {

Result<void> checkPosition(const Vec3& p) {
    if (!p.isFinite()) {
        return Error{
            ErrorCode::NotFinite, "vertex position must be finite (got NaN or infinity)", {}, 0};
    }
    return {};
}

}  // namespace

// --- vertices -----------------------------------------------------------------------

void Graph::placeVertex(std::uint32_t id, const Vec3& position, const ExactPoint3* exact) {
    std::size_t size = std::max<std::size_t>(_vPos.size(), std::size_t{id} + 1);
    growTo(_vPos, size, Vec3{});
    growTo(_vExact, size, kNone);
    growTo(_vColor, size, 0u);
    growTo(_vSize, size, 0.0f);
    growTo(_vFlags, size, std::uint8_t{0});
    if (_vEdges.size() < size)
        _vEdges.resize(size);
    _vPos[id] = position;
    _vFlags[id] = kAlive | kVisible;
    _vColor[id] = 0;
    _vSize[id] = 0.0f;
    _vEdges[id].clear();
    if (exact) {
        std::uint32_t slot;
        if (!_exactFree.empty()) {
            slot = _exactFree.back();
            _exactFree.pop_back();
            _exact[slot] = *exact;
        } else {
            slot = static_cast<std::uint32_t>(_exact.size());
            _exact.push_back(*exact);
        }
        _vExact[id] = slot;
    } else {
        _vExact[id] = kNone;
    }
    ++_vertexCount;
    markVertex(id, detail::kAdded);
}

void detail::GraphAccess::appendVertices(Graph& g, std::uint32_t first,
                                         std::span<const double> xyz) {
    const std::size_t count = xyz.size() / 3;
    const std::size_t size = std::size_t{first} + count;
    g._vPos.resize(size, Vec3{});
    g._vExact.resize(size, Graph::kNone);
    g._vColor.resize(size, 0u);
    g._vSize.resize(size, 0.0f);
    g._vFlags.resize(size, std::uint8_t{0});  // ids skipped below `first` stay dead
    g._vEdges.resize(size);
    g._vDirty.resize(size, std::uint8_t{0});
    g._vDirtyList.reserve(g._vDirtyList.size() + count);
    for (std::size_t i = 0; i < count; ++i) {
        const auto id = static_cast<std::uint32_t>(first + i);
        g._vPos[id] = Vec3{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
        g._vFlags[id] = Graph::kAlive | Graph::kVisible;
        g.markVertex(id, detail::kAdded);
    }
    g._vertexCount += count;
}

Result<VertexId> Graph::tryAddVertex(const Vec3& position) {
    if (auto ok = checkPosition(position); !ok)
        return ok.error();
    auto id = static_cast<std::uint32_t>(_vPos.size());
    if (id == kNone)
        return Error{ErrorCode::InvalidArgument, "too many vertices", {}, 0};
    placeVertex(id, position, nullptr);
    return VertexId{id};
}

Result<VertexId> Graph::tryAddVertex(const ExactPoint3& position) {
    Vec3 p = position.toVec3();
    if (auto ok = checkPosition(p); !ok)
        return ok.error();
    auto id = static_cast<std::uint32_t>(_vPos.size());
    placeVertex(id, p, &position);
    return VertexId{id};
}

VertexId Graph::addVertex(const Vec3& position) {
    return tryAddVertex(position).value();
}
VertexId Graph::addVertex(const ExactPoint3& position) {
    return tryAddVertex(position).value();
}

void Graph::insertVertex(VertexId id, const Vec3& position) {
    checkPosition(position).value();
    if (!id.isValid())
        fail(ErrorCode::InvalidArgument, "insertVertex: invalid vertex id");
    if (contains(id))
        fail(ErrorCode::DuplicateId, "insertVertex: " + vertexName(id) + " exists");
    placeVertex(id.value(), position, nullptr);
}

void Graph::insertVertex(VertexId id, const ExactPoint3& position) {
    Vec3 p = position.toVec3();
    checkPosition(p).value();
    if (!id.isValid())
        fail(ErrorCode::InvalidArgument, "insertVertex: invalid vertex id");
    if (contains(id))
        fail(ErrorCode::DuplicateId, "insertVertex: " + vertexName(id) + " exists");
    placeVertex(id.value(), p, &position);
}

void Graph::removeVertex(VertexId vertex) {
    requireVertex(vertex, "removeVertex");
    std::uint32_t id = vertex.value();
    while (!_vEdges[id].empty())
        unlinkEdge(_vEdges[id].back().value());
    if (_vExact[id] != kNone) {
        _exactFree.push_back(_vExact[id]);
        _vExact[id] = kNone;
    }
    _vFlags[id] = 0;
    _labels[0].erase(id);
    --_vertexCount;
    markVertex(id, detail::kRemoved);
}

std::vector<VertexId> Graph::vertices() const {
    std::vector<VertexId> out;
    out.reserve(_vertexCount);
    for (std::uint32_t i = 0; i < _vFlags.size(); ++i) {
        if (_vFlags[i] & kAlive)
            out.emplace_back(i);
    }
    return out;
}

Vec3 Graph::position(VertexId vertex) const {
    requireVertex(vertex, "position");
    return _vPos[vertex.value()];
}

std::optional<ExactPoint3> Graph::exactPosition(VertexId vertex) const {
    requireVertex(vertex, "exactPosition");
    std::uint32_t slot = _vExact[vertex.value()];
    if (slot == kNone)
        return std::nullopt;
    return _exact[slot];
}

bool Graph::hasExactPosition(VertexId vertex) const {
    requireVertex(vertex, "hasExactPosition");
    return _vExact[vertex.value()] != kNone;
}

Result<void> Graph::trySetPosition(VertexId vertex, const Vec3& position) {
    if (!contains(vertex)) {
        return Error{
            ErrorCode::UnknownId, "setPosition: " + vertexName(vertex) + " does not exist", {}, 0};
    }
    if (auto ok = checkPosition(position); !ok)
        return ok;
    std::uint32_t id = vertex.value();
    if (_vExact[id] != kNone) {
        _exactFree.push_back(_vExact[id]);
        _vExact[id] = kNone;
    }
    _vPos[id] = position;
    markVertex(id, detail::kMoved);
    return {};
}

Result<void> Graph::trySetPosition(VertexId vertex, const ExactPoint3& position) {
    if (!contains(vertex)) {
        return Error{
            ErrorCode::UnknownId, "setPosition: " + vertexName(vertex) + " does not exist", {}, 0};
    }
    Vec3 p = position.toVec3();
    if (auto ok = checkPosition(p); !ok)
        return ok;
    std::uint32_t id = vertex.value();
    if (_vExact[id] != kNone) {
        _exact[_vExact[id]] = position;
    } else if (!_exactFree.empty()) {
        _vExact[id] = _exactFree.back();
        _exactFree.pop_back();
        _exact[_vExact[id]] = position;
    } else {
        _vExact[id] = static_cast<std::uint32_t>(_exact.size());
        _exact.push_back(position);
    }
    _vPos[id] = p;
    markVertex(id, detail::kMoved);
    return {};
}

Result<void> Graph::trySetPositions(std::span<const double> xyz) {
    if (xyz.size() != 3 * std::size_t(_vPos.size())) {
        return Error{ErrorCode::InvalidArgument,
                     "setPositions: " + std::to_string(xyz.size()) + " values for " +
                         std::to_string(_vPos.size()) + " vertex ids (need x, y, z per id)",
                     {},
                     0};
    }
    // Checked whole first, so that a bad value leaves the graph unchanged.
    for (std::uint32_t id = 0; id < _vPos.size(); ++id) {
        if ((_vFlags[id] & kAlive) &&
            !Vec3{xyz[3 * id], xyz[3 * id + 1], xyz[3 * id + 2]}.isFinite()) {
            return Error{ErrorCode::NotFinite,
                         "setPositions: the position of " + vertexName(VertexId{id}) +
                             " is not finite (NaN or infinity)",
                         {},
                         0};
        }
    }
    growTo(_vDirty, _vPos.size(), std::uint8_t{0});
    for (std::uint32_t id = 0; id < _vPos.size(); ++id) {
        if (!(_vFlags[id] & kAlive))
            continue;
        if (_vExact[id] != kNone) {
            _exactFree.push_back(_vExact[id]);
            _vExact[id] = kNone;
        }
        _vPos[id] = Vec3{xyz[3 * id], xyz[3 * id + 1], xyz[3 * id + 2]};
        mark(_vDirty, _vDirtyList, id, detail::kMoved);
    }
    return {};
}

void Graph::setPositions(std::span<const double> xyz) {
    trySetPositions(xyz).value();
}

void Graph::setPosition(VertexId vertex, const Vec3& position) {
    trySetPosition(vertex, position).value();
}
void Graph::setPosition(VertexId vertex, const ExactPoint3& position) {
    trySetPosition(vertex, position).value();
}

// --- edges --------------------------------------------------------------------------

EdgeId Graph::placeEdge(std::uint32_t id, VertexId u, VertexId v) {
    std::size_t size = std::max<std::size_t>(_eEnds.size(), std::size_t{id} + 1);
    growTo(_eEnds, size, std::array<VertexId, 2>{});
    growTo(_eFaces, size, std::array<std::uint32_t, 2>{kNone, kNone});
    growTo(_eColor, size, 0u);
    growTo(_eSize, size, 0.0f);
    growTo(_eFlags, size, std::uint8_t{0});
    _eEnds[id] = {u, v};
    _eFaces[id] = {kNone, kNone};
    _eColor[id] = 0;
    _eSize[id] = 0.0f;
    _eFlags[id] = kAlive | kVisible;
    _vEdges[u.value()].emplace_back(id);
    _vEdges[v.value()].emplace_back(id);
    ++_edgeCount;
    markEdge(id, detail::kAdded);
    return EdgeId{id};
}

Result<EdgeId> Graph::tryAddEdge(VertexId u, VertexId v) {
    for (VertexId w : {u, v}) {
        if (!contains(w)) {
            return Error{
                ErrorCode::UnknownId, "addEdge: " + vertexName(w) + " does not exist", {}, 0};
        }
    }
    if (u == v) {
        return Error{ErrorCode::InvalidArgument, "addEdge: a loop at " + vertexName(u), {}, 0};
    }
    if (auto e = findEdge(u, v)) {
        return Error{ErrorCode::DuplicateId,
                     "addEdge: edge " + std::to_string(e->value()) + " already joins " +
                         vertexName(u) + " and " + vertexName(v),
                     {},
                     0};
    }
    return placeEdge(static_cast<std::uint32_t>(_eEnds.size()), u, v);
}

EdgeId Graph::addEdge(VertexId u, VertexId v) {
    return tryAddEdge(u, v).value();
}

void Graph::insertEdge(EdgeId id, VertexId u, VertexId v) {
    if (!id.isValid())
        fail(ErrorCode::InvalidArgument, "insertEdge: invalid edge id");
    if (contains(id)) {
        fail(ErrorCode::DuplicateId, "insertEdge: edge " + std::to_string(id.value()) + " exists");
    }
    requireVertex(u, "insertEdge");
    requireVertex(v, "insertEdge");
    if (u == v)
        fail(ErrorCode::InvalidArgument, "insertEdge: a loop at " + vertexName(u));
    if (findEdge(u, v)) {
        fail(ErrorCode::DuplicateId,
             "insertEdge: " + vertexName(u) + " and " + vertexName(v) + " are already joined");
    }
    placeEdge(id.value(), u, v);
}

void Graph::unlinkEdge(std::uint32_t edge) {
    for (std::uint32_t face : _eFaces[edge]) {
        if (face != kNone)
            unlinkFace(face);
    }
    for (VertexId end : _eEnds[edge]) {
        auto& list = _vEdges[end.value()];
        list.erase(std::find(list.begin(), list.end(), EdgeId{edge}));
    }
    _eFlags[edge] = 0;
    _labels[1].erase(edge);
    --_edgeCount;
    markEdge(edge, detail::kRemoved);
}

void Graph::removeEdge(EdgeId edge) {
    requireEdge(edge, "removeEdge");
    unlinkEdge(edge.value());
}

std::vector<EdgeId> Graph::edges() const {
    std::vector<EdgeId> out;
    out.reserve(_edgeCount);
    for (std::uint32_t i = 0; i < _eFlags.size(); ++i) {
        if (_eFlags[i] & kAlive)
            out.emplace_back(i);
    }
    return out;
}

std::array<VertexId, 2> Graph::endpoints(EdgeId edge) const {
    requireEdge(edge, "endpoints");
    return _eEnds[edge.value()];
}

std::optional<EdgeId> Graph::findEdge(VertexId u, VertexId v) const {
    if (!contains(u) || !contains(v))
        return std::nullopt;
    const auto& du = _vEdges[u.value()];
    const auto& dv = _vEdges[v.value()];
    const auto& list = du.size() <= dv.size() ? du : dv;
    for (EdgeId e : list) {
        const auto& ends = _eEnds[e.value()];
        if ((ends[0] == u && ends[1] == v) || (ends[0] == v && ends[1] == u))
            return e;
    }
    return std::nullopt;
}

std::span<const EdgeId> Graph::incidentEdges(VertexId vertex) const {
    requireVertex(vertex, "incidentEdges");
    return _vEdges[vertex.value()];
}

void Graph::setRotation(VertexId vertex, std::span<const VertexId> ccwNeighbours) {
    requireVertex(vertex, "setRotation");
    auto& list = _vEdges[vertex.value()];
    if (ccwNeighbours.size() != list.size()) {
        fail(ErrorCode::InvalidArgument, "setRotation: " + vertexName(vertex) + " has " +
                                             std::to_string(list.size()) + " neighbours, got " +
                                             std::to_string(ccwNeighbours.size()));
    }
    std::vector<EdgeId> order;
    order.reserve(list.size());
    for (VertexId w : ccwNeighbours) {
        auto e = findEdge(vertex, w);
        if (!e || std::find(order.begin(), order.end(), *e) != order.end()) {
            fail(ErrorCode::InvalidArgument, "setRotation: " + vertexName(w) +
                                                 " is not a neighbour of " + vertexName(vertex) +
                                                 " (or is listed twice)");
        }
        order.push_back(*e);
    }
    list = std::move(order);
}

// --- faces --------------------------------------------------------------------------

Result<void> Graph::checkFace(std::span<const VertexId> cycle, std::optional<FaceId> id) const {
    auto err = [](ErrorCode code, std::string message) {
        return Result<void>(Error{code, "addFace: " + std::move(message), {}, 0});
    };
    if (id && !id->isValid())
        return err(ErrorCode::InvalidArgument, "invalid face id");
    if (id && contains(*id)) {
        return err(ErrorCode::DuplicateId, "face " + std::to_string(id->value()) + " exists");
    }
    if (cycle.size() < 3) {
        return err(ErrorCode::InvalidArgument,
                   "a face needs at least 3 vertices, got " + std::to_string(cycle.size()));
    }
    for (std::size_t i = 0; i < cycle.size(); ++i) {
        if (!contains(cycle[i])) {
            return err(ErrorCode::UnknownId, "vertex_ids[" + std::to_string(i) +
                                                 "]: " + vertexName(cycle[i]) + " does not exist");
        }
    }
    std::vector<VertexId> sorted(cycle.begin(), cycle.end());
    std::sort(sorted.begin(), sorted.end());
    if (auto dup = std::adjacent_find(sorted.begin(), sorted.end()); dup != sorted.end()) {
        return err(ErrorCode::InvalidArgument, vertexName(*dup) + " appears twice in the cycle");
    }
    for (std::size_t i = 0; i < cycle.size(); ++i) {
        VertexId a = cycle[i];
        VertexId b = cycle[(i + 1) % cycle.size()];
        if (auto e = findEdge(a, b)) {
            const auto& ends = _eEnds[e->value()];
            std::uint32_t used = _eFaces[e->value()][ends[0] == a ? 0 : 1];
            if (used != kNone) {
                return err(ErrorCode::InvalidArgument,
                           "the directed edge " + std::to_string(a.value()) + "->" +
                               std::to_string(b.value()) + " already belongs to face " +
                               std::to_string(used) +
                               " (faces must be counter-clockwise seen from outside)");
            }
        }
    }
    return {};
}

FaceId Graph::placeFace(std::uint32_t id, std::span<const VertexId> cycle) {
    std::size_t size = std::max<std::size_t>(_fStart.size(), std::size_t{id} + 1);
    growTo(_fStart, size, 0u);
    growTo(_fSize, size, 0u);
    growTo(_fColor, size, 0u);
    growTo(_fFlags, size, std::uint8_t{0});
    _fStart[id] = static_cast<std::uint32_t>(_cyclePool.size());
    _fSize[id] = static_cast<std::uint32_t>(cycle.size());
    _cyclePool.insert(_cyclePool.end(), cycle.begin(), cycle.end());
    _fColor[id] = 0;
    _fFlags[id] = kAlive | kVisible;
    for (std::size_t i = 0; i < cycle.size(); ++i) {
        VertexId a = cycle[i];
        VertexId b = cycle[(i + 1) % cycle.size()];
        auto e = findEdge(a, b);
        EdgeId edge = e ? *e : placeEdge(static_cast<std::uint32_t>(_eEnds.size()), a, b);
        _eFaces[edge.value()][_eEnds[edge.value()][0] == a ? 0 : 1] = id;
    }
    ++_faceCount;
    markFace(id, detail::kAdded);
    return FaceId{id};
}

Result<FaceId> Graph::tryAddFace(std::span<const VertexId> cycle) {
    if (auto ok = checkFace(cycle, std::nullopt); !ok)
        return ok.error();
    return placeFace(static_cast<std::uint32_t>(_fStart.size()), cycle);
}

FaceId Graph::addFace(std::span<const VertexId> cycle) {
    return tryAddFace(cycle).value();
}

FaceId Graph::addFace(std::initializer_list<VertexId> cycle) {
    return addFace(std::span<const VertexId>(cycle.begin(), cycle.size()));
}

void Graph::insertFace(FaceId id, std::span<const VertexId> cycle) {
    checkFace(cycle, id).value();
    placeFace(id.value(), cycle);
}

void Graph::unlinkFace(std::uint32_t face) {
    auto cycle = std::span<const VertexId>(_cyclePool.data() + _fStart[face], _fSize[face]);
    for (std::size_t i = 0; i < cycle.size(); ++i) {
        VertexId a = cycle[i];
        VertexId b = cycle[(i + 1) % cycle.size()];
        if (auto e = findEdge(a, b)) {
            auto& slot = _eFaces[e->value()][_eEnds[e->value()][0] == a ? 0 : 1];
            if (slot == face)
                slot = kNone;
        }
    }
    _fFlags[face] = 0;
    _labels[2].erase(face);
    --_faceCount;
    _cyclePoolHoles += _fSize[face];
    markFace(face, detail::kRemoved);
    // Compact the cycle pool once half of it is holes: amortized O(1) per removal.
    if (_cyclePoolHoles > 1024 && _cyclePoolHoles * 2 > _cyclePool.size()) {
        std::vector<VertexId> pool;
        pool.reserve(_cyclePool.size() - _cyclePoolHoles);
        for (std::uint32_t f = 0; f < _fStart.size(); ++f) {
            if (!(_fFlags[f] & kAlive))
                continue;
            auto start = static_cast<std::uint32_t>(pool.size());
            pool.insert(pool.end(), _cyclePool.begin() + _fStart[f],
                        _cyclePool.begin() + _fStart[f] + _fSize[f]);
            _fStart[f] = start;
        }
        _cyclePool = std::move(pool);
        _cyclePoolHoles = 0;
    }
}

void Graph::removeFace(FaceId face) {
    requireFace(face, "removeFace");
    unlinkFace(face.value());
}

std::vector<FaceId> Graph::faces() const {
    std::vector<FaceId> out;
    out.reserve(_faceCount);
    for (std::uint32_t i = 0; i < _fFlags.size(); ++i) {
        if (_fFlags[i] & kAlive)
            out.emplace_back(i);
    }
    return out;
}

std::span<const VertexId> Graph::faceVertices(FaceId face) const {
    requireFace(face, "faceVertices");
    return {_cyclePool.data() + _fStart[face.value()], _fSize[face.value()]};
}

std::optional<FaceId> Graph::leftFace(VertexId from, VertexId to) const {
    auto e = findEdge(from, to);
    if (!e)
        return std::nullopt;
    std::uint32_t f = _eFaces[e->value()][_eEnds[e->value()][0] == from ? 0 : 1];
    if (f == kNone)
        return std::nullopt;
    return FaceId{f};
}

std::vector<FaceId> Graph::addFacesFromRotation() {
    // Directed edge (e, dir): dir 0 = ends[0]->ends[1]. Visited marks avoid retracing.
    std::vector<std::uint8_t> visited(_eEnds.size() * 2, 0);
    std::vector<FaceId> created;
    std::vector<VertexId> cycle;
    auto activeRotation = [&](std::uint32_t v) {
        std::vector<EdgeId> rotation;
        for (EdgeId e : _vEdges[v]) {
            if (!(_eFlags[e.value()] & kMasked))
                rotation.push_back(e);
        }
        return rotation;
    };
    for (std::uint32_t start = 0; start < _eEnds.size(); ++start) {
        if (!(_eFlags[start] & kAlive) || (_eFlags[start] & kMasked))
            continue;
        for (int dir = 0; dir < 2; ++dir) {
            if (visited[start * 2 + dir] || _eFaces[start][dir] != kNone)
                continue;
            cycle.clear();
            bool free = true;
            std::uint32_t e = start;
            int d = dir;
            std::size_t steps = 0;
            do {
                visited[e * 2 + d] = 1;
                if (_eFaces[e][d] != kNone)
                    free = false;
                VertexId from = _eEnds[e][d];
                VertexId to = _eEnds[e][1 - d];
                cycle.push_back(from);
                // next of from->to is to->w, w the neighbour before `from` in to's rotation
                auto rotation = activeRotation(to.value());
                auto it = std::find(rotation.begin(), rotation.end(), EdgeId{e});
                std::size_t i = static_cast<std::size_t>(it - rotation.begin());
                EdgeId next = rotation[(i + rotation.size() - 1) % rotation.size()];
                e = next.value();
                d = _eEnds[e][0] == to ? 0 : 1;
            } while ((e != start || d != dir) && ++steps <= 2 * _eEnds.size());
            if (!free || cycle.size() < 3)
                continue;
            std::vector<VertexId> sorted = cycle;
            std::sort(sorted.begin(), sorted.end());
            if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
                continue;
            created.push_back(placeFace(static_cast<std::uint32_t>(_fStart.size()), cycle));
        }
    }
    return created;
}

}  // namespace nb
