#pragma once

#include <cstdint>

// The built-in operators' registration order and panel widget ids: what a test or a
// script driving the viewer sends in WidgetEvents. The host registers the operators in
// the order of BuiltinOperatorIndex, so a fresh host session gets operator ids 1..12 in
// that order (Session numbers operators from 1); look them up by label to be safe.
namespace nb::ops {

enum class BuiltinOperatorIndex : std::uint32_t {
    RandomPoints = 1,    // Scene > "Random Points", Ctrl+Shift+R, generator
    PlatonicSolid = 2,   // Scene > "Platonic Solid", Ctrl+Shift+P, generator
    ConvexHull = 3,      // Object > "Convex Hull", Ctrl+H, mesh operator
    Delaunay = 4,        // Object > "Delaunay Triangulation", Ctrl+D, mesh operator
    Voronoi = 5,         // Object > "Voronoi Diagram", Ctrl+Shift+D, mesh operator
    LoadMesh = 6,        // Scene > "Load Mesh", generator (File > Open uses it)
    SaveMesh = 7,        // Scene > "Save Mesh", Ctrl+S, mesh operator (File > Save As)
    Delete = 8,          // Object > "Delete", X (or Delete), mesh operator
    Join = 9,            // Object > "Join", J, mesh operator
    Transform = 10,      // Object > "Transform", T, mesh operator with a live panel
    MergeVertices = 11,  // Vertex > "Merge Vertices", M, vertex operator
    Delaunay3 = 12,      // Object > "Delaunay 3D", Ctrl+Alt+D, mesh operator (exploding)
};

/// How many operators the host registers (the last BuiltinOperatorIndex).
inline constexpr std::uint32_t kBuiltinOperatorCount = 12;

namespace widgets {

// Every panel has a status label with this id: a one-line summary of the result.
inline constexpr std::uint32_t kStatus = 100;

// Random Points
inline constexpr std::uint32_t kPointsDomain =
    1;  // combo: Box Ball Sphere Hemisphere Disc Paraboloid
inline constexpr std::uint32_t kPointsCount = 2;   // int spin box
inline constexpr std::uint32_t kPointsRadius = 3;  // decimal spin box
inline constexpr std::uint32_t kPointsSeed = 4;    // int spin box

// Platonic Solid
inline constexpr std::uint32_t kSolidKind =
    1;  // combo: Tetrahedron Cube Octahedron Dodecahedron Icosahedron
inline constexpr std::uint32_t kSolidScale = 2;  // decimal spin box, taken as an exact decimal

// Convex Hull, Delaunay Triangulation
inline constexpr std::uint32_t kKernel = 1;  // combo: "Exact (Epeck)", "Inexact (Epick)"

// Delaunay 3D (also kKernel)
inline constexpr std::uint32_t kExplode = 2;  // slider 0..100: how far the tetrahedra move apart

// Voronoi Diagram
inline constexpr std::uint32_t kVoronoiMargin = 2;  // decimal spin box: box margin / extent

// Load Mesh
inline constexpr std::uint32_t kLoadPath = 3;  // file path (open): .obj .off .ply .geom

// Save Mesh
inline constexpr std::uint32_t kSavePath = 2;  // file path (save): .geom .obj .off

// Transform: decimal spin boxes (world position x y z, world scale x y z) and a button
inline constexpr std::uint32_t kTranslateX = 1;
inline constexpr std::uint32_t kTranslateY = 2;
inline constexpr std::uint32_t kTranslateZ = 3;
inline constexpr std::uint32_t kScaleX = 4;
inline constexpr std::uint32_t kScaleY = 5;
inline constexpr std::uint32_t kScaleZ = 6;
inline constexpr std::uint32_t kApplyTransformation = 7;  // button: bake into the positions

}  // namespace widgets
}  // namespace nb::ops
