#include "viewer/render/renderer.h"

#include "viewer/render/readable_detail.h"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstdio>
#include <deque>
#include <utility>

#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace nb::viewer::render {
namespace {

// The style's vertices and edges, less those too dense to read on screen when the style
// asks for readable ones only.
ReadableElements drawnDetail(const RenderMesh& mesh, const FrameParams& params) {
    const RenderMeshStyle& style = mesh.style;
    if (!style.readableOnly)
        return {style.showEdges, style.showVertices, 1.0f};
    ReadableElements readable = readableElementsInView(
        style.showFaces && mesh.triangleCount() > 0, mesh.edgeCount() > 0, style.typicalEdgeLength,
        mesh.vertexCount(), mesh.positionBoundsMin(), mesh.positionBoundsMax(), style.vertexSizePx,
        params.viewFromWorld * style.worldFromLocal, params.clipFromView,
        float(params.viewportPx.y));
    readable.edges = readable.edges && style.showEdges;
    readable.vertices = readable.vertices && style.showVertices;
    return readable;
}

// The faces program comes in variants, one bit each: triangles in sorted order, a
// per-pixel highlight, depth-peeled (never with sorted), smooth normals; and, chosen once
// per context, a triangle's corners and a vertex's position in one texel or three (xyz).
// The bits index Renderer::_faces.
constexpr std::size_t kSortedVariant = 1;
constexpr std::size_t kSpecularVariant = 2;
constexpr std::size_t kPeeledVariant = 4;
constexpr std::size_t kSmoothVariant = 8;
constexpr std::size_t kFacesVariants = 16;

bool isFacesVariant(std::size_t variant) {
    return (variant & kSortedVariant) == 0 || (variant & kPeeledVariant) == 0;
}

// Per variant bit: the program name's suffix and the define the shaders see.
struct VariantBit {
    std::size_t bit;
    const char* suffix;
    const char* define;
};
constexpr VariantBit kVariantBits[] = {
    {kSortedVariant, "_sorted", "NB_SORTED_TRIANGLES"},
    {kPeeledVariant, "_peeled", "NB_DEPTH_PEEL"},
    {kSpecularVariant, "_specular", "NB_SPECULAR"},
    {kSmoothVariant, "_smooth", "NB_SMOOTH_NORMALS"},
};

std::string facesProgramName(std::size_t variant, bool xyzTexels) {
    std::string name = xyzTexels ? "faces_xyz" : "faces";
    for (const VariantBit& v : kVariantBits) {
        if (variant & v.bit) {
            name += v.suffix;
        }
    }
    return name;
}

std::string facesDefines(std::size_t variant, bool xyzTexels) {
    std::string defines = xyzTexels ? "#define NB_XYZ_TEXELS 1\n" : "";
    for (const VariantBit& v : kVariantBits) {
        if (variant & v.bit) {
            defines += std::string("#define ") + v.define + " 1\n";
        }
    }
    return defines;
}

// Every program the renderer may build. The specs view strings kept here.
struct ProgramTable {
    std::vector<ShaderProgramSpec> specs;
    std::deque<std::string> texts;  // a deque: growing it moves no string
};

const ProgramTable& programTable() {
    static const ProgramTable table = [] {
        ProgramTable t;
        auto keep = [&](std::string text) -> std::string_view {
            return t.texts.emplace_back(std::move(text));
        };
        t.specs.push_back({"background", "background.vert", "", "background.frag"});
        for (bool xyz : {false, true}) {
            for (std::size_t variant = 0; variant < kFacesVariants; ++variant) {
                if (isFacesVariant(variant)) {
                    t.specs.push_back({keep(facesProgramName(variant, xyz)), "faces.vert", "",
                                       "faces.frag", keep(facesDefines(variant, xyz))});
                }
            }
        }
        t.specs.push_back({"peel_composite", "background.vert", "", "peel_composite.frag"});
        t.specs.push_back({"lines", "lines.vert", "lines.geom", "lines.frag"});
        t.specs.push_back({"points", "points.vert", "points.geom", "points.frag"});
        t.specs.push_back(
            {"impostor_spheres", "impostors.vert", "impostors.geom", "impostors.frag"});
        t.specs.push_back({"impostor_cylinders", "impostors.vert", "impostors.geom",
                           "impostors.frag", "#define NB_CYLINDER 1\n"});
        t.specs.push_back({"labels", "labels.vert", "", "labels.frag"});
        t.specs.push_back({"bare", "bare.vert", "", "bare.frag"});
        t.specs.push_back({"grid", "grid.vert", "", "grid.frag"});
        t.specs.push_back({"gizmo", "gizmo.vert", "", "gizmo.frag"});
        return t;
    }();
    return table;
}

const ShaderProgramSpec* findProgram(std::string_view name) {
    const auto& specs = programTable().specs;
    const auto spec = std::find_if(specs.begin(), specs.end(),
                                   [&](const ShaderProgramSpec& s) { return s.name == name; });
    return spec == specs.end() ? nullptr : &*spec;
}

// The faces program variant for a mesh's style, peeled or not.
std::size_t facesVariant(const RenderMeshStyle& style, bool peeling) {
    const TransparencyOrder order =
        style.transparency > 0.0f ? style.transparencyOrder : TransparencyOrder::SlotOrder;
    // Depth peeling that could not peel this frame draws sorted triangles instead.
    const bool sorted = !peeling && (order == TransparencyOrder::SortedTriangles ||
                                     order == TransparencyOrder::DepthPeeling);
    const bool specular =
        style.shading == FaceShading::BlinnPhong || style.shading == FaceShading::CookTorrance;
    return (sorted ? kSortedVariant : 0) | (peeling ? kPeeledVariant : 0) |
           (specular ? kSpecularVariant : 0) | (style.smoothNormals ? kSmoothVariant : 0);
}

int shadingUniform(FaceShading shading) {
    switch (shading) {
        case FaceShading::Unlit:
            return 0;
        case FaceShading::Lit:
            return 1;
        case FaceShading::BlinnPhong:
            return 2;
        case FaceShading::CookTorrance:
            return 3;
    }
    return 1;
}

// Frames that upload more than this are followed by releaseFreedMemory(); trimming the
// heap then costs little next to the upload.
constexpr std::uint64_t kLargeUploadBytes = 16u << 20;

// Points are pulled towards the eye by this much NDC depth so a vertex disc wins against
// the edges that end in it.
constexpr float kPointDepthBias = 2e-4f;
// Hidden lines are pulled towards the eye by this much, so an edge that is drawn in front
// does not also pass the "behind" test against its own depth.
constexpr float kHiddenLineDepthBias = 1e-4f;
// Dashes and gaps of hidden lines, and the width of hidden lines of impostor edges (whose
// own widths are world units), in pixels.
constexpr float kHiddenLineDashPx = 4.0f;
constexpr float kHiddenImpostorLineWidthPx = 1.5f;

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

// The uniforms every lit program shares: the lights, where the eye is, the mesh's
// opacity and tint.
void setLighting(ShaderProgram& program, const FrameParams& params, const RenderMeshStyle& style) {
    glUniform3fv(program.uniform("uLightDirections"), 3,
                 glm::value_ptr(params.lighting.directionsInView[0]));
    glUniform3fv(program.uniform("uLightColors"), 3, glm::value_ptr(params.lighting.colors[0]));
    glUniform3fv(program.uniform("uAmbient"), 1, glm::value_ptr(params.lighting.ambient));
    glUniform4fv(program.uniform("uEyeInView"), 1, glm::value_ptr(eyeInView(params)));
    glUniform1f(program.uniform("uOpacity"), 1.0f - style.transparency);
    glUniform4fv(program.uniform("uTint"), 1, glm::value_ptr(style.tint));
}

// The GL face (GL_FRONT: counter-clockwise in the window) that shows a mesh's outside.
// GL's projections map local to clip space with a negative determinant; a positive one
// means a mirroring transform, which turns the window-space winding around. A mesh without
// a known outside follows the protocol's convention: counter-clockwise seen from outside.
GLenum outsideFace(const RenderMeshStyle& style, const glm::mat4& clipFromLocal) {
    const bool mirrored = glm::determinant(clipFromLocal) > 0.0f;
    const bool outsideRunsCcw = (style.culling != FaceCulling::BackOfCw) != mirrored;
    return outsideRunsCcw ? GL_FRONT : GL_BACK;
}

GLenum otherFace(GLenum face) {
    return face == GL_FRONT ? GL_BACK : GL_FRONT;
}

// The face side GL may skip for opaque `mesh` this frame (see FaceCulling), or GL_NONE.
// Skipping is only safe while every corner of the mesh's box lies beyond the near plane:
// then every eye ray meets the surface from outside first, wherever the eye is.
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
    return otherFace(outsideFace(style, clipFromLocal));
}

