#pragma once

#include "viewer/input/camera.h"
#include "viewer/input/camera_controller.h"
#include "viewer/render/frame_stats.h"
#include "viewer/render/gizmo_overlay.h"
#include "viewer/render/rgba_image.h"
#include "viewer/scene/element_highlight.h"
#include "viewer/scene/svg_export.h"
#include "viewer/tools/transform_gizmo.h"
#include "viewer/tools/world_picking.h"

#include "viewer/world/viewer_event.h"

#include <QOpenGLWidget>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace nb::viewer {
class World;
}

namespace nb::viewer::ui {

/// The 3-D view of the main window: a QOpenGLWidget that hosts the renderer.
///
/// Qt owns the GL context; the renderer (nb_viewer_render) draws with it in paintGL,
/// after the scene sync copied what changed in the world. Mouse and keys drive the
/// camera (input::CameraController): left drag orbits, middle or Shift + left drag pans,
/// the wheel zooms, numpad 1/3/7 (Shift: opposite side) choose views, numpad 5 toggles
/// the projection, Home frames the scene. The right button is for selection: the view
/// reports presses, drags and releases of it (rightPressed, ...), and pickView() gives
/// the projection to pick with; G starts a grab (grabKey, see setGrabbing). Mouse input other than
/// the camera's left button, and keys the view does not use, are reported as operatorMouse /
/// operatorKey for the active operator. Screenshots render into an offscreen framebuffer of any
/// size with the same context.
class RenderView : public QOpenGLWidget {
    Q_OBJECT

public:
    /// `world` must outlive the view; it is only read.
    explicit RenderView(const World& world, QWidget* parent = nullptr);
    ~RenderView() override;

    input::Camera& camera() { return _camera; }
    const input::Camera& camera() const { return _camera; }

    /// Frames every visible mesh.
    void frameScene();
    /// The view was set on purpose (a client's camera): the first content no longer
    /// frames itself.
    void keepView() { _framedOnce = true; }
    /// Schedules a repaint after the world changed.
    void worldChanged() { update(); }
    /// Shows `world` from now on (a step of the history, or the live world again); it
    /// must outlive the view or be replaced first. The scene is read afresh.
    void setWorld(const World& world);
    const World& world() const { return *_world; }
    /// Colours over the world's for some elements (what the step shown changed); empty
    /// for none. Schedules a repaint.
    void setHighlights(std::map<MeshKey, scene::ElementHighlight> highlights);
    bool hasHighlights() const { return !_highlights.empty(); }
    /// Whether a highlight holds ghosts (what the step shown removed).
    bool hasGhosts() const {
        for (const auto& entry : _highlights) {
            if (!entry.second.ghosts.empty()) {
                return true;
            }
        }
        return false;
    }

    /// Renders the current view into an image of `sizePx` (0 = the view's size in device
    /// pixels), larger than the window if asked, in tiles of at most the screenshot tile
    /// size. `progress` (optional) hears each tile done and may stop the render by
    /// returning false; the view does not repaint meanwhile. Nothing, with the reason in
    /// `error`, when the view has no GL context yet (never shown), GL fails or it stopped.
    std::optional<render::RgbaImage> renderScreenshot(
        glm::ivec2 sizePx, std::string& error,
        const std::function<bool(int done, int total)>& progress = {});
    /// Largest tile edge of screenshots (screenshot_tile; 0 = as large as the GL allows).
    void setScreenshotTilePx(int px) { _screenshotTilePx = std::max(px, 0); }
    /// The current view as an SVG export sees it, at `sizePx` (0 = the view's size), with
    /// sizes scaled like renderScreenshot's. Needs no GL context.
    scene::SvgView svgView(glm::ivec2 sizePx) const;

    /// The background, the lights and how meshes without their own shading are lit
    /// (the console's r_ variables); each schedules a repaint.
    void setBackground(const render::Background& background);
    void setLighting(const render::Lighting& lighting);
    void setDefaultShading(ShadingMode mode);
    const render::Background& background() const { return _background; }
    /// Draws the ground grid and the axes (r_grid), in the view and its screenshots.
    void setGridVisible(bool visible);
    bool gridVisible() const { return _gridVisible; }
    /// Multisampling of the view and its screenshots (r_msaa): 0 = none, else the samples
    /// per pixel, limited to what the GL offers. Default 4.
    void setSamples(int samples);
    int samples() const { return _samples; }
    const render::Lighting& lighting() const { return _lighting; }

    /// "renderer, version" of the GL context, empty before initialization.
    QString glDescription() const { return _glDescription; }
    /// Whether the renderer initialized (shaders built) on this view's context.
    bool isRendererReady() const;
    /// The projection on screen and the viewport in device pixels, for picking.
    tools::PickView pickView() const;

