#pragma once
// The world as seen by a camera, as an SVG document: vector output for slides and papers.
//
// Faces are filled polygons, flat-lit like the renderer's faces (three lights fixed to the
// camera; the specular models and smooth normals are drawn flat Lambert), drawn back to
// front by the depth of their centre; back faces of closed opaque surfaces are left out.
// Edges and vertices are drawn after the faces, with hidden-line removal: every edge is cut
// into short pieces, and a piece (or a vertex, or a label's anchor) behind an opaque face
// is not drawn, so visibility does not depend on the painter's order. A mesh with hidden
// lines gets its hidden pieces drawn dashed and lighter. Impostor vertices and edges take
// their sizes in world units, as on screen, and the spheres get a highlight. Labels (text entities
// and element labels) come last, 16 px with a light halo, only where their anchor is in view. The
// selection's highlight is left out: exports show the content, not the editing state.
//
// No GL and no Qt: pure geometry over the world, so it works without a GPU context.

#include <cstddef>
#include <string>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>

#include "viewer/render/frame_look.h"
#include "viewer/world/world.h"

namespace nb::viewer::scene {

/// The camera and the look of an export.
struct SvgView {
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    glm::ivec2 sizePx{1280, 960};
    /// Multiplies vertex sizes and edge widths, as for screenshots.
    float pixelScale = 1.0f;
    render::Background background;
    render::Lighting lighting;
};

/// Exports refuse views with more elements than this (faces + edges + vertices shown):
/// an SVG of millions of polygons is no use to anyone and would take minutes to write.
inline constexpr std::size_t kSvgMaxElements = 400'000;

/// The SVG document of `world` seen through `view`; empty with `error` set when the view
/// shows more than kSvgMaxElements elements.
std::string exportSvg(const World& world, const SvgView& view, std::string& error);

}  // namespace nb::viewer::scene