// View-space z of the centre of the mesh's box; more negative is farther from the eye.
float centreDepthInView(const RenderMesh& mesh, const glm::mat4& viewFromWorld) {
    const glm::vec3 lo = mesh.positionBoundsMin();
    const glm::vec3 hi = mesh.positionBoundsMax();
    if (!(lo.x <= hi.x)) {
        return 0.0f;  // no positions: draws nothing anyway
    }
    const glm::vec4 centre(0.5f * (lo + hi), 1.0f);
    return (viewFromWorld * mesh.style.worldFromLocal * centre).z;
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
    return programTable().specs;
}

bool Renderer::initialize(std::string& error, bool allowXyzTexels) {
    releaseGl();
    _xyzTexels = allowXyzTexels && hasRgb32TextureBuffers();
    auto build = [&](ShaderProgram& program, std::string_view name) {
        const ShaderProgramSpec* spec = findProgram(name);
        return spec != nullptr && program.build(*spec, error);
    };
    bool built = build(_background, "background") && build(_lines, "lines") &&
                 build(_points, "points") && build(_labels, "labels") &&
                 build(_peelComposite, "peel_composite") &&
                 build(_impostorSpheres, "impostor_spheres") &&
                 build(_impostorCylinders, "impostor_cylinders") && build(_grid, "grid");
    // The other variants are built when first drawn: most scenes need none of them.
    built = built && build(_faces[0], facesProgramName(0, _xyzTexels));
    _failedFacesVariants = 0;
    if (!built) {
        releaseGl();
        return false;
    }
    glGenVertexArrays(1, &_emptyVertexArray);
    _maxTextureBufferTexels = std::size_t(std::max(0, queryLimits().maxTextureBufferTexels));
    _initialized = true;
    return true;
}