    /// While on, the cursor moves what G grabbed: moves report grabMoved, a left click or
    /// Enter grabEnded(true), a right click or Escape grabEnded(false). During a grab or a
    /// right-button drag, X, Y and Z report grabAxis, and digits, '.', '-' and Backspace
    /// grabTyped (menu shortcuts on those keys wait until it ends).
    void setGrabbing(bool on) { _grabbing = on; }
    bool grabbing() const { return _grabbing; }

    /// Shows the transform gizmo's handles at `originWorld` (none: hidden), the axis
    /// `highlightedAxis` bright. A left press on a handle reports gizmoPressed instead of
    /// turning the camera; the drag then reports grabMoved and its release grabEnded(true).
    void setGizmo(std::optional<glm::dvec3> originWorld, int highlightedAxis = -1,
                  render::GizmoTips tips = render::GizmoTips::Squares);
    /// The gizmo's tips, which tell its mode.
    render::GizmoTips gizmoTips() const { return _gizmoTips; }
    /// Where the gizmo is for the current camera, if it shows.
    std::optional<tools::TransformGizmo::Placement> gizmoPlacement() const;

    /// Frames painted so far.
    std::uint64_t frameCount() const { return _frameCount; }
    /// What the last frame drew and uploaded, and how long frames take (milliseconds of
    /// paintGL, smoothed over the last frames; 0 before the first).
    const render::FrameStats& lastFrame() const;
    double frameMilliseconds() const { return _frameMs; }

signals:
    void cameraChanged();
    /// The right button went down at `devicePx` (device pixels from the top-left corner).
    void rightPressed(QPointF devicePx, bool shift);
    /// The cursor moved with the right button held.
    void rightDragged(QPointF devicePx, bool snap);
    void rightReleased();
    /// G was pressed with the cursor at `devicePx` (its last position in the view).
    void grabKey(QPointF devicePx);
    void grabMoved(QPointF devicePx, bool snap);
    /// A world axis (0 x, 1 y, 2 z) chosen during a grab or drag.
    void grabAxis(int axis);
    /// A character of a typed move during a grab or drag ('\b' erases).
    void grabTyped(char character);
    void grabEnded(bool keep);
    /// A left press on the gizmo's handle of `axis` (0 x, 1 y, 2 z).
    void gizmoPressed(QPointF devicePx, int axis);
    /// 1, 2 or 3 outside a grab: the gizmo's translate, scale or rotate mode.
    void gizmoModeKey(int mode);
    /// Mouse input for the active operator: every press, release, double click, wheel
    /// turn and move except the left button's (the camera's), in device pixels; a move
    /// names the button held (right before middle), or none.
    void operatorMouse(const nb::viewer::MouseEventData& event);
    /// A key press or release the view did not use itself.
    void operatorKey(const nb::viewer::KeyEventData& event);
    /// GL could not be initialized (message for the log).
    void renderError(const QString& message);
    /// Local files were dropped onto the view (absolute paths, in the drop's order).
    void filesDropped(const QStringList& paths);

protected:
    void initializeGL() override;
    void resizeGL(int width, int height) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    bool event(QEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    struct Gl;  // renderer, scene and sync: GL types stay out of this Qt header
    glm::ivec2 devicePixels() const;
    void releaseGl();
    void releaseGlOfDyingContext();
    void reportMouse(MouseAction action, MouseButton button, Qt::KeyboardModifiers modifiers,
                     QPointF position, double wheelDelta = 0.0);
    void reportKey(KeyAction action, const QKeyEvent& event);
    // A key of a running grab or drag (axis or typed move): emits and returns true.
    bool grabKeyPressed(const QKeyEvent& event);
    // Binds the multisampled frame of `sizePx` (made when needed); false: draw directly.
    bool bindMultisampledTarget(glm::ivec2 sizePx);

    const World* _world;
    std::map<MeshKey, scene::ElementHighlight> _highlights;
    bool _highlightsChanged = false;
    input::Camera _camera;
    render::Background _background;
    bool _gridVisible = false;
    int _samples = 4;
    int _screenshotTilePx = 0;
    bool _renderingScreenshot = false;  // paintGL waits while a screenshot's tiles render
    int _maxSamples = 0;                // of the context, read at initialization
    render::Lighting _lighting;
    ShadingMode _defaultShading = ShadingMode::Lambert;
    input::CameraController _controller{_camera};
    std::unique_ptr<Gl> _gl;
    QString _glDescription;
    std::uint64_t _frameCount = 0;
    double _frameMs = 0.0;
    bool _framedOnce = false;
    bool _rightHeld = false;
    bool _grabbing = false;
    std::optional<glm::dvec3> _gizmoOrigin;
    int _gizmoAxis = -1;
    render::GizmoTips _gizmoTips = render::GizmoTips::Squares;
    bool _gizmoHeld = false;  // the left button went down on a handle
    QPointF _cursorPx;        // the cursor's last position in the view, device pixels
};

}  // namespace nb::viewer::ui
