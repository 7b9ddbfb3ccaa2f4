#include "viewer/tools/transform_gizmo.h"

#include "viewer/input/picking.h"

#include <glm/geometric.hpp>

namespace nb::viewer::tools {
namespace {

std::optional<glm::vec2> pixelOf(const PickView& view, glm::dvec3 world) {
    const auto px = input::projectToPixel(view.clipFromWorld, glm::vec3(world), view.viewportPx);
    if (!px) {
        return std::nullopt;
    }
    return glm::vec2(px->x, px->y);
}

// Distance from `p` to the segment a-b, in pixels.
float distanceToSegment(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const glm::vec2 ab = b - a;
    const float lengthSquared = glm::dot(ab, ab);
    const float t =
        lengthSquared > 0.0f ? glm::clamp(glm::dot(p - a, ab) / lengthSquared, 0.0f, 1.0f) : 0.0f;
    return glm::length(p - (a + t * ab));
}

}  // namespace

std::optional<TransformGizmo::Placement> TransformGizmo::place(const PickView& view,
                                                               glm::dvec3 originWorld) {
    // The world length that kLengthPx covers at the origin's depth: the ray through the
    // pixel kLengthPx beside the origin's meets the plane through the origin facing the eye.
    const auto originPx = pixelOf(view, originWorld);
    if (!originPx) {
        return std::nullopt;
    }
    const auto ray = input::rayThroughPixel(
        view.clipFromWorld, *originPx + glm::vec2(kLengthPx, 0.0f), view.viewportPx);
    if (!ray) {
        return std::nullopt;
    }
    const auto beside = input::intersectPlane(*ray, glm::vec3(originWorld), view.viewDirection);
    if (!beside) {
        return std::nullopt;
    }
    const double length = glm::length(glm::dvec3(*beside) - originWorld);
    if (!(length > 0.0)) {
        return std::nullopt;
    }
    return Placement{originWorld, length};
}

std::optional<glm::vec2> TransformGizmo::tipPx(const PickView& view, const Placement& placement,
                                               int axis) {
    glm::dvec3 tip = placement.originWorld;
    tip[axis] += placement.lengthWorld;
    return pixelOf(view, tip);
}

std::optional<int> TransformGizmo::handleAt(const PickView& view, const Placement& placement,
                                            glm::vec2 cursorPx) {
    const auto originPx = pixelOf(view, placement.originWorld);
    if (!originPx) {
        return std::nullopt;
    }
    std::optional<int> nearest;
    float nearestPx = kGraspPx;
    for (int axis = 0; axis < 3; ++axis) {
        const auto tip = tipPx(view, placement, axis);
        if (!tip || glm::length(*tip - *originPx) < 2.0f * kGraspPx) {
            continue;  // seen end-on: no handle to grasp
        }
        // The part near the origin belongs to no axis: every handle starts there.
        const glm::vec2 from = *originPx + (*tip - *originPx) * 0.2f;
        const float distance = distanceToSegment(cursorPx, from, *tip);
        if (distance <= nearestPx) {
            nearest = axis;
            nearestPx = distance;
        }
    }
    return nearest;
}

}  // namespace nb::viewer::tools