void Renderer::releaseGl() {
    _background.release();
    _peelComposite.release();
    _peelTargets.releaseGl();
    _depthCopy.releaseGl();
    for (ShaderProgram& program : _faces) {
        program.release();
    }
    _lines.release();
    _points.release();
    _impostorSpheres.release();
    _impostorCylinders.release();
    _labels.release();
    _grid.release();
    _gizmo.release();
    _gizmoFailed = false;
    if (_emptyVertexArray != 0) {
        glDeleteVertexArrays(1, &_emptyVertexArray);
        _emptyVertexArray = 0;
    }
    _initialized = false;
}

void Renderer::drawGrid(const FrameParams& params) {
    const Grid& grid = params.grid;
    if (!grid.visible || grid.halfLines <= 0 || !(grid.spacing > 0.0f)) {
        return;
    }
    // The axes drawn after the grid line under them win at equal depth.
    glDepthFunc(GL_LEQUAL);
    _grid.use();
    const glm::mat4 clipFromWorld = params.clipFromView * params.viewFromWorld;
    glUniformMatrix4fv(_grid.uniform("uClipFromWorld"), 1, GL_FALSE, glm::value_ptr(clipFromWorld));
    glUniform1f(_grid.uniform("uSpacing"), grid.spacing);
    glUniform1i(_grid.uniform("uHalfLines"), grid.halfLines);
    glUniform1i(_grid.uniform("uUpAxis"), grid.upAxis == 1 ? 1 : 2);
    glUniform3fv(_grid.uniform("uGridColor"), 1, glm::value_ptr(grid.color));
    glBindVertexArray(_emptyVertexArray);
    const GLsizei lines = 2 * (2 * grid.halfLines + 1) + 3;
    glDrawArrays(GL_LINES, 0, 2 * lines);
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
    glGetIntegerv(GL_MAX_SAMPLES, &limits.maxSamples);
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
    _lastFrame = {};
    _lastFrame.uploadedBytes = scene.prepareGpu(_xyzTexels);
    _freedMemoryPending = _lastFrame.uploadedBytes >= kLargeUploadBytes;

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
    drawGrid(params);
    glDepthFunc(GL_LESS);
    // Opaque meshes in id order; transparent ones afterwards, back to front by the depth of
    // their box's centre (ties in id order), blended over what is behind them.
    _transparentMeshes.clear();
    scene.forEachMesh([&](RenderMeshId, RenderMesh& mesh) {
        const RenderMeshStyle& style = mesh.style;
        _lastFrame.gpuBytes += mesh.stats().gpuBytes;
        if (!style.visible || style.transparency >= 1.0f) {
            return;
        }
        const ReadableElements drawn = drawnDetail(mesh, params);
        _lastFrame.triangles += style.showFaces ? mesh.triangleCount() : 0;
        _lastFrame.edges += drawn.edges ? mesh.edgeCount() : 0;
        _lastFrame.points += drawn.vertices ? mesh.vertexCount() : 0;
        if (style.transparency > 0.0f) {
            _transparentMeshes.push_back({centreDepthInView(mesh, params.viewFromWorld), &mesh});
            return;
        }
        drawMesh(mesh, params);
    });
    const bool anyPeeled = std::any_of(
        _transparentMeshes.begin(), _transparentMeshes.end(), [](const DepthSortedMesh& entry) {
            return entry.mesh->style.transparencyOrder == TransparencyOrder::DepthPeeling;
        });
    if (!anyPeeled) {
        _peelTargets.releaseGl();  // a viewport's worth of textures, kept only while used
    }
    if (!_transparentMeshes.empty()) {
        std::stable_sort(_transparentMeshes.begin(), _transparentMeshes.end(),
                         [](const DepthSortedMesh& a, const DepthSortedMesh& b) {
                             return a.depthInView < b.depthInView;
                         });
        _peeledThisFrame = anyPeeled && peelTransparentFaces(scene, params);
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
        glDepthMask(GL_FALSE);  // see-through surfaces must not hide what is behind
        for (const DepthSortedMesh& entry : _transparentMeshes) {
            drawMesh(*entry.mesh, params);
        }
    }
    drawLabels(scene, params);
    if (params.gizmo) {
        drawGizmo(*params.gizmo, params);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glBindVertexArray(0);
    for (GLenum unit : {GL_TEXTURE6, GL_TEXTURE3, GL_TEXTURE2, GL_TEXTURE1, GL_TEXTURE0}) {
        glActiveTexture(unit);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
    }
    _peeledThisFrame = false;
    glUseProgram(0);
}

// The gizmo is drawn over everything: its handles must stay graspable inside a mesh.
void Renderer::drawGizmo(const GizmoOverlay& gizmo, const FrameParams& params) {
    if (!_gizmo.isValid()) {
        const ShaderProgramSpec* spec = findProgram("gizmo");
        std::string error;
        if (_gizmoFailed || spec == nullptr || !_gizmo.build(*spec, error)) {
            if (!_gizmoFailed) {
                std::fprintf(stderr, "nubuck: the gizmo program failed: %s\n", error.c_str());
            }
            _gizmoFailed = true;  // reported once; the frame is drawn without it
            return;
        }
    }
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glEnable(GL_PROGRAM_POINT_SIZE);
    _gizmo.use();
    const glm::mat4 clipFromWorld = params.clipFromView * params.viewFromWorld;
    glUniformMatrix4fv(_gizmo.uniform("uClipFromWorld"), 1, GL_FALSE,
                       glm::value_ptr(clipFromWorld));
    glUniform3fv(_gizmo.uniform("uOrigin"), 1, glm::value_ptr(gizmo.originWorld));
    glUniform1f(_gizmo.uniform("uLength"), gizmo.lengthWorld);
    glUniform1i(_gizmo.uniform("uHighlight"), gizmo.highlightedAxis);
    glUniform1i(_gizmo.uniform("uTipShape"), int(gizmo.tips));
    glUniform1f(_gizmo.uniform("uTipSizePx"), 9.0f * params.pixelScale);
    glBindVertexArray(_emptyVertexArray);
    glUniform1i(_gizmo.uniform("uTips"), 0);
    glDrawArrays(GL_LINES, 0, 6);
    glUniform1i(_gizmo.uniform("uTips"), 1);
    glDrawArrays(GL_POINTS, 0, 3);
    glDisable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_DEPTH_TEST);
}

