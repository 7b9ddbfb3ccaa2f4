#include "viewer/input/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace nb::viewer::input {
namespace {

// The orientation whose camera looks along `forward` with `up` as screen up.
glm::quat orientationLookingAlong(glm::vec3 forward, glm::vec3 up) {
    forward = glm::normalize(forward);
    glm::vec3 right = glm::cross(forward, up);
    if (glm::length(right) < 1e-6f) {
        // Up parallel to the view: any perpendicular will do.
        right = glm::cross(forward,
                           std::abs(forward.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0));
    }
    right = glm::normalize(right);
    const glm::vec3 trueUp = glm::cross(right, forward);
    glm::mat3 worldFromCamera(right, trueUp, -forward);
    return glm::normalize(glm::quat_cast(worldFromCamera));
}

glm::vec3 upVector(UpAxis axis) {
    return axis == UpAxis::Z ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
}

}  // namespace

void Bounds::add(const glm::vec3& point) {
    if (isEmpty()) {
        min = max = point;
        return;
    }
    min = glm::min(min, point);
    max = glm::max(max, point);
}

Camera::Camera() {
    reset();
}

void Camera::reset() {
    _target = glm::vec3(0.0f);
    _distance = 5.0f;
    _fovYDegrees = 40.0f;
    _orthographic = false;
    _sceneRadius = 1.0f;
    // From the front: along +Y standing on Z, along -Z standing on Y.
    const glm::vec3 front = _upAxis == UpAxis::Z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
    _orientation = orientationLookingAlong(front, upVector(_upAxis));
    orbit(glm::radians(30.0f), glm::radians(-25.0f));
}

void Camera::setUpAxis(UpAxis axis) {
    _upAxis = axis;
    reset();
}

glm::vec3 Camera::forward() const {
    return _orientation * glm::vec3(0.0f, 0.0f, -1.0f);
}
glm::vec3 Camera::up() const {
    return _orientation * glm::vec3(0.0f, 1.0f, 0.0f);
}
glm::vec3 Camera::right() const {
    return _orientation * glm::vec3(1.0f, 0.0f, 0.0f);
}
glm::vec3 Camera::eye() const {
    return _target - forward() * _distance;
}

glm::mat4 Camera::viewFromWorld() const {
    const glm::mat4 rotation = glm::mat4_cast(glm::conjugate(_orientation));
    return rotation * glm::translate(glm::mat4(1.0f), -eye());
}

glm::mat4 Camera::clipFromView(float aspect) const {
    aspect = aspect > 0.0f && std::isfinite(aspect) ? aspect : 1.0f;
    const float depthRange = std::max(_sceneRadius * 2.0f, _distance);
    const float farPlane = _distance + depthRange * 2.0f;
    if (_orthographic) {
        const float halfHeight = _distance * std::tan(glm::radians(_fovYDegrees) * 0.5f);
        const float halfWidth = halfHeight * aspect;
        // Orthographic has no near-plane singularity: put the near plane behind the eye
        // so nothing in the scene is cut when zoomed in close.
        return glm::ortho(-halfWidth, halfWidth, -halfHeight, halfHeight, -depthRange * 2.0f,
                          farPlane);
    }
    const float nearPlane = std::max(_distance * 1e-3f, farPlane * 1e-5f);
    return glm::perspective(glm::radians(_fovYDegrees), aspect, nearPlane, farPlane);
}

void Camera::orbit(float yawRad, float pitchRad) {
    const glm::quat yaw = glm::angleAxis(yawRad, upVector(_upAxis));
    const glm::quat pitch = glm::angleAxis(pitchRad, right());
    _orientation = glm::normalize(yaw * pitch * _orientation);
}

void Camera::pan(const glm::vec2& deltaInView) {
    _target += right() * deltaInView.x + up() * deltaInView.y;
}

