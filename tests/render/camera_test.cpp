// Camera, controller and picking math: pure, no GL.
#include "viewer/input/camera.h"
#include "viewer/input/camera_controller.h"
#include "viewer/input/picking.h"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include <cmath>

namespace nb::viewer::input {
namespace {

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-4f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

struct ViewCase {
    CameraKey key;
    bool shift;
    glm::vec3 forward;
    glm::vec3 up;
};

TEST(CameraTest, NumpadViewsFollowBlender) {
    const ViewCase cases[] = {
        {CameraKey::Numpad1, false, {0, 1, 0}, {0, 0, 1}},   // front
        {CameraKey::Numpad1, true, {0, -1, 0}, {0, 0, 1}},   // back
        {CameraKey::Numpad3, false, {-1, 0, 0}, {0, 0, 1}},  // right
        {CameraKey::Numpad3, true, {1, 0, 0}, {0, 0, 1}},    // left
        {CameraKey::Numpad7, false, {0, 0, -1}, {0, 1, 0}},  // top
        {CameraKey::Numpad7, true, {0, 0, 1}, {0, -1, 0}},   // bottom
    };
    for (const ViewCase& c : cases) {
        Camera camera;
        CameraController controller(camera);
        Modifiers modifiers;
        modifiers.shift = c.shift;
        EXPECT_TRUE(controller.key(c.key, modifiers));
        expectNear(camera.forward(), c.forward);
        expectNear(camera.up(), c.up);
        // The target stays in the middle of the view.
        const glm::vec4 center = camera.viewFromWorld() * glm::vec4(camera.target(), 1.0f);
        EXPECT_NEAR(center.x, 0.0f, 1e-4f);
        EXPECT_NEAR(center.y, 0.0f, 1e-4f);
        EXPECT_NEAR(center.z, -camera.distance(), 1e-3f);
    }
}

TEST(CameraTest, FlatFirstContentIsSeenAlongItsNormal) {
    struct FlatCase {
        UpAxis up;
        Bounds bounds;
        glm::vec3 forward;
        glm::vec3 screenUp;
    };
    const FlatCase cases[] = {
        {UpAxis::Z, {{-1, -2, 0}, {3, 1, 0}}, {0, 0, -1}, {0, 1, 0}},   // z = 0, seen from +Z
        {UpAxis::Z, {{-1, 5, -1}, {1, 5, 2}}, {0, -1, 0}, {0, 0, 1}},   // y = 5
        {UpAxis::Z, {{2, -1, -1}, {2, 1, 1}}, {-1, 0, 0}, {0, 0, 1}},   // x = 2
        {UpAxis::Y, {{-1, 0, -1}, {1, 0, 1}}, {0, -1, 0}, {0, 0, -1}},  // y = 0 standing on Y
        {UpAxis::Y, {{-1, -1, 0}, {1, 1, 0}}, {0, 0, -1}, {0, 1, 0}},   // z = 0 standing on Y
    };
    for (const FlatCase& c : cases) {
        Camera camera;
        camera.setUpAxis(c.up);
        camera.frameContent(c.bounds, 4.0f / 3.0f);
        expectNear(camera.forward(), c.forward);
        expectNear(camera.up(), c.screenUp);
        expectNear(camera.target(), (c.bounds.min + c.bounds.max) * 0.5f);
    }
    // Solid content keeps the default direction, which stands on the up axis.
    Camera solid;
    const glm::vec3 before = solid.forward();
    solid.frameContent({{-1, -1, -1}, {1, 1, 1}}, 1.0f);
    expectNear(solid.forward(), before);
    EXPECT_GT(solid.up().z, 0.5f);
    Camera yUp;
    yUp.setUpAxis(UpAxis::Y);
    EXPECT_GT(yUp.up().y, 0.5f);
    // The turntable turns about the up axis: the eye's height above the target stays.
    const float height = glm::dot(yUp.eye() - yUp.target(), glm::vec3(0, 1, 0));
    yUp.orbit(0.7f, 0.0f);
    EXPECT_NEAR(glm::dot(yUp.eye() - yUp.target(), glm::vec3(0, 1, 0)), height, 1e-4f);
}

TEST(CameraTest, Numpad5TogglesProjectionKeepingScaleAtTarget) {
    Camera camera;
    CameraController controller(camera);
    EXPECT_FALSE(camera.isOrthographic());
    const glm::vec3 offTarget = camera.target() + camera.right() * 0.5f;
    auto ndcX = [&](const Camera& c) {
        const glm::vec4 clip = c.clipFromView(1.0f) * c.viewFromWorld() * glm::vec4(offTarget, 1);
        return clip.x / clip.w;
    };
    const float perspectiveX = ndcX(camera);
    controller.key(CameraKey::Numpad5, {});
    EXPECT_TRUE(camera.isOrthographic());
    EXPECT_NEAR(ndcX(camera), perspectiveX, 1e-4f);
    controller.key(CameraKey::Numpad5, {});
    EXPECT_FALSE(camera.isOrthographic());
}

TEST(CameraTest, LeftDragOrbitsAroundTarget) {
    Camera camera;
    CameraController controller(camera);
    controller.setViewportSize({400, 300});
    const glm::vec3 target = camera.target();
    const float distance = camera.distance();
    const glm::vec3 eyeBefore = camera.eye();
    ASSERT_TRUE(controller.press(MouseButton::Left, {}, {100, 100}));
    EXPECT_TRUE(controller.move({160, 100}));
    controller.release(MouseButton::Left);
    EXPECT_FALSE(controller.isDragging());
    expectNear(camera.target(), target);
    EXPECT_NEAR(glm::length(camera.eye() - target), distance, 1e-3f);
    EXPECT_GT(glm::length(camera.eye() - eyeBefore), 0.1f);
    // A horizontal drag is a turn about world Z: the eye's height does not change.
    EXPECT_NEAR(camera.eye().z, eyeBefore.z, 1e-3f);
}

TEST(CameraTest, MiddleAndShiftLeftDragPanWithTheCursor) {
    for (const bool useShift : {false, true}) {
        Camera camera;
        camera.setStandardView(StandardView::Front);
        CameraController controller(camera);
        controller.setViewportSize({400, 300});
        Modifiers modifiers;
        modifiers.shift = useShift;
        const glm::vec3 target = camera.target();
        ASSERT_TRUE(controller.press(useShift ? MouseButton::Left : MouseButton::Middle, modifiers,
                                     {200, 150}));
        controller.move({250, 150});
        // Dragging right moves the scene right: the target goes left (-X in front view).
        EXPECT_LT(camera.target().x, target.x - 1e-3f);
        EXPECT_NEAR(camera.target().z, target.z, 1e-5f);
        const float expected = 50.0f * camera.worldPerPixelAtTarget(300.0f);
        EXPECT_NEAR(target.x - camera.target().x, expected, 1e-4f);
    }
}

TEST(CameraTest, WheelZoomsAndRightButtonIsNotTheCameras) {
    Camera camera;
    CameraController controller(camera);
    const float distance = camera.distance();
    controller.wheel(1.0f);
    EXPECT_LT(camera.distance(), distance);
    controller.wheel(-2.0f);
    EXPECT_GT(camera.distance(), distance);
    controller.wheel(std::nanf(""));
    EXPECT_TRUE(std::isfinite(camera.distance()));
    EXPECT_FALSE(controller.press(MouseButton::Right, {}, {0, 0}));
}

TEST(CameraTest, FrameFitsTheBoundsAndResetRestores) {
    Camera camera;
    CameraController controller(camera);
    controller.setViewportSize({200, 100});
    Bounds bounds;
    bounds.add({10, 10, 10});
    bounds.add({12, 14, 11});
    controller.setSceneBounds(bounds);
    controller.key(CameraKey::Frame, {});
    expectNear(camera.target(), {11, 12, 10.5f});
    // Every box corner projects inside the view.
    const glm::mat4 clipFromWorld = camera.clipFromView(2.0f) * camera.viewFromWorld();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? 12 : 10, (i & 2) ? 14 : 10, (i & 4) ? 11 : 10);
        const glm::vec4 clip = clipFromWorld * glm::vec4(corner, 1);
        EXPECT_LE(std::abs(clip.x / clip.w), 1.0f);
        EXPECT_LE(std::abs(clip.y / clip.w), 1.0f);
    }
    controller.key(CameraKey::Reset, {});
    expectNear(camera.target(), {0, 0, 0});
}

