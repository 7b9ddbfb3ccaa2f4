#include "render/renderer.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace nb::viewer::render {
namespace {

constexpr ShaderProgramSpec kPrograms[] = {
    {"background", "background.vert", "", "background.frag"},
    {"faces", "faces.vert", "", "faces.frag"},
    {"faces_xyz", "faces.vert", "", "faces.frag", "#define NB_XYZ_TEXELS 1\n"},
    {"lines", "lines.vert", "lines.geom", "lines.frag"},
    {"points", "points.vert", "points.geom", "points.frag"},
    {"labels", "labels.vert", "", "labels.frag"},
    {"bare", "bare.vert", "", "bare.frag"},
};

// Frames that upload more than this are followed by releaseFreedMemory(); trimming the
// heap then costs little next to the upload.
constexpr std::uint64_t kLargeUploadBytes = 16u << 20;

// Points are pulled towards the eye by this much NDC depth so a vertex disc wins against
// the edges that end in it.
constexpr float kPointDepthBias = 2e-4f;

void setMatrices(ShaderProgram& program, const glm::mat4& viewFromLocal,
                 const glm::mat4& clipFromView) {
    glUniformMatrix4fv(program.uniform("uViewFromLocal"), 1, GL_FALSE,
                       glm::value_ptr(viewFromLocal));
    glUniformMatrix4fv(program.uniform("uClipFromView"), 1, GL_FALSE, glm::value_ptr(clipFromView));
}

// Where the eye is in view space, homogeneous: the origin for a perspective projection,
// the direction +z (a point at infinity) for an orthographic one. Faces turn their normal
// towards it, so both sides of a face are lit alike.
glm::vec4 eyeInView(const FrameParams& params) {
    const bool orthographic = params.clipFromView[2][3] == 0.0f;
    return orthographic ? glm::vec4(0.0f, 0.0f, 1.0f, 0.0f) : glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
}

// The face side GL may skip for `mesh` this frame (see FaceCulling), or GL_NONE. Skipping is
// only safe while every corner of the mesh's box lies beyond the near plane: then every
// eye ray meets the surface from outside first, wherever the eye is. GL's projections map
// local to clip space with a negative determinant; a positive one means a mirroring
// transform, which turns the window-space winding around.
GLenum culledFace(const RenderMesh& mesh, const glm::mat4& clipFromLocal) {
    const RenderMeshStyle& style = mesh.style;
    if (style.culling == FaceCulling::None || style.transparency > 0.0f) {
        return GL_NONE;
    }
    const glm::vec3 lo = mesh.positionBoundsMin();
    const glm::vec3 hi = mesh.positionBoundsMax();
    if (!(lo.x <= hi.x)) {
        return GL_NONE;
    }
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec4 p =
            clipFromLocal * glm::vec4(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y,
                                      corner & 4 ? hi.z : lo.z, 1.0f);
        if (!(p.z > -p.w)) {  // on or before the near plane, or behind the eye
            return GL_NONE;
        }
    }
    const bool mirrored = glm::determinant(clipFromLocal) > 0.0f;
    const bool outsideRunsCcw = (style.culling == FaceCulling::BackOfCcw) != mirrored;
    return outsideRunsCcw ? GL_BACK : GL_FRONT;
}

// Three-component (RGB32F, RGB32UI) buffer textures: core since GL 4.0, an extension before.
bool hasRgb32TextureBuffers() {
    GLint major = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    if (major >= 4) {
        return true;
    }
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
        if (name && std::string_view(name) == "GL_ARB_texture_buffer_object_rgb32") {
            return true;
        }
    }
    return false;
}

}  // namespace

std::span<const ShaderProgramSpec> Renderer::programSpecs() {
    return kPrograms;
}

bool Renderer::initialize(std::string& error, bool allowXyzTexels) {
    releaseGl();
    _xyzTexels = allowXyzTexels && hasRgb32TextureBuffers();
    ShaderProgram* targets[] = {&_background, &_faces, &_lines, &_points, &_labels};
    const std::string_view names[] = {"background", _xyzTexels ? "faces_xyz" : "faces", "lines",
                                      "points", "labels"};
    for (std::size_t i = 0; i < std::size(targets); ++i) {
        const auto spec =
            std::find_if(std::begin(kPrograms), std::end(kPrograms),
                         [&](const ShaderProgramSpec& s) { return s.name == names[i]; });
        if (!targets[i]->build(*spec, error)) {
            releaseGl();
            return false;
        }
    }
    glGenVertexArrays(1, &_emptyVertexArray);
    _maxTextureBufferTexels = std::size_t(std::max(0, queryLimits().maxTextureBufferTexels));
    _initialized = true;
    return true;
}

