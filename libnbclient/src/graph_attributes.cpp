// nb::Graph: per-element attributes, content comparison, and the mirror copy helpers.
#include <cmath>
#include <string>

#include "graph_access.h"
#include "nb/graph.h"

namespace nb {

namespace {

void checkSize(float size) {
    if (!std::isfinite(size) || size < 0.0f) {
        throw Exception(Error{ErrorCode::InvalidArgument,
                              "setSize: size must be finite and >= 0, got " + std::to_string(size),
                              {},
                              0});
    }
}

std::optional<Color> colorOf(std::uint8_t flags, std::uint32_t rgba) {
    if (!detail::GraphAccess::hasColor(flags))
        return std::nullopt;
    return Color::fromRgba8(rgba);
}

void setFlag(std::uint8_t& flags, std::uint8_t bit, bool on) {
    flags = static_cast<std::uint8_t>(on ? (flags | bit) : (flags & ~bit));
}

void setLabelIn(std::unordered_map<std::uint32_t, std::string>& map, std::uint32_t id,
                std::string label) {
    if (label.empty()) {
        map.erase(id);
    } else {
        map[id] = std::move(label);
    }
}

std::string labelIn(const std::unordered_map<std::uint32_t, std::string>& map, std::uint32_t id) {
    auto it = map.find(id);
    return it == map.end() ? std::string() : it->second;
}

}  // namespace

// Colours are stored as 8-bit RGBA: that is the wire precision, so what the graph
// reports is what the viewer shows.
void Graph::setColor(VertexId v, const Color& color) {
    requireVertex(v, "setColor");
    _vColor[v.value()] = color.toRgba8();
    _vFlags[v.value()] |= kHasColor;
    markVertex(v.value(), detail::kColorChanged);
}
void Graph::setColor(EdgeId e, const Color& color) {
    requireEdge(e, "setColor");
    _eColor[e.value()] = color.toRgba8();
    _eFlags[e.value()] |= kHasColor;
    markEdge(e.value(), detail::kColorChanged);
}
void Graph::setColor(FaceId f, const Color& color) {
    requireFace(f, "setColor");
    _fColor[f.value()] = color.toRgba8();
    _fFlags[f.value()] |= kHasColor;
    markFace(f.value(), detail::kColorChanged);
}
std::optional<Color> Graph::color(VertexId v) const {
    requireVertex(v, "color");
    return colorOf(_vFlags[v.value()], _vColor[v.value()]);
}
std::optional<Color> Graph::color(EdgeId e) const {
    requireEdge(e, "color");
    return colorOf(_eFlags[e.value()], _eColor[e.value()]);
}
std::optional<Color> Graph::color(FaceId f) const {
    requireFace(f, "color");
    return colorOf(_fFlags[f.value()], _fColor[f.value()]);
}

void Graph::setSize(VertexId v, float size) {
    requireVertex(v, "setSize");
    checkSize(size);
    _vSize[v.value()] = size;
    _vFlags[v.value()] |= kHasSize;
    markVertex(v.value(), detail::kSizeChanged);
}
void Graph::setSize(EdgeId e, float size) {
    requireEdge(e, "setSize");
    checkSize(size);
    _eSize[e.value()] = size;
    _eFlags[e.value()] |= kHasSize;
    markEdge(e.value(), detail::kSizeChanged);
}
std::optional<float> Graph::size(VertexId v) const {
    requireVertex(v, "size");
    if (!(_vFlags[v.value()] & kHasSize))
        return std::nullopt;
    return _vSize[v.value()];
}
std::optional<float> Graph::size(EdgeId e) const {
    requireEdge(e, "size");
    if (!(_eFlags[e.value()] & kHasSize))
        return std::nullopt;
    return _eSize[e.value()];
}

void Graph::setVisible(VertexId v, bool visible) {
    requireVertex(v, "setVisible");
    setFlag(_vFlags[v.value()], kVisible, visible);
    markVertex(v.value(), detail::kFlagsChanged);
}
void Graph::setVisible(EdgeId e, bool visible) {
    requireEdge(e, "setVisible");
    setFlag(_eFlags[e.value()], kVisible, visible);
    markEdge(e.value(), detail::kFlagsChanged);
}
void Graph::setVisible(FaceId f, bool visible) {
    requireFace(f, "setVisible");
    setFlag(_fFlags[f.value()], kVisible, visible);
    markFace(f.value(), detail::kFlagsChanged);
}
bool Graph::isVisible(VertexId v) const {
    requireVertex(v, "isVisible");
    return _vFlags[v.value()] & kVisible;
}
bool Graph::isVisible(EdgeId e) const {
    requireEdge(e, "isVisible");
    return _eFlags[e.value()] & kVisible;
}
bool Graph::isVisible(FaceId f) const {
    requireFace(f, "isVisible");
    return _fFlags[f.value()] & kVisible;
}

void Graph::setMasked(VertexId v, bool masked) {
    requireVertex(v, "setMasked");
    setFlag(_vFlags[v.value()], kMasked, masked);
    markVertex(v.value(), detail::kFlagsChanged);
}
void Graph::setMasked(EdgeId e, bool masked) {
    requireEdge(e, "setMasked");
    setFlag(_eFlags[e.value()], kMasked, masked);
    markEdge(e.value(), detail::kFlagsChanged);
}
void Graph::setMasked(FaceId f, bool masked) {
    requireFace(f, "setMasked");
    setFlag(_fFlags[f.value()], kMasked, masked);
    markFace(f.value(), detail::kFlagsChanged);
}
bool Graph::isMasked(VertexId v) const {
    requireVertex(v, "isMasked");
    return _vFlags[v.value()] & kMasked;
}
bool Graph::isMasked(EdgeId e) const {
    requireEdge(e, "isMasked");
    return _eFlags[e.value()] & kMasked;
}
bool Graph::isMasked(FaceId f) const {
    requireFace(f, "isMasked");
    return _fFlags[f.value()] & kMasked;
}

void Graph::setLabel(VertexId v, std::string label) {
    requireVertex(v, "setLabel");
    setLabelIn(_labels[0], v.value(), std::move(label));
    markVertex(v.value(), detail::kLabelChanged);
}
void Graph::setLabel(EdgeId e, std::string label) {
    requireEdge(e, "setLabel");
    setLabelIn(_labels[1], e.value(), std::move(label));
    markEdge(e.value(), detail::kLabelChanged);
}
void Graph::setLabel(FaceId f, std::string label) {
    requireFace(f, "setLabel");
    setLabelIn(_labels[2], f.value(), std::move(label));
    markFace(f.value(), detail::kLabelChanged);
}
std::string Graph::label(VertexId v) const {
    requireVertex(v, "label");
    return labelIn(_labels[0], v.value());
}
std::string Graph::label(EdgeId e) const {
    requireEdge(e, "label");
    return labelIn(_labels[1], e.value());
}
std::string Graph::label(FaceId f) const {
    requireFace(f, "label");
    return labelIn(_labels[2], f.value());
}

bool Graph::sameContentAs(const Graph& other) const {
    using A = detail::GraphAccess;
    if (_vertexCount != other._vertexCount || _edgeCount != other._edgeCount ||
        _faceCount != other._faceCount || _labels != other._labels) {
        return false;
    }
    // Compare flags without the bits that only say "attribute unset", then values.
    for (std::uint32_t i = 0; i < std::max(_vFlags.size(), other._vFlags.size()); ++i) {
        bool a = A::vertexAlive(*this, i), b = A::vertexAlive(other, i);
        if (a != b)
            return false;
        if (!a)
            continue;
        if (_vFlags[i] != other._vFlags[i] || _vPos[i] != other._vPos[i])
            return false;
        const ExactPoint3* ea = A::exact(*this, i);
        const ExactPoint3* eb = A::exact(other, i);
        if ((ea == nullptr) != (eb == nullptr) || (ea && !(*ea == *eb)))
            return false;
        if ((_vFlags[i] & kHasColor) && _vColor[i] != other._vColor[i])
            return false;
        if ((_vFlags[i] & kHasSize) && _vSize[i] != other._vSize[i])
            return false;
    }
    for (std::uint32_t i = 0; i < std::max(_eFlags.size(), other._eFlags.size()); ++i) {
        bool a = A::edgeAlive(*this, i), b = A::edgeAlive(other, i);
        if (a != b)
            return false;
        if (!a)
            continue;
        if (_eFlags[i] != other._eFlags[i] || _eEnds[i] != other._eEnds[i])
            return false;
        if ((_eFlags[i] & kHasColor) && _eColor[i] != other._eColor[i])
            return false;
        if ((_eFlags[i] & kHasSize) && _eSize[i] != other._eSize[i])
            return false;
    }
    for (std::uint32_t i = 0; i < std::max(_fFlags.size(), other._fFlags.size()); ++i) {
        bool a = A::faceAlive(*this, i), b = A::faceAlive(other, i);
        if (a != b)
            return false;
        if (!a)
            continue;
        if (_fFlags[i] != other._fFlags[i])
            return false;
        if ((_fFlags[i] & kHasColor) && _fColor[i] != other._fColor[i])
            return false;
        auto ca = A::cycle(*this, i);
        auto cb = A::cycle(other, i);
        if (!std::equal(ca.begin(), ca.end(), cb.begin(), cb.end()))
            return false;
    }
    return true;
}

// --- mirror helpers -----------------------------------------------------------------

namespace detail {

void GraphAccess::setVertexRgba(Graph& g, std::uint32_t id, std::uint32_t rgba) {
    g._vColor[id] = rgba;
    g._vFlags[id] |= Graph::kHasColor;
    g.markVertex(id, kColorChanged);
}
void GraphAccess::setEdgeRgba(Graph& g, std::uint32_t id, std::uint32_t rgba) {
    g._eColor[id] = rgba;
    g._eFlags[id] |= Graph::kHasColor;
    g.markEdge(id, kColorChanged);
}
void GraphAccess::setFaceRgba(Graph& g, std::uint32_t id, std::uint32_t rgba) {
    g._fColor[id] = rgba;
    g._fFlags[id] |= Graph::kHasColor;
    g.markFace(id, kColorChanged);
}

void GraphAccess::copyVertexAttributes(Graph& t, const Graph& s, std::uint32_t id) {
    t._vFlags[id] = s._vFlags[id];
    t._vColor[id] = s._vColor[id];
    t._vSize[id] = s._vSize[id];
    setLabelIn(t._labels[0], id, labelIn(s._labels[0], id));
}
void GraphAccess::copyEdgeAttributes(Graph& t, const Graph& s, std::uint32_t id) {
    t._eFlags[id] = s._eFlags[id];
    t._eColor[id] = s._eColor[id];
    t._eSize[id] = s._eSize[id];
    setLabelIn(t._labels[1], id, labelIn(s._labels[1], id));
}
void GraphAccess::copyFaceAttributes(Graph& t, const Graph& s, std::uint32_t id) {
    t._fFlags[id] = s._fFlags[id];
    t._fColor[id] = s._fColor[id];
    setLabelIn(t._labels[2], id, labelIn(s._labels[2], id));
}

void GraphAccess::copyVertex(Graph& t, const Graph& s, std::uint32_t id) {
    bool inSource = vertexAlive(s, id);
    if (vertexAlive(t, id)) {
        if (inSource) {
            // Same vertex, moved: take the position only (attribute changes come as their
            // own entries), keep the incidences.
            if (const ExactPoint3* e = exact(s, id)) {
                t.setPosition(VertexId{id}, *e);
            } else {
                t.setPosition(VertexId{id}, s._vPos[id]);
            }
            return;
        }
        t.removeVertex(VertexId{id});
        return;
    }
    if (!inSource)
        return;
    t.placeVertex(id, s._vPos[id], exact(s, id));
    copyVertexAttributes(t, s, id);
}

void GraphAccess::copyEdge(Graph& t, const Graph& s, std::uint32_t id) {
    bool inSource = edgeAlive(s, id);
    if (edgeAlive(t, id)) {
        if (inSource && t._eEnds[id] == s._eEnds[id]) {
            copyEdgeAttributes(t, s, id);
            return;
        }
        t.unlinkEdge(id);
    }
    if (!inSource)
        return;
    t.placeEdge(id, s._eEnds[id][0], s._eEnds[id][1]);
    copyEdgeAttributes(t, s, id);
}

void GraphAccess::copyFace(Graph& t, const Graph& s, std::uint32_t id) {
    bool inSource = faceAlive(s, id);
    if (faceAlive(t, id)) {
        auto ct = cycle(t, id);
        auto cs = inSource ? cycle(s, id) : std::span<const VertexId>{};
        if (inSource && std::equal(ct.begin(), ct.end(), cs.begin(), cs.end())) {
            copyFaceAttributes(t, s, id);
            return;
        }
        t.unlinkFace(id);
    }
    if (!inSource)
        return;
    t.placeFace(id, cycle(s, id));
    copyFaceAttributes(t, s, id);
}

}  // namespace detail

}  // namespace nb
