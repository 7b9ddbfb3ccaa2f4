#include "viewer/render/depth_peel_targets.h"

#include <epoxy/gl.h>

#include <initializer_list>

namespace nb::viewer::render {

bool DepthPeelTargets::resize(glm::ivec2 sizePx) {
    if (sizePx == _sizePx && _framebuffers[kOpaqueFbo] != 0) {
        return true;
    }
    releaseGl();
    glGenTextures(kTextures, _textures);
    glGenFramebuffers(kFramebuffers, _framebuffers);
    auto storage = [&](GLuint texture, GLenum internalFormat, GLenum format, GLenum type) {
        glBindTexture(GL_TEXTURE_2D, texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GLint(internalFormat), sizePx.x, sizePx.y, 0, format, type,
                     nullptr);
        // Read with texelFetch only; a complete texture needs no mipmaps all the same.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    };
    for (Texture depth : {kOpaqueDepth, kLayerDepth, kLayerDepth2}) {
        storage(_textures[depth], GL_DEPTH_COMPONENT32F, GL_DEPTH_COMPONENT, GL_FLOAT);
    }
    storage(_textures[kLayerColor], GL_RGBA8, GL_RGBA, GL_UNSIGNED_BYTE);
    storage(_textures[kAccumulation], GL_RGBA16F, GL_RGBA, GL_FLOAT);
    glBindTexture(GL_TEXTURE_2D, 0);

    auto attach = [&](Framebuffer fbo, GLuint color, GLuint depth) {
        glBindFramebuffer(GL_FRAMEBUFFER, _framebuffers[fbo]);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color, 0);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, depth, 0);
        const GLenum drawBuffer = color != 0 ? GL_COLOR_ATTACHMENT0 : GL_NONE;
        glDrawBuffers(1, &drawBuffer);
        glReadBuffer(drawBuffer);
        return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    };
    const bool complete = attach(kOpaqueFbo, 0, _textures[kOpaqueDepth]) &&
                          attach(kLayerFbo, _textures[kLayerColor], _textures[kLayerDepth]) &&
                          attach(kLayerFbo2, _textures[kLayerColor], _textures[kLayerDepth2]) &&
                          attach(kAccumulationFbo, _textures[kAccumulation], 0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (!complete) {
        releaseGl();
        return false;
    }
    _sizePx = sizePx;
    return true;
}

void DepthPeelTargets::bindOpaqueDepth() const {
    glBindFramebuffer(GL_FRAMEBUFFER, _framebuffers[kOpaqueFbo]);
}

void DepthPeelTargets::bindLayer(int layer) const {
    glBindFramebuffer(GL_FRAMEBUFFER, _framebuffers[kLayerFbo + layer % 2]);
}

void DepthPeelTargets::bindAccumulation() const {
    glBindFramebuffer(GL_FRAMEBUFFER, _framebuffers[kAccumulationFbo]);
}

void DepthPeelTargets::releaseGl() {
    if (_framebuffers[kOpaqueFbo] != 0) {
        glDeleteFramebuffers(kFramebuffers, _framebuffers);
        glDeleteTextures(kTextures, _textures);
    }
    for (GLuint& name : _framebuffers) {
        name = 0;
    }
    for (GLuint& name : _textures) {
        name = 0;
    }
    _sizePx = {0, 0};
}

}  // namespace nb::viewer::render
