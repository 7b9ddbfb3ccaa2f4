// Wire-size bounds of the issue, checked on a 10,000-vertex mesh (sizes are exact
// functions of the encoding, so this is deterministic). The 1,000,000-vertex numbers
// come from the benchmark program (graph_update_bench).
#include <gtest/gtest.h>

#include "nb/testing.h"
#include "test_meshes.h"

namespace nb {
namespace {

TEST(WireSize, FullGraphWithin115PercentOfRawPayload) {
    Graph g = test::makeTorus(100, 100);  // 10,000 vertices, 20,000 triangles
    ASSERT_EQ(g.vertexCount(), 10000u);
    testing::MeshUpdateEncoder encoder(MeshId{1}, 1);
    auto bytes = encoder.updateBytes(g);
    ASSERT_TRUE(bytes.ok());
    std::size_t raw = testing::rawPayloadBytes(g);
    EXPECT_EQ(raw, 10000u * 24 + 20000u * 12);
    double ratio = static_cast<double>(bytes.value()) / static_cast<double>(raw);
    RecordProperty("wire_ratio", std::to_string(ratio));
    EXPECT_LE(ratio, 1.15) << bytes.value() << " wire bytes for " << raw << " raw bytes";
}

TEST(WireSize, MovingOneVertexCostsAtMost64Bytes) {
    Graph g = test::makeTorus(100, 100);
    testing::MeshUpdateEncoder encoder(MeshId{1}, 1);
    ASSERT_TRUE(encoder.update(g).ok());
    for (std::uint32_t step = 0; step < 200; ++step) {
        // The highest ids need the longest varints.
        VertexId v{9999 - step};
        g.setPosition(v, Vec3{0.123456789 * step, -1e300, 3.5});
        auto bytes = encoder.updateBytes(g);
        ASSERT_TRUE(bytes.ok());
        EXPECT_GT(bytes.value(), 0u);
        EXPECT_LE(bytes.value(), 64u) << "step " << step;
    }
}

}  // namespace
}  // namespace nb
