#pragma once

#include "viewer/render/renderer.h"
#include "viewer/render/rgba_image.h"

#include <functional>
#include <optional>
#include <string>

namespace nb::viewer::render {

/// A framebuffer object with an RGBA8 color and a 24-bit depth renderbuffer, optionally
/// multisampled (then resolved into a single-sample one for reading). Owns its GL
/// names; create and destroy with the same context current.
class OffscreenFramebuffer {
public:
    OffscreenFramebuffer() = default;
    ~OffscreenFramebuffer();
    OffscreenFramebuffer(const OffscreenFramebuffer&) = delete;
    OffscreenFramebuffer& operator=(const OffscreenFramebuffer&) = delete;

    /// (Re)creates the framebuffer. Returns false with a reason when GL refuses.
    bool create(glm::ivec2 sizePx, int samples, std::string& error);
    void release();

    /// Binds the framebuffer for drawing.
    void bind() const;
    /// Resolves (if multisampled) and reads the pixels, top row first, into `target` at
    /// (x, y) of the target image measured from its top-left corner.
    void readInto(RgbaImage& target, int x, int y) const;
    /// Resolves (if multisampled) or copies the color into the framebuffer object named
    /// `framebuffer` (0: the default one), which has this one's size; leaves it bound
    /// for drawing.
    void resolveInto(unsigned framebuffer) const;

    /// Multisampling of the color and depth buffers (0 = none).
    int samples() const { return _samples; }

    glm::ivec2 size() const { return _size; }

private:
    // The single-sample framebuffer holding the color: the draw one, or the resolve one
    // after resolving the samples into it.
    GlName resolved() const;

    glm::ivec2 _size{0, 0};
    int _samples = 0;
    GlName _drawFbo = 0;
    GlName _resolveFbo = 0;
    GlName _renderbuffers[3] = {0, 0, 0};  // draw color, draw depth, resolve color
};

/// Options of an offscreen render.
struct OffscreenOptions {
    /// Largest tile edge; 0 = as large as the GL allows. Images larger than a tile are
    /// rendered tile by tile with sub-frustum projections and stitched.
    int maxTilePx = 0;
    /// Multisampling (0 = none; golden images use none), limited to what the GL offers.
    int samples = 0;
    /// Called after each tile with the tiles done and their total; returning false stops
    /// the render (an error, "canceled").
    std::function<bool(int done, int total)> progress;
};

/// Renders the scene into an image of `sizePx` (any size: tiles beyond the GL limits),
/// with the matrices and looks of `params` (its viewport fields are overwritten). Expects
/// the renderer's context to be current; restores the previously bound framebuffer.
std::optional<RgbaImage> renderImage(Renderer& renderer, RenderScene& scene,
                                     const FrameParams& params, glm::ivec2 sizePx,
                                     const OffscreenOptions& options, std::string& error);

}  // namespace nb::viewer::render