// Labels come last, blended over everything and depth-tested without writing depth.
void Renderer::drawLabels(const RenderScene& scene, const FrameParams& params) {
    bool anyPixelSized = false;
    scene.forEachLabel([&](const RenderLabel& label, GLuint) {
        anyPixelSized = anyPixelSized || label.heightPx > 0.0f;
    });
    if (!anyPixelSized) {
        _depthCopy.releaseGl();  // a viewport's worth of depth, kept only while used
    }
    if (scene.labelCount() == 0) {
        return;
    }
    // Pixel-sized labels show while their anchors do: they read the frame's depth.
    const bool sceneDepth = anyPixelSized && _depthCopy.copy(params.viewportPx);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    _labels.use();
    glUniform1i(_labels.uniform("uHasSceneDepth"), sceneDepth ? 1 : 0);
    glUniform1i(_labels.uniform("uSceneDepth"), 1);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, sceneDepth ? _depthCopy.texture() : 0);
    glUniformMatrix4fv(_labels.uniform("uClipFromView"), 1, GL_FALSE,
                       glm::value_ptr(params.clipFromView));
    glUniform1i(_labels.uniform("uImage"), 0);
    glUniform2f(_labels.uniform("uViewportPx"), float(params.viewportPx.x),
                float(params.viewportPx.y));
    glActiveTexture(GL_TEXTURE0);
    glBindVertexArray(_emptyVertexArray);
    scene.forEachLabel([&](const RenderLabel& label, GLuint texture) {
        const glm::vec4 anchor = params.viewFromWorld * glm::vec4(label.anchor, 1.0f);
        const float aspect = float(label.image.width) / float(label.image.height);
        const bool pixelSized = label.heightPx > 0.0f;
        const float heightPx = label.heightPx * params.pixelScale;
        glUniform3f(_labels.uniform("uAnchorInView"), anchor.x, anchor.y, anchor.z);
        glUniform2f(_labels.uniform("uSizeInView"), label.height * aspect, label.height);
        glUniform1i(_labels.uniform("uPixelSized"), pixelSized ? 1 : 0);
        if (pixelSized && sceneDepth) {
            glDisable(GL_DEPTH_TEST);
        } else {
            glEnable(GL_DEPTH_TEST);
        }
        glUniform2f(_labels.uniform("uSizePx"), heightPx * aspect, heightPx);
        glUniform2f(_labels.uniform("uOffsetPx"), label.offsetPx.x * params.pixelScale,
                    label.offsetPx.y * params.pixelScale);
        glUniform4fv(_labels.uniform("uColor"), 1, glm::value_ptr(label.color));
        glUniform3fv(_labels.uniform("uHaloColor"), 1, glm::value_ptr(label.haloColor));
        glBindTexture(GL_TEXTURE_2D, texture);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    });
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, 0);
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_DEPTH_TEST);
}