TEST(CameraTest, LookAtHandlesDegenerateInput) {
    Camera camera;
    camera.setLookAt({0, 0, 5}, {0, 0, 0}, {0, 0, 1});  // up parallel to the view
    expectNear(camera.forward(), {0, 0, -1});
    EXPECT_NEAR(glm::dot(camera.up(), camera.forward()), 0.0f, 1e-5f);
    camera.setLookAt({1, 1, 1}, {1, 1, 1}, {0, 0, 1});  // eye == target
    EXPECT_TRUE(std::isfinite(camera.eye().x));
    EXPECT_GT(camera.distance(), 0.0f);
}

TEST(PickingTest, RayThroughCenterHitsTheTarget) {
    Camera camera;
    const glm::mat4 clipFromWorld = camera.clipFromView(1.5f) * camera.viewFromWorld();
    const auto ray = rayThroughPixel(clipFromWorld, {149.5f, 99.5f}, {300, 200});
    ASSERT_TRUE(ray.has_value());
    const glm::vec3 toTarget = camera.target() - ray->origin;
    const glm::vec3 closest = ray->origin + ray->direction * glm::dot(toTarget, ray->direction);
    EXPECT_LT(glm::length(closest - camera.target()), 1e-3f);
    EXPECT_FALSE(rayThroughPixel(glm::mat4(0.0f), {0, 0}, {10, 10}).has_value());
}

