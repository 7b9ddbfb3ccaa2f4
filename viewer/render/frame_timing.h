#pragma once

#include "viewer/render/offscreen_renderer.h"
#include "viewer/render/renderer.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace nb::viewer::render {

/// Wall-clock cost of drawing frames, each finished with glFinish so the (software) GPU
/// work is inside the measurement.
struct FrameTiming {
    int frames = 0;
    double meanSecs = 0.0;
    double minSecs = 0.0;
};

/// Renders `frames` frames of the scene into an offscreen framebuffer of
/// params.viewportPx (after one untimed warm-up frame that uploads pending data) and
/// reports the time per frame. For a faces-only measurement, the caller sets each mesh's
/// style to faces only. Expects the renderer's context to be current and frames >= 1.
/// Returns nothing, with the reason in `error`, when no frame could be drawn (the
/// framebuffer could not be created): a time of zero would read as a measurement.
std::optional<FrameTiming> measureFrameTimeSecs(Renderer& renderer, RenderScene& scene,
                                                const FrameParams& params, int frames,
                                                std::string& error);

/// The baseline for measureFrameTimeSecs: the same triangles drawn by the smallest GL
/// program that can draw them (position-only vertex shader, constant color, one
/// glDrawElements, no lighting, colors, edges or vertices), in the same context, so the
/// ratio between the two is the renderer's overhead.
class BareTriangleBaseline {
public:
    BareTriangleBaseline() = default;
    ~BareTriangleBaseline();
    BareTriangleBaseline(const BareTriangleBaseline&) = delete;
    BareTriangleBaseline& operator=(const BareTriangleBaseline&) = delete;

    /// Builds the program and uploads the mesh. Expects a current context; every index
    /// must be below positions.size(). Returns false with a reason on failure.
    bool initialize(std::span<const glm::vec3> positions, std::span<const glm::uvec3> triangles,
                    std::string& error);

    /// Draws `frames` frames into an offscreen framebuffer of viewportPx with
    /// clipFromLocal (after one warm-up frame). Returns nothing, with the reason in
    /// `error`, before initialize() succeeded or when the framebuffer cannot be created.
    std::optional<FrameTiming> measureFrameTimeSecs(const glm::mat4& clipFromLocal,
                                                    glm::ivec2 viewportPx, int frames,
                                                    std::string& error);

    /// Replaces the positions (one glBufferSubData) and waits until GL holds them
    /// (glFinish), so that the caller can time a bare upload. Expects initialize() to
    /// have succeeded with as many positions.
    void uploadPositions(std::span<const glm::vec3> positions);

    void releaseGl();

private:
    ShaderProgram _program;
    GlName _vertexArray = 0;
    GlName _buffers[2] = {0, 0};
    std::int32_t _indexCount = 0;  // a GLsizei
};

}  // namespace nb::viewer::render
