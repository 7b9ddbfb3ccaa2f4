#pragma once

#include "viewer/input/camera.h"
#include "viewer/render/render_scene.h"
#include "viewer/scene/element_highlight.h"
#include "viewer/scene/element_labels.h"
#include "viewer/scene/label_budget.h"

#include "viewer/world/world.h"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <map>
#include <span>
#include <unordered_map>
#include <vector>

namespace nb::viewer::scene {

/// What one SceneSync::update() did, for tests and statistics.
struct SceneSyncStats {
    std::uint32_t meshesCreated = 0;
    std::uint32_t meshesDestroyed = 0;
    std::uint32_t meshesFullyRead = 0;
    std::uint32_t meshesUpdated = 0;
};

/// Keeps a render::RenderScene equal to the world's meshes and text labels, incrementally.
///
/// The world stores each mesh in dense slot arrays (positions, edge endpoints, a fan
/// triangulation of the faces) and journals which slot ranges changed at which revision.
/// The render mesh uses the same slots, so an update copies exactly the changed ranges
/// (doubles to floats, colors resolved against the mesh defaults, dead or hidden elements
/// as alpha 0) into the render mesh, which uploads just those bytes. The renderer stays
/// ignorant of the world and the world of the renderer; this class is the one place that
/// knows both.
///
/// Edges and vertex colors and sizes are only kept on the GPU while the mesh's render mode
/// shows them; switching them on reads them in full. Edge widths are kept once an edge has
/// its own. A faces-only mesh thus costs 22 bytes per triangle of GPU memory (closed
/// triangle mesh), one with everything 44, and 50 with edge widths.
///
/// Not thread-safe; call from the thread that owns the world.
class SceneSync {
public:
    explicit SceneSync(render::RenderScene& scene) : _scene(scene) {}

    /// Brings the render scene up to date with `world`.
    SceneSyncStats update(const World& world);

    /// Forgets what was synced, so the next update re-reads everything (after the render
    /// scene was emptied, e.g. because the GL context went away).
    void invalidate();

    /// How faces of meshes without a shading of their own (ShadingMode::Default) are lit:
    /// as meshes of `mode` are. Takes effect with the next update.
    void setDefaultShading(ShadingMode mode);

    /// Colours that override the world's for some elements (element_highlight.h), e.g.
    /// what the step of the history on screen changed. A mesh whose highlight changes is
    /// read again in full with the next update; an empty map shows the world's own colours.
    /// Ghosts become render meshes of their own (faded, kGhostColor), drawn after the
    /// world's.
    void setHighlights(std::map<MeshKey, ElementHighlight> highlights);

    /// The render mesh showing `mesh`, if it is synced.
    const render::RenderMesh* renderMesh(MeshKey mesh) const;

    /// The world-space box around every visible mesh's live vertices.
    static input::Bounds worldBounds(const World& world);

    /// The colour of ghosts (what the step shown removed), drawn kGhostTransparency faded.
    static constexpr render::Rgba8 kGhostColor{230, 60, 60, 255};
    static constexpr float kGhostTransparency = 0.6f;
    /// The color shown for selected vertices.
    static constexpr render::Rgba8 kSelectedColor{255, 150, 20, 255};
    /// The tint of selected meshes (rgb, amount): every drawn color leans towards it.
    static constexpr glm::vec4 kSelectedMeshTint{1.0f, 0.55f, 0.1f, 0.45f};

private:
    struct Tracked {
        render::RenderMeshId id;
        std::uint64_t revision = 0;
        std::uint64_t createdRevision = 0;
        glm::vec4 vertexColor{0.0f};
        glm::vec4 edgeColor{0.0f};
        glm::vec4 faceColor{0.0f};
        float vertexSize = -1.0f;
        float edgeWidth = -1.0f;
        // Edges and vertex colors/sizes live on the GPU only while the mesh shows them.
        bool edgesSynced = false;
        bool edgeWidthsSynced = false;  // once an edge has its own width
        bool vertexAttributesSynced = false;
        // The mean length of a sample of the mesh's edges (its own units), for the
        // renderer's judgement of what is readable; renewed when the geometry changes.
        float typicalEdgeLength = 0.0f;
    };

    struct TrackedLabel {
        render::RenderLabelId id;
        std::uint64_t revision = 0;
        std::size_t imageBytes = 0;  // of the label in the scene, 0 when none
    };
    /// Label images together (texts and element labels) stay below this.
    static constexpr std::size_t kLabelBudgetBytes = 64u << 20;

    void syncMesh(const Mesh& mesh, Tracked& tracked, SceneSyncStats& stats);
    // Texts are rasterized again whenever they changed (they are few and small).
    void syncLabels(const World& world);
    // Each writes [begin, end) in chunks, so the scratch buffers stay small.
    void writeVertices(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                       std::uint32_t end, std::uint8_t bits);
    void writeVerticesChunk(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                            std::uint32_t end, std::uint8_t bits);
    void writeEdges(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                    std::uint32_t end, std::uint8_t bits);
    void writeEdgesChunk(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                         std::uint32_t end, std::uint8_t bits);
    void writeTriangles(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                        std::uint32_t end, std::uint8_t bits);
    void writeTrianglesChunk(const Mesh& mesh, render::RenderMesh& target, std::uint32_t begin,
                             std::uint32_t end, std::uint8_t bits);

    // Each element's own size, else `fallback`, for slots [begin, begin + count) into _sizes.
    void resolveSizes(std::span<const float> sizes, std::span<const std::uint8_t> states,
                      std::uint32_t begin, std::size_t count, float fallback);

    static render::Rgba8 highlighted(const std::unordered_map<Slot, HighlightColor>* colors,
                                     Slot slot, render::Rgba8 color);

    // Makes the render meshes of the highlights' ghosts afresh.
    void syncGhosts();

    std::map<MeshKey, ElementHighlight> _highlights;
    std::vector<render::RenderMeshId> _ghostMeshes;
    const ElementHighlight* _highlight = nullptr;  // of the mesh being synced
    render::RenderScene& _scene;
    render::FaceShading _defaultShading = render::FaceShading::Lit;
    std::map<MeshKey, Tracked> _tracked;
    std::uint64_t _nextRenderId = 1;
    std::map<TextKey, TrackedLabel> _labels;
    std::uint64_t _nextLabelId = 1;
    LabelBudget _labelBudget{0, kLabelBudgetBytes};
    ElementLabels _elementLabels;
    // Scratch buffers reused between updates, so small updates allocate nothing.
    std::vector<glm::vec3> _positions;
    std::vector<render::Rgba8> _colors;
    std::vector<float> _sizes;
    std::vector<glm::uvec2> _edges;
    std::vector<glm::uvec3> _triangles;
};

}  // namespace nb::viewer::scene
