#pragma once
// The ground grid (r_grid) for a world: sized to what the world holds, in the plane of the
// camera's up axis. Shared by the window and the headless host.

#include "viewer/input/camera.h"
#include "viewer/render/frame_look.h"
#include "viewer/scene/scene_sync.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace nb::viewer::scene {

/// A visible grid reaching past the world's content (a unit grid for an empty world).
inline render::Grid sceneGrid(const World& world, input::UpAxis up) {
    const input::Bounds bounds = SceneSync::worldBounds(world);
    float extent = 1.0f;
    if (!bounds.isEmpty()) {
        extent = std::max({glm::length(bounds.min), glm::length(bounds.max), 1e-3f});
    }
    return render::gridFor(extent, up == input::UpAxis::Y ? 1 : 2);
}

}  // namespace nb::viewer::scene
