#pragma once

#include "viewer/input/camera.h"

#include <glm/vec2.hpp>

#include <optional>

namespace nb::viewer::input {

enum class MouseButton { Left, Middle, Right };

/// The modifier keys held during an input event.
struct Modifiers {
    bool shift = false;
    bool control = false;
    bool alt = false;
};

/// The keys the camera reacts to (the host maps its toolkit's keys to these).
enum class CameraKey {
    Numpad1,  ///< front (Shift: back)
    Numpad3,  ///< right (Shift: left)
    Numpad7,  ///< top (Shift: bottom)
    Numpad5,  ///< toggle perspective / orthographic
    Frame,    ///< frame the scene (Home)
    Reset,    ///< the default camera
};

/// Turns mouse and key input into camera motion, like Blender's viewport: left drag
/// orbits, middle drag or Shift + left drag pans, the wheel zooms, numpad keys choose
/// standard views. Positions are in pixels from the viewport's top-left corner. Knows no
/// toolkit; the render view forwards its events here.
class CameraController {
public:
    explicit CameraController(Camera& camera) : _camera(camera) {}

    void setViewportSize(glm::ivec2 sizePx) { _viewportPx = sizePx; }
    glm::ivec2 viewportSize() const { return _viewportPx; }
    /// The scene box used by CameraKey::Frame.
    void setSceneBounds(const Bounds& bounds) { _sceneBounds = bounds; }

    /// Starts a drag. Returns true when the button drives the camera (right is not ours).
    bool press(MouseButton button, Modifiers modifiers, glm::vec2 cursorPx);
    /// Continues a drag. Returns true when the camera changed.
    bool move(glm::vec2 cursorPx);
    void release(MouseButton button);
    bool isDragging() const { return _drag.has_value(); }

    /// Zooms by wheel notches (positive: towards the scene).
    void wheel(float notches);
    /// Returns true when the key changed the camera.
    bool key(CameraKey key, Modifiers modifiers);

    /// Radians of orbit per pixel of drag.
    float orbitRadPerPx = 0.008f;
    /// Distance factor per wheel notch.
    float zoomPerNotch = 1.15f;

private:
    enum class DragMode { Orbit, Pan };
    struct Drag {
        MouseButton button;
        DragMode mode;
        glm::vec2 lastPx;
    };

    Camera& _camera;
    glm::ivec2 _viewportPx{1, 1};
    Bounds _sceneBounds;
    std::optional<Drag> _drag;
};

}  // namespace nb::viewer::input