void Renderer::drawMesh(RenderMesh& mesh, const FrameParams& params) {
    const RenderMeshStyle& style = mesh.style;
    const float opacity = 1.0f - style.transparency;
    const glm::mat4 viewFromLocal = params.viewFromWorld * style.worldFromLocal;
    const glm::vec2 viewport(params.viewportPx);

    const bool peeled = _peeledThisFrame && style.transparency > 0.0f &&
                        style.transparencyOrder == TransparencyOrder::DepthPeeling;
    if (style.showFaces && mesh.triangleCount() > 0 && facesFit(mesh) && !peeled) {
        drawFaces(mesh, params, viewFromLocal);
    }
    glActiveTexture(GL_TEXTURE0);
    const ReadableElements drawn = drawnDetail(mesh, params);
    const bool edges = drawn.edges && mesh.edgeCount() > 0;
    // Edges without widths of their own are all as wide as the style says.
    const float uniformWidth =
        style.elements == ElementStyle::Lines || !mesh.hasEdgeWidths() ? style.edgeWidthPx : 0.0f;
    if (edges && style.elements == ElementStyle::Impostors) {
        drawImpostors(mesh, params, viewFromLocal, true, uniformWidth);
    } else if (edges) {
        drawEdgeLines(mesh, params, viewFromLocal, uniformWidth, 0.0f, 0.0f);
    }
    if (edges && style.hiddenLines) {
        // Stylized hidden lines: dashed where the edges are behind what is drawn so far;
        // the depth test passes only behind, and depth stays as it is.
        const float uniformWidthPx =
            style.elements == ElementStyle::Impostors ? kHiddenImpostorLineWidthPx : uniformWidth;
        glDepthFunc(GL_GREATER);
        glDepthMask(GL_FALSE);
        drawEdgeLines(mesh, params, viewFromLocal, uniformWidthPx, kHiddenLineDepthBias,
                      kHiddenLineDashPx);
        glDepthFunc(GL_LESS);
        glDepthMask(style.transparency > 0.0f ? GL_FALSE : GL_TRUE);
    }
    if (!drawn.vertices || mesh.vertexCount() == 0 || !mesh.hasVertexAttributes()) {
        return;
    }
    if (style.elements == ElementStyle::Impostors) {
        drawImpostors(mesh, params, viewFromLocal, false, 0.0f);
        return;
    }
    const bool lines = style.elements == ElementStyle::Lines;
    _points.use();
    setMatrices(_points, viewFromLocal, params.clipFromView);
    glUniform2fv(_points.uniform("uViewportPx"), 1, glm::value_ptr(viewport));
    glUniform1f(_points.uniform("uSizeScale"), params.pixelScale * drawn.vertexScale);
    glUniform1f(_points.uniform("uUniformSizePx"),
                lines ? style.vertexSizePx * params.pixelScale * drawn.vertexScale : 0.0f);
    glUniform1i(_points.uniform("uSquare"), lines ? 1 : 0);
    glUniform1f(_points.uniform("uDepthBias"), kPointDepthBias);
    glUniform1f(_points.uniform("uOpacity"), opacity);
    glUniform4fv(_points.uniform("uTint"), 1, glm::value_ptr(style.tint));
    glBindVertexArray(mesh.pointVertexArray());
    glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertexCount()));
}

