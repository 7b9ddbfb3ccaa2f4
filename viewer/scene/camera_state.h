#pragma once

#include "viewer/input/camera.h"

#include "viewer/core/viewer_host.h"

#include <string>

namespace nb::viewer::scene {

/// The protocol's view of a camera (eye, target, up, field of view, projection).
CameraState cameraStateOf(const input::Camera& camera);

/// Applies `state` to `camera`. Returns an error message (and changes nothing) when a
/// value is not finite, the field of view is outside (0, 180) degrees or eye == target.
std::string applyCameraState(const CameraState& state, input::Camera& camera);

}  // namespace nb::viewer::scene
