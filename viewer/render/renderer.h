#pragma once

#include "viewer/render/depth_copy.h"
#include "viewer/render/depth_peel_targets.h"
#include "viewer/render/frame_look.h"
#include "viewer/render/frame_stats.h"
#include "viewer/render/gizmo_overlay.h"
#include "viewer/render/render_scene.h"
#include "viewer/render/shader_program.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace nb::viewer::render {

/// Everything one frame needs besides the scene.
struct FrameParams {
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    /// Size of the framebuffer region drawn now (the whole target, or one tile).
    glm::ivec2 viewportPx{1, 1};
    /// Where the region sits in the final image, and the image's size; for tiles of a
    /// big screenshot. imageSizePx 0 means: the viewport is the image.
    glm::ivec2 tileOriginPx{0, 0};
    glm::ivec2 imageSizePx{0, 0};
    Background background;
    Lighting lighting;
    /// The ground grid and axes; not drawn unless `grid.visible`.
    Grid grid;
    /// Multiplies point sizes and line widths (a 4x screenshot wants thicker lines).
    float pixelScale = 1.0f;
    /// The transform gizmo, drawn last over everything; none in screenshots unless set.
    std::optional<GizmoOverlay> gizmo;
};

/// Facts about the current GL implementation that callers size things by.
struct GlLimits {
    int maxRenderbufferSize = 0;
    int maxViewportWidth = 0;
    int maxViewportHeight = 0;
    /// Texels a buffer texture may hold; faces need 3 per vertex slot and per triangle.
    int maxTextureBufferTexels = 0;
    /// Most samples per pixel of a multisampled renderbuffer.
    int maxSamples = 0;
    std::string renderer;
    std::string version;
};

/// The OpenGL 3.3 core renderer: draws a RenderScene with the GL context it is given.
/// Over the background it draws the ground grid and axes when FrameParams::grid asks.
///
/// It knows no windowing system: the Qt render view calls it inside paintGL, the headless
/// host with an EGL surfaceless context and an offscreen framebuffer. Per mesh it draws
/// faces (flat, lit, polygon-offset behind the edges), edges and vertices in the mesh's
/// ElementStyle (screen-space quads and squares or discs, or ray-cast cylinders and
/// spheres), and its hidden lines dashed: opaque meshes first, then transparent ones blended back
/// to front by the depth of their box's centre, each in its TransparencyOrder, then the labels. GL
/// calls go through libepoxy, which resolves them for GLX and EGL contexts alike.
///
/// Not thread-safe; every call expects the same context to be current.
class Renderer {
public:
    Renderer() = default;
    ~Renderer() = default;  // GL objects go in releaseGl()
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    /// Most layers depth peeling peels; it stops early when a layer is empty.
    static constexpr int kMaxPeelLayers = 8;

    /// The programs the renderer builds; tests compile each of them.
    static std::span<const ShaderProgramSpec> programSpecs();

    /// Builds the shader programs. Expects a current GL >= 3.3 core context. On failure
    /// returns false with the reason in `error`; the renderer then draws nothing. Faces
    /// read a triangle's corners and a vertex's position in one texel each where the
    /// context can (RGB32UI / RGB32F buffer textures: GL 4.0 or
    /// ARB_texture_buffer_object_rgb32), one value per texel otherwise;
    /// `allowXyzTexels = false` forces the latter (tests compare both).
    bool initialize(std::string& error, bool allowXyzTexels = true);
    bool isInitialized() const { return _initialized; }
    /// Whether faces read three values per texel (see initialize).
    bool usesXyzTexels() const { return _xyzTexels; }

    /// Draws the scene into the currently bound draw framebuffer, viewport (0, 0,
    /// params.viewportPx), clearing it first. Uploads the scene's pending writes.
    void render(RenderScene& scene, const FrameParams& params);
    /// What the last render() drew and uploaded.
    const FrameStats& lastFrame() const { return _lastFrame; }

    /// Deletes the renderer's GL objects (not the scene's). Context must be current.
    void releaseGl();