void Renderer::drawEdgeLines(RenderMesh& mesh, const FrameParams& params,
                             const glm::mat4& viewFromLocal, float uniformWidthPx, float depthBias,
                             float dashPx) {
    const RenderMeshStyle& style = mesh.style;
    const glm::vec2 viewport(params.viewportPx);
    _lines.use();
    setMatrices(_lines, viewFromLocal, params.clipFromView);
    glUniform1i(_lines.uniform("uEdgeColors"), 0);
    glUniform1i(_lines.uniform("uEdgeWidths"), 1);
    glUniform2fv(_lines.uniform("uViewportPx"), 1, glm::value_ptr(viewport));
    glUniform1f(_lines.uniform("uWidthScale"), params.pixelScale);
    glUniform1f(_lines.uniform("uUniformWidthPx"), uniformWidthPx * params.pixelScale);
    glUniform1f(_lines.uniform("uDepthBias"), depthBias);
    glUniform1f(_lines.uniform("uDashPx"), dashPx * params.pixelScale);
    glUniform1f(_lines.uniform("uOpacity"), 1.0f - style.transparency);
    glUniform4fv(_lines.uniform("uTint"), 1, glm::value_ptr(style.tint));
    bindEdgeTextures(mesh);
    glBindVertexArray(mesh.edgeVertexArray());
    glDrawElements(GL_LINES, static_cast<GLsizei>(mesh.edgeCount() * 2), GL_UNSIGNED_INT, nullptr);
}

void Renderer::bindEdgeTextures(const RenderMesh& mesh) {
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.edgeWidthTexture());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.edgeColorTexture());
}

void Renderer::drawImpostors(RenderMesh& mesh, const FrameParams& params,
                             const glm::mat4& viewFromLocal, bool cylinders, float uniformWidth) {
    const RenderMeshStyle& style = mesh.style;
    ShaderProgram& program = cylinders ? _impostorCylinders : _impostorSpheres;
    program.use();
    setMatrices(program, viewFromLocal, params.clipFromView);
    setLighting(program, params, style);
    if (cylinders) {
        glUniform1i(program.uniform("uEdgeColors"), 0);
        glUniform1i(program.uniform("uEdgeWidths"), 1);
        glUniform1f(program.uniform("uUniformWidth"), uniformWidth);
        bindEdgeTextures(mesh);
        glBindVertexArray(mesh.edgeVertexArray());
        glDrawElements(GL_LINES, static_cast<GLsizei>(mesh.edgeCount() * 2), GL_UNSIGNED_INT,
                       nullptr);
    } else {
        glBindVertexArray(mesh.pointVertexArray());
        glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(mesh.vertexCount()));
    }
}

