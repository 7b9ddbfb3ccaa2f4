#pragma once
// A frame's counts, as the renderer reports them (plain values, no GL).

#include <cstdint>

namespace nb::viewer::render {

/// What the last frame drew and uploaded (the viewer's r_stats readout).
struct FrameStats {
    std::uint64_t triangles = 0;      ///< of the visible meshes that draw faces
    std::uint64_t edges = 0;          ///< of the visible meshes that draw edges
    std::uint64_t points = 0;         ///< of the visible meshes that draw vertices
    std::uint64_t uploadedBytes = 0;  ///< CPU -> GL this frame
    std::uint64_t gpuBytes = 0;       ///< the scene's buffers on the GL side
};

}  // namespace nb::viewer::render
