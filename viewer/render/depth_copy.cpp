#include "viewer/render/depth_copy.h"

#include <epoxy/gl.h>

namespace nb::viewer::render {

bool DepthCopy::copy(glm::ivec2 sizePx) {
    GLint drawFramebuffer = 0;
    GLint readFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
    // A depth blit needs equal formats on both sides: the copy takes the frame's.
    const GLenum attachment = drawFramebuffer == 0 ? GL_DEPTH : GL_DEPTH_ATTACHMENT;
    GLint depthBits = 0;
    GLint stencilBits = 0;
    GLint componentType = GL_UNSIGNED_NORMALIZED;
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depthBits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE, &stencilBits);
    glGetFramebufferAttachmentParameteriv(GL_DRAW_FRAMEBUFFER, attachment,
                                          GL_FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE, &componentType);
    GLenum format = GL_DEPTH_COMPONENT24;
    if (componentType == GL_FLOAT) {
        format = stencilBits > 0 ? GL_DEPTH32F_STENCIL8 : GL_DEPTH_COMPONENT32F;
    } else if (stencilBits > 0) {
        format = GL_DEPTH24_STENCIL8;
    } else if (depthBits == 16) {
        format = GL_DEPTH_COMPONENT16;
    } else if (depthBits == 32) {
        format = GL_DEPTH_COMPONENT32;
    } else if (depthBits == 0) {
        return false;  // no depth to copy
    }
    if (sizePx != _sizePx || format != _format || _framebuffer == 0) {
        releaseGl();
        const bool stencil = format == GL_DEPTH24_STENCIL8 || format == GL_DEPTH32F_STENCIL8;
        glGenTextures(1, &_texture);
        glBindTexture(GL_TEXTURE_2D, _texture);
        glTexImage2D(GL_TEXTURE_2D, 0, GLint(format), sizePx.x, sizePx.y, 0,
                     stencil ? GL_DEPTH_STENCIL : GL_DEPTH_COMPONENT,
                     stencil ? (format == GL_DEPTH24_STENCIL8 ? GL_UNSIGNED_INT_24_8
                                                              : GL_FLOAT_32_UNSIGNED_INT_24_8_REV)
                             : GL_FLOAT,
                     nullptr);
        // Read with texelFetch only; a complete texture needs no mipmaps all the same.
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glBindTexture(GL_TEXTURE_2D, 0);
        glGenFramebuffers(1, &_framebuffer);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, _framebuffer);
        glFramebufferTexture2D(GL_DRAW_FRAMEBUFFER,
                               stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT,
                               GL_TEXTURE_2D, _texture, 0);
        const GLenum none = GL_NONE;
        glDrawBuffers(1, &none);
        if (glCheckFramebufferStatus(GL_DRAW_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
            glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer));
            releaseGl();
            return false;
        }
        _sizePx = sizePx;
        _format = format;
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(drawFramebuffer));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, _framebuffer);
    // From a multisampled frame this takes one sample per pixel (depth is not averaged).
    glBlitFramebuffer(0, 0, sizePx.x, sizePx.y, 0, 0, sizePx.x, sizePx.y, GL_DEPTH_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFramebuffer));
    return true;
}

void DepthCopy::releaseGl() {
    if (_framebuffer != 0) {
        glDeleteFramebuffers(1, &_framebuffer);
        glDeleteTextures(1, &_texture);
    }
    _framebuffer = 0;
    _texture = 0;
    _sizePx = {0, 0};
}

}  // namespace nb::viewer::render