ShaderProgram& Renderer::useFacesProgram(RenderMesh& mesh, const FrameParams& params,
                                         const glm::mat4& viewFromLocal, bool peeling) {
    const RenderMeshStyle& style = mesh.style;
    const std::size_t variant = facesVariant(style, peeling);
    const bool sorted = (variant & kSortedVariant) != 0;
    ShaderProgram& faces = facesProgram(variant);
    glActiveTexture(GL_TEXTURE3);
    const GLuint orderTexture = sorted ? mesh.sortedTriangleTexture(viewFromLocal) : 0;
    glActiveTexture(GL_TEXTURE6);
    const GLuint normalTexture = style.smoothNormals ? mesh.vertexNormalTexture() : 0;
    faces.use();
    setMatrices(faces, viewFromLocal, params.clipFromView);
    glUniform1i(faces.uniform("uTriangleColors"), 0);
    setLighting(faces, params, style);
    glUniform1i(faces.uniform("uShading"), shadingUniform(style.shading));
    glUniform1i(faces.uniform("uTriangleCorners"), 1);
    glUniform1i(faces.uniform("uPositions"), 2);
    if (style.smoothNormals) {
        const glm::mat3 normalFromLocal = glm::transpose(glm::inverse(glm::mat3(viewFromLocal)));
        glUniformMatrix3fv(faces.uniform("uNormalFromLocal"), 1, GL_FALSE,
                           glm::value_ptr(normalFromLocal));
        glUniform1i(faces.uniform("uVertexNormals"), 6);
        glBindTexture(GL_TEXTURE_BUFFER, normalTexture);
    }
    if (sorted) {
        glUniform1i(faces.uniform("uTriangleOrder"), 3);
        glActiveTexture(GL_TEXTURE3);
        glBindTexture(GL_TEXTURE_BUFFER, orderTexture);
    }
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.triangleColorTexture());
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.triangleCornerTexture());
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_BUFFER, mesh.positionTexture());
    // No vertex attributes: vertex k is corner k % 3 of triangle k / 3 (faces.vert).
    glBindVertexArray(_emptyVertexArray);
    return faces;
}

ShaderProgram& Renderer::facesProgram(std::size_t variant) {
    ShaderProgram& program = _faces[variant];
    if (program.isValid() || (_failedFacesVariants & (1u << variant)) != 0) {
        return program.isValid() ? program : _faces[0];
    }
    // Every variant compiles on Mesa (shader_compile_gl_test); a GL that refuses one draws
    // those faces with the plain program rather than not at all, and says so once.
    std::string error;
    const ShaderProgramSpec* spec = findProgram(facesProgramName(variant, _xyzTexels));
    if (spec == nullptr || !program.build(*spec, error)) {
        _failedFacesVariants |= 1u << variant;
        std::fprintf(stderr, "nubuck: faces program variant %zu failed, drawn plain: %s\n", variant,
                     error.c_str());
        return _faces[0];
    }
    return program;
}

void Renderer::drawFaces(RenderMesh& mesh, const FrameParams& params,
                         const glm::mat4& viewFromLocal) {
    const RenderMeshStyle& style = mesh.style;
    useFacesProgram(mesh, params, viewFromLocal, false);
    // Faces go slightly back in depth so edges drawn on them do not stitch.
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    const auto vertices = static_cast<GLsizei>(mesh.triangleCount() * 3);
    const glm::mat4 clipFromLocal = params.clipFromView * viewFromLocal;
    if (style.transparency > 0.0f && style.transparencyOrder == TransparencyOrder::BackThenFront) {
        // Two passes, the faces turned away first: over-blending then runs back to front
        // wherever the surface is convex.
        const GLenum outside = outsideFace(style, clipFromLocal);
        glEnable(GL_CULL_FACE);
        glCullFace(outside);
        glDrawArrays(GL_TRIANGLES, 0, vertices);
        glCullFace(otherFace(outside));
        glDrawArrays(GL_TRIANGLES, 0, vertices);
    } else {
        const GLenum culled = culledFace(mesh, clipFromLocal);
        if (culled != GL_NONE) {
            glEnable(GL_CULL_FACE);
            glCullFace(culled);
        }
        glDrawArrays(GL_TRIANGLES, 0, vertices);
    }
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
}

// Beyond the buffer textures' reach (tens of millions of triangles on common GL
// implementations) the faces would read garbage: they are left out instead.
bool Renderer::facesFit(const RenderMesh& mesh) const {
    const std::size_t valuesPerTexel = _xyzTexels ? 3 : 1;
    return 3 * std::size_t(mesh.triangleCount()) <= valuesPerTexel * _maxTextureBufferTexels &&
           3 * std::size_t(mesh.vertexCount()) <= valuesPerTexel * _maxTextureBufferTexels;
}

