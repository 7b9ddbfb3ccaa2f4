// The renderer's headers bring no GL declarations (GL stays inside render's sources), so
// Qt's OpenGL headers may come in any order.
#include "viewer/render/offscreen_renderer.h"
#include "viewer/render/renderer.h"
#include "viewer/scene/scene_grid.h"
#include "viewer/scene/scene_sync.h"

#include "viewer/ui/render_view.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QElapsedTimer>
#include <QMimeData>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>

#include "viewer/world/world.h"

namespace nb::viewer::ui {

struct RenderView::Gl {
    render::Renderer renderer;
    render::RenderScene scene;
    scene::SceneSync sync{scene};
    // With multisampling the frame is drawn here and resolved into the widget's own
    // framebuffer (QOpenGLWidget's format cannot change once shown; this can).
    render::OffscreenFramebuffer multisampled;
};

namespace {

input::Modifiers modifiersOf(Qt::KeyboardModifiers modifiers) {
    input::Modifiers result;
    result.shift = modifiers & Qt::ShiftModifier;
    result.control = modifiers & Qt::ControlModifier;
    result.alt = modifiers & Qt::AltModifier;
    return result;
}

std::uint32_t modifierBitsOf(Qt::KeyboardModifiers modifiers) {
    std::uint32_t bits = 0;
    bits |= (modifiers & Qt::ShiftModifier) ? kModifierShift : 0u;
    bits |= (modifiers & Qt::ControlModifier) ? kModifierCtrl : 0u;
    bits |= (modifiers & Qt::AltModifier) ? kModifierAlt : 0u;
    return bits;
}

MouseButton eventButtonOf(Qt::MouseButton button) {
    switch (button) {
        case Qt::LeftButton:
            return MouseButton::Left;
        case Qt::RightButton:
            return MouseButton::Right;
        case Qt::MiddleButton:
            return MouseButton::Middle;
        default:
            return MouseButton::None;
    }
}

std::optional<input::MouseButton> buttonOf(Qt::MouseButton button) {
    switch (button) {
        case Qt::LeftButton:
            return input::MouseButton::Left;
        case Qt::MiddleButton:
            return input::MouseButton::Middle;
        case Qt::RightButton:
            return input::MouseButton::Right;
        default:
            return std::nullopt;
    }
}

// Numpad keys arrive as digits with the keypad modifier; with Shift held, X11 turns them
// into their navigation meanings (KP_7 -> Home, ...), so both spellings are accepted.
std::optional<std::pair<input::CameraKey, bool>> numpadKey(const QKeyEvent& event) {
    const bool keypad = event.modifiers() & Qt::KeypadModifier;
    const bool shift = event.modifiers() & Qt::ShiftModifier;
    if (keypad) {
        switch (event.key()) {
            case Qt::Key_1:
                return std::pair{input::CameraKey::Numpad1, shift};
            case Qt::Key_3:
                return std::pair{input::CameraKey::Numpad3, shift};
            case Qt::Key_7:
                return std::pair{input::CameraKey::Numpad7, shift};
            case Qt::Key_5:
                return std::pair{input::CameraKey::Numpad5, shift};
            case Qt::Key_End:
                return std::pair{input::CameraKey::Numpad1, true};
            case Qt::Key_PageDown:
                return std::pair{input::CameraKey::Numpad3, true};
            case Qt::Key_Home:
                return std::pair{input::CameraKey::Numpad7, true};
            case Qt::Key_Clear:
                return std::pair{input::CameraKey::Numpad5, true};
            default:
                break;
        }
    }
    if (event.key() == Qt::Key_Home) {
        return std::pair{input::CameraKey::Frame, false};
    }
    return std::nullopt;
}

// The world axis a key chooses during a grab (X, Y, Z without Ctrl or Alt), or -1.
int grabAxisOf(const QKeyEvent& event) {
    if (event.modifiers() & (Qt::ControlModifier | Qt::AltModifier)) {
        return -1;
    }
    switch (event.key()) {
        case Qt::Key_X:
            return 0;
        case Qt::Key_Y:
            return 1;
        case Qt::Key_Z:
            return 2;
        default:
            return -1;
    }
}

// The character a key types into a grab's number ('\b' for Backspace), or 0.
char grabCharacterOf(const QKeyEvent& event) {
    if (event.modifiers() & (Qt::ControlModifier | Qt::AltModifier)) {
        return 0;
    }
    const int key = event.key();
    if (key >= Qt::Key_0 && key <= Qt::Key_9) {
        return char('0' + (key - Qt::Key_0));
    }
    switch (key) {
        case Qt::Key_Period:
            return '.';
        case Qt::Key_Minus:
            return '-';
        case Qt::Key_Backspace:
            return '\b';
        default:
            return 0;
    }
}

}  // namespace

RenderView::RenderView(const World& world, QWidget* parent)
    : QOpenGLWidget(parent), _world(&world) {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    setFormat(format);
    setFocusPolicy(Qt::StrongFocus);
    setAcceptDrops(true);
    setMouseTracking(true);  // moves without a button held reach the active operator
    setMinimumSize(160, 120);
}

RenderView::~RenderView() {
    if (context() != nullptr) {
        // QOpenGLWidget's destructor destroys the context after this object is gone.
        disconnect(context(), nullptr, this, nullptr);
    }
    if (_gl && context() != nullptr) {
        makeCurrent();
        releaseGl();
        doneCurrent();
    }
}

bool RenderView::isRendererReady() const {
    return _gl && _gl->renderer.isInitialized();
}

void RenderView::releaseGl() {
    if (!_gl) {
        return;
    }
    _gl->scene.releaseGl();
    _gl->renderer.releaseGl();
    _gl->multisampled.release();
    _gl->sync.invalidate();
}

void RenderView::releaseGlOfDyingContext() {
    makeCurrent();
    releaseGl();
    doneCurrent();
}

glm::ivec2 RenderView::devicePixels() const {
    const qreal ratio = devicePixelRatioF();
    return {std::max(1, int(width() * ratio)), std::max(1, int(height() * ratio))};
}

void RenderView::initializeGL() {
    if (!_gl) {
        _gl = std::make_unique<Gl>();
    }
    // A re-parented widget gets a new context: the old one's objects go with it.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
            &RenderView::releaseGlOfDyingContext, Qt::UniqueConnection);
    std::string error;
    if (!_gl->renderer.initialize(error)) {
        emit renderError(QString::fromStdString("renderer: " + error));
    }
    const render::GlLimits limits = render::Renderer::queryLimits();
    _glDescription = QString::fromStdString(limits.renderer + ", " + limits.version);
    _maxSamples = limits.maxSamples;
}

