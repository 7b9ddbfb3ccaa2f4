/// \file
/// nb::adapters::GraphSync: mirrors an evolving foreign structure into an nb::Graph.
///
/// Part of the opt-in adapter layer (nb/cgal/, nb/leda/). This header itself includes no
/// third-party header: the CGAL and the LEDA adapters are thin layers over it.
/// \ingroup cgal_adapters
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "nb/color.h"
#include "nb/exact_point3.h"
#include "nb/graph.h"
#include "nb/vec3.h"

namespace nb::adapters {

/// \addtogroup cgal_adapters
/// @{

/// A vertex position as an adapter reads it: the drawing double and, when the source
/// structure is exact, the exact rational point (which then defines the drawing value).
struct VertexPosition {
    /// The position drawn (derived from `exact` when that is set).
    Vec3 drawn;
    /// The exact position, for exact sources.
    std::optional<ExactPoint3> exact;
};

/// What one synchronization pass could not mirror (elements the graph rejected).
struct SyncReport {
    /// Vertices the graph rejected (e.g. NaN positions).
    std::size_t skippedVertices = 0;
    /// Edges the graph rejected.
    std::size_t skippedEdges = 0;
    /// Faces the graph rejected (e.g. non-manifold input).
    std::size_t skippedFaces = 0;
    std::string firstProblem;  ///< the graph's message for the first skipped element

    /// True when nothing was skipped.
    bool complete() const { return skippedVertices + skippedEdges + skippedFaces == 0; }
};

/// Keeps an nb::Graph equal to a foreign structure across repeated passes, changing only
/// what changed, so `Session::updateMesh` sends a small diff for a small change.
///
/// A pass is `begin()`, then `vertex()` for every vertex (keyed by a stable 64-bit key the
/// adapter derives from the foreign handle or index), `face()` / `edge()` for every face
/// and free edge, then `end()`. Vertices are matched by key (a moved vertex keeps its id
/// and becomes one VertexMoves entry); faces are matched by their vertex cycle (up to
/// rotation) and edges by their endpoints, so handles that the foreign structure recycles
/// cannot confuse the mapping. Everything not seen in a pass is removed at `end()`.
///
/// Expects: within one pass, distinct vertices have distinct keys. Faces the graph
/// rejects (e.g. a directed edge used twice by a non-manifold input) are skipped and
/// counted in the SyncReport instead of throwing. Not synchronized; a value type.
class GraphSync {
public:
    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _graph; }
    /// The mirrored graph; attribute changes made here (labels, sizes) are kept across
    /// passes for elements that survive.
    Graph& graph() { return _graph; }

    /// Starts a pass.
    void begin() {
        ++_pass;
        _faces.clear();
        _edges.clear();
        _report = {};
    }

    /// Declares a vertex of this pass; returns its (stable) id.
    VertexId vertex(std::uint64_t key, const VertexPosition& position) {
        auto it = _vertexOfKey.find(key);
        if (it != _vertexOfKey.end() && _graph.contains(it->second.id)) {
            it->second.pass = _pass;
            move(it->second.id, position);
            return it->second.id;
        }
        auto added = position.exact ? _graph.tryAddVertex(*position.exact)
                                    : _graph.tryAddVertex(position.drawn);
        if (!added) {
            // A position the graph refuses (NaN, infinity): keep the vertex at the origin
            // so faces stay intact, and report it.
            noteProblem(_report.skippedVertices, added.error().message);
            added = _graph.tryAddVertex(Vec3{});
        }
        const VertexId id = added.value();
        _vertexOfKey[key] = {id, _pass};
        return id;
    }

    /// Declares a face (counter-clockwise seen from outside) with an optional colour.
    void face(std::vector<VertexId> cycle, std::optional<Color> color = std::nullopt) {
        _faces.push_back({std::move(cycle), color});
    }

    /// Declares an edge that no face implies.
    void edge(VertexId u, VertexId v) { _edges.emplace_back(u, v); }

