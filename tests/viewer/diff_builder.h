#pragma once
// Owns the arrays a GraphDiffView points into, for direct world tests.

#include <deque>
#include <string>
#include <vector>

#include "viewer/world/graph_diff.h"

namespace nb::test {

struct DiffBuilder {
    bool reset = false;
    std::vector<std::uint32_t> removedFaces, removedEdges, removedVertices;
    std::uint32_t vertexFirstId = 0;
    std::vector<std::uint32_t> vertexIds;
    std::vector<double> positions;
    std::vector<std::string> exact;
    std::uint32_t edgeFirstId = 0;
    std::vector<std::uint32_t> edgeIds, endpoints;
    std::uint32_t faceFirstId = 0;
    std::vector<std::uint32_t> faceIds;
    std::uint32_t uniformSize = 0;
    std::vector<std::uint32_t> sizes, faceVertices;
    std::uint32_t firstImplicitEdgeId = 0;
    std::vector<std::uint32_t> moveIds;
    std::vector<double> movePositions;
    std::vector<std::string> moveExact;
    struct Colors {
        viewer::ElementKind kind;
        std::vector<std::uint32_t> ids, rgba;
    };
    struct Sizes {
        viewer::ElementKind kind;
        std::vector<std::uint32_t> ids;
        std::vector<float> values;
    };
    struct Flags {
        viewer::ElementKind kind;
        viewer::ElementFlag flag;
        std::vector<std::uint32_t> set, cleared;
    };
    struct Labels {
        viewer::ElementKind kind;
        std::vector<std::uint32_t> ids;
        std::vector<std::string> labels;
    };
    std::deque<Colors> colors;
    std::deque<Sizes> sizeAttrs;
    std::deque<Flags> flags;
    std::deque<Labels> labels;

    void vertex(std::uint32_t id, double x, double y, double z) {
        vertexIds.push_back(id);
        positions.insert(positions.end(), {x, y, z});
    }
    void face(std::uint32_t id, std::initializer_list<std::uint32_t> cycle) {
        faceIds.push_back(id);
        sizes.push_back(std::uint32_t(cycle.size()));
        faceVertices.insert(faceVertices.end(), cycle);
    }
    void edge(std::uint32_t id, std::uint32_t a, std::uint32_t b) {
        edgeIds.push_back(id);
        endpoints.insert(endpoints.end(), {a, b});
    }
    void move(std::uint32_t id, double x, double y, double z) {
        moveIds.push_back(id);
        movePositions.insert(movePositions.end(), {x, y, z});
    }

    viewer::GraphDiffView view() const {
        viewer::GraphDiffView v;
        v.reset = reset;
        v.removedFaces = removedFaces;
        v.removedEdges = removedEdges;
        v.removedVertices = removedVertices;
        v.addedVertices.firstId = vertexFirstId;
        v.addedVertices.ids = vertexIds;
        v.addedVertices.positions = positions;
        for (const std::string& s : exact)
            v.addedVertices.exact.emplace_back(s);
        v.addedEdges.firstId = edgeFirstId;
        v.addedEdges.ids = edgeIds;
        v.addedEdges.endpoints = endpoints;
        v.addedFaces.firstId = faceFirstId;
        v.addedFaces.ids = faceIds;
        v.addedFaces.uniformSize = uniformSize;
        v.addedFaces.sizes = sizes;
        v.addedFaces.vertexIds = faceVertices;
        v.addedFaces.firstImplicitEdgeId = firstImplicitEdgeId;
        v.movedVertices.ids = moveIds;
        v.movedVertices.positions = movePositions;
        for (const std::string& s : moveExact)
            v.movedVertices.exact.emplace_back(s);
        for (const Colors& c : colors)
            v.colors.push_back({c.kind, c.ids, c.rgba});
        for (const Sizes& s : sizeAttrs)
            v.sizes.push_back({s.kind, s.ids, s.values});
        for (const Flags& f : flags)
            v.flags.push_back({f.kind, f.flag, f.set, f.cleared});
        for (const Labels& l : labels) {
            viewer::LabelAttributeView lv{l.kind, l.ids, {}};
            for (const std::string& s : l.labels)
                lv.labels.emplace_back(s);
            v.labels.push_back(std::move(lv));
        }
        return v;
    }
};

// A closed tetrahedron (vertices 0..3, faces 0..3, implicit edges 100..105).
inline DiffBuilder tetrahedronDiff() {
    DiffBuilder d;
    d.vertex(0, 0, 0, 0);
    d.vertex(1, 1, 0, 0);
    d.vertex(2, 0, 1, 0);
    d.vertex(3, 0, 0, 1);
    d.face(0, {0, 2, 1});
    d.face(1, {0, 1, 3});
    d.face(2, {0, 3, 2});
    d.face(3, {1, 2, 3});
    d.firstImplicitEdgeId = 100;
    return d;
}

}  // namespace nb::test
