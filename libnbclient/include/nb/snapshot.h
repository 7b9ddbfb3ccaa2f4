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

/// What to capture; 0 x 0 = the render view's size.
struct ScreenshotRequest {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path;        ///< non-empty: the viewer writes the PNG there
    bool returnPng = false;  ///< the reply carries the PNG bytes
};

struct Screenshot {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::string path;
    std::vector<std::uint8_t> png;
};

}  // namespace nb