void RenderView::resizeGL(int, int) {
    _controller.setViewportSize(devicePixels());
}

void RenderView::paintGL() {
    if (!_gl || _renderingScreenshot) {
        return;  // a screenshot's tiles use the scene as it was when they began
    }
    QElapsedTimer clock;
    clock.start();
    if (!_framedOnce && !_world->meshes().empty()) {
        // The first content (not an empty mesh) gets framed, flat content seen along its
        // normal; later the user's view stays.
        const input::Bounds bounds = scene::SceneSync::worldBounds(*_world);
        if (!bounds.isEmpty()) {
            _framedOnce = true;
            const glm::ivec2 px = devicePixels();
            _camera.frameContent(bounds, float(px.x) / float(std::max(px.y, 1)));
            emit cameraChanged();
        }
    }
    _gl->sync.setDefaultShading(_defaultShading);
    if (_highlightsChanged) {
        _highlightsChanged = false;
        _gl->sync.setHighlights(_highlights);
    }
    _gl->sync.update(*_world);
    const glm::ivec2 size = devicePixels();
    render::FrameParams params;
    params.viewFromWorld = _camera.viewFromWorld();
    params.clipFromView = _camera.clipFromView(float(size.x) / float(size.y));
    params.viewportPx = size;
    params.background = _background;
    params.lighting = _lighting;
    if (_gridVisible) {
        params.grid = scene::sceneGrid(*_world, _camera.upAxis());
    }
    if (const auto gizmo = gizmoPlacement()) {
        params.gizmo = render::GizmoOverlay{glm::vec3(gizmo->originWorld),
                                            float(gizmo->lengthWorld), _gizmoAxis, _gizmoTips};
    }
    const bool multisampled = bindMultisampledTarget(size);
    _gl->renderer.render(_gl->scene, params);
    if (multisampled) {
        _gl->multisampled.resolveInto(defaultFramebufferObject());
    }
    ++_frameCount;
    const double ms = double(clock.nsecsElapsed()) / 1e6;
    _frameMs = _frameCount == 1 ? ms : 0.8 * _frameMs + 0.2 * ms;
}

