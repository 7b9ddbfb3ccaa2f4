#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "nb/ops/poly_mesh.h"

namespace nb::ops {

enum class PlatonicSolid { Tetrahedron, Cube, Octahedron, Dodecahedron, Icosahedron };

inline constexpr std::array<std::string_view, 5> kPlatonicSolidNames = {
    "Tetrahedron", "Cube", "Octahedron", "Dodecahedron", "Icosahedron"};

// The golden ratio used for the icosahedron and dodecahedron: the Fibonacci quotient
// F(28)/F(27) = 317811/196418, within 1.2e-11 of (1 + sqrt 5) / 2.
inline constexpr std::string_view kGoldenRatioApproximation = "317811/196418";

// A platonic solid centred at the origin with exact rational coordinates and its true
// polygonal faces (squares and pentagons are single faces), counter-clockwise seen from
// outside. `scale` is exact rational text multiplying the canonical coordinates:
// tetrahedron (1,1,1), (1,-1,-1), (-1,1,-1), (-1,-1,1); cube (+-1,+-1,+-1); octahedron
// (+-1,0,0) and permutations; icosahedron (0,+-1,+-g) and cyclic permutations; the
// dodecahedron is the polar dual of that icosahedron scaled so that (+-1,+-1,+-1) are
// among its vertices. With g the rational golden ratio above, the icosahedron and
// dodecahedron are exact convex polyhedra with exactly planar faces (the dual's faces
// are planar by construction), regular up to about 1e-11. Returns nullopt when `scale`
// is not positive rational text.
std::optional<PolyMesh> platonicSolid(PlatonicSolid solid, std::string_view scale = "1");

}  // namespace nb::ops
