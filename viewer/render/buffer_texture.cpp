#include "viewer/render/buffer_texture.h"

#include <epoxy/gl.h>

namespace nb::viewer::render {

void BufferTexture::upload(std::span<const std::byte> bytes) {
    _buffer.resize(bytes.size());
    _buffer.write(0, bytes);
    _buffer.flush();
}

GLuint BufferTexture::texture(GLenum format) {
    if (_texture == 0) {
        glGenTextures(1, &_texture);
    }
    if (_buffer.generation() != _boundGeneration || format != _boundFormat) {
        _boundGeneration = _buffer.generation();
        _boundFormat = format;
        glBindTexture(GL_TEXTURE_BUFFER, _texture);
        glTexBuffer(GL_TEXTURE_BUFFER, format, _buffer.id());
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    return _texture;
}

void BufferTexture::takeGlNames(std::vector<GLuint>& buffers, std::vector<GLuint>& textures) {
    if (GLuint name = _buffer.takeGlName(); name != 0) {
        buffers.push_back(name);
    }
    if (_texture != 0) {
        textures.push_back(_texture);
        _texture = 0;
    }
    _boundGeneration = ~std::uint64_t{0};
    _boundFormat = GL_NONE;
}

}  // namespace nb::viewer::render