bool RenderView::bindMultisampledTarget(glm::ivec2 sizePx) {
    const int samples = std::min(_samples, _maxSamples);
    if (samples <= 0) {
        _gl->multisampled.release();
        return false;
    }
    if (_gl->multisampled.size() != sizePx || _gl->multisampled.samples() != samples) {
        std::string error;
        if (!_gl->multisampled.create(sizePx, samples, error)) {
            // Drawn without multisampling; say why once per failed size.
            emit renderError(QString::fromStdString("r_msaa " + std::to_string(samples) + ": " +
                                                    error + "; drawing without multisampling"));
            _samples = 0;
            return false;
        }
    }
    _gl->multisampled.bind();
    return true;
}

void RenderView::setSamples(int samples) {
    samples = std::max(samples, 0);
    if (samples == _samples) {
        return;
    }
    _samples = samples;
    update();
}

void RenderView::setHighlights(std::map<MeshKey, scene::ElementHighlight> highlights) {
    _highlights = std::move(highlights);
    _highlightsChanged = true;
    update();
}

void RenderView::setWorld(const World& world) {
    if (&world == _world) {
        return;
    }
    _world = &world;
    if (_gl && context() != nullptr && isValid()) {
        // Another world's meshes share keys with this one's: start the scene afresh.
        makeCurrent();
        _gl->scene.clear();
        _gl->sync.invalidate();
        doneCurrent();
    }
    update();
}

void RenderView::setGridVisible(bool visible) {
    _gridVisible = visible;
    update();
}

const render::FrameStats& RenderView::lastFrame() const {
    static const render::FrameStats none;
    return _gl ? _gl->renderer.lastFrame() : none;
}

void RenderView::frameScene() {
    _controller.setSceneBounds(scene::SceneSync::worldBounds(*_world));
    _controller.setViewportSize(devicePixels());
    _controller.key(input::CameraKey::Frame, {});
    emit cameraChanged();
    update();
}

std::optional<render::RgbaImage> RenderView::renderScreenshot(
    glm::ivec2 sizePx, std::string& error,
    const std::function<bool(int done, int total)>& progress) {
    if (!_gl || context() == nullptr || !isValid()) {
        error = "the render view has no GL context yet (the window was never shown)";
        return std::nullopt;
    }
    if (sizePx.x <= 0 || sizePx.y <= 0) {
        sizePx = devicePixels();
    }
    makeCurrent();
    _gl->sync.setDefaultShading(_defaultShading);
    if (_highlightsChanged) {
        _highlightsChanged = false;
        _gl->sync.setHighlights(_highlights);
    }
    _gl->sync.update(*_world);
    render::FrameParams params;
    params.viewFromWorld = _camera.viewFromWorld();
    params.clipFromView = _camera.clipFromView(float(sizePx.x) / float(sizePx.y));
    params.background = _background;
    params.lighting = _lighting;
    if (_gridVisible) {
        params.grid = scene::sceneGrid(*_world, _camera.upAxis());
    }
    // Lines and points keep their on-screen size relative to the image height.
    params.pixelScale = std::max(1.0f, float(sizePx.y) / float(devicePixels().y));
    render::OffscreenOptions options;
    options.samples = _samples;
    options.maxTilePx = _screenshotTilePx;
    if (progress) {
        options.progress = [this, &progress](int done, int total) {
            const bool goOn = progress(done, total);  // may run the event loop
            makeCurrent();
            return goOn;
        };
    }
    _renderingScreenshot = true;
    auto image = render::renderImage(_gl->renderer, _gl->scene, params, sizePx, options, error);
    _renderingScreenshot = false;
    doneCurrent();
    update();
    return image;
}

scene::SvgView RenderView::svgView(glm::ivec2 sizePx) const {
    if (sizePx.x <= 0 || sizePx.y <= 0) {
        sizePx = devicePixels();
    }
    scene::SvgView view;
    view.viewFromWorld = _camera.viewFromWorld();
    view.clipFromView = _camera.clipFromView(float(sizePx.x) / float(sizePx.y));
    view.sizePx = sizePx;
    view.pixelScale = std::max(1.0f, float(sizePx.y) / float(devicePixels().y));
    view.background = _background;
    view.lighting = _lighting;
    return view;
}

void RenderView::setBackground(const render::Background& background) {
    _background = background;
    update();
}

void RenderView::setLighting(const render::Lighting& lighting) {
    _lighting = lighting;
    update();
}

void RenderView::setDefaultShading(ShadingMode mode) {
    _defaultShading = mode;
    update();
}

