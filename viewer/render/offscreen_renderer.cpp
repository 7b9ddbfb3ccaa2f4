#include "viewer/render/offscreen_renderer.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace nb::viewer::render {

OffscreenFramebuffer::~OffscreenFramebuffer() {
    release();
}

bool OffscreenFramebuffer::create(glm::ivec2 sizePx, int samples, std::string& error) {
    release();
    _size = sizePx;
    _samples = std::max(samples, 0);
    glGenRenderbuffers(3, _renderbuffers);
    glBindRenderbuffer(GL_RENDERBUFFER, _renderbuffers[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, _samples, GL_RGBA8, sizePx.x, sizePx.y);
    glBindRenderbuffer(GL_RENDERBUFFER, _renderbuffers[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, _samples, GL_DEPTH_COMPONENT24, sizePx.x,
                                     sizePx.y);
    glGenFramebuffers(1, &_drawFbo);
    glBindFramebuffer(GL_FRAMEBUFFER, _drawFbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              _renderbuffers[0]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                              _renderbuffers[1]);
    GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status == GL_FRAMEBUFFER_COMPLETE && _samples > 0) {
        glBindRenderbuffer(GL_RENDERBUFFER, _renderbuffers[2]);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, sizePx.x, sizePx.y);
        glGenFramebuffers(1, &_resolveFbo);
        glBindFramebuffer(GL_FRAMEBUFFER, _resolveFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                  _renderbuffers[2]);
        status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        error = "offscreen framebuffer of " + std::to_string(sizePx.x) + "x" +
                std::to_string(sizePx.y) + " is incomplete (GL status " + std::to_string(status) +
                ")";
        release();
        return false;
    }
    return true;
}

void OffscreenFramebuffer::release() {
    _size = {0, 0};
    _samples = 0;
    if (_drawFbo != 0) {
        glDeleteFramebuffers(1, &_drawFbo);
        _drawFbo = 0;
    }
    if (_resolveFbo != 0) {
        glDeleteFramebuffers(1, &_resolveFbo);
        _resolveFbo = 0;
    }
    if (_renderbuffers[0] != 0) {
        glDeleteRenderbuffers(3, _renderbuffers);
        std::fill(std::begin(_renderbuffers), std::end(_renderbuffers), 0u);
    }
}

void OffscreenFramebuffer::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, _drawFbo);
}

