// detail::GraphDelta: journal, full and comparison deltas, and applying them to a mirror.
#include "graph_delta.h"

#include <algorithm>
#include <cmath>

#include "graph_access.h"

namespace nb::detail {

using A = GraphAccess;

bool GraphDelta::empty() const {
    return changeCount() == 0 && !reset;
}

std::size_t GraphDelta::changeCount() const {
    std::size_t n = removedFaces.size() + removedEdges.size() + removedVertices.size() +
                    addedVertices.size() + addedEdges.size() + addedFaces.size() +
                    movedVertices.size();
    for (int k = 0; k < 3; ++k) {
        n += colors[k].size() + sizes[k].size() + flags[k].size() + labels[k].size();
    }
    return n;
}

namespace {

// Non-default attributes of an added element go out with it.
void addAttributes(GraphDelta& d, int kind, std::uint8_t flags, bool hasLabel, std::uint32_t id) {
    if (A::hasColor(flags))
        d.colors[kind].push_back(id);
    if (A::hasSize(flags))
        d.sizes[kind].push_back(id);
    if (!A::visible(flags) || A::masked(flags))
        d.flags[kind].push_back(id);
    if (hasLabel)
        d.labels[kind].push_back(id);
}

void changedAttributes(GraphDelta& d, int kind, std::uint8_t bits, std::uint32_t id) {
    if (bits & kColorChanged)
        d.colors[kind].push_back(id);
    if (bits & kSizeChanged)
        d.sizes[kind].push_back(id);
    if (bits & kFlagsChanged)
        d.flags[kind].push_back(id);
    if (bits & kLabelChanged)
        d.labels[kind].push_back(id);
}

void sortAll(GraphDelta& d) {
    for (auto* list : {&d.removedFaces, &d.removedEdges, &d.removedVertices, &d.addedVertices,
                       &d.addedEdges, &d.addedFaces, &d.movedVertices}) {
        std::sort(list->begin(), list->end());
    }
    for (int k = 0; k < 3; ++k) {
        for (auto* list : {&d.colors[k], &d.sizes[k], &d.flags[k], &d.labels[k]}) {
            std::sort(list->begin(), list->end());
        }
    }
}

}  // namespace

GraphDelta deltaFromJournal(const Graph& g) {
    GraphDelta d;
    for (std::uint32_t id : A::dirtyVertices(g)) {
        std::uint8_t bits = A::vertexDirty(g, id);
        if (bits & kRemoved)
            d.removedVertices.push_back(id);
        if (bits & kAdded) {
            d.addedVertices.push_back(id);
            addAttributes(d, 0, A::vertexFlags(g, id), A::label(g, 0, id) != nullptr, id);
        } else if (A::vertexAlive(g, id)) {
            if (bits & kMoved)
                d.movedVertices.push_back(id);
            changedAttributes(d, 0, bits, id);
        }
    }
    for (std::uint32_t id : A::dirtyEdges(g)) {
        std::uint8_t bits = A::edgeDirty(g, id);
        if (bits & kRemoved)
            d.removedEdges.push_back(id);
        if (bits & kAdded) {
            d.addedEdges.push_back(id);
            addAttributes(d, 1, A::edgeFlags(g, id), A::label(g, 1, id) != nullptr, id);
        } else if (A::edgeAlive(g, id)) {
            changedAttributes(d, 1, bits, id);
        }
    }
    for (std::uint32_t id : A::dirtyFaces(g)) {
        std::uint8_t bits = A::faceDirty(g, id);
        if (bits & kRemoved)
            d.removedFaces.push_back(id);
        if (bits & kAdded) {
            d.addedFaces.push_back(id);
            addAttributes(d, 2, A::faceFlags(g, id), A::label(g, 2, id) != nullptr, id);
        } else if (A::faceAlive(g, id)) {
            changedAttributes(d, 2, bits & ~kSizeChanged, id);
        }
    }
    sortAll(d);
    return d;
}

GraphDelta fullDelta(const Graph& g) {
    GraphDelta d;
    d.reset = true;
    for (std::uint32_t id = 0; id < g.vertexIdBound(); ++id) {
        if (!A::vertexAlive(g, id))
            continue;
        d.addedVertices.push_back(id);
        addAttributes(d, 0, A::vertexFlags(g, id), A::label(g, 0, id) != nullptr, id);
    }
    for (std::uint32_t id = 0; id < g.edgeIdBound(); ++id) {
        if (!A::edgeAlive(g, id))
            continue;
        d.addedEdges.push_back(id);
        addAttributes(d, 1, A::edgeFlags(g, id), A::label(g, 1, id) != nullptr, id);
    }
    for (std::uint32_t id = 0; id < g.faceIdBound(); ++id) {
        if (!A::faceAlive(g, id))
            continue;
        d.addedFaces.push_back(id);
        addAttributes(d, 2, A::faceFlags(g, id), A::label(g, 2, id) != nullptr, id);
    }
    return d;
}

namespace {

bool sameExact(const ExactPoint3* a, const ExactPoint3* b) {
    if (a == nullptr || b == nullptr)
        return a == b;
    return *a == *b;
}

bool sameLabel(const std::string* a, const std::string* b) {
    if (a == nullptr || b == nullptr)
        return a == b;
    return *a == *b;
}

constexpr std::uint8_t kFlagMask = 2 | 4;  // Graph's visible and masked bits

// Attribute differences of an element alive in both graphs.
void compareAttributes(GraphDelta& d, int kind, std::uint32_t id, std::uint8_t fm, std::uint8_t fg,
                       std::uint32_t cm, std::uint32_t cg, float sm, float sg,
                       const std::string* lm, const std::string* lg) {
    if (A::hasColor(fg) && (!A::hasColor(fm) || cm != cg))
        d.colors[kind].push_back(id);
    if (kind < 2 && A::hasSize(fg) && (!A::hasSize(fm) || sm != sg))
        d.sizes[kind].push_back(id);
    if ((fm & kFlagMask) != (fg & kFlagMask))
        d.flags[kind].push_back(id);
    if (!sameLabel(lm, lg))
        d.labels[kind].push_back(id);
}

}  // namespace

GraphDelta deltaByComparison(const Graph& m, const Graph& g) {
    GraphDelta d;
    std::uint32_t vBound = std::max(m.vertexIdBound(), g.vertexIdBound());
    for (std::uint32_t id = 0; id < vBound; ++id) {
        bool inM = A::vertexAlive(m, id), inG = A::vertexAlive(g, id);
        if (inM && !inG)
            d.removedVertices.push_back(id);
        if (inG && !inM) {
            d.addedVertices.push_back(id);
            addAttributes(d, 0, A::vertexFlags(g, id), A::label(g, 0, id) != nullptr, id);
        }
        if (inM && inG) {
            if (!(A::position(m, id) == A::position(g, id)) ||
                !sameExact(A::exact(m, id), A::exact(g, id))) {
                d.movedVertices.push_back(id);
            }
            compareAttributes(d, 0, id, A::vertexFlags(m, id), A::vertexFlags(g, id),
                              A::vertexColor(m, id), A::vertexColor(g, id), A::vertexSize(m, id),
                              A::vertexSize(g, id), A::label(m, 0, id), A::label(g, 0, id));
        }
    }
    std::uint32_t eBound = std::max(m.edgeIdBound(), g.edgeIdBound());
    for (std::uint32_t id = 0; id < eBound; ++id) {
        bool inM = A::edgeAlive(m, id), inG = A::edgeAlive(g, id);
        // An edge whose endpoint is removed goes with it on the viewer side, but naming it
        // keeps the diff explicit.
        bool same = inM && inG && A::ends(m, id) == A::ends(g, id) &&
                    A::vertexAlive(g, A::ends(m, id)[0].value());
        bool vertexReplaced =
            same && (std::binary_search(d.removedVertices.begin(), d.removedVertices.end(),
                                        A::ends(m, id)[0].value()) ||
                     std::binary_search(d.removedVertices.begin(), d.removedVertices.end(),
                                        A::ends(m, id)[1].value()));
        if (vertexReplaced)
            same = false;
        if (inM && !same)
            d.removedEdges.push_back(id);
        if (inG && !same) {
            d.addedEdges.push_back(id);
            addAttributes(d, 1, A::edgeFlags(g, id), A::label(g, 1, id) != nullptr, id);
        }
        if (same) {
            compareAttributes(d, 1, id, A::edgeFlags(m, id), A::edgeFlags(g, id),
                              A::edgeColor(m, id), A::edgeColor(g, id), A::edgeSize(m, id),
                              A::edgeSize(g, id), A::label(m, 1, id), A::label(g, 1, id));
        }
    }
    std::uint32_t fBound = std::max(m.faceIdBound(), g.faceIdBound());
    for (std::uint32_t id = 0; id < fBound; ++id) {
        bool inM = A::faceAlive(m, id), inG = A::faceAlive(g, id);
        bool same = false;
        if (inM && inG) {
            auto cm = A::cycle(m, id);
            auto cg = A::cycle(g, id);
            same = std::equal(cm.begin(), cm.end(), cg.begin(), cg.end());
            // A face survives only if all its edges survive unchanged.
            for (std::size_t i = 0; same && i < cg.size(); ++i) {
                auto e = g.findEdge(cg[i], cg[(i + 1) % cg.size()]);
                same = e && std::binary_search(d.addedEdges.begin(), d.addedEdges.end(),
                                               e->value()) == false;
            }
        }
        if (inM && !same)
            d.removedFaces.push_back(id);
        if (inG && !same) {
            d.addedFaces.push_back(id);
            addAttributes(d, 2, A::faceFlags(g, id), A::label(g, 2, id) != nullptr, id);
        }
        if (same) {
            compareAttributes(d, 2, id, A::faceFlags(m, id), A::faceFlags(g, id),
                              A::faceColor(m, id), A::faceColor(g, id), 0.0f, 0.0f,
                              A::label(m, 2, id), A::label(g, 2, id));
        }
    }
    return d;
}

void applyDelta(Graph& m, const Graph& g, const GraphDelta& d) {
    if (d.reset)
        m.clear();
    for (std::uint32_t id : d.removedFaces) {
        if (A::faceAlive(m, id))
            m.removeFace(FaceId{id});
    }
    for (std::uint32_t id : d.removedEdges) {
        if (A::edgeAlive(m, id))
            m.removeEdge(EdgeId{id});
    }
    for (std::uint32_t id : d.removedVertices) {
        if (A::vertexAlive(m, id))
            m.removeVertex(VertexId{id});
    }
    for (std::uint32_t id : d.addedVertices)
        A::copyVertex(m, g, id);
    for (std::uint32_t id : d.addedEdges)
        A::copyEdge(m, g, id);
    for (std::uint32_t id : d.addedFaces)
        A::copyFace(m, g, id);
    for (std::uint32_t id : d.movedVertices)
        A::copyVertex(m, g, id);
    for (std::uint32_t id : d.colors[0])
        A::copyVertexAttributes(m, g, id);
    for (std::uint32_t id : d.sizes[0])
        A::copyVertexAttributes(m, g, id);
    for (std::uint32_t id : d.flags[0])
        A::copyVertexAttributes(m, g, id);
    for (std::uint32_t id : d.labels[0])
        A::copyVertexAttributes(m, g, id);
    for (std::uint32_t id : d.colors[1])
        A::copyEdgeAttributes(m, g, id);
    for (std::uint32_t id : d.sizes[1])
        A::copyEdgeAttributes(m, g, id);
    for (std::uint32_t id : d.flags[1])
        A::copyEdgeAttributes(m, g, id);
    for (std::uint32_t id : d.labels[1])
        A::copyEdgeAttributes(m, g, id);
    for (std::uint32_t id : d.colors[2])
        A::copyFaceAttributes(m, g, id);
    for (std::uint32_t id : d.flags[2])
        A::copyFaceAttributes(m, g, id);
    for (std::uint32_t id : d.labels[2])
        A::copyFaceAttributes(m, g, id);
    // The mirror's own journal is never sent; drop it so it does not grow.
    A::consumeChanges(m);
}

Result<void> validateDelta(const Graph& g, const GraphDelta& d) {
    auto bad = [](std::uint32_t id, const char* what) {
        return Error{ErrorCode::NotFinite,
                     "vertex " + std::to_string(id) + " has a " + what + " that is NaN or infinite",
                     {},
                     0};
    };
    for (const auto* list : {&d.addedVertices, &d.movedVertices}) {
        for (std::uint32_t id : *list) {
            if (!A::position(g, id).isFinite())
                return bad(id, "position");
        }
    }
    for (std::uint32_t id : d.sizes[0]) {
        if (!std::isfinite(A::vertexSize(g, id)))
            return bad(id, "size");
    }
    return {};
}

}  // namespace nb::detail
