#include "nb/ops/random_points.h"

#include <gtest/gtest.h>

#include <cmath>

#include "exact_check.h"
#include "nb/ops/rational_text.h"

namespace nb::ops {
namespace {

struct DomainCase {
    PointDomain domain;
    double radius;
};

class RandomPointsDomain : public ::testing::TestWithParam<DomainCase> {};

TEST_P(RandomPointsDomain, PointsLieInTheDomainWithExactCoordinates) {
    const auto [domain, radius] = GetParam();
    const auto result = randomPoints({domain, 500, radius, 42});
    const auto& mesh = result.mesh;
    ASSERT_TRUE(result.message.empty()) << result.message;
    ASSERT_EQ(mesh.vertexCount(), 500u);
    // Doubles are exact: only the paraboloid's heights need exact text.
    ASSERT_EQ(mesh.exact.size(), domain == PointDomain::Paraboloid ? 500u : 0u);
    EXPECT_EQ(mesh.validate(), "");
    const double eps = 1e-12 * radius;
    for (std::uint32_t i = 0; i < mesh.vertexCount(); ++i) {
        const Vec3& p = mesh.positions[i];
        const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
        const double rxy = std::sqrt(p.x * p.x + p.y * p.y);
        switch (domain) {
            case PointDomain::Box:
                EXPECT_LE(std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)}), radius);
                break;
            case PointDomain::Ball:
                EXPECT_LE(r, radius + eps);
                break;
            case PointDomain::Sphere:
                EXPECT_NEAR(r, radius, eps * 10);
                break;
            case PointDomain::Hemisphere:
                EXPECT_NEAR(r, radius, eps * 10);
                EXPECT_GE(p.z, 0.0);
                break;
            case PointDomain::Disc:
                EXPECT_LE(rxy, radius + eps);
                EXPECT_EQ(p.z, 0.0);
                break;
            case PointDomain::Paraboloid: {
                // Exactly on z = (x^2 + y^2) / r.
                const auto e = test::exactOf(mesh, i);
                EXPECT_EQ(e[2] * test::q(rational::fromDouble(radius)), e[0] * e[0] + e[1] * e[1]);
                break;
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(AllDomains, RandomPointsDomain,
                         ::testing::Values(DomainCase{PointDomain::Box, 1.0},
                                           DomainCase{PointDomain::Ball, 2.5},
                                           DomainCase{PointDomain::Sphere, 1.0},
                                           DomainCase{PointDomain::Hemisphere, 3.0},
                                           DomainCase{PointDomain::Disc, 0.5},
                                           DomainCase{PointDomain::Paraboloid, 1.5}));

TEST(RandomPoints, SameSeedSamePointsOtherSeedOtherPoints) {
    const auto a = randomPoints({PointDomain::Ball, 50, 1.0, 7}).mesh;
    const auto b = randomPoints({PointDomain::Ball, 50, 1.0, 7}).mesh;
    const auto c = randomPoints({PointDomain::Ball, 50, 1.0, 8}).mesh;
    EXPECT_EQ(a.positions, b.positions);
    EXPECT_NE(a.positions, c.positions);
}

TEST(RandomPoints, AbsurdParametersAreClampedWithAMessage) {
    const auto huge = randomPoints({PointDomain::Box, kMaxRandomPoints + 1, 1.0, 1});
    EXPECT_EQ(huge.mesh.vertexCount(), static_cast<std::size_t>(kMaxRandomPoints));
    EXPECT_NE(huge.message.find("capped"), std::string::npos);
    const auto negative = randomPoints({PointDomain::Box, -5, 1.0, 1});
    EXPECT_EQ(negative.mesh.vertexCount(), 0u);
    EXPECT_NE(negative.message.find("negative"), std::string::npos);
    const auto badRadius = randomPoints({PointDomain::Sphere, 3, std::nan(""), 1});
    EXPECT_EQ(badRadius.mesh.vertexCount(), 3u);
    EXPECT_NE(badRadius.message.find("radius"), std::string::npos);
    EXPECT_EQ(badRadius.mesh.validate(), "");
}

TEST(RandomPoints, ZeroPointsIsAnEmptyValidMesh) {
    const auto r = randomPoints({PointDomain::Disc, 0, 1.0, 1});
    EXPECT_TRUE(r.message.empty());
    EXPECT_EQ(r.mesh.vertexCount(), 0u);
    EXPECT_EQ(r.mesh.validate(), "");
}

}  // namespace
}  // namespace nb::ops