    /// Applies the pass: removes what was not declared, adds what is new.
    SyncReport end() {
        std::map<std::vector<std::uint32_t>, std::size_t> wanted;  // canonical cycle -> index
        for (std::size_t i = 0; i < _faces.size(); ++i) {
            wanted.emplace(canonical(_faces[i].cycle), i);
        }
        // Stale faces first, so a replaced face's directed edges are free again.
        for (auto it = _faceOfCycle.begin(); it != _faceOfCycle.end();) {
            if (!wanted.count(it->first) || !_graph.contains(it->second)) {
                if (_graph.contains(it->second)) {
                    _graph.removeFace(it->second);
                }
                it = _faceOfCycle.erase(it);
            } else {
                ++it;
            }
        }
        for (auto it = _vertexOfKey.begin(); it != _vertexOfKey.end();) {
            if (it->second.pass != _pass) {
                if (_graph.contains(it->second.id)) {
                    _graph.removeVertex(it->second.id);
                }
                it = _vertexOfKey.erase(it);
            } else {
                ++it;
            }
        }
        for (const auto& [cycleKey, index] : wanted) {
            const auto& f = _faces[index];
            auto known = _faceOfCycle.find(cycleKey);
            if (known == _faceOfCycle.end()) {
                auto added = _graph.tryAddFace(f.cycle);
                if (!added) {
                    noteProblem(_report.skippedFaces, added.error().message);
                    continue;
                }
                known = _faceOfCycle.emplace(cycleKey, added.value()).first;
            }
            if (f.color) {
                // The graph keeps 8-bit colours: compare in that precision, or every pass
                // would re-send an unchanged colour.
                const Color quantized = Color::fromRgba8(f.color->toRgba8());
                if (_graph.color(known->second) != quantized) {
                    _graph.setColor(known->second, quantized);
                }
            }
        }
        std::map<std::pair<std::uint32_t, std::uint32_t>, bool> freeEdges;
        for (const auto& [u, v] : _edges) {
            freeEdges[ordered(u, v)] = true;
            if (!_graph.findEdge(u, v)) {
                auto added = _graph.tryAddEdge(u, v);
                if (!added) {
                    noteProblem(_report.skippedEdges, added.error().message);
                }
            }
        }
        // Edges neither declared nor on a face are left over from removed faces.
        for (EdgeId e : _graph.edges()) {
            const auto [u, v] = _graph.endpoints(e);
            if (!freeEdges.count(ordered(u, v)) && !_graph.leftFace(u, v) &&
                !_graph.leftFace(v, u)) {
                _graph.removeEdge(e);
            }
        }
        return _report;
    }

private:
    struct KeyedVertex {
        VertexId id;
        std::uint64_t pass = 0;
    };
    struct PendingFace {
        std::vector<VertexId> cycle;
        std::optional<Color> color;
    };

    void move(VertexId id, const VertexPosition& position) {
        if (position.exact) {
            if (_graph.exactPosition(id) != position.exact) {
                if (auto r = _graph.trySetPosition(id, *position.exact); !r) {
                    noteProblem(_report.skippedVertices, r.error().message);
                }
            }
        } else if (_graph.hasExactPosition(id) || _graph.position(id) != position.drawn) {
            if (auto r = _graph.trySetPosition(id, position.drawn); !r) {
                noteProblem(_report.skippedVertices, r.error().message);
            }
        }
    }

    static std::vector<std::uint32_t> canonical(const std::vector<VertexId>& cycle) {
        std::vector<std::uint32_t> ids;
        ids.reserve(cycle.size());
        for (VertexId v : cycle) {
            ids.push_back(v.value());
        }
        if (!ids.empty()) {
            std::rotate(ids.begin(), std::min_element(ids.begin(), ids.end()), ids.end());
        }
        return ids;
    }

    static std::pair<std::uint32_t, std::uint32_t> ordered(VertexId u, VertexId v) {
        return std::minmax(u.value(), v.value());
    }

    void noteProblem(std::size_t& counter, const std::string& message) {
        ++counter;
        if (_report.firstProblem.empty()) {
            _report.firstProblem = message;
        }
    }

    Graph _graph;
    std::uint64_t _pass = 0;
    std::unordered_map<std::uint64_t, KeyedVertex> _vertexOfKey;
    std::map<std::vector<std::uint32_t>, FaceId> _faceOfCycle;
    std::vector<PendingFace> _faces;
    std::vector<std::pair<VertexId, VertexId>> _edges;
    SyncReport _report;
};

/// @}

}  // namespace nb::adapters
