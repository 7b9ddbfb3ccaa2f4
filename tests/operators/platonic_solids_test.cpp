#include "nb/ops/platonic_solids.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mesh_checks.h"

namespace nb::ops {
namespace {

struct SolidCase {
    PlatonicSolid solid;
    std::size_t vertices, edges, faces, faceSize;
};

class PlatonicSolids : public ::testing::TestWithParam<SolidCase> {};

TEST_P(PlatonicSolids, HaveTheirTruePolygonalFacesAndAreExactConvexPolyhedra) {
    const auto c = GetParam();
    const auto mesh = platonicSolid(c.solid, "3/2");
    ASSERT_TRUE(mesh.has_value());
    EXPECT_EQ(mesh->validate(), "");
    EXPECT_EQ(mesh->vertexCount(), c.vertices);
    EXPECT_EQ(mesh->edgeCount(), c.edges);
    ASSERT_EQ(mesh->faces.size(), c.faces);
    for (const auto& f : mesh->faces) {
        EXPECT_EQ(f.size(), c.faceSize);
    }
    ASSERT_TRUE(mesh->hasExact());
    EXPECT_TRUE(test::isClosedAndOriented(*mesh));
    EXPECT_EQ(test::eulerCharacteristic(*mesh), 2);
    EXPECT_TRUE(test::isConvexPolyhedron(*mesh, {}));
}

INSTANTIATE_TEST_SUITE_P(AllFive, PlatonicSolids,
                         ::testing::Values(SolidCase{PlatonicSolid::Tetrahedron, 4, 6, 4, 3},
                                           SolidCase{PlatonicSolid::Cube, 8, 12, 6, 4},
                                           SolidCase{PlatonicSolid::Octahedron, 6, 12, 8, 3},
                                           SolidCase{PlatonicSolid::Dodecahedron, 20, 30, 12, 5},
                                           SolidCase{PlatonicSolid::Icosahedron, 12, 30, 20, 3}));

TEST(PlatonicSolids, NearlyRegular) {
    // Every edge of the icosahedron and dodecahedron has the same length to 1e-9.
    for (auto solid : {PlatonicSolid::Icosahedron, PlatonicSolid::Dodecahedron}) {
        const auto mesh = platonicSolid(solid, "1");
        double minLength = 1e9, maxLength = 0;
        for (const auto& f : mesh->faces) {
            for (std::size_t k = 0; k < f.size(); ++k) {
                const auto& a = mesh->positions[f[k]];
                const auto& b = mesh->positions[f[(k + 1) % f.size()]];
                const double l = std::hypot(a.x - b.x, a.y - b.y, a.z - b.z);
                minLength = std::min(minLength, l);
                maxLength = std::max(maxLength, l);
            }
        }
        EXPECT_LT((maxLength - minLength) / maxLength, 1e-9);
    }
}

TEST(PlatonicSolids, ScaleIsExactAndValidated) {
    const auto cube = platonicSolid(PlatonicSolid::Cube, "1/3");
    ASSERT_TRUE(cube);
    EXPECT_EQ(cube->exact[0].x, "-1/3");
    EXPECT_FALSE(platonicSolid(PlatonicSolid::Cube, "0"));
    EXPECT_FALSE(platonicSolid(PlatonicSolid::Cube, "-1"));
    EXPECT_FALSE(platonicSolid(PlatonicSolid::Cube, "big"));
}

}  // namespace
}  // namespace nb::ops