bool Renderer::peelTransparentFaces(RenderScene& scene, const FrameParams& params) {
    // A GL that refuses a peeling variant would draw the front layer in every layer:
    // such meshes are drawn with sorted triangles instead.
    for (const DepthSortedMesh& entry : _transparentMeshes) {
        const RenderMeshStyle& style = entry.mesh->style;
        const std::size_t variant = facesVariant(style, true);
        if (style.transparencyOrder == TransparencyOrder::DepthPeeling &&
            &facesProgram(variant) != &_faces[variant]) {
            return false;
        }
    }
    GLint drawFramebuffer = 0;
    GLint readFramebuffer = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer);
    glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer);
    const bool ready = _peelTargets.resize(params.viewportPx);
    if (!ready) {
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer));
        glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFramebuffer));
        return false;
    }
    // The opaque scene's depth, once more: the frame's own may be multisampled.
    _peelTargets.bindOpaqueDepth();
    glDisable(GL_BLEND);
    glDepthMask(GL_TRUE);
    glClear(GL_DEPTH_BUFFER_BIT);
    scene.forEachMesh([&](RenderMeshId, RenderMesh& mesh) {
        if (mesh.style.visible && mesh.style.transparency <= 0.0f) {
            drawMesh(mesh, params);
        }
    });
    _peelTargets.bindAccumulation();
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    GLuint anyDrawn = 0;
    glGenQueries(1, &anyDrawn);
    for (int layer = 0; layer < kMaxPeelLayers; ++layer) {
        // The nearest fragments behind the previous layer, in front of the opaque scene.
        _peelTargets.bindLayer(layer);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_BLEND);
        glBeginQuery(GL_ANY_SAMPLES_PASSED, anyDrawn);
        for (const DepthSortedMesh& entry : _transparentMeshes) {
            RenderMesh& mesh = *entry.mesh;
            if (mesh.style.transparencyOrder != TransparencyOrder::DepthPeeling ||
                !mesh.style.showFaces || mesh.triangleCount() == 0 || !facesFit(mesh)) {
                continue;
            }
            const glm::mat4 viewFromLocal = params.viewFromWorld * mesh.style.worldFromLocal;
            ShaderProgram& faces = useFacesProgram(mesh, params, viewFromLocal, true);
            glUniform1i(faces.uniform("uOpaqueDepth"), 4);
            glUniform1i(faces.uniform("uPeeledDepth"), 5);
            glUniform1i(faces.uniform("uBehindPeeled"), layer > 0 ? 1 : 0);
            glActiveTexture(GL_TEXTURE4);
            glBindTexture(GL_TEXTURE_2D, _peelTargets.opaqueDepthTexture());
            glActiveTexture(GL_TEXTURE5);
            glBindTexture(GL_TEXTURE_2D, _peelTargets.layerDepthTexture(layer + 1));
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1.0f, 1.0f);
            glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(mesh.triangleCount() * 3));
            glDisable(GL_POLYGON_OFFSET_FILL);
        }
        glEndQuery(GL_ANY_SAMPLES_PASSED);
        GLuint drawn = 0;
        glGetQueryObjectuiv(anyDrawn, GL_QUERY_RESULT, &drawn);
        if (drawn == 0) {
            break;
        }
        // Under the layers before it (front to back, premultiplied).
        _peelTargets.bindAccumulation();
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
        drawFullViewport(_peelTargets.layerColorTexture(), true);
    }
    glDeleteQueries(1, &anyDrawn);

    // The accumulated layers over the frame.
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, GLuint(drawFramebuffer));
    glBindFramebuffer(GL_READ_FRAMEBUFFER, GLuint(readFramebuffer));
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    drawFullViewport(_peelTargets.accumulationTexture(), false);
    for (GLenum unit : {GL_TEXTURE5, GL_TEXTURE4}) {
        glActiveTexture(unit);
        glBindTexture(GL_TEXTURE_2D, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    glEnable(GL_DEPTH_TEST);
    return true;
}

void Renderer::drawFullViewport(GLuint texture, bool premultiply) {
    _peelComposite.use();
    glUniform1i(_peelComposite.uniform("uLayer"), 4);
    glUniform1i(_peelComposite.uniform("uPremultiply"), premultiply ? 1 : 0);
    glActiveTexture(GL_TEXTURE4);
    glBindTexture(GL_TEXTURE_2D, texture);
    glBindVertexArray(_emptyVertexArray);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace nb::viewer::render
