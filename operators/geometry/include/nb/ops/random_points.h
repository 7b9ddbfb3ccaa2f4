#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include "nb/ops/poly_mesh.h"

namespace nb::ops {

// Where random points are drawn from. Every domain is centred at the origin.
enum class PointDomain {
    Box,         // uniform in the cube [-r, r]^3
    Ball,        // uniform in the ball of radius r
    Sphere,      // uniform on the sphere of radius r
    Hemisphere,  // uniform on the upper half (z >= 0) of the sphere of radius r
    Disc,        // uniform in the disc of radius r in the xy-plane (z = 0)
    Paraboloid,  // (x, y) uniform in the disc of radius r, z = (x^2 + y^2) / r exactly
};

inline constexpr std::array<std::string_view, 6> kPointDomainNames = {
    "Box", "Ball", "Sphere", "Hemisphere", "Disc", "Paraboloid"};

struct RandomPointsParams {
    PointDomain domain = PointDomain::Box;
    std::int64_t count = 100;
    double radius = 1.0;
    std::uint64_t seed = 1;
};

// Counts above this are capped (with a message): more points than a viewer shows usefully.
inline constexpr std::int64_t kMaxRandomPoints = 1'000'000;

struct RandomPointsResult {
    PolyMesh mesh;        // vertices only; exact text only for the paraboloid
    std::string message;  // non-empty when a parameter was adjusted, says which and why
};

// Draws points deterministically from `seed` (std::mt19937_64 and explicit transforms, so
// the same seed gives the same points on every platform). The doubles are the exact
// coordinates (a double is an exact rational), so `exact` stays empty, except on the
// paraboloid, whose heights are computed exactly from the doubles and kept as text. Counts below
// zero or above kMaxRandomPoints and non-positive or non-finite radii are clamped and
// explained in `message`; nothing throws.
RandomPointsResult randomPoints(const RandomPointsParams& params);

}  // namespace nb::ops
