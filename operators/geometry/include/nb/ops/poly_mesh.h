#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace nb::ops {

// A point or vector in drawing precision.
struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    friend bool operator==(const Vec3&, const Vec3&) = default;
};

// Exact coordinates as rational text ("p" or "p/q", canonical lowest terms), the form
// the wire and GMP both speak. Text keeps every digit, so nothing rounds on the way.
struct ExactPoint3 {
    std::string x;
    std::string y;
    std::string z;

    friend bool operator==(const ExactPoint3&, const ExactPoint3&) = default;
};

// Colour packed as 0xRRGGBBAA.
using Rgba = std::uint32_t;

// The geometry library's mesh: what generators, algorithms and file readers produce and
// what the operator host turns into an nb::Graph. Kept free of CGAL and of libnbclient so
// the algorithms, the file formats and their tests stand on their own.
//
// Invariants (checked by validate()): `exact` is empty or has one entry per vertex and
// agrees with `positions` up to rounding; faces are vertex cycles of at least three
// distinct consecutive vertices, counter-clockwise seen from outside; `edges` holds the
// edges no face implies (plane graphs, segments); colour vectors are empty or one per
// element.
struct PolyMesh {
    std::vector<Vec3> positions;
    std::vector<ExactPoint3> exact;
    std::vector<std::vector<std::uint32_t>> faces;
    std::vector<std::array<std::uint32_t, 2>> edges;
    std::vector<Rgba> vertexColors;
    std::vector<Rgba> faceColors;

    std::size_t vertexCount() const { return positions.size(); }
    bool hasExact() const { return !exact.empty(); }

    // Appends a vertex; `exactPoint` must be given for every vertex or for none.
    std::uint32_t addVertex(const Vec3& position,
                            const std::optional<ExactPoint3>& exactPoint = std::nullopt);

    // Empty when the invariants hold, otherwise a sentence naming the first violation.
    std::string validate() const;

    // Number of distinct undirected edges: explicit ones plus those the faces imply.
    std::size_t edgeCount() const;
};

// A set of input points for an algorithm: drawing positions and, when known, exact ones.
struct PointSet {
    std::vector<Vec3> positions;
    std::vector<ExactPoint3> exact;  // empty or one per point

    std::size_t size() const { return positions.size(); }
};

// The points of a mesh (all vertices), keeping exact coordinates.
PointSet pointsOf(const PolyMesh& mesh);

}  // namespace nb::ops
