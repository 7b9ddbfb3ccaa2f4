#include "frame_benchmark.h"

#include <optional>
#include <string>
#include <vector>

#include "torus_mesh.h"
#include "torus_world.h"
#include "viewer/input/camera.h"
#include "viewer/render/egl_headless_context.h"
#include "viewer/render/frame_timing.h"
#include "viewer/render/renderer.h"
#include "viewer/scene/scene_sync.h"
#include "viewer/world/world.h"

namespace nb::bench {

void runFrameBenchmark(const BenchConfig& config, Report& report) {
    namespace v = nb::viewer;
    const char* name = "frame_time.faces_only_ratio";
    const char* description = "faces-only frame time / bare one-draw-call GL program";
    auto fail = [&](const std::string& why) {
        report.notMeasured(name, description, "x", GoalKind::AtMost, 1.25, why);
    };
    std::string error;
    std::unique_ptr<v::render::EglHeadlessContext> context =
        v::render::EglHeadlessContext::create(error);
    if (!context)
        return fail("no EGL headless context: " + error);
    const glm::ivec2 viewport{1280, 960};
    const TorusGrid grid = TorusGrid::withTriangles(config.meshTriangles);
    const std::vector<double> positions = grid.positions();
    const std::vector<std::uint32_t> triangles = grid.triangles();

    v::World world;
    v::MeshPropertiesUpdate facesOnly;
    facesOnly.renderMode = v::kRenderFaces;
    if (const std::string e = addTriangleMesh(world, positions, triangles, facesOnly); !e.empty())
        return fail(e);

    v::render::Renderer renderer;
    if (!renderer.initialize(error))
        return fail("renderer: " + error);
    v::render::RenderScene scene;
    v::scene::SceneSync sync(scene);
    sync.update(world);
    v::input::Camera camera;
    camera.frame(v::scene::SceneSync::worldBounds(world), float(viewport.x) / float(viewport.y));
    v::render::FrameParams params;
    params.viewFromWorld = camera.viewFromWorld();
    params.clipFromView = camera.clipFromView(float(viewport.x) / float(viewport.y));
    params.viewportPx = viewport;

    // Alternate the two a few times so a burst of load on the machine hits both alike.
    const int rounds = 3;
    double rendererSecs = 0, bareSecs = 0;
    std::vector<glm::vec3> bareVertices;
    bareVertices.reserve(positions.size() / 3);
    for (std::size_t k = 0; k < positions.size(); k += 3)
        bareVertices.emplace_back(positions[k], positions[k + 1], positions[k + 2]);
    std::vector<glm::uvec3> bareTriangles;
    bareTriangles.reserve(triangles.size() / 3);
    for (std::size_t k = 0; k < triangles.size(); k += 3)
        bareTriangles.emplace_back(triangles[k], triangles[k + 1], triangles[k + 2]);
    v::render::BareTriangleBaseline bare;
    if (!bare.initialize(bareVertices, bareTriangles, error))
        return fail("bare baseline: " + error);
    // The torus is closed and seen from outside, so the renderer culls its back faces
    // (RenderMeshStyle::culling, set by the scene sync). The same frame with culling off,
    // as for an open surface or an eye inside the mesh, is reported beside it.
    v::render::FaceCulling culling = v::render::FaceCulling::None;
    scene.forEachMesh(
        [&](v::render::RenderMeshId, v::render::RenderMesh& m) { culling = m.style.culling; });
    auto setCulling = [&](v::render::FaceCulling c) {
        scene.forEachMesh(
            [&](v::render::RenderMeshId, v::render::RenderMesh& m) { m.style.culling = c; });
    };
    std::vector<double> rendererFrames, bareFrames, unculledFrames;
    std::string notMeasured;  // why a frame could not be timed
    for (int r = 0; r < rounds; ++r) {
        setCulling(culling);
        const std::optional<v::render::FrameTiming> t =
            v::render::measureFrameTimeSecs(renderer, scene, params, config.frames, error);
        if (!t) {
            notMeasured = "renderer frame: " + error;
            break;
        }
        const std::optional<v::render::FrameTiming> b = bare.measureFrameTimeSecs(
            params.clipFromView * params.viewFromWorld, viewport, config.frames, error);
        if (!b) {
            notMeasured = "bare baseline frame: " + error;
            break;
        }
        setCulling(v::render::FaceCulling::None);
        const std::optional<v::render::FrameTiming> u =
            v::render::measureFrameTimeSecs(renderer, scene, params, config.frames, error);
        if (!u) {
            notMeasured = "unculled renderer frame: " + error;
            break;
        }
        rendererFrames.push_back(t->minSecs);
        bareFrames.push_back(b->minSecs);
        unculledFrames.push_back(u->minSecs);
        rendererSecs += t->meanSecs;
        bareSecs += b->meanSecs;
    }
    const v::render::GlLimits limits = v::render::Renderer::queryLimits();
    bare.releaseGl();
    scene.releaseGl();
    renderer.releaseGl();
    if (!notMeasured.empty())
        return fail(notMeasured);

    const double rendererBest = *std::min_element(rendererFrames.begin(), rendererFrames.end());
    const double bareBest = *std::min_element(bareFrames.begin(), bareFrames.end());
    const double unculledBest = *std::min_element(unculledFrames.begin(), unculledFrames.end());
    // A frame drawn and finished takes time; zero would be a clock or driver fault, and a
    // ratio of it meaningless.
    if (rendererBest <= 0.0 || bareBest <= 0.0 || unculledBest <= 0.0)
        return fail("a frame time was not positive (renderer " + std::to_string(rendererBest) +
                    " s, bare " + std::to_string(bareBest) + " s, unculled " +
                    std::to_string(unculledBest) + " s)");
    const std::string shape = std::to_string(grid.triangleCount()) + " triangles, " +
                              std::to_string(viewport.x) + "x" + std::to_string(viewport.y);
    Figure t;
    t.name = "frame_time.faces_only";
    t.description = "faces-only frame of the renderer (" + shape + ")";
    t.value = rendererBest;
    t.unit = "s";
    t.baselineName = "BareTriangleBaseline: same triangles, one glDrawElements, same context";
    t.baseline = bareBest;
    t.baselineUnit = "s";
    t.note =
        "best of " + std::to_string(rounds) + " x " + std::to_string(config.frames) +
        " frames (means " + std::to_string(rendererSecs / rounds) + " s vs " +
        std::to_string(bareSecs / rounds) + " s); back faces culled: " +
        (culling == v::render::FaceCulling::None ? "no" : "yes (closed mesh seen from outside)") +
        "; corners and positions read " +
        (renderer.usesXyzTexels() ? "three values per texel" : "one value per texel") +
        "; GL: " + limits.renderer;
    report.add(t);
    Figure r;
    r.name = name;
    r.description = description;
    r.value = rendererBest / bareBest;
    r.unit = "x";
    r.baselineName = t.baselineName;
    r.baseline = bareBest;
    r.baselineUnit = "s";
    r.goalKind = GoalKind::AtMost;
    r.goal = 1.25;
    report.add(r);
    Figure u;
    u.name = "frame_time.faces_only_unculled_ratio";
    u.description = "the same frame with back-face culling off (open mesh, eye inside) / bare";
    u.value = unculledBest / bareBest;
    u.unit = "x";
    u.baselineName = t.baselineName;
    u.baseline = bareBest;
    u.baselineUnit = "s";
    report.add(u);
}

}  // namespace nb::bench