void Camera::zoom(float factor) {
    if (!(factor > 0.0f) || !std::isfinite(factor)) {
        return;
    }
    _distance = std::clamp(_distance / factor, 1e-4f, 1e7f);
}

void Camera::frame(const Bounds& bounds, float aspect) {
    Bounds box = bounds;
    if (box.isEmpty()) {
        box.min = glm::vec3(-0.5f);
        box.max = glm::vec3(0.5f);
    }
    _target = (box.min + box.max) * 0.5f;
    _sceneRadius = std::max(glm::length(box.max - box.min) * 0.5f, 1e-3f);
    const float halfFovY = glm::radians(_fovYDegrees) * 0.5f;
    const float halfFovX = std::atan(std::tan(halfFovY) * (aspect > 0.0f ? aspect : 1.0f));
    const float halfFov = std::min(halfFovX, halfFovY);
    // 10 % margin around the bounding sphere.
    _distance = _sceneRadius * 1.1f / std::sin(halfFov);
}

void Camera::frameContent(const Bounds& bounds, float aspect) {
    if (!bounds.isEmpty()) {
        const glm::vec3 extent = bounds.max - bounds.min;
        const float largest = std::max({extent.x, extent.y, extent.z});
        int flat = -1;
        for (int axis = 0; axis < 3; ++axis) {
            if (largest > 0.0f && extent[axis] <= largest * 1e-4f)
                flat = flat < 0 ? axis : 3;  // flat in two axes: a line, seen as it is
        }
        if (flat >= 0 && flat < 3) {
            glm::vec3 normal(0.0f);
            normal[flat] = 1.0f;
            const glm::vec3 up = upVector(_upAxis);
            // Seen from above (the normal is the up axis), north is up on screen: +Y when
            // standing on Z, -Z when standing on Y.
            const glm::vec3 north = _upAxis == UpAxis::Z ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
            const glm::vec3 screenUp = std::abs(glm::dot(normal, up)) > 0.5f ? north : up;
            // Looking against the normal: a z = 0 plane is seen from +Z, as drawn on paper.
            _orientation = orientationLookingAlong(-normal, screenUp);
        }
    }
    frame(bounds, aspect);
}

void Camera::setStandardView(StandardView view) {
    switch (view) {
        case StandardView::Front:
            _orientation = orientationLookingAlong({0, 1, 0}, {0, 0, 1});
            break;
        case StandardView::Back:
            _orientation = orientationLookingAlong({0, -1, 0}, {0, 0, 1});
            break;
        case StandardView::Right:
            _orientation = orientationLookingAlong({-1, 0, 0}, {0, 0, 1});
            break;
        case StandardView::Left:
            _orientation = orientationLookingAlong({1, 0, 0}, {0, 0, 1});
            break;
        case StandardView::Top:
            _orientation = orientationLookingAlong({0, 0, -1}, {0, 1, 0});
            break;
        case StandardView::Bottom:
            _orientation = orientationLookingAlong({0, 0, 1}, {0, -1, 0});
            break;
    }
}

void Camera::setFovYDegrees(float degrees) {
    if (std::isfinite(degrees)) {
        _fovYDegrees = std::clamp(degrees, 1.0f, 170.0f);
    }
}

void Camera::setLookAt(const glm::vec3& eyePoint, const glm::vec3& targetPoint,
                       const glm::vec3& upDirection) {
    glm::vec3 direction = targetPoint - eyePoint;
    float length = glm::length(direction);
    if (!(length > 1e-9f) || !std::isfinite(length)) {
        direction = forward();
        length = _distance;
    }
    _target = targetPoint;
    _distance = length;
    _orientation = orientationLookingAlong(direction / length, upDirection);
}

float Camera::worldPerPixelAtTarget(float heightPx) const {
    const float viewHeight = 2.0f * _distance * std::tan(glm::radians(_fovYDegrees) * 0.5f);
    return viewHeight / std::max(heightPx, 1.0f);
}

}  // namespace nb::viewer::input