TEST(PickingTest, NearestPointWithinRadiusFrontMostWins) {
    Camera camera;
    camera.setStandardView(StandardView::Front);
    const glm::mat4 clipFromWorld = camera.clipFromView(1.0f) * camera.viewFromWorld();
    // Two points on the same ray (the front one at smaller y), one off to the side.
    const std::vector<glm::vec3> points = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}};
    const auto center = projectToPixel(clipFromWorld, {0, 0, 0}, {100, 100});
    ASSERT_TRUE(center.has_value());
    EXPECT_NEAR(center->x, 50.0f, 1e-3f);
    EXPECT_EQ(pickNearestPoint(points, clipFromWorld, {50, 50}, {100, 100}, 5.0f),
              std::optional<std::size_t>(1));
    EXPECT_EQ(pickNearestPoint(points, clipFromWorld, {0, 0}, {100, 100}, 5.0f), std::nullopt);
}

TEST(PickingTest, RayTriangleHitsInsideEitherSideAndMissesOutside) {
    const glm::vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    const Ray down{{0.25f, 0.25f, 2.0f}, {0, 0, -1}};
    EXPECT_NEAR(intersectTriangle(down, a, b, c).value_or(-1.0f), 2.0f, 1e-6f);
    EXPECT_NEAR(intersectTriangle(down, a, c, b).value_or(-1.0f), 2.0f, 1e-6f);    // back side
    EXPECT_FALSE(intersectTriangle({{0.75f, 0.75f, 2.0f}, {0, 0, -1}}, a, b, c));  // outside
    EXPECT_FALSE(intersectTriangle({{0.25f, 0.25f, 2.0f}, {0, 0, 1}}, a, b, c));   // behind
    EXPECT_FALSE(intersectTriangle({{0.25f, 0.25f, 0.0f}, {1, 0, 0}}, a, b, c));   // parallel
}

TEST(PickingTest, RayPlaneMeetsInFrontOnly) {
    const Ray ray{{1, 2, 5}, {0, 0, -1}};
    const auto hit = intersectPlane(ray, {0, 0, 1}, {0, 0, 1});
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(glm::length(*hit - glm::vec3(1, 2, 1)), 0.0f, 1e-6f);
    EXPECT_FALSE(intersectPlane(ray, {0, 0, 9}, {0, 0, 1}));  // behind the origin
    EXPECT_FALSE(intersectPlane(ray, {0, 0, 0}, {1, 0, 0}));  // parallel
}

}  // namespace
}  // namespace nb::viewer::input
