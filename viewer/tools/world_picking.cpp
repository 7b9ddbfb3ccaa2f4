#include "viewer/tools/world_picking.h"

#include "viewer/input/picking.h"

#include <glm/geometric.hpp>

namespace nb::viewer::tools {

namespace {

// Depths are NDC z in [-1, 1]; a vertex drawn on a face wins against that face.
constexpr float kVertexOnFaceTolerance = 2e-3f;
constexpr std::uint8_t kDrawn = kStateAlive | kStateVisible;

struct Candidate {
    MeshKey mesh;
    Slot slot = kNoSlot;
    float distancePx = 0.0f;
    float depth = 2.0f;
};

void pickVertices(const Mesh& mesh, const PickView& view, glm::vec2 cursorPx, float radiusPx,
                  std::optional<Candidate>& best) {
    const MeshGraph& graph = mesh.graph();
    const auto states = graph.vertexStates();
    for (Slot s = 0; s < graph.vertexSlotCount(); ++s) {
        if ((states[s] & kDrawn) != kDrawn) {
            continue;
        }
        const auto hit = input::hitPoint(view.clipFromWorld, glm::vec3(worldPositionOf(mesh, s)),
                                         cursorPx, view.viewportPx, radiusPx);
        if (hit && (!best || input::beats(*hit, {best->distancePx, best->depth}))) {
            best = Candidate{mesh.key(), s, hit->distancePx, hit->depth};
        }
    }
}

void pickFaces(const Mesh& mesh, const PickView& view, const input::Ray& ray,
               std::optional<Candidate>& best) {
    const MeshGraph& graph = mesh.graph();
    const auto triangles = graph.triangles();
    const auto triangleFaces = graph.triangleFaces();
    const auto faceStates = graph.faceStates();
    for (std::uint32_t t = 0; t < graph.triangleCount(); ++t) {
        const Slot face = triangleFaces[t];
        if (face >= faceStates.size() || (faceStates[face] & kDrawn) != kDrawn) {
            continue;
        }
        const glm::vec3 a(worldPositionOf(mesh, triangles[3 * t]));
        const glm::vec3 b(worldPositionOf(mesh, triangles[3 * t + 1]));
        const glm::vec3 c(worldPositionOf(mesh, triangles[3 * t + 2]));
        const auto distance = input::intersectTriangle(ray, a, b, c);
        if (!distance) {
            continue;
        }
        const auto projected = input::projectToPixel(
            view.clipFromWorld, ray.origin + *distance * ray.direction, view.viewportPx);
        if (!projected || projected->z < -1.0f || projected->z > 1.0f) {
            continue;
        }
        if (!best || projected->z < best->depth) {
            best = Candidate{mesh.key(), kNoSlot, 0.0f, projected->z};
        }
    }
}

}  // namespace

std::optional<VertexId> pickVertexOf(const Mesh& mesh, const PickView& view, glm::vec2 cursorPx,
                                     float radiusPx) {
    std::optional<Candidate> vertex;
    pickVertices(mesh, view, cursorPx, radiusPx, vertex);
    if (!vertex) {
        return std::nullopt;
    }
    return VertexId{mesh.graph().vertexIds()[vertex->slot]};
}

std::optional<WorldPick> pickWorld(const World& world, const PickView& view, glm::vec2 cursorPx,
                                   float vertexRadiusPx) {
    const auto ray = input::rayThroughPixel(view.clipFromWorld, cursorPx, view.viewportPx);
    if (!ray) {
        return std::nullopt;
    }
    std::optional<Candidate> vertex;
    std::optional<Candidate> face;
    for (const auto& [key, mesh] : world.meshes()) {
        const MeshProperties& properties = mesh->properties();
        if (!properties.visible || properties.opacity <= 0.0f) {
            continue;
        }
        const bool showsFaces = (properties.renderMode & kRenderFaces) && mesh->graph().faceCount();
        if ((properties.renderMode & kRenderVertices) || !showsFaces) {
            pickVertices(*mesh, view, cursorPx, vertexRadiusPx, vertex);
        }
        if (showsFaces) {
            pickFaces(*mesh, view, *ray, face);
        }
    }
    if (vertex && (!face || vertex->depth <= face->depth + kVertexOnFaceTolerance)) {
        const Mesh* mesh = world.mesh(vertex->mesh);
        return WorldPick{vertex->mesh, VertexId{mesh->graph().vertexIds()[vertex->slot]}};
    }
    if (face) {
        return WorldPick{face->mesh, std::nullopt};
    }
    return std::nullopt;
}

std::optional<WorldPick> WorldPicker::pick(const World& world, const PickView& view,
                                           glm::vec2 cursorPx) {
    const Question question{&world, world.revision(), view, cursorPx};
    if (_question != question) {
        _answer = pickWorld(world, view, cursorPx);
        _question = question;
        ++_passes;
    }
    return _answer;
}

}  // namespace nb::viewer::tools
