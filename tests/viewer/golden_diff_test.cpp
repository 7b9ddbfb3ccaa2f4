// The viewer's validation and application of graph diffs against the golden diffs
// (tests/golden_diffs, the one specification of the order; libnbclient's mirror is
// tests/client/golden_diff_test.cpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "golden_diff_case.h"
#include "viewer/net/wire_world.h"
#include "viewer/world/mesh_graph.h"

namespace nb::viewer {
namespace {

using golden::goldenNumber;

// The live slots of one kind, ordered by id.
std::vector<std::pair<std::uint32_t, Slot>> byId(std::span<const std::uint32_t> ids,
                                                 std::span<const std::uint8_t> states) {
    std::vector<std::pair<std::uint32_t, Slot>> out;
    for (Slot s = 0; s < ids.size(); ++s) {
        if (states[s] & kStateAlive) {
            out.emplace_back(ids[s], s);
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

// The graph in the golden form: by kind, then id.
std::string goldenText(const MeshGraph& g) {
    std::string out;
    const auto vertices = byId(g.vertexIds(), g.vertexStates());
    const auto edges = byId(g.edgeIds(), g.edgeStates());
    const auto faces = byId(g.faceIds(), g.faceStates());
    for (const auto& [id, s] : vertices) {
        const glm::dvec3 p = g.position(s);
        out += "v " + std::to_string(id) + " " + goldenNumber(p.x) + " " + goldenNumber(p.y) + " " +
               goldenNumber(p.z);
        if (const std::string_view exact = g.exact(s); !exact.empty()) {
            std::string xyz(exact);
            std::replace(xyz.begin(), xyz.end(), '\n', ' ');
            out += " exact " + xyz;
        }
        out += "\n";
    }
    const auto vertexIds = g.vertexIds();
    const auto endpoints = g.edgeEndpoints();
    for (const auto& [id, s] : edges) {
        out += "e " + std::to_string(id) + " " + std::to_string(vertexIds[endpoints[2 * s]]) + " " +
               std::to_string(vertexIds[endpoints[2 * s + 1]]) + "\n";
    }
    std::vector<Slot> cycle;
    for (const auto& [id, s] : faces) {
        out += "f " + std::to_string(id);
        g.faceCycle(s, cycle);
        for (Slot v : cycle) {
            out += " " + std::to_string(vertexIds[v]);
        }
        out += "\n";
    }
    auto labels = [&](const char* name, ElementKind kind, const auto& elements) {
        for (const auto& [id, s] : elements) {
            if (const std::string_view text = g.label(kind, s); !text.empty()) {
                out += std::string("label ") + name + " " + std::to_string(id) + " " +
                       std::string(text) + "\n";
            }
        }
    };
    labels("v", ElementKind::Vertex, vertices);
    labels("e", ElementKind::Edge, edges);
    labels("f", ElementKind::Face, faces);
    return out;
}

// Decodes, validates and (when valid) applies `diff` as the viewer does a client's.
CommandResult applyAsViewer(MeshGraph& g, const nubuck::v1::GraphDiff& diff,
                            std::uint64_t revision) {
    GraphDiffView view;
    if (CommandResult e = net::wire_in::decodeGraphDiff(diff, view)) {
        return e;
    }
    DiffPlan plan;
    if (CommandResult e = g.validate(view, &plan)) {
        return e;
    }
    g.apply(view, revision, &plan);
    return std::nullopt;
}

TEST(GoldenDiffs, ViewerAppliesEveryCase) {
    const auto cases = golden::readGoldenDiffCases(NB_GOLDEN_DIFFS_DIR);
    ASSERT_GE(cases.size(), 10u);
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        MeshGraph g;
        const CommandResult before = applyAsViewer(g, c.before, 1);
        ASSERT_FALSE(before) << before->field << ": " << before->message;
        const std::string start = goldenText(g);
        const CommandResult result = applyAsViewer(g, c.diff, 2);
        if (c.expect.rfind("rejected ", 0) == 0) {
            ASSERT_TRUE(result) << "the diff was accepted";
            EXPECT_EQ("rejected " + result->field + "\n", c.expect);
            EXPECT_EQ(goldenText(g), start);  // all or nothing
        } else {
            ASSERT_FALSE(result) << result->field << ": " << result->message;
            EXPECT_EQ(goldenText(g), c.expect);
        }
    }
}

}  // namespace
}  // namespace nb::viewer
