/// \file
/// nb::Snapshot: the viewer's world as a query returns it.
/// \ingroup queries
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "nb/graph.h"
#include "nb/ids.h"
#include "nb/mesh_properties.h"
#include "nb/text_properties.h"

namespace nb {

/// \addtogroup queries
/// @{

/// One mesh of the viewer's world, as the viewer holds it.
struct MeshSnapshot {
    /// The mesh's id within its owner.
    MeshId mesh{};
    /// Its owner; 0 means this session.
    ClientInstance owner = 0;
    /// Every property the viewer holds for it.
    MeshProperties properties{};
    /// Its vertices, edges and faces with their ids and attributes.
    Graph graph{};
    /// False once the owner has disconnected (the mesh stays).
    bool ownerConnected = true;
};

/// One text label of the viewer's world.
struct TextSnapshot {
    /// The text's id within its owner.
    TextId text{};
    /// Its owner; 0 means this session.
    ClientInstance owner = 0;
    /// Every property the viewer holds for it.
    TextProperties properties{};
    /// False once the owner has disconnected.
    bool ownerConnected = true;
};

/// The viewer's world (or the asked-for part of it), as Session::trySnapshot returns it.
struct Snapshot {
    /// The meshes.
    std::vector<MeshSnapshot> meshes{};
    /// The text labels.
    std::vector<TextSnapshot> texts{};
    /// The world hash of the whole world at the time of the snapshot.
    std::uint64_t worldHash = 0;
};

/// The 64-bit canonical world hash (PROTOCOL.md "World hash").
struct WorldHash {
    /// The hash.
    std::uint64_t hash = 0;
    /// How many entities it covers.
    std::uint32_t entityCount = 0;
};

/// Rendered pixels, or a vector drawing of the same view with hidden lines removed.
enum class ImageFormat { Png, Svg };

/// What to capture; 0 x 0 = the render view's size.
struct ScreenshotRequest {
    /// Width in pixels (0: the render view's).
    std::uint32_t width = 0;
    /// Height in pixels (0: the render view's).
    std::uint32_t height = 0;
    std::string path{};      ///< non-empty: the viewer writes the image there
    bool returnPng = false;  ///< the reply carries the image (`png`, or `svg` for Svg)
    /// PNG pixels or an SVG drawing.
    ImageFormat format = ImageFormat::Png;
};

/// What Session::tryScreenshot returns.
struct Screenshot {
    /// Width of the image in pixels.
    std::uint32_t width = 0;
    /// Height of the image in pixels.
    std::uint32_t height = 0;
    /// Where the viewer wrote it (empty when not asked to).
    std::string path{};
    /// The PNG file's bytes, when `returnPng` was set for a Png request.
    std::vector<std::uint8_t> png{};
    std::string svg{};  ///< ImageFormat::Svg: the SVG document
};

/// @}

}  // namespace nb