GlName OffscreenFramebuffer::resolved() const {
    if (_samples == 0) {
        return _drawFbo;
    }
    // A multisampled blit needs the same format on both sides: into our own RGBA8.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, _drawFbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, _resolveFbo);
    glBlitFramebuffer(0, 0, _size.x, _size.y, 0, 0, _size.x, _size.y, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    return _resolveFbo;
}

void OffscreenFramebuffer::readInto(RgbaImage& target, int x, int y) const {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    std::vector<std::uint8_t> rows(static_cast<std::size_t>(_size.x) * _size.y * 4);
    glReadPixels(0, 0, _size.x, _size.y, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
    // GL rows go bottom to top; the image's go top to bottom.
    const std::size_t rowBytes = static_cast<std::size_t>(_size.x) * 4;
    for (int row = 0; row < _size.y; ++row) {
        const int targetRow = y + (_size.y - 1 - row);
        std::memcpy(
            target.pixels.data() + (static_cast<std::size_t>(targetRow) * target.width + x) * 4,
            rows.data() + static_cast<std::size_t>(row) * rowBytes, rowBytes);
    }
}

void OffscreenFramebuffer::resolveInto(unsigned framebuffer) const {
    // The target's format may differ (a window's RGB8): resolved first, then copied.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    glBlitFramebuffer(0, 0, _size.x, _size.y, 0, 0, _size.x, _size.y, GL_COLOR_BUFFER_BIT,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
}

std::optional<RgbaImage> renderImage(Renderer& renderer, RenderScene& scene,
                                     const FrameParams& params, glm::ivec2 sizePx,
                                     const OffscreenOptions& options, std::string& error) {
    if (sizePx.x <= 0 || sizePx.y <= 0) {
        error = "image size " + std::to_string(sizePx.x) + "x" + std::to_string(sizePx.y) +
                " is not positive";
        return std::nullopt;
    }
    constexpr long long kMaxPixels = 1LL << 28;  // 256 Mpixel = 1 GiB of RGBA
    if (static_cast<long long>(sizePx.x) * sizePx.y > kMaxPixels) {
        error = "image size " + std::to_string(sizePx.x) + "x" + std::to_string(sizePx.y) +
                " exceeds the limit of 268435456 pixels";
        return std::nullopt;
    }
    const GlLimits limits = Renderer::queryLimits();
    int tile = std::min(
        {limits.maxRenderbufferSize, limits.maxViewportWidth, limits.maxViewportHeight, 4096});
    if (options.maxTilePx > 0) {
        tile = std::min(tile, options.maxTilePx);
    }
    if (tile <= 0) {
        error = "the GL context reports no usable renderbuffer size";
        return std::nullopt;
    }
    GLint previousDraw = 0;
    GLint previousRead = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previousDraw);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &previousRead);

    const glm::ivec2 tileSize(std::min(tile, sizePx.x), std::min(tile, sizePx.y));
    OffscreenFramebuffer framebuffer;
    if (!framebuffer.create(tileSize, std::min(options.samples, limits.maxSamples), error)) {
        return std::nullopt;
    }
    RgbaImage image;
    image.width = sizePx.x;
    image.height = sizePx.y;
    image.pixels.resize(static_cast<std::size_t>(sizePx.x) * sizePx.y * 4);

    // Tiles are numbered from the bottom-left corner, like GL window coordinates.
    const int tiles =
        ((sizePx.x + tileSize.x - 1) / tileSize.x) * ((sizePx.y + tileSize.y - 1) / tileSize.y);
    int tilesDone = 0;
    bool canceled = false;
    for (int y0 = 0; y0 < sizePx.y && !canceled; y0 += tileSize.y) {
        for (int x0 = 0; x0 < sizePx.x; x0 += tileSize.x) {
            const int w = std::min(tileSize.x, sizePx.x - x0);
            const int h = std::min(tileSize.y, sizePx.y - y0);
            // Maps the whole image's NDC onto this tile's NDC: a sub-frustum that is
            // exact for perspective and orthographic projections alike.
            glm::mat4 tileFromImage(1.0f);
            tileFromImage[0][0] = static_cast<float>(sizePx.x) / static_cast<float>(w);
            tileFromImage[1][1] = static_cast<float>(sizePx.y) / static_cast<float>(h);
            tileFromImage[3][0] = static_cast<float>(sizePx.x - 2 * x0 - w) / static_cast<float>(w);
            tileFromImage[3][1] = static_cast<float>(sizePx.y - 2 * y0 - h) / static_cast<float>(h);
            FrameParams tileParams = params;
            tileParams.clipFromView = tileFromImage * params.clipFromView;
            tileParams.viewportPx = {w, h};
            tileParams.tileOriginPx = {x0, y0};
            tileParams.imageSizePx = sizePx;
            framebuffer.bind();
            renderer.render(scene, tileParams);
            // Partial tiles use the bottom-left w x h of the framebuffer.
            if (w == tileSize.x && h == tileSize.y) {
                framebuffer.readInto(image, x0, sizePx.y - y0 - h);
            } else {
                RgbaImage part;
                part.width = tileSize.x;
                part.height = tileSize.y;
                part.pixels.resize(static_cast<std::size_t>(tileSize.x) * tileSize.y * 4);
                framebuffer.readInto(part, 0, 0);
                for (int row = 0; row < h; ++row) {
                    const int sourceRow = tileSize.y - h + row;  // bottom h rows of the part
                    const int targetRow = sizePx.y - y0 - h + row;
                    std::memcpy(
                        image.pixels.data() +
                            (static_cast<std::size_t>(targetRow) * sizePx.x + x0) * 4,
                        part.pixels.data() + static_cast<std::size_t>(sourceRow) * tileSize.x * 4,
                        static_cast<std::size_t>(w) * 4);
                }
            }
            ++tilesDone;
            if (options.progress && !options.progress(tilesDone, tiles)) {
                canceled = true;
                break;
            }
        }
    }
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(previousDraw));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(previousRead));
    renderer.releaseFreedMemory();  // the readback finished the frame
    if (canceled) {
        error = "canceled after " + std::to_string(tilesDone) + " of " + std::to_string(tiles) +
                " tiles";
        return std::nullopt;
    }
    return image;
}

}  // namespace nb::viewer::render
