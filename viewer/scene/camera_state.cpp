#include "viewer/scene/camera_state.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace nb::viewer::scene {
namespace {

bool finite(const glm::dvec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

CameraState cameraStateOf(const input::Camera& camera) {
    CameraState state;
    state.eye = glm::dvec3(camera.eye());
    state.target = glm::dvec3(camera.target());
    state.up = glm::dvec3(camera.up());
    state.fovYDegrees = camera.fovYDegrees();
    state.orthographic = camera.isOrthographic();
    return state;
}

std::string applyCameraState(const CameraState& state, input::Camera& camera) {
    if (!finite(state.eye) || !finite(state.target) || !finite(state.up) ||
        !std::isfinite(state.fovYDegrees)) {
        return "camera values must be finite";
    }
    if (state.fovYDegrees <= 0.0 || state.fovYDegrees >= 180.0) {
        return "fov_y_degrees must lie in (0, 180)";
    }
    if (glm::length(state.target - state.eye) <= 1e-9) {
        return "camera eye and target coincide";
    }
    if (glm::length(state.up) <= 1e-12) {
        return "camera up vector is zero";
    }
    camera.setFovYDegrees(float(state.fovYDegrees));
    camera.setOrthographic(state.orthographic);
    camera.setLookAt(glm::vec3(state.eye), glm::vec3(state.target), glm::vec3(state.up));
    return {};
}

}  // namespace nb::viewer::scene
