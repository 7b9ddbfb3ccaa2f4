/// \file
/// nb::adapters::GraphSync: mirrors an evolving foreign structure into an nb::Graph.
///
/// Part of the opt-in adapter layer (nb/cgal/, nb/leda/). This header itself includes no
/// third-party header: the CGAL and the LEDA adapters are thin layers over it.
/// \ingroup cgal_adapters
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <unordered_set>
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
        // Each declared face is looked up by its cycle; new ones get an entry without an id.
        constexpr std::uint32_t kNone = ~std::uint32_t(0);
        std::vector<std::uint32_t> entries(_faces.size(), kNone);
        bool removedFaces = false;
        _faceOfCycle.compact();
        _faceOfCycle.reserve(_faces.size());
        for (std::size_t i = 0; i < _faces.size(); ++i) {
            bool added = false;
            const std::uint32_t r = _faceOfCycle.findOrAdd(_faces[i].cycle, added);
            FaceTable::Record& entry = _faceOfCycle.record(r);
            if (!added && entry.pass == _pass) {
                continue;  // declared twice in this pass: once is enough
            }
            if (!added && !_graph.contains(entry.id)) {
                entry.id = FaceId();  // removed from the graph by hand: added again below
            }
            entry.pass = _pass;
            entries[i] = r;
        }
        // Stale faces first, so a replaced face's directed edges are free again.
        _faceOfCycle.forEachLive([&](std::uint32_t r, FaceTable::Record& entry) {
            if (entry.pass != _pass) {
                if (entry.id.isValid() && _graph.contains(entry.id)) {
                    _graph.removeFace(entry.id);
                    removedFaces = true;
                }
                _faceOfCycle.remove(r);
            }
        });
        for (auto it = _vertexOfKey.begin(); it != _vertexOfKey.end();) {
            if (it->second.pass != _pass) {
                if (_graph.contains(it->second.id)) {
                    _graph.removeVertex(it->second.id);
                    removedFaces = true;  // its faces and edges went with it
                }
                it = _vertexOfKey.erase(it);
            } else {
                ++it;
            }
        }
        // New faces in the order they were declared, then the colours.
        for (std::size_t i = 0; i < _faces.size(); ++i) {
            if (entries[i] == kNone) {
                continue;
            }
            FaceTable::Record* entry = &_faceOfCycle.record(entries[i]);
            const PendingFace& f = _faces[i];
            if (!entry->id.isValid()) {
                auto added = _graph.tryAddFace(f.cycle);
                if (!added) {
                    noteProblem(_report.skippedFaces, added.error().message);
                    _faceOfCycle.remove(entries[i]);
                    continue;
                }
                entry->id = added.value();
            }
            if (f.color) {
                // The graph keeps 8-bit colours: compare in that precision, or every pass
                // would re-send an unchanged colour.
                const Color quantized = Color::fromRgba8(f.color->toRgba8());
                if (_graph.color(entry->id) != quantized) {
                    _graph.setColor(entry->id, quantized);
                }
            }
        }
        std::unordered_set<std::uint64_t> freeEdges;
        freeEdges.reserve(_edges.size());
        for (const auto& [u, v] : _edges) {
            freeEdges.insert(edgeKey(u, v));
            if (!_graph.findEdge(u, v)) {
                auto added = _graph.tryAddEdge(u, v);
                if (!added) {
                    noteProblem(_report.skippedEdges, added.error().message);
                }
            }
        }
        // Edges neither declared nor on a face are left over from removed faces or from
        // free edges declared before and not now.
        bool droppedFreeEdge = false;
        for (std::uint64_t key : _freeEdges) {
            droppedFreeEdge = droppedFreeEdge || !freeEdges.count(key);
        }
        if (removedFaces || droppedFreeEdge) {
            for (EdgeId e : _graph.edges()) {
                const auto [u, v] = _graph.endpoints(e);
                if (!freeEdges.count(edgeKey(u, v)) && !_graph.leftFace(u, v) &&
                    !_graph.leftFace(v, u)) {
                    _graph.removeEdge(e);
                }
            }
        }
        _freeEdges = std::move(freeEdges);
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
    /// \cond INTERNAL
    // Faces by vertex cycle (rotated to start at its smallest id, so the same face is found
    // whichever vertex its cycle starts at): an open-addressing table of records whose
    // cycles live in one array, so that a lookup allocates nothing. Removed records stay
    // (dead) until compact(), so record numbers are stable within a pass.
    class FaceTable {
    public:
        struct Record {
            std::uint32_t offset = 0;  // of the rotated cycle in _cycles
            std::uint32_t size = 0;
            std::uint64_t hash = 0;
            FaceId id;  // invalid: to be added in this pass
            std::uint64_t pass = 0;
            bool live = true;
        };

        Record& record(std::uint32_t r) { return _records[r]; }

        // Room for `more` new records without growing the slots.
        void reserve(std::size_t more) {
            const std::size_t wanted = 2 * (_records.size() + more);
            if (_slots.size() < wanted) {
                std::size_t capacity = 16;
                while (capacity < wanted) {
                    capacity *= 2;
                }
                rehash(capacity);
            }
        }

        // The record of `cycle`, made (invalid id, pass 0) when there is none: `added`.
        std::uint32_t findOrAdd(const std::vector<VertexId>& cycle, bool& added) {
            if (2 * (_records.size() + 1) > _slots.size()) {
                rehash(std::max<std::size_t>(16, 2 * _slots.size()));
            }
            const std::size_t n = cycle.size();
            std::size_t first = 0;
            for (std::size_t i = 1; i < n; ++i) {
                if (cycle[i].value() < cycle[first].value()) {
                    first = i;
                }
            }
            std::uint64_t h = 0x9e3779b97f4a7c15ull ^ n;
            for (std::size_t i = 0; i < n; ++i) {
                h = (h ^ cycle[(first + i) % n].value()) * 0xff51afd7ed558ccdull;
                h ^= h >> 29;
            }
            const std::size_t mask = _slots.size() - 1;
            for (std::size_t slot = h & mask;; slot = (slot + 1) & mask) {
                const std::uint32_t r = _slots[slot];
                if (r == kEmpty) {
                    added = true;
                    Record record;
                    record.offset = std::uint32_t(_cycles.size());
                    record.size = std::uint32_t(n);
                    record.hash = h;
                    for (std::size_t i = 0; i < n; ++i) {
                        _cycles.push_back(cycle[(first + i) % n].value());
                    }
                    _slots[slot] = std::uint32_t(_records.size());
                    _records.push_back(record);
                    return _slots[slot];
                }
                const Record& other = _records[r];
                if (other.live && other.hash == h && other.size == n) {
                    bool same = true;
                    for (std::size_t i = 0; i < n && same; ++i) {
                        same = _cycles[other.offset + i] == cycle[(first + i) % n].value();
                    }
                    if (same) {
                        added = false;
                        return r;
                    }
                }
            }
        }

        void remove(std::uint32_t r) {
            if (_records[r].live) {
                _records[r].live = false;
                ++_dead;
            }
        }

        template <class F>
        void forEachLive(F f) {
            for (std::uint32_t r = 0; r < _records.size(); ++r) {
                if (_records[r].live) {
                    f(r, _records[r]);
                }
            }
        }

        // Drops the dead records when they are many (renumbers the live ones).
        void compact() {
            if (_dead == 0 || 2 * _dead < _records.size()) {
                return;
            }
            std::vector<Record> records;
            std::vector<std::uint32_t> cycles;
            records.reserve(_records.size() - _dead);
            for (const Record& old : _records) {
                if (old.live) {
                    Record moved = old;
                    moved.offset = std::uint32_t(cycles.size());
                    cycles.insert(cycles.end(), _cycles.begin() + old.offset,
                                  _cycles.begin() + old.offset + old.size);
                    records.push_back(moved);
                }
            }
            _records = std::move(records);
            _cycles = std::move(cycles);
            _dead = 0;
            rehash(_slots.size());
        }

    private:
        static constexpr std::uint32_t kEmpty = ~std::uint32_t(0);

        void rehash(std::size_t capacity) {
            _slots.assign(capacity, kEmpty);
            const std::size_t mask = capacity - 1;
            for (std::uint32_t r = 0; r < _records.size(); ++r) {
                if (!_records[r].live) {
                    continue;
                }
                std::size_t slot = _records[r].hash & mask;
                while (_slots[slot] != kEmpty) {
                    slot = (slot + 1) & mask;
                }
                _slots[slot] = r;
            }
        }

        std::vector<Record> _records;
        std::vector<std::uint32_t> _cycles;
        std::vector<std::uint32_t> _slots;  // record numbers, kEmpty where none
        std::size_t _dead = 0;
    };
    /// \endcond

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

    static std::uint64_t edgeKey(VertexId u, VertexId v) {
        const std::uint32_t a = u.value();
        const std::uint32_t b = v.value();
        return a < b ? (std::uint64_t(a) << 32) | b : (std::uint64_t(b) << 32) | a;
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
    FaceTable _faceOfCycle;
    std::unordered_set<std::uint64_t> _freeEdges;  // declared in the last pass
    std::vector<PendingFace> _faces;
    std::vector<std::pair<VertexId, VertexId>> _edges;
    SyncReport _report;
};

/// @}

}  // namespace nb::adapters
