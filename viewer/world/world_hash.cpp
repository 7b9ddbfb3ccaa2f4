// The canonical world hash (PROTOCOL.md, "World hash"). Everything that a client sent and
// the viewer shows goes in, in a canonical order; client instances, session numbers,
// connection state, slots and the selection stay out, so the same client run twice (or
// two viewers fed the same messages) give the same hash.

#include <algorithm>
#include <cstring>
#include <string>
#include <tuple>
#include <vector>

#include "viewer/world/world.h"

namespace nb::viewer {

namespace {

class Hasher {
public:
    void add(std::uint64_t v) { _h = mixHash(_h ^ v) + 0x9E3779B97F4A7C15ull; }
    void add(double v) {
        if (v == 0.0) {
            v = 0.0;  // -0 and +0 draw the same
        }
        std::uint64_t bits;
        std::memcpy(&bits, &v, sizeof bits);
        add(bits);
    }
    void add(float v) { add(double(v)); }
    void add(bool v) { add(std::uint64_t(v ? 1 : 0)); }
    void add(std::string_view text) {
        add(std::uint64_t(text.size()));
        std::uint64_t word = 0;
        std::size_t n = 0;
        for (char c : text) {
            word = (word << 8) | std::uint8_t(c);
            if (++n == 8) {
                add(word);
                word = 0;
                n = 0;
            }
        }
        if (n > 0) {
            add(word);
        }
    }
    template <int N, class T>
    void addVec(const T& v) {
        for (int k = 0; k < N; ++k)
            add(double(v[k]));
    }
    std::uint64_t value() const { return _h; }

private:
    std::uint64_t _h = 0x243F6A8885A308D3ull;
};

// The per-element attributes a client can set (not alive/selected: viewer state).
void addElementAttributes(Hasher& h, std::uint8_t state, std::span<const std::uint32_t> colors,
                          std::span<const float> sizes, std::string_view label, Slot s) {
    h.add(std::uint64_t(state & (kStateVisible | kStateMasked)));
    const bool ownColor = state & kStateOwnColor;
    h.add(ownColor);
    if (ownColor)
        h.add(std::uint64_t(colors[s]));
    const bool ownSize = state & kStateOwnSize;
    h.add(ownSize);
    if (ownSize)
        h.add(sizes[s]);
    h.add(label);
}

std::vector<std::pair<std::uint32_t, Slot>> sortedById(std::span<const std::uint32_t> ids,
                                                       std::span<const std::uint8_t> states) {
    std::vector<std::pair<std::uint32_t, Slot>> order;
    for (Slot s = 0; s < ids.size(); ++s) {
        if (states[s] & kStateAlive)
            order.emplace_back(ids[s], s);
    }
    std::sort(order.begin(), order.end());
    return order;
}

std::uint64_t meshHash(const Mesh& mesh) {
    Hasher h;
    const MeshProperties& p = mesh.properties();
    h.add(std::string_view(p.name));
    h.add(std::uint64_t(p.renderMode));
    h.add(std::uint64_t(p.shading));
    h.add(std::uint64_t(p.transparency));
    h.add(p.opacity);
    h.add(p.visible);
    h.addVec<3>(p.worldPosition);
    h.addVec<3>(p.worldScale);
    h.addVec<4>(p.defaultVertexColor);
    h.addVec<4>(p.defaultEdgeColor);
    h.addVec<4>(p.defaultFaceColor);
    h.add(p.defaultVertexSize);
    h.add(p.defaultEdgeWidth);
    h.add(std::uint64_t(p.elementStyle));
    h.add(p.hiddenLines);

    const MeshGraph& g = mesh.graph();
    const auto positions = g.positions();
    const auto vIds = g.vertexIds();
    h.add(std::uint64_t(g.vertexCount()));
    for (auto [id, s] : sortedById(vIds, g.vertexStates())) {
        h.add(std::uint64_t(id));
        h.add(positions[3 * std::size_t(s)]);
        h.add(positions[3 * std::size_t(s) + 1]);
        h.add(positions[3 * std::size_t(s) + 2]);
        h.add(g.exact(s));
        addElementAttributes(h, g.vertexStates()[s], g.vertexColors(), g.vertexSizes(),
                             g.label(ElementKind::Vertex, s), s);
    }
    const auto endpoints = g.edgeEndpoints();
    h.add(std::uint64_t(g.edgeCount()));
    for (auto [id, s] : sortedById(g.edgeIds(), g.edgeStates())) {
        h.add(std::uint64_t(id));
        // Edges are undirected: hash the endpoints in id order.
        std::uint32_t a = vIds[endpoints[2 * std::size_t(s)]];
        std::uint32_t b = vIds[endpoints[2 * std::size_t(s) + 1]];
        h.add(std::uint64_t(std::min(a, b)));
        h.add(std::uint64_t(std::max(a, b)));
        addElementAttributes(h, g.edgeStates()[s], g.edgeColors(), g.edgeSizes(),
                             g.label(ElementKind::Edge, s), s);
    }
    h.add(std::uint64_t(g.faceCount()));
    std::vector<Slot> cycle;
    for (auto [id, s] : sortedById(g.faceIds(), g.faceStates())) {
        h.add(std::uint64_t(id));
        g.faceCycle(s, cycle);
        h.add(std::uint64_t(cycle.size()));
        for (Slot v : cycle)
            h.add(std::uint64_t(vIds[v]));
        addElementAttributes(h, g.faceStates()[s], g.faceColors(), {},
                             g.label(ElementKind::Face, s), s);
    }
    return h.value();
}

std::uint64_t textHash(const TextEntity& text) {
    Hasher h;
    const TextProperties& p = text.properties();
    h.add(std::string_view(p.text));
    h.addVec<3>(p.worldPosition);
    h.addVec<4>(p.color);
    h.add(p.size);
    h.add(p.visible);
    return h.value();
}

struct Keyed {
    std::string_view clientName;
    EntityKind kind;
    std::uint32_t id;
    std::uint64_t hash;
    auto key() const { return std::tie(clientName, kind, id, hash); }
};

}  // namespace

std::uint64_t Mesh::contentHash() const {
    if (!_hashed || _hashedRevision != revision()) {
        _hash = meshHash(*this);
        _hashedRevision = revision();
        _hashed = true;
    }
    return _hash;
}

std::uint64_t World::hash() const {
    static const std::string kUnknown;
    auto nameOf = [&](ClientInstance c) -> std::string_view {
        auto it = _clients.find(c);
        return it == _clients.end() ? std::string_view(kUnknown)
                                    : std::string_view(it->second.name);
    };
    std::vector<Keyed> entities;
    entities.reserve(entityCount());
    for (const auto& [key, mesh] : _meshes) {
        entities.push_back(Keyed{nameOf(key.owner), EntityKind::Mesh, key.id, mesh->contentHash()});
    }
    for (const auto& [key, text] : _texts) {
        entities.push_back(Keyed{nameOf(key.owner), EntityKind::Text, key.id, textHash(*text)});
    }
    // Ties (two clients of one name with the same entity id) fall back to the content
    // hash, so the order never depends on client instances.
    std::sort(entities.begin(), entities.end(),
              [](const Keyed& a, const Keyed& b) { return a.key() < b.key(); });
    Hasher h;
    h.add(std::uint64_t(entities.size()));
    for (const Keyed& e : entities) {
        h.add(e.clientName);
        // The wire's number of the kind (ENTITY_KIND_MESH = 1, ...), which the hash has
        // always used: hashes stay comparable with other viewers and recordings.
        h.add(std::uint64_t(e.kind) + 1);
        h.add(std::uint64_t(e.id));
        h.add(e.hash);
    }
    return h.value();
}

}  // namespace nb::viewer
