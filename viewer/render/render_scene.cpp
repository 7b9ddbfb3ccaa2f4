#include "viewer/render/render_scene.h"

#include <epoxy/gl.h>

namespace nb::viewer::render {

// GL names still held here leak with their context; the owner calls releaseGl() while
// the context is current (a context that is already gone frees them itself).
RenderScene::~RenderScene() = default;

RenderMesh& RenderScene::mesh(RenderMeshId id) {
    auto& slot = _meshes[id];
    if (!slot) {
        slot = std::make_unique<RenderMesh>();
    }
    return *slot;
}

RenderMesh* RenderScene::findMesh(RenderMeshId id) {
    auto found = _meshes.find(id);
    return found == _meshes.end() ? nullptr : found->second.get();
}

const RenderMesh* RenderScene::findMesh(RenderMeshId id) const {
    auto found = _meshes.find(id);
    return found == _meshes.end() ? nullptr : found->second.get();
}

void RenderScene::destroyMesh(RenderMeshId id) {
    auto found = _meshes.find(id);
    if (found == _meshes.end()) {
        return;
    }
    found->second->takeGlNames(_deadBuffers, _deadVertexArrays, _deadTextures);
    _meshes.erase(found);
}

void RenderScene::clear() {
    while (!_meshes.empty()) {
        destroyMesh(_meshes.begin()->first);
    }
    while (!_labels.empty()) {
        destroyLabel(_labels.begin()->first);
    }
}

void RenderScene::setLabel(RenderLabelId id, RenderLabel label) {
    LabelEntry& entry = _labels[id];
    entry.label = std::move(label);
    entry.uploaded = false;
}

const RenderLabel* RenderScene::findLabel(RenderLabelId id) const {
    auto found = _labels.find(id);
    return found == _labels.end() ? nullptr : &found->second.label;
}

void RenderScene::destroyLabel(RenderLabelId id) {
    auto found = _labels.find(id);
    if (found == _labels.end()) {
        return;
    }
    if (found->second.texture != 0) {
        _deadTextures.push_back(found->second.texture);
    }
    _labels.erase(found);
}

void RenderScene::placeLabel(RenderLabelId id, glm::vec3 anchor, bool visible) {
    auto found = _labels.find(id);
    if (found != _labels.end()) {
        found->second.label.anchor = anchor;
        found->second.label.visible = visible;
    }
}

void RenderScene::forEachLabel(
    const std::function<void(const RenderLabel&, GLuint texture)>& visit) const {
    for (const auto& [id, entry] : _labels) {
        if (entry.uploaded && entry.label.visible) {
            visit(entry.label, entry.texture);
        }
    }
}

void RenderScene::forEachMesh(const std::function<void(RenderMeshId, RenderMesh&)>& visit) {
    for (auto& [id, mesh] : _meshes) {
        visit(id, *mesh);
    }
}

std::uint64_t RenderScene::gpuBytes() const {
    std::uint64_t sum = 0;
    for (const auto& [id, mesh] : _meshes) {
        sum += mesh->stats().gpuBytes;
    }
    return sum;
}

std::uint64_t RenderScene::prepareGpu(bool xyzTexels) {
    if (!_deadBuffers.empty()) {
        glDeleteBuffers(static_cast<GLsizei>(_deadBuffers.size()), _deadBuffers.data());
        _deadBuffers.clear();
    }
    if (!_deadVertexArrays.empty()) {
        glDeleteVertexArrays(static_cast<GLsizei>(_deadVertexArrays.size()),
                             _deadVertexArrays.data());
        _deadVertexArrays.clear();
    }
    if (!_deadTextures.empty()) {
        glDeleteTextures(static_cast<GLsizei>(_deadTextures.size()), _deadTextures.data());
        _deadTextures.clear();
    }
    std::uint64_t uploaded = 0;
    for (auto& [id, mesh] : _meshes) {
        uploaded += mesh->prepareGpu(xyzTexels);
    }
    for (auto& [id, entry] : _labels) {
        const RgbaImage& image = entry.label.image;
        if (entry.uploaded || image.width <= 0 || image.height <= 0 ||
            image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4) {
            continue;  // drawn once it has an image
        }
        if (entry.texture == 0) {
            glGenTextures(1, &entry.texture);
        }
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, entry.texture);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, image.width, image.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, image.pixels.data());
        glGenerateMipmap(GL_TEXTURE_2D);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        glBindTexture(GL_TEXTURE_2D, 0);
        entry.uploaded = true;
        uploaded += image.pixels.size();
        entry.label.image.pixels = {};  // the texture holds them now
    }
    return uploaded;
}

void RenderScene::releaseGl() {
    clear();
    prepareGpu();  // deletes what clear() collected
}

}  // namespace nb::viewer::render
