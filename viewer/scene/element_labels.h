#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "viewer/render/render_scene.h"
#include "viewer/scene/label_budget.h"
#include "viewer/world/world.h"

namespace nb::viewer::scene {

/// Draws the labels clients give to vertices, edges and faces (GraphDiff.labels) as
/// pixel-sized render labels: beside each vertex, on the midpoint of each edge and on the
/// centroid of each face, dark with a light halo (readable on any surface). They follow vertex
/// moves, the mesh's world transform and visibility (a label shows while its mesh is visible with a
/// render mode other than 0 and its element's visible flag is set).
///
/// A text is rasterized only when it changes; on any other change of a labelled mesh the
/// labels are only moved (O(labels)). A mesh without labels costs one check per update.
/// Labels beyond the shared LabelBudget are left out until the mesh's labels change.
class ElementLabels {
public:
    using NewLabelId = std::function<render::RenderLabelId()>;

    void sync(const World& world, render::RenderScene& scene, LabelBudget& budget,
              const NewLabelId& newId);
    /// Forgets every label (the scene was emptied).
    void invalidate() { _meshes.clear(); }
    /// Labels currently in the scene.
    std::size_t drawnCount() const;

    static constexpr glm::vec4 kColor{0.08f, 0.08f, 0.10f, 1.0f};
    static constexpr glm::vec3 kHaloColor{0.97f, 0.97f, 0.95f};
    /// Where a vertex's label starts, from the vertex on the screen (right and up).
    static constexpr glm::vec2 kVertexOffsetPx{6.0f, 2.0f};

private:
    struct Entry {
        ElementKind kind = ElementKind::Vertex;
        Slot slot = 0;
        std::string text;
        render::RenderLabelId id;  // 0 when the label did not fit the budget
        std::size_t imageBytes = 0;
    };
    struct MeshLabels {
        std::uint64_t revision = 0;
        std::uint64_t createdRevision = 0;
        std::vector<Entry> entries;  // ordered by kind, then slot
    };

    void readTexts(const Mesh& mesh, MeshLabels& labels, render::RenderScene& scene,
                   LabelBudget& budget, const NewLabelId& newId);
    void place(const Mesh& mesh, MeshLabels& labels, render::RenderScene& scene);
    static void drop(Entry& entry, render::RenderScene& scene, LabelBudget& budget);

    std::map<MeshKey, MeshLabels> _meshes;
    std::vector<Slot> _cycle;
};

}  // namespace nb::viewer::scene