void RenderView::setGizmo(std::optional<glm::dvec3> originWorld, int highlightedAxis,
                          render::GizmoTips tips) {
    if (originWorld != _gizmoOrigin || highlightedAxis != _gizmoAxis || tips != _gizmoTips) {
        _gizmoOrigin = originWorld;
        _gizmoAxis = highlightedAxis;
        _gizmoTips = tips;
        update();
    }
}

std::optional<tools::TransformGizmo::Placement> RenderView::gizmoPlacement() const {
    if (!_gizmoOrigin) {
        return std::nullopt;
    }
    return tools::TransformGizmo::place(pickView(), *_gizmoOrigin);
}

tools::PickView RenderView::pickView() const {
    const glm::ivec2 size = devicePixels();
    tools::PickView view;
    view.clipFromWorld =
        _camera.clipFromView(float(size.x) / float(size.y)) * _camera.viewFromWorld();
    view.viewportPx = size;
    view.viewDirection = _camera.forward();
    return view;
}

void RenderView::reportMouse(MouseAction action, MouseButton button,
                             Qt::KeyboardModifiers modifiers, QPointF position, double wheelDelta) {
    MouseEventData forwarded;
    forwarded.action = action;
    forwarded.button = button;
    forwarded.modifiers = modifierBitsOf(modifiers);
    const QPointF device = position * devicePixelRatioF();
    forwarded.x = device.x();
    forwarded.y = device.y();
    forwarded.wheelDelta = wheelDelta;
    emit operatorMouse(forwarded);
}

void RenderView::reportKey(KeyAction action, const QKeyEvent& event) {
    KeyEventData forwarded;
    forwarded.action = action;
    forwarded.key = std::uint32_t(event.key());
    forwarded.text = event.text().toStdString();
    forwarded.modifiers = modifierBitsOf(event.modifiers());
    forwarded.autoRepeat = event.isAutoRepeat();
    emit operatorKey(forwarded);
}

void RenderView::mousePressEvent(QMouseEvent* event) {
    const auto button = buttonOf(event->button());
    const QPointF position = event->position() * devicePixelRatioF();
    if (_grabbing && (event->button() == Qt::LeftButton || event->button() == Qt::RightButton)) {
        emit grabEnded(event->button() == Qt::LeftButton);  // the click belongs to the grab
        event->accept();
        return;
    }
    if (event->button() != Qt::LeftButton) {
        reportMouse(MouseAction::Press, eventButtonOf(event->button()), event->modifiers(),
                    event->position());
    }
    if (event->button() == Qt::LeftButton && !_rightHeld) {
        const auto gizmo = gizmoPlacement();
        const auto axis = gizmo
                              ? tools::TransformGizmo::handleAt(
                                    pickView(), *gizmo, {float(position.x()), float(position.y())})
                              : std::nullopt;
        if (axis) {
            _gizmoHeld = true;
            emit gizmoPressed(position, *axis);
            event->accept();
            return;
        }
    }
    if (event->button() == Qt::RightButton) {
        _rightHeld = true;
        emit rightPressed(position, event->modifiers() & Qt::ShiftModifier);
        event->accept();
        return;
    }
    if (button && _controller.press(*button, modifiersOf(event->modifiers()),
                                    {float(position.x()), float(position.y())})) {
        event->accept();
        return;
    }
    QOpenGLWidget::mousePressEvent(event);
}

void RenderView::mouseMoveEvent(QMouseEvent* event) {
    const QPointF position = event->position() * devicePixelRatioF();
    _cursorPx = position;
    if (!(event->buttons() & Qt::LeftButton)) {
        const MouseButton held = (event->buttons() & Qt::RightButton)    ? MouseButton::Right
                                 : (event->buttons() & Qt::MiddleButton) ? MouseButton::Middle
                                                                         : MouseButton::None;
        reportMouse(MouseAction::Move, held, event->modifiers(), event->position());
    }
    const bool snap = event->modifiers() & Qt::ControlModifier;
    if (_grabbing) {
        emit grabMoved(position, snap);
        return;
    }
    if (_rightHeld) {
        emit rightDragged(position, snap);
        return;
    }
    if (_controller.move({float(position.x()), float(position.y())})) {
        emit cameraChanged();
        update();
    }
}

void RenderView::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() != Qt::LeftButton) {
        reportMouse(MouseAction::Release, eventButtonOf(event->button()), event->modifiers(),
                    event->position());
    }
    if (event->button() == Qt::RightButton && _rightHeld) {
        _rightHeld = false;
        emit rightReleased();
        return;
    }
    if (event->button() == Qt::LeftButton && _gizmoHeld) {
        _gizmoHeld = false;
        if (_grabbing) {
            emit grabEnded(true);
        }
        return;
    }
    if (const auto button = buttonOf(event->button())) {
        _controller.release(*button);
    }
}

