#include "viewer/render/frame_timing.h"

#include <epoxy/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <functional>

namespace nb::viewer::render {
namespace {

FrameTiming timeFrames(int frames, const std::function<void()>& drawFrame) {
    drawFrame();  // warm-up: uploads, shader variants, first-touch of buffers
    glFinish();
    FrameTiming timing;
    timing.frames = std::max(frames, 1);
    double total = 0.0;
    timing.minSecs = 1e300;
    for (int i = 0; i < timing.frames; ++i) {
        const auto start = std::chrono::steady_clock::now();
        drawFrame();
        glFinish();
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        total += secs;
        timing.minSecs = std::min(timing.minSecs, secs);
    }
    timing.meanSecs = total / timing.frames;
    return timing;
}

}  // namespace

std::optional<FrameTiming> measureFrameTimeSecs(Renderer& renderer, RenderScene& scene,
                                                const FrameParams& params, int frames,
                                                std::string& error) {
    OffscreenFramebuffer framebuffer;
    if (!framebuffer.create(params.viewportPx, 0, error)) {
        return std::nullopt;
    }
    framebuffer.bind();
    FrameTiming timing = timeFrames(frames, [&] { renderer.render(scene, params); });
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return timing;
}

BareTriangleBaseline::~BareTriangleBaseline() = default;

bool BareTriangleBaseline::initialize(std::span<const glm::vec3> positions,
                                      std::span<const glm::uvec3> triangles, std::string& error) {
    releaseGl();
    const auto spec = std::find_if(Renderer::programSpecs().begin(), Renderer::programSpecs().end(),
                                   [](const ShaderProgramSpec& s) { return s.name == "bare"; });
    if (spec == Renderer::programSpecs().end() || !_program.build(*spec, error)) {
        return false;
    }
    glGenVertexArrays(1, &_vertexArray);
    glGenBuffers(2, _buffers);
    glBindVertexArray(_vertexArray);
    glBindBuffer(GL_ARRAY_BUFFER, _buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size_bytes()), positions.data(),
                 GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, _buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size_bytes()),
                 triangles.data(), GL_STATIC_DRAW);
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    _indexCount = static_cast<GLsizei>(triangles.size() * 3);
    return true;
}

std::optional<FrameTiming> BareTriangleBaseline::measureFrameTimeSecs(
    const glm::mat4& clipFromLocal, glm::ivec2 viewportPx, int frames, std::string& error) {
    if (!_program.isValid()) {
        error = "the baseline is not initialized";
        return std::nullopt;
    }
    OffscreenFramebuffer framebuffer;
    if (!framebuffer.create(viewportPx, 0, error)) {
        return std::nullopt;
    }
    framebuffer.bind();
    FrameTiming timing = timeFrames(frames, [&] {
        glViewport(0, 0, viewportPx.x, viewportPx.y);
        glEnable(GL_DEPTH_TEST);
        glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        _program.use();
        glUniformMatrix4fv(_program.uniform("uClipFromLocal"), 1, GL_FALSE,
                           glm::value_ptr(clipFromLocal));
        glBindVertexArray(_vertexArray);
        glDrawElements(GL_TRIANGLES, _indexCount, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    });
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return timing;
}

void BareTriangleBaseline::uploadPositions(std::span<const glm::vec3> positions) {
    glBindBuffer(GL_ARRAY_BUFFER, _buffers[0]);
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(positions.size_bytes()),
                    positions.data());
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glFinish();
}

void BareTriangleBaseline::releaseGl() {
    _program.release();
    if (_vertexArray != 0) {
        glDeleteVertexArrays(1, &_vertexArray);
        _vertexArray = 0;
    }
    if (_buffers[0] != 0) {
        glDeleteBuffers(2, _buffers);
        _buffers[0] = _buffers[1] = 0;
    }
    _indexCount = 0;
}

}  // namespace nb::viewer::render
