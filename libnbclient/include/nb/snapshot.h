// nb::Snapshot: the viewer's world as a query returns it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nb/graph.h"
#include "nb/ids.h"
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"

namespace nb {

struct MeshSnapshot {
    MeshId mesh;
    ClientInstance owner = 0;
    MeshProperties properties;
    Graph graph;
    bool ownerConnected = true;
};

struct TextSnapshot {
    TextId text;
    ClientInstance owner = 0;
    TextProperties properties;
    bool ownerConnected = true;
};

struct Snapshot {
    std::vector<MeshSnapshot> meshes;
    std::vector<TextSnapshot> texts;
    std::uint64_t worldHash = 0;
};

/// The 64-bit canonical world hash (PROTOCOL.md "World hash").
struct WorldHash {
    std::uint64_t hash = 0;
    std::uint32_t entityCount = 0;
};

/// Rendered pixels, or a vector drawing of the same view with hidden lines removed.
enum class ImageFormat { Png, Svg };

/// What to capture; 0 x 0 = the render view's size.
struct ScreenshotRequest {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path;        ///< non-empty: the viewer writes the image there
    bool returnPng = false;  ///< the reply carries the image (`png`, or `svg` for Svg)
    ImageFormat format = ImageFormat::Png;
};

struct Screenshot {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path;
    std::vector<std::uint8_t> png;
    std::string svg;  ///< ImageFormat::Svg: the SVG document
};

}  // namespace nb