    /// After a frame that uploaded a large mesh, gives the heap memory that the upload
    /// freed (the queued bytes, the GL implementation's temporaries) back to the system;
    /// with a software GL both live in this process and would otherwise stay resident.
    /// This is the one heap trim of a bulk load: it also returns what the world freed when
    /// it dropped its growth reserve at the end of the graph update that the frame shows.
    /// Expects the frame to be finished (read back or presented): render() calls it for
    /// the previous frame itself, offscreen rendering after its readback.
    void releaseFreedMemory();

    /// Reads the limits of the current context.
    static GlLimits queryLimits();

private:
    struct DepthSortedMesh {
        float depthInView;
        RenderMesh* mesh;
    };

    void drawMesh(RenderMesh& mesh, const FrameParams& params);
    void drawLabels(const RenderScene& scene, const FrameParams& params);
    void drawGizmo(const GizmoOverlay& gizmo, const FrameParams& params);
    // The edges as quads: each of its own width, or every one `uniformWidthPx` wide (> 0);
    // dashed when dashPx > 0.
    void drawEdgeLines(RenderMesh& mesh, const FrameParams& params, const glm::mat4& viewFromLocal,
                       float uniformWidthPx, float depthBias, float dashPx);
    // Binds the edge colors to texture unit 0 and the widths to unit 1.
    static void bindEdgeTextures(const RenderMesh& mesh);
    // The vertices as spheres or the edges as cylinders, each of its own diameter or, for
    // cylinders, every one `uniformWidth` thick (> 0).
    void drawImpostors(RenderMesh& mesh, const FrameParams& params, const glm::mat4& viewFromLocal,
                       bool cylinders, float uniformWidth);
    // The faces program of `variant` (see renderer.cpp), built on first use.
    ShaderProgram& facesProgram(std::size_t variant);
    // Binds the faces program and textures for `mesh`; the caller draws.
    ShaderProgram& useFacesProgram(RenderMesh& mesh, const FrameParams& params,
                                   const glm::mat4& viewFromLocal, bool peeling);
    void drawFaces(RenderMesh& mesh, const FrameParams& params, const glm::mat4& viewFromLocal);
    bool facesFit(const RenderMesh& mesh) const;
    // Peels the faces of the depth-peeled transparent meshes and blends them over the
    // frame; false (nothing drawn) when the peeling targets cannot be made.
    bool peelTransparentFaces(RenderScene& scene, const FrameParams& params);
    void drawFullViewport(GlName texture, bool premultiply);
    void drawGrid(const FrameParams& params);

    bool _initialized = false;
    FrameStats _lastFrame;
    ShaderProgram _background;
    // Indexed by variant bits: 1 = triangles in sorted order, 2 = with a per-pixel
    // highlight, 4 = depth-peeled (never with 1), 8 = smooth normals.
    std::array<ShaderProgram, 16> _faces;
    std::uint32_t _failedFacesVariants = 0;  // bits of variants the GL refused
    ShaderProgram _peelComposite;
    DepthPeelTargets _peelTargets;
    DepthCopy _depthCopy;  // for pixel-sized labels, kept while any is drawn
    bool _peeledThisFrame = false;
    ShaderProgram _lines;
    ShaderProgram _points;
    ShaderProgram _impostorSpheres;
    ShaderProgram _impostorCylinders;
    ShaderProgram _labels;
    ShaderProgram _grid;
    ShaderProgram _gizmo;          // built when a gizmo is first drawn
    bool _gizmoFailed = false;     // its program failed to build: drawn without it
    GlName _emptyVertexArray = 0;  // core profile needs a bound VAO even for no attributes
    // Faces of a mesh larger than its buffer textures can address are not drawn.
    std::size_t _maxTextureBufferTexels = 0;
    bool _freedMemoryPending = false;  // the last frame uploaded a large mesh
    bool _xyzTexels = false;
    std::vector<DepthSortedMesh> _transparentMeshes;  // reused from frame to frame
};

}  // namespace nb::viewer::render
