#include "viewer/input/picking.h"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <cmath>

namespace nb::viewer::input {

std::optional<Ray> rayThroughPixel(const glm::mat4& clipFromWorld, glm::vec2 cursorPx,
                                   glm::ivec2 viewportPx) {
    if (viewportPx.x <= 0 || viewportPx.y <= 0 ||
        std::abs(glm::determinant(clipFromWorld)) < 1e-30f) {
        return std::nullopt;
    }
    const glm::mat4 worldFromClip = glm::inverse(clipFromWorld);
    const float ndcX = (cursorPx.x + 0.5f) / static_cast<float>(viewportPx.x) * 2.0f - 1.0f;
    const float ndcY = 1.0f - (cursorPx.y + 0.5f) / static_cast<float>(viewportPx.y) * 2.0f;
    glm::vec4 nearPoint = worldFromClip * glm::vec4(ndcX, ndcY, -1.0f, 1.0f);
    glm::vec4 farPoint = worldFromClip * glm::vec4(ndcX, ndcY, 1.0f, 1.0f);
    if (nearPoint.w == 0.0f || farPoint.w == 0.0f) {
        return std::nullopt;
    }
    const glm::vec3 from = glm::vec3(nearPoint) / nearPoint.w;
    const glm::vec3 to = glm::vec3(farPoint) / farPoint.w;
    const glm::vec3 direction = to - from;
    const float length = glm::length(direction);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        return std::nullopt;
    }
    return Ray{from, direction / length};
}

std::optional<glm::vec3> projectToPixel(const glm::mat4& clipFromWorld, const glm::vec3& point,
                                        glm::ivec2 viewportPx) {
    const glm::vec4 clip = clipFromWorld * glm::vec4(point, 1.0f);
    if (clip.w <= 0.0f) {
        return std::nullopt;
    }
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    return glm::vec3((ndc.x + 1.0f) * 0.5f * static_cast<float>(viewportPx.x),
                     (1.0f - ndc.y) * 0.5f * static_cast<float>(viewportPx.y), ndc.z);
}

std::optional<PointHit> hitPoint(const glm::mat4& clipFromWorld, const glm::vec3& point,
                                 glm::vec2 cursorPx, glm::ivec2 viewportPx, float radiusPx) {
    const auto projected = projectToPixel(clipFromWorld, point, viewportPx);
    if (!projected || projected->z < -1.0f || projected->z > 1.0f) {
        return std::nullopt;
    }
    const float distance = glm::length(glm::vec2(*projected) - cursorPx);
    if (distance > radiusPx) {
        return std::nullopt;
    }
    return PointHit{distance, projected->z};
}

bool beats(const PointHit& hit, const PointHit& best) {
    constexpr float kSamePx = 1e-4f;
    return hit.distancePx < best.distancePx - kSamePx ||
           (hit.distancePx <= best.distancePx + kSamePx && hit.depth < best.depth);
}

std::optional<std::size_t> pickNearestPoint(std::span<const glm::vec3> worldPoints,
                                            const glm::mat4& clipFromWorld, glm::vec2 cursorPx,
                                            glm::ivec2 viewportPx, float radiusPx) {
    std::optional<std::size_t> best;
    PointHit bestHit;
    for (std::size_t i = 0; i < worldPoints.size(); ++i) {
        const auto hit = hitPoint(clipFromWorld, worldPoints[i], cursorPx, viewportPx, radiusPx);
        if (hit && (!best || beats(*hit, bestHit))) {
            best = i;
            bestHit = *hit;
        }
    }
    return best;
}

std::optional<float> intersectTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b,
                                       const glm::vec3& c) {
    const glm::vec3 ab = b - a;
    const glm::vec3 ac = c - a;
    const glm::vec3 p = glm::cross(ray.direction, ac);
    const float determinant = glm::dot(ab, p);
    if (std::abs(determinant) < 1e-12f) {
        return std::nullopt;
    }
    const float inverse = 1.0f / determinant;
    const glm::vec3 toOrigin = ray.origin - a;
    const float u = glm::dot(toOrigin, p) * inverse;
    if (u < 0.0f || u > 1.0f) {
        return std::nullopt;
    }
    const glm::vec3 q = glm::cross(toOrigin, ab);
    const float v = glm::dot(ray.direction, q) * inverse;
    if (v < 0.0f || u + v > 1.0f) {
        return std::nullopt;
    }
    const float t = glm::dot(ac, q) * inverse;
    if (!(t >= 0.0f)) {
        return std::nullopt;
    }
    return t;
}

std::optional<glm::vec3> intersectPlane(const Ray& ray, const glm::vec3& point,
                                        const glm::vec3& normal) {
    const float denominator = glm::dot(ray.direction, normal);
    if (std::abs(denominator) < 1e-12f) {
        return std::nullopt;
    }
    const float t = glm::dot(point - ray.origin, normal) / denominator;
    if (!(t >= 0.0f) || !std::isfinite(t)) {
        return std::nullopt;
    }
    return ray.origin + t * ray.direction;
}

}  // namespace nb::viewer::input
