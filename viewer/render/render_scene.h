#pragma once

#include "viewer/render/render_label.h"
#include "viewer/render/render_mesh.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <vector>

namespace nb::viewer::render {

/// Names a mesh of a RenderScene. Chosen by whoever fills the scene.
struct RenderMeshId {
    std::uint64_t value = 0;
    friend auto operator<=>(const RenderMeshId&, const RenderMeshId&) = default;
};

/// Names a label of a RenderScene. Chosen by whoever fills the scene.
struct RenderLabelId {
    std::uint64_t value = 0;
    friend auto operator<=>(const RenderLabelId&, const RenderLabelId&) = default;
};

/// What the renderer draws: a set of RenderMeshes and RenderLabels, independent of the viewer's
/// world (the scene sync in the UI layer fills it from the world). Meshes are drawn in id order,
/// which makes images reproducible.
///
/// GL names of destroyed meshes are kept until the next frame (or releaseGl), because a
/// mesh may be destroyed while no context is current. Not thread-safe.
class RenderScene {
public:
    RenderScene() = default;
    RenderScene(const RenderScene&) = delete;
    RenderScene& operator=(const RenderScene&) = delete;
    ~RenderScene();

    /// The mesh `id`, created empty if it did not exist.
    RenderMesh& mesh(RenderMeshId id);
    /// The mesh `id` or nullptr.
    RenderMesh* findMesh(RenderMeshId id);
    const RenderMesh* findMesh(RenderMeshId id) const;
    void destroyMesh(RenderMeshId id);
    /// Destroys every mesh.
    void clear();

    std::size_t meshCount() const { return _meshes.size(); }
    void forEachMesh(const std::function<void(RenderMeshId, RenderMesh&)>& visit);

    /// Creates or replaces label `id`; its image goes to the GPU at the next frame.
    void setLabel(RenderLabelId id, RenderLabel label);
    const RenderLabel* findLabel(RenderLabelId id) const;
    void destroyLabel(RenderLabelId id);
    /// Moves, shows or hides label `id` without uploading its image again.
    void placeLabel(RenderLabelId id, glm::vec3 anchor, bool visible);
    std::size_t labelCount() const { return _labels.size(); }
    /// Visits every visible label with its texture (uploaded by prepareGpu), in id order.
    void forEachLabel(const std::function<void(const RenderLabel&, GlName texture)>& visit) const;

    /// Sum of every mesh's GL buffer bytes.
    std::uint64_t gpuBytes() const;
    /// Uploads pending writes of every mesh and deletes the GL names of destroyed meshes;
    /// returns the bytes uploaded. Expects the rendering context to be current. Called by
    /// Renderer::render (see RenderMesh::prepareGpu for `xyzTexels`).
    std::uint64_t prepareGpu(bool xyzTexels = false);

    /// Deletes every GL object of the scene and every mesh and label with them (the scene
    /// is then empty). Call with the context current before the context goes away; whoever fills
    /// the scene must fill it again for a new context.
    void releaseGl();

private:
    struct LabelEntry {
        RenderLabel label;
        GlName texture = 0;
        bool uploaded = false;
    };

    std::map<RenderMeshId, std::unique_ptr<RenderMesh>> _meshes;
    std::map<RenderLabelId, LabelEntry> _labels;
    std::vector<GlName> _deadBuffers;
    std::vector<GlName> _deadVertexArrays;
    std::vector<GlName> _deadTextures;
};

}  // namespace nb::viewer::render
