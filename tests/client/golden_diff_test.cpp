// libnbclient's mirror of the viewer's diff application against the golden diffs
// (tests/golden_diffs, the one specification of the order; the viewer's side is
// tests/viewer/golden_diff_test.cpp).

#include <gtest/gtest.h>

#include <string>

#include "golden_diff_case.h"
#include "graph_encoder.h"
#include "nb/graph.h"

namespace nb {
namespace {

using golden::goldenNumber;

// The graph in the golden form: by kind, then id.
std::string goldenText(const Graph& g) {
    std::string out;
    for (VertexId v : g.vertices()) {
        const Vec3 p = g.position(v);
        out += "v " + std::to_string(v.value()) + " " + goldenNumber(p.x) + " " +
               goldenNumber(p.y) + " " + goldenNumber(p.z);
        if (const auto exact = g.exactPosition(v)) {
            out += " exact " + exact->x.text() + " " + exact->y.text() + " " + exact->z.text();
        }
        out += "\n";
    }
    for (EdgeId e : g.edges()) {
        const auto ends = g.endpoints(e);
        out += "e " + std::to_string(e.value()) + " " + std::to_string(ends[0].value()) + " " +
               std::to_string(ends[1].value()) + "\n";
    }
    for (FaceId f : g.faces()) {
        out += "f " + std::to_string(f.value());
        for (VertexId v : g.faceVertices(f)) {
            out += " " + std::to_string(v.value());
        }
        out += "\n";
    }
    auto labels = [&](const char* kind, const auto& ids) {
        for (auto id : ids) {
            if (const std::string text = g.label(id); !text.empty()) {
                out += std::string("label ") + kind + " " + std::to_string(id.value()) + " " +
                       text + "\n";
            }
        }
    };
    labels("v", g.vertices());
    labels("e", g.edges());
    labels("f", g.faces());
    return out;
}

TEST(GoldenDiffs, ClientMirrorAppliesEveryCase) {
    const auto cases = golden::readGoldenDiffCases(NB_GOLDEN_DIFFS_DIR);
    ASSERT_GE(cases.size(), 10u);
    for (const auto& c : cases) {
        SCOPED_TRACE(c.name);
        Graph g;
        const auto before = detail::applyGraphDiff(g, c.before);
        ASSERT_TRUE(before.ok()) << before.error().message;
        const std::string start = goldenText(g);
        const auto result = detail::applyGraphDiff(g, c.diff);
        if (c.expect.rfind("rejected ", 0) == 0) {
            ASSERT_FALSE(result.ok()) << "the diff was accepted";
            // The mirror may name the field less precisely than the viewer (the message
            // list rather than the id in it): its field starts the expected one.
            const std::string expected = "graph_diff." + c.expect.substr(9, c.expect.size() - 10);
            EXPECT_EQ(expected.rfind(result.error().field, 0), 0u)
                << "refused at " << result.error().field << ", expected " << expected;
            EXPECT_EQ(goldenText(g), start);  // all or nothing
        } else {
            ASSERT_TRUE(result.ok()) << result.error().field << ": " << result.error().message;
            EXPECT_EQ(goldenText(g), c.expect);
        }
    }
}

}  // namespace
}  // namespace nb
