#include "viewer/core/graph_diff_inverse.h"

#include <algorithm>
#include <unordered_set>

namespace nb::viewer {

GraphDiffView OwnedGraphDiff::view() const {
    GraphDiffView v;
    v.removedFaces = removedFaces;
    v.removedEdges = removedEdges;
    v.removedVertices = removedVertices;
    v.addedVertices.ids = vertexIds;
    v.addedVertices.positions = positions;
    for (const std::string& s : exact)
        v.addedVertices.exact.emplace_back(s);
    v.addedEdges.ids = edgeIds;
    v.addedEdges.endpoints = endpoints;
    v.addedFaces.ids = faceIds;
    v.addedFaces.sizes = faceSizes;
    v.addedFaces.vertexIds = faceVertices;
    v.addedFaces.firstImplicitEdgeId = firstImplicitEdgeId;
    v.movedVertices.ids = moveIds;
    v.movedVertices.positions = movePositions;
    for (const std::string& s : moveExact)
        v.movedVertices.exact.emplace_back(s);
    for (const Colors& c : colors)
        v.colors.push_back({c.kind, c.ids, c.rgba});
    for (const Sizes& s : sizes)
        v.sizes.push_back({s.kind, s.ids, s.values});
    for (const Flags& f : flags)
        v.flags.push_back({f.kind, f.flag, f.set, f.cleared});
    for (const Labels& l : labels) {
        LabelAttributeView lv{l.kind, l.ids, {}};
        for (const std::string& s : l.labels)
            lv.labels.emplace_back(s);
        v.labels.push_back(std::move(lv));
    }
    return v;
}

namespace {

bool alive(std::span<const std::uint8_t> states, Slot s) {
    return s != kNoSlot && s < states.size() && (states[s] & kStateAlive);
}

std::span<const std::uint8_t> statesOf(const MeshGraph& g, ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return g.vertexStates();
        case ElementKind::Edge:
            return g.edgeStates();
        case ElementKind::Face:
            return g.faceStates();
    }
    return {};
}

std::span<const std::uint32_t> colorsOf(const MeshGraph& g, ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return g.vertexColors();
        case ElementKind::Edge:
            return g.edgeColors();
        case ElementKind::Face:
            return g.faceColors();
    }
    return {};
}

std::span<const float> sizesOf(const MeshGraph& g, ElementKind kind) {
    switch (kind) {
        case ElementKind::Vertex:
            return g.vertexSizes();
        case ElementKind::Edge:
            return g.edgeSizes();
        case ElementKind::Face:
            return {};
    }
    return {};
}

std::uint8_t flagBit(ElementFlag flag) {
    return flag == ElementFlag::Visible ? kStateVisible : kStateMasked;
}

// The attributes of the undo diff, one list per kind (and flag), filled on demand.
class Restorer {
public:
    explicit Restorer(OwnedGraphDiff& undo) : _undo(undo) {}

    OwnedGraphDiff::Colors& colors(ElementKind kind) {
        return find(
            _undo.colors, [&](const auto& c) { return c.kind == kind; },
            OwnedGraphDiff::Colors{kind, {}, {}});
    }
    OwnedGraphDiff::Sizes& sizes(ElementKind kind) {
        return find(
            _undo.sizes, [&](const auto& s) { return s.kind == kind; },
            OwnedGraphDiff::Sizes{kind, {}, {}});
    }
    OwnedGraphDiff::Flags& flags(ElementKind kind, ElementFlag flag) {
        return find(
            _undo.flags, [&](const auto& f) { return f.kind == kind && f.flag == flag; },
            OwnedGraphDiff::Flags{kind, flag, {}, {}});
    }
    OwnedGraphDiff::Labels& labels(ElementKind kind) {
        return find(
            _undo.labels, [&](const auto& l) { return l.kind == kind; },
            OwnedGraphDiff::Labels{kind, {}, {}});
    }

    // Everything an element had besides its geometry (an element removed, to come back).
    void element(const MeshGraph& g, ElementKind kind, Slot s, std::uint32_t id) {
        const std::uint8_t state = statesOf(g, kind)[s];
        if (state & kStateOwnColor) {
            colors(kind).ids.push_back(id);
            colors(kind).rgba.push_back(colorsOf(g, kind)[s]);
        }
        if ((state & kStateOwnSize) && kind != ElementKind::Face) {
            sizes(kind).ids.push_back(id);
            sizes(kind).values.push_back(sizesOf(g, kind)[s]);
        }
        for (ElementFlag flag : {ElementFlag::Visible, ElementFlag::Masked})
            flag_(kind, flag, id, (state & flagBit(flag)) != 0);
        if (const std::string_view label = g.label(kind, s); !label.empty()) {
            labels(kind).ids.push_back(id);
            labels(kind).labels.emplace_back(label);
        }
    }

