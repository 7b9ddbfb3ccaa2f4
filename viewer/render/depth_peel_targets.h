#pragma once

#include "viewer/render/gl_name.h"

#include <cstdint>

#include <glm/vec2.hpp>

namespace nb::viewer::render {

/// The offscreen targets of depth peeling, one viewport in size, single-sampled.
///
/// Peeling finds the transparent surfaces' layers front to back: the opaque scene's depth
/// once, then per layer the nearest fragments behind the previous layer (two depth
/// textures used in turn) in a colour texture, which is blended under the layers before
/// it into a half-float accumulation texture (premultiplied alpha). The accumulation is
/// finally blended over the frame. Depths are 32-bit floats, so a fragment compares equal
/// to the depth it wrote in the previous layer and is not peeled twice. The layers are not
/// multisampled: a peeled surface's silhouette is not antialiased.
///
/// Not thread-safe; every call with the renderer's context current.
class DepthPeelTargets {
public:
    DepthPeelTargets() = default;
    ~DepthPeelTargets() = default;  // GL objects go in releaseGl()
    DepthPeelTargets(const DepthPeelTargets&) = delete;
    DepthPeelTargets& operator=(const DepthPeelTargets&) = delete;

    /// Makes the targets `sizePx` large (re-creating them when the size changed). Returns
    /// false when the GL cannot render to them; they are then released.
    bool resize(glm::ivec2 sizePx);

    /// Binds the framebuffer that takes the opaque scene's depth (no colour).
    void bindOpaqueDepth() const;
    /// Binds layer `layer`'s framebuffer: the layer colour and depth texture layer % 2.
    void bindLayer(int layer) const;
    /// Binds the framebuffer of the accumulated layers.
    void bindAccumulation() const;

    GlName opaqueDepthTexture() const { return _textures[kOpaqueDepth]; }
    /// The depth texture layer `layer` writes (the next layer reads it).
    GlName layerDepthTexture(int layer) const { return _textures[kLayerDepth + layer % 2]; }
    GlName layerColorTexture() const { return _textures[kLayerColor]; }
    GlName accumulationTexture() const { return _textures[kAccumulation]; }

    /// Deletes the GL objects. Context must be current.
    void releaseGl();

private:
    enum Texture { kOpaqueDepth, kLayerDepth, kLayerDepth2, kLayerColor, kAccumulation, kTextures };
    enum Framebuffer { kOpaqueFbo, kLayerFbo, kLayerFbo2, kAccumulationFbo, kFramebuffers };

    glm::ivec2 _sizePx{0, 0};
    GlName _textures[kTextures] = {};
    GlName _framebuffers[kFramebuffers] = {};
};

}  // namespace nb::viewer::render
