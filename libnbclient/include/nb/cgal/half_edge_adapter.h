/// \file
/// nb::adapters::HalfEdgeAdapter: any half-edge (dart) structure into an nb::Graph.
///
/// CGAL-free generic layer of the opt-in adapters: the CGAL Surface_mesh and Polyhedron_3
/// adapters and the LEDA GRAPH adapter are traits for it.
/// \ingroup cgal_adapters
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "nb/cgal/graph_sync.h"

namespace nb::adapters {

/// \addtogroup cgal_adapters
/// @{

/// Mirrors a half-edge structure described by `Traits` into an nb::Graph, keeping ids
/// stable across `update` calls (see GraphSync). Faces are the dart cycles that
/// `Traits::inFace` accepts; edges whose darts are both outside faces become free edges.
///
/// `Traits` (a concept; all members const):
///   - `template <class F> void forEachVertex(F f)` calls `f(vertex)` for every vertex;
///   - `template <class F> void forEachDart(F f)` calls `f(dart)` for every dart;
///   - `std::uint64_t vertexKey(vertex)`, `std::uint64_t dartKey(dart)`: stable, unique;
///   - `VertexPosition position(vertex)`;
///   - `vertex source(dart)`, `vertex target(dart)`, `dart next(dart)` (next dart of the
///     same face cycle), `dart twin(dart)` (the reverse dart; may be the dart itself when it
///     has none), `bool inFace(dart)`.
template <class Traits>
class HalfEdgeAdapter {
public:
    /// Expects a structure whose face cycles close (next() returns to the start).
    SyncReport update(const Traits& traits) {
        _sync.begin();
        // Sized from the last pass: a mesh changes little between updates.
        std::unordered_map<std::uint64_t, VertexId> ids;
        ids.reserve(_lastVertices);
        traits.forEachVertex([&](const auto& v) {
            ids[traits.vertexKey(v)] = _sync.vertex(traits.vertexKey(v), traits.position(v));
        });
        _lastVertices = ids.size();
        auto idOf = [&](const auto& v) { return ids.at(traits.vertexKey(v)); };
        std::unordered_set<std::uint64_t> visited;
        visited.reserve(_lastDarts);
        std::vector<VertexId> cycle;
        traits.forEachDart([&](const auto& d) {
            if (visited.count(traits.dartKey(d))) {
                return;
            }
            if (!traits.inFace(d)) {
                const auto t = traits.twin(d);
                if (!traits.inFace(t)) {
                    visited.insert(traits.dartKey(t));
                    _sync.edge(idOf(traits.source(d)), idOf(traits.target(d)));
                }
                visited.insert(traits.dartKey(d));
                return;
            }
            cycle.clear();
            auto e = d;
            do {
                visited.insert(traits.dartKey(e));
                cycle.push_back(idOf(traits.source(e)));
                e = traits.next(e);
            } while (traits.dartKey(e) != traits.dartKey(d) && cycle.size() <= ids.size());
            _sync.face(cycle);
        });
        _lastDarts = visited.size();
        return _sync.end();
    }

    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _sync.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _sync.graph(); }

private:
    GraphSync _sync;
    std::size_t _lastVertices = 0;
    std::size_t _lastDarts = 0;
};

/// Mirrors a range of points into an nb::Graph of vertices, keyed by position in the
/// range (so growing a range adds vertices, moving a point moves its vertex).
/// `positionOf(point)` returns a VertexPosition: an exact coordinate accessor for exact
/// sources (CGAL Epeck, LEDA rational points) or the doubles.
class PointRangeAdapter {
public:
    template <class Range, class PositionOf>
    /// Mirrors the current state; returns what could not be mirrored.
    SyncReport update(const Range& points, PositionOf positionOf) {
        _sync.begin();
        std::uint64_t index = 0;
        for (const auto& p : points) {
            _sync.vertex(index++, positionOf(p));
        }
        return _sync.end();
    }

    /// The mirrored graph, to send with Session::createMesh or Session::updateMesh.
    const Graph& graph() const { return _sync.graph(); }
    /// The mirrored graph, for attribute changes of your own (kept for elements that survive, see
    /// GraphSync::graph).
    Graph& graph() { return _sync.graph(); }

private:
    GraphSync _sync;
};

/// @}

}  // namespace nb::adapters
