#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <optional>
#include <span>

namespace nb::viewer::input {

/// A half-line in world space; `direction` is unit length.
struct Ray {
    glm::vec3 origin{0.0f};
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
};

/// The ray through the pixel `cursorPx` (from the viewport's top-left corner) for the
/// projection `clipFromWorld`; starts on the near plane. Works for perspective and
/// orthographic projections. Nothing when the matrix is singular.
std::optional<Ray> rayThroughPixel(const glm::mat4& clipFromWorld, glm::vec2 cursorPx,
                                   glm::ivec2 viewportPx);

/// Where `point` appears, in pixels from the top-left corner, and its NDC depth; nothing
/// when it lies behind the eye.
std::optional<glm::vec3> projectToPixel(const glm::mat4& clipFromWorld, const glm::vec3& point,
                                        glm::ivec2 viewportPx);

/// How a point is drawn relative to the cursor: its distance in pixels and its NDC depth.
struct PointHit {
    float distancePx = 0.0f;
    float depth = 2.0f;
};

/// `point`'s hit when it is drawn inside the view volume within `radiusPx` of `cursorPx`.
std::optional<PointHit> hitPoint(const glm::mat4& clipFromWorld, const glm::vec3& point,
                                 glm::vec2 cursorPx, glm::ivec2 viewportPx, float radiusPx);

/// Whether `hit` wins against `best`: nearer the cursor, or as near and nearer the eye.
bool beats(const PointHit& hit, const PointHit& best);

/// The index of the point drawn closest to `cursorPx`, within `radiusPx`; among equally
/// close points the one nearest the eye wins. Nothing when no point is that close.
std::optional<std::size_t> pickNearestPoint(std::span<const glm::vec3> worldPoints,
                                            const glm::mat4& clipFromWorld, glm::vec2 cursorPx,
                                            glm::ivec2 viewportPx, float radiusPx);

/// The distance along `ray` at which it hits the triangle (a, b, c), either side, or
/// nothing when it misses (Moeller-Trumbore).
std::optional<float> intersectTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b,
                                       const glm::vec3& c);

/// Where `ray` meets the plane through `point` with normal `normal`; nothing when the ray
/// runs parallel to it or points away from it.
std::optional<glm::vec3> intersectPlane(const Ray& ray, const glm::vec3& point,
                                        const glm::vec3& normal);

}  // namespace nb::viewer::input