    void flag_(ElementKind kind, ElementFlag flag, std::uint32_t id, bool set) {
        OwnedGraphDiff::Flags& f = flags(kind, flag);
        (set ? f.set : f.cleared).push_back(id);
    }

private:
    template <class T, class Match>
    static T& find(std::vector<T>& list, Match match, T fresh) {
        for (T& item : list)
            if (match(item))
                return item;
        list.push_back(std::move(fresh));
        return list.back();
    }
    OwnedGraphDiff& _undo;
};

// Appends the three coordinates of a joined exact text ("x\ny\nz"); three empty texts
// when there is none.
void appendExact(std::string_view joined, std::vector<std::string>& out) {
    std::size_t start = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const std::size_t end = axis < 2 ? joined.find('\n', start) : joined.size();
        out.emplace_back(joined.empty() ? std::string_view() : joined.substr(start, end - start));
        start = end + 1;
    }
}

// The ids a diff removes that exist, each once.
struct RemovedIds {
    std::unordered_set<std::uint32_t> faces, edges, vertices;
};

// What goes comes back: faces, edges and vertices with everything they had.
RemovedIds keepRemovedElements(const MeshGraph& g, const GraphDiffView& diff, OwnedGraphDiff& undo,
                               Restorer& restore) {
    RemovedIds removed;
    std::vector<Slot> cycle;
    for (std::uint32_t id : diff.removedFaces) {
        const Slot s = g.faceSlot(FaceId{id});
        if (!alive(g.faceStates(), s) || !removed.faces.insert(id).second)
            continue;
        g.faceCycle(s, cycle);
        undo.faceIds.push_back(id);
        undo.faceSizes.push_back(std::uint32_t(cycle.size()));
        for (Slot v : cycle)
            undo.faceVertices.push_back(g.vertexIds()[v]);
        restore.element(g, ElementKind::Face, s, id);
    }
    for (std::uint32_t id : diff.removedEdges) {
        const Slot s = g.edgeSlot(EdgeId{id});
        if (!alive(g.edgeStates(), s) || !removed.edges.insert(id).second)
            continue;
        undo.edgeIds.push_back(id);
        undo.endpoints.push_back(g.vertexIds()[g.edgeEndpoints()[2 * s]]);
        undo.endpoints.push_back(g.vertexIds()[g.edgeEndpoints()[2 * s + 1]]);
        restore.element(g, ElementKind::Edge, s, id);
    }
    bool anyExact = false;
    for (std::uint32_t id : diff.removedVertices) {
        const Slot s = g.vertexSlot(VertexId{id});
        if (!alive(g.vertexStates(), s) || !removed.vertices.insert(id).second)
            continue;
        undo.vertexIds.push_back(id);
        const glm::dvec3 p = g.position(s);
        undo.positions.insert(undo.positions.end(), {p.x, p.y, p.z});
        anyExact = anyExact || !g.exact(s).empty();
        restore.element(g, ElementKind::Vertex, s, id);
    }
    if (anyExact) {
        // Exact text is all or nothing per block: "" x 3 for vertices without.
        for (std::uint32_t id : undo.vertexIds)
            appendExact(g.exact(g.vertexSlot(VertexId{id})), undo.exact);
    }
    return removed;
}

// Moved vertices go back; those with exact text in a block of their own.
void keepMovedPositions(const MeshGraph& g, const VertexMovesView& moves, OwnedGraphDiff& undo,
                        OwnedGraphDiff& exactMoves) {
    for (std::size_t i = 0; i < moves.ids.size(); ++i) {
        const Slot s = g.vertexSlot(VertexId{moves.ids[i]});
        if (!alive(g.vertexStates(), s))
            continue;  // added by this diff: it goes anyway
        const glm::dvec3 p = g.position(s);
        const std::string_view joined = g.exact(s);
        OwnedGraphDiff& target = joined.empty() ? undo : exactMoves;
        target.moveIds.push_back(moves.ids[i]);
        target.movePositions.insert(target.movePositions.end(), {p.x, p.y, p.z});
        if (!joined.empty())
            appendExact(joined, target.moveExact);
    }
}

