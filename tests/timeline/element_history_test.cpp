// What a removal took along, in the history of elements: a diff that names only a vertex
// removes its edges and faces too, and their histories say so (History::elementHistory);
// History::removedAlong names them for the vertex (the Inspector's report), and
// History::removedGeometry says where they were (the ghosts). An edge that did not touch
// the vertex stays.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "viewer/core/graph_diff_inverse.h"
#include "viewer/core/history.h"
#include "viewer/world/world.h"

namespace nb::viewer {
namespace {

const MeshKey kMesh{ClientInstance{9}, 1};

class ElementHistoryTest : public ::testing::Test {
protected:
    // Step 1: vertices 0-3, the triangle face 0 over 0, 1, 2 (its edges implicit) and the
    // edge 2-3 (id 5). Step 2 removes vertex 2 and nothing else by name.
    void SetUp() override {
        ASSERT_FALSE(live.createMesh(kMesh, {}));
        OwnedGraphDiff build;
        build.vertexIds = {0, 1, 2, 3};
        build.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        build.edgeIds = {5};
        build.endpoints = {2, 3};
        build.faceIds = {0};
        build.faceSizes = {3};
        build.faceVertices = {0, 1, 2};
        build.firstImplicitEdgeId = 10;
        ASSERT_FALSE(live.applyGraphDiff(kMesh, build.view()));
        history.closeStep(std::chrono::steady_clock::now());
        const MeshGraph& g = live.mesh(kMesh)->graph();
        const Slot two = g.vertexSlot(VertexId{2});
        for (Slot e = 0; e < g.edgeSlotCount(); ++e) {
            if (!(g.edgeStates()[e] & kStateAlive))
                continue;
            const bool touches =
                g.edgeEndpoints()[2 * e] == two || g.edgeEndpoints()[2 * e + 1] == two;
            (touches ? aroundTwo : notAroundTwo).push_back(g.edgeIds()[e]);
        }
        std::sort(aroundTwo.begin(), aroundTwo.end());
        ASSERT_EQ(aroundTwo.size(), 3u);  // 5 and the face's two edges at vertex 2
        ASSERT_EQ(notAroundTwo.size(), 1u);

        OwnedGraphDiff remove;
        remove.removedVertices = {2};
        ASSERT_FALSE(live.applyGraphDiff(kMesh, remove.view()));
        ASSERT_EQ(live.mesh(kMesh)->graph().faceCount(), 0u);
        history.closeStep(std::chrono::steady_clock::now());
        ASSERT_EQ(history.lastPosition(), 2u);
    }

    static std::vector<ElementEvent::What> whats(const std::vector<ElementEvent>& events) {
        std::vector<ElementEvent::What> out;
        for (const ElementEvent& e : events)
            out.push_back(e.what);
        return out;
    }

    World live;
    History history{live};
    std::vector<std::uint32_t> aroundTwo, notAroundTwo;
};

TEST_F(ElementHistoryTest, EdgesAndFacesThatWentWithTheirVertexAreRemovedThere) {
    using What = ElementEvent::What;
    const std::vector<What> createdThenRemoved{What::Created, What::Removed};
    EXPECT_EQ(whats(history.elementHistory(kMesh, ElementKind::Edge, 5)), createdThenRemoved);
    // Each of the three edges at vertex 2 (the face's implicit ones too) went at step 2.
    for (std::uint32_t edge : aroundTwo) {
        const auto events = history.elementHistory(kMesh, ElementKind::Edge, edge);
        ASSERT_FALSE(events.empty()) << "edge " << edge;
        EXPECT_EQ(events.back().what, What::Removed) << "edge " << edge;
        EXPECT_EQ(events.back().position, 2u) << "edge " << edge;
    }
    const auto face = history.elementHistory(kMesh, ElementKind::Face, 0);
    EXPECT_EQ(whats(face), createdThenRemoved);
    for (const ElementEvent& e : history.elementHistory(kMesh, ElementKind::Edge, notAroundTwo[0]))
        EXPECT_NE(e.what, What::Removed);  // edge 0-1 stays
    const auto vertex = history.elementHistory(kMesh, ElementKind::Vertex, 2);
    EXPECT_EQ(whats(vertex), createdThenRemoved);
}

TEST_F(ElementHistoryTest, TheVertexNamesWhatWentAlong) {
    History::RemovedAlong along = history.removedAlong(kMesh, 2, 2);
    std::sort(along.edges.begin(), along.edges.end());
    EXPECT_EQ(along.edges, aroundTwo);
    EXPECT_EQ(along.faces, std::vector<std::uint32_t>{0});
    // Vertex 3 was not removed; before step 2 it had edge 5 only.
    EXPECT_EQ(history.removedAlong(kMesh, 3, 2).edges, std::vector<std::uint32_t>{5});
    EXPECT_TRUE(history.removedAlong(kMesh, 2, 1).edges.empty());  // not there before step 1
}

// The ghosts of step 2: where vertex 2, its three edges and the face were before it.
TEST_F(ElementHistoryTest, TheRemovedGeometryIsWhereTheElementsWere) {
    const auto ghosts = history.removedGeometry(2);
    ASSERT_EQ(ghosts.size(), 1u);
    const History::RemovedGeometry& g = ghosts.at(kMesh);
    EXPECT_EQ(g.points, (std::vector<double>{0, 1, 0}));
    EXPECT_EQ(g.segments.size(), 3u * 2 * 3);
    EXPECT_EQ(g.triangles.size(), 1u * 3 * 3);
    EXPECT_TRUE(history.removedGeometry(1).empty());  // step 1 removed nothing
}

}  // namespace
}  // namespace nb::viewer