void Renderer::releaseGl() {
    _background.release();
    _faces.release();
    _lines.release();
    _points.release();
    _labels.release();
    if (_emptyVertexArray != 0) {
        glDeleteVertexArrays(1, &_emptyVertexArray);
        _emptyVertexArray = 0;
    }
    _initialized = false;
}

void Renderer::releaseFreedMemory() {
    if (!_freedMemoryPending) {
        return;
    }
    _freedMemoryPending = false;
#ifdef __GLIBC__
    malloc_trim(0);
#endif
}

GlLimits Renderer::queryLimits() {
    GlLimits limits;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.maxRenderbufferSize);
    GLint dims[2] = {0, 0};
    glGetIntegerv(GL_MAX_VIEWPORT_DIMS, dims);
    limits.maxViewportWidth = dims[0];
    limits.maxViewportHeight = dims[1];
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &limits.maxTextureBufferTexels);
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    limits.renderer = text(GL_RENDERER);
    limits.version = text(GL_VERSION);
    return limits;
}

void Renderer::render(RenderScene& scene, const FrameParams& params) {
    glViewport(0, 0, params.viewportPx.x, params.viewportPx.y);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_CULL_FACE);
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glClearColor(params.background.bottom.r, params.background.bottom.g, params.background.bottom.b,
                 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    if (!_initialized) {
        return;
    }
    releaseFreedMemory();  // of the previous frame, which is finished by now
    _freedMemoryPending = scene.prepareGpu(_xyzTexels) >= kLargeUploadBytes;

    const glm::vec2 imageSize =
        params.imageSizePx.x > 0 ? glm::vec2(params.imageSizePx) : glm::vec2(params.viewportPx);
    glDisable(GL_DEPTH_TEST);
    _background.use();
    glUniform3fv(_background.uniform("uBottomColor"), 1, glm::value_ptr(params.background.bottom));
    glUniform3fv(_background.uniform("uTopColor"), 1, glm::value_ptr(params.background.top));
    glUniform2f(_background.uniform("uTileOriginPx"), static_cast<float>(params.tileOriginPx.x),
                static_cast<float>(params.tileOriginPx.y));
    glUniform2fv(_background.uniform("uImageSizePx"), 1, glm::value_ptr(imageSize));
    glBindVertexArray(_emptyVertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);

    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    for (bool transparentPass : {false, true}) {
        if (transparentPass) {
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                GL_ONE_MINUS_SRC_ALPHA);
            glDepthMask(GL_FALSE);  // see-through surfaces must not hide what is behind
        }
        scene.forEachMesh(
            [&](RenderMeshId, RenderMesh& mesh) { drawMesh(mesh, params, transparentPass); });
    }
    drawLabels(scene, params);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    for (GLenum unit : {GL_TEXTURE2, GL_TEXTURE1, GL_TEXTURE0}) {
        glActiveTexture(unit);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    glUseProgram(0);
}