void RenderView::mouseDoubleClickEvent(QMouseEvent* event) {
    if (event->button() == Qt::LeftButton) {
        QOpenGLWidget::mouseDoubleClickEvent(event);  // a second press for the camera
        return;
    }
    reportMouse(MouseAction::DoubleClick, eventButtonOf(event->button()), event->modifiers(),
                event->position());
    event->accept();
}

void RenderView::wheelEvent(QWheelEvent* event) {
    // One notch is 120 eighths of a degree; touchpads send fractions.
    const float notches = float(event->angleDelta().y()) / 120.0f;
    if (notches != 0.0f) {
        reportMouse(MouseAction::Wheel, MouseButton::None, event->modifiers(), event->position(),
                    notches);
        _controller.wheel(notches);
        emit cameraChanged();
        update();
    }
    event->accept();
}

bool RenderView::event(QEvent* event) {
    // During a grab its keys are the grab's, not the menus' (X would delete the mesh).
    if (event->type() == QEvent::ShortcutOverride && (_grabbing || _rightHeld)) {
        const auto* key = static_cast<QKeyEvent*>(event);
        if (grabCharacterOf(*key) || grabAxisOf(*key) >= 0) {
            event->accept();
            return true;
        }
    }
    return QOpenGLWidget::event(event);
}

bool RenderView::grabKeyPressed(const QKeyEvent& event) {
    if (!_grabbing && !_rightHeld) {
        return false;
    }
    if (const int axis = grabAxisOf(event); axis >= 0) {
        emit grabAxis(axis);
        return true;
    }
    if (const char character = grabCharacterOf(event)) {
        emit grabTyped(character);
        return true;
    }
    return false;
}

void RenderView::keyPressEvent(QKeyEvent* event) {
    const int pressed = event->key();
    if (_grabbing &&
        (pressed == Qt::Key_Escape || pressed == Qt::Key_Return || pressed == Qt::Key_Enter)) {
        emit grabEnded(pressed != Qt::Key_Escape);
        event->accept();
        return;
    }
    if (grabKeyPressed(*event)) {
        event->accept();
        return;
    }
    if ((pressed == Qt::Key_1 || pressed == Qt::Key_2 || pressed == Qt::Key_3) &&
        !event->isAutoRepeat() &&
        !(event->modifiers() & (Qt::KeypadModifier | Qt::ControlModifier | Qt::AltModifier))) {
        emit gizmoModeKey(pressed == Qt::Key_1 ? 1 : pressed == Qt::Key_2 ? 2 : 3);
        event->accept();
        return;
    }
    if (pressed == Qt::Key_G && !event->isAutoRepeat() &&
        !(event->modifiers() & (Qt::ControlModifier | Qt::AltModifier))) {
        emit grabKey(_cursorPx);  // and the operator hears the key too
    }
    if (const auto key = numpadKey(*event)) {
        if (key->first == input::CameraKey::Frame) {
            frameScene();
        } else {
            input::Modifiers modifiers;
            modifiers.shift = key->second;
            _controller.key(key->first, modifiers);
            emit cameraChanged();
            update();
        }
        event->accept();
        return;
    }
    reportKey(KeyAction::Press, *event);
    QOpenGLWidget::keyPressEvent(event);
}

void RenderView::keyReleaseEvent(QKeyEvent* event) {
    if (!numpadKey(*event)) {
        reportKey(KeyAction::Release, *event);
    }
    QOpenGLWidget::keyReleaseEvent(event);
}

namespace {

QStringList localFiles(const QMimeData* data) {
    QStringList paths;
    if (data != nullptr) {
        for (const QUrl& url : data->urls()) {
            if (url.isLocalFile()) {
                paths << url.toLocalFile();
            }
        }
    }
    return paths;
}

}  // namespace

void RenderView::dragEnterEvent(QDragEnterEvent* event) {
    if (!localFiles(event->mimeData()).isEmpty()) {
        event->acceptProposedAction();
    }
}

void RenderView::dropEvent(QDropEvent* event) {
    const QStringList paths = localFiles(event->mimeData());
    if (!paths.isEmpty()) {
        event->acceptProposedAction();
        emit filesDropped(paths);
    }
}

}  // namespace nb::viewer::ui
