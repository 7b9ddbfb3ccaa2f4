#include "viewer/input/camera_controller.h"

#include <algorithm>
#include <cmath>

namespace nb::viewer::input {

bool CameraController::press(MouseButton button, Modifiers modifiers, glm::vec2 cursorPx) {
    if (_drag) {
        return false;  // one drag at a time; a second button does nothing
    }
    if (button == MouseButton::Middle || (button == MouseButton::Left && modifiers.shift)) {
        _drag = Drag{button, DragMode::Pan, cursorPx};
        return true;
    }
    if (button == MouseButton::Left) {
        _drag = Drag{button, DragMode::Orbit, cursorPx};
        return true;
    }
    return false;
}

bool CameraController::move(glm::vec2 cursorPx) {
    if (!_drag) {
        return false;
    }
    const glm::vec2 delta = cursorPx - _drag->lastPx;
    _drag->lastPx = cursorPx;
    if (delta == glm::vec2(0.0f)) {
        return false;
    }
    if (_drag->mode == DragMode::Orbit) {
        // Dragging right turns the scene right (the camera goes left round it); dragging
        // down tilts the scene towards the viewer.
        _camera.orbit(-delta.x * orbitRadPerPx, -delta.y * orbitRadPerPx);
    } else {
        // The point under the cursor stays under the cursor (at the target's depth).
        const float scale = _camera.worldPerPixelAtTarget(static_cast<float>(_viewportPx.y));
        _camera.pan(glm::vec2(-delta.x, delta.y) * scale);
    }
    return true;
}

void CameraController::release(MouseButton button) {
    if (_drag && _drag->button == button) {
        _drag.reset();
    }
}

void CameraController::wheel(float notches) {
    if (std::isfinite(notches) && notches != 0.0f) {
        _camera.zoom(std::pow(zoomPerNotch, notches));
    }
}

bool CameraController::key(CameraKey key, Modifiers modifiers) {
    switch (key) {
        case CameraKey::Numpad1:
            _camera.setStandardView(modifiers.shift ? StandardView::Back : StandardView::Front);
            return true;
        case CameraKey::Numpad3:
            _camera.setStandardView(modifiers.shift ? StandardView::Left : StandardView::Right);
            return true;
        case CameraKey::Numpad7:
            _camera.setStandardView(modifiers.shift ? StandardView::Bottom : StandardView::Top);
            return true;
        case CameraKey::Numpad5:
            _camera.toggleProjection();
            return true;
        case CameraKey::Frame:
            _camera.frame(_sceneBounds, static_cast<float>(_viewportPx.x) /
                                            static_cast<float>(std::max(_viewportPx.y, 1)));
            return true;
        case CameraKey::Reset:
            _camera.reset();
            return true;
    }
    return false;
}

}  // namespace nb::viewer::input
