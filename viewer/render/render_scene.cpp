#include "render/render_scene.h"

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
    return uploaded;
}

void RenderScene::releaseGl() {
    clear();
    prepareGpu();  // deletes what clear() collected
}

}  // namespace nb::viewer::render