// Attributes of elements that stay get their old values back. False when one has no way
// back (an own color or size over the mesh default).
bool keepOldAttributes(const MeshGraph& g, const GraphDiffView& diff, Restorer& restore) {
    auto existing = [&](ElementKind kind, std::uint32_t id) -> Slot {
        const Slot s = g.slotOf(kind, id);
        return alive(statesOf(g, kind), s) ? s : kNoSlot;
    };
    for (const ColorAttributeView& c : diff.colors) {
        for (std::uint32_t id : c.ids) {
            const Slot s = existing(c.kind, id);
            if (s == kNoSlot)
                continue;
            if (!(statesOf(g, c.kind)[s] & kStateOwnColor))
                return false;  // no way back to the mesh default
            restore.colors(c.kind).ids.push_back(id);
            restore.colors(c.kind).rgba.push_back(colorsOf(g, c.kind)[s]);
        }
    }
    for (const SizeAttributeView& a : diff.sizes) {
        for (std::uint32_t id : a.ids) {
            const Slot s = existing(a.kind, id);
            if (s == kNoSlot)
                continue;
            if (a.kind == ElementKind::Face || !(statesOf(g, a.kind)[s] & kStateOwnSize))
                return false;
            restore.sizes(a.kind).ids.push_back(id);
            restore.sizes(a.kind).values.push_back(sizesOf(g, a.kind)[s]);
        }
    }
    for (const FlagAttributeView& f : diff.flags) {
        for (const auto* ids : {&f.setIds, &f.clearedIds}) {
            for (std::uint32_t id : *ids) {
                const Slot s = existing(f.kind, id);
                if (s != kNoSlot)
                    restore.flag_(f.kind, f.flag, id, (statesOf(g, f.kind)[s] & flagBit(f.flag)));
            }
        }
    }
    for (const LabelAttributeView& l : diff.labels) {
        for (std::uint32_t id : l.ids) {
            const Slot s = existing(l.kind, id);
            if (s == kNoSlot)
                continue;
            restore.labels(l.kind).ids.push_back(id);
            restore.labels(l.kind).labels.emplace_back(g.label(l.kind, s));
        }
    }
    return true;
}

}  // namespace

bool GraphDiffInverter::before(const MeshGraph& g, const GraphDiffView& diff) {
    _undo = {};
    _exactMoves = {};
    _addedEdgeIds.clear();
    _implicitCandidates.clear();
    _candidateExisted.clear();
    if (diff.reset)
        return false;
    Restorer restore(_undo);
    const RemovedIds removed = keepRemovedElements(g, diff, _undo, restore);

    // What comes goes again (the added faces' new edges are known after the diff).
    for (std::size_t i = 0; i < diff.addedFaces.count(); ++i)
        _undo.removedFaces.push_back(diff.addedFaces.idAt(i));
    for (std::size_t i = 0; i < diff.addedEdges.count(); ++i)
        _addedEdgeIds.push_back(diff.addedEdges.idAt(i));
    for (std::size_t i = 0; i < diff.addedVertices.count(); ++i)
        _undo.removedVertices.push_back(diff.addedVertices.idAt(i));
    for (std::uint32_t k = 0; k < diff.addedFaces.vertexIds.size(); ++k) {
        const std::uint32_t id = diff.addedFaces.firstImplicitEdgeId + k;
        _implicitCandidates.push_back(id);
        _candidateExisted.push_back(alive(g.edgeStates(), g.edgeSlot(EdgeId{id})));
    }

    keepMovedPositions(g, diff.movedVertices, _undo, _exactMoves);
    if (!keepOldAttributes(g, diff, restore))
        return false;

    _expected.vertices = g.vertexCount() - removed.vertices.size() + diff.addedVertices.count();
    _expected.edges = g.edgeCount() - removed.edges.size() + diff.addedEdges.count();
    _expected.faces = g.faceCount() - removed.faces.size() + diff.addedFaces.count();
    return true;
}

bool GraphDiffInverter::after(const MeshGraph& g, std::vector<OwnedGraphDiff>& out) {
    // The added faces' new edges: ids of the implicit range that did not exist before.
    std::vector<std::uint32_t> removedEdges = _addedEdgeIds;
    for (std::size_t k = 0; k < _implicitCandidates.size(); ++k) {
        const std::uint32_t id = _implicitCandidates[k];
        if (!_candidateExisted[k] && alive(g.edgeStates(), g.edgeSlot(EdgeId{id})) &&
            std::find(_addedEdgeIds.begin(), _addedEdgeIds.end(), id) == _addedEdgeIds.end())
            removedEdges.push_back(id);
    }
    const std::size_t implicitEdges = removedEdges.size() - _addedEdgeIds.size();
    // A removal that took more with it than the diff named cannot be undone from this.
    if (g.vertexCount() != _expected.vertices || g.faceCount() != _expected.faces ||
        g.edgeCount() != _expected.edges + implicitEdges)
        return false;
    _undo.removedEdges = std::move(removedEdges);
    // The faces coming back find their edges (none are created), so any id will do.
    _undo.firstImplicitEdgeId = 0xF0000000u;
    out.push_back(std::move(_undo));
    if (!_exactMoves.moveIds.empty())
        out.push_back(std::move(_exactMoves));
    _undo = {};
    _exactMoves = {};
    return true;
}

}  // namespace nb::viewer