// Labels come last, blended over everything and depth-tested without writing depth (the
// transparent pass left blending on and depth writes off).
void Renderer::drawLabels(const RenderScene& scene, const FrameParams& params) {
    if (scene.labelCount() == 0) {
        return;
    }
    _labels.use();
    glUniformMatrix4fv(_labels.uniform("uClipFromView"), 1, GL_FALSE,
                       glm::value_ptr(params.clipFromView));
    glUniform1i(_labels.uniform("uImage"), 0);
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(_emptyVertexArray);
    scene.forEachLabel([&](const RenderLabel& label, GLuint texture) {
        const glm::vec4 anchor = params.viewFromWorld * glm::vec4(label.anchor, 1.0f);
        const float aspect = float(label.image.width) / float(label.image.height);
        glUniform3f(_labels.uniform("uAnchorInView"), anchor.x, anchor.y, anchor.z);
        glUniform2f(_labels.uniform("uSizeInView"), label.height * aspect, label.height);
        glUniform4fv(_labels.uniform("uColor"), 1, glm::value_ptr(label.color));
        glBindTexture(GL_TEXTURE_2D, texture);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    });
    glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::drawMesh(RenderMesh& mesh, const FrameParams& params, bool transparentPass) {
    const RenderMeshStyle& style = mesh.style;
    const bool transparent = style.transparency > 0.0f;
    if (!style.visible || transparent != transparentPass || style.transparency >= 1.0f) {
        return;
    }
    const float opacity = 1.0f - style.transparency;
    const glm::mat4 viewFromLocal = params.viewFromWorld * style.worldFromLocal;
    const glm::vec2 viewport(params.viewportPx);
    glActiveTexture(GL_TEXTURE0);

    // Beyond the buffer textures' reach (tens of millions of triangles on common GL
    // implementations) the faces would read garbage: they are left out instead.
    const std::size_t valuesPerTexel = _xyzTexels ? 3 : 1;
    const bool facesFit =
        3 * std::size_t(mesh.triangleCount()) <= valuesPerTexel * _maxTextureBufferTexels &&
        3 * std::size_t(mesh.vertexCount()) <= valuesPerTexel * _maxTextureBufferTexels;
    if (style.showFaces && mesh.triangleCount() > 0 && facesFit) {
        _faces.use();
        setMatrices(_faces, viewFromLocal, params.clipFromView);
        glUniform1i(_faces.uniform("uTriangleColors"), 0);
        glUniform3fv(_faces.uniform("uLightDirections"), 3,
                     glm::value_ptr(params.lighting.directionsInView[0]));
        glUniform3fv(_faces.uniform("uLightColors"), 3, glm::value_ptr(params.lighting.colors[0]));
        glUniform3fv(_faces.uniform("uAmbient"), 1, glm::value_ptr(params.lighting.ambient));
        glUniform1f(_faces.uniform("uOpacity"), opacity);
        glUniform4fv(_faces.uniform("uTint"), 1, glm::value_ptr(style.tint));
        glUniform1i(_faces.uniform("uLit"), style.shading == FaceShading::Lit ? 1 : 0);
        glUniform4fv(_faces.uniform("uEyeInView"), 1, glm::value_ptr(eyeInView(params)));
        glUniform1i(_faces.uniform("uTriangleCorners"), 1);
        glUniform1i(_faces.uniform("uPositions"), 2);
        glBindTexture(GL_TEXTURE_BUFFER, mesh.triangleColorTexture());
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_BUFFER, mesh.triangleCornerTexture());
        glActiveTexture(GL_TEXTURE2);
        glBindTexture(GL_TEXTURE_BUFFER, mesh.positionTexture());
        glActiveTexture(GL_TEXTURE0);
        // No vertex attributes: vertex k is corner k % 3 of triangle k / 3 (faces.vert).
        glBindVertexArray(_emptyVertexArray);
        // Faces go slightly back in depth so edges drawn on them do not stitch.
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 1.0f);
        const GLenum culled = culledFace(mesh, params.clipFromView * viewFromLocal);
        if (culled != GL_NONE) {
            glEnable(GL_CULL_FACE);
            glCullFace(culled);
        }
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.triangleCount() * 3));
        glDisable(GL_CULL_FACE);
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (style.showEdges && mesh.edgeCount() > 0) {
        _lines.use();
        setMatrices(_lines, viewFromLocal, params.clipFromView);
        glUniform1i(_lines.uniform("uEdgeColors"), 0);
        glUniform2fv(_lines.uniform("uViewportPx"), 1, glm::value_ptr(viewport));
        glUniform1f(_lines.uniform("uWidthPx"), style.edgeWidthPx * params.pixelScale);
        glUniform1f(_lines.uniform("uDepthBias"), 0.0f);
        glUniform1f(_lines.uniform("uOpacity"), opacity);
        glUniform4fv(_lines.uniform("uTint"), 1, glm::value_ptr(style.tint));
        glBindTexture(GL_TEXTURE_BUFFER, mesh.edgeColorTexture());
        glBindVertexArray(mesh.edgeVertexArray());
        glDrawElements(GL_LINES, static_cast<GLsizei>(mesh.edgeCount() * 2), GL_UNSIGNED_INT,
                       nullptr);
    }
    if (style.showVertices && mesh.vertexCount() > 0 && mesh.hasVertexAttributes()) {
        _points.use();
        setMatrices(_points, viewFromLocal, params.clipFromView);
        glUniform2fv(_points.uniform("uViewportPx"), 1, glm::value_ptr(viewport));
        glUniform1f(_points.uniform("uSizeScale"), style.vertexSizeScale * params.pixelScale);
        glUniform1f(_points.uniform("uDepthBias"), kPointDepthBias);
        glUniform1f(_points.uniform("uOpacity"), opacity);
        glUniform4fv(_points.uniform("uTint"), 1, glm::value_ptr(style.tint));
        glBindVertexArray(mesh.pointVertexArray());
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertexCount()));
    }
}

}  // namespace nb::viewer::render
