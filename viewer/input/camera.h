#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace nb::viewer::input {

/// The standard views of the numeric keypad (Blender's convention, world Z up).
enum class StandardView {
    Front,   ///< numpad 1: looking along +Y
    Back,    ///< Shift + numpad 1
    Right,   ///< numpad 3: looking along -X
    Left,    ///< Shift + numpad 3
    Top,     ///< numpad 7: looking down -Z, +Y up on screen
    Bottom,  ///< Shift + numpad 7
};

/// Which world axis is up: the turntable orbits about it, the default view stands on it.
/// Z (the default) is Blender's and CGAL's habit; Y is OpenGL's and most mesh files'.
enum class UpAxis { Z, Y };

/// An axis-aligned box in world space; empty when min > max.
struct Bounds {
    glm::vec3 min{1.0f};
    glm::vec3 max{-1.0f};
    bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    void add(const glm::vec3& point);
};

/// An orbit camera: it looks at a target from a distance along an orientation, in
/// perspective or orthographic projection.
///
/// The orientation maps camera axes to world axes (camera looks along its -Z, +Y up).
/// The orthographic view shows the same size at the target as the perspective one, so
/// toggling keeps the framing. Pure math: no GL, no Qt; the render view turns
/// viewFromWorld()/clipFromView() into renderer FrameParams.
class Camera {
public:
    Camera();

    /// The default view: looking at the origin from the front, a little from the right
    /// and above (standing on the up axis).
    void reset();
    /// Sets the world's up axis and resets the view to the default one for it.
    void setUpAxis(UpAxis axis);
    UpAxis upAxis() const { return _upAxis; }

    glm::vec3 target() const { return _target; }
    float distance() const { return _distance; }
    glm::quat orientation() const { return _orientation; }
    float fovYDegrees() const { return _fovYDegrees; }
    bool isOrthographic() const { return _orthographic; }

    glm::vec3 eye() const;
    glm::vec3 forward() const;  ///< unit, world space
    glm::vec3 up() const;       ///< unit, world space
    glm::vec3 right() const;    ///< unit, world space

    glm::mat4 viewFromWorld() const;
    /// Projection for a viewport of `aspect` = width / height. Near and far planes cover
    /// the scene radius given to frame() around the target.
    glm::mat4 clipFromView(float aspect) const;

    /// Turntable orbit: `yawRad` about the world's up axis through the target, then
    /// `pitchRad` about the camera's right axis.
    void orbit(float yawRad, float pitchRad);
    /// Moves target and eye along the view plane by `deltaInView` (world units).
    void pan(const glm::vec2& deltaInView);
    /// Divides the distance by `factor` (> 1 zooms in). Expects factor > 0.
    void zoom(float factor);
    /// Looks at the center of `bounds` from the current direction, so that the bounding
    /// sphere fits the view of `aspect`. An empty box frames the unit cube.
    void frame(const Bounds& bounds, float aspect);
    /// Frames the first content of a view: like frame(), but flat content (one extent of
    /// `bounds` under 1e-4 of the largest, e.g. a 2-D result in the z = 0 plane) is seen
    /// along its normal, the up axis up on screen (or +Y when the normal is the up axis).
    void frameContent(const Bounds& bounds, float aspect);
    void setStandardView(StandardView view);
    void setOrthographic(bool orthographic) { _orthographic = orthographic; }
    void toggleProjection() { _orthographic = !_orthographic; }
    void setFovYDegrees(float degrees);
    /// Sets the camera like gluLookAt; `up` need not be orthogonal to the view direction.
    /// Degenerate input (eye == target, up parallel to the view) keeps a sane camera.
    void setLookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up);

    /// World units per pixel at the target's depth, for a viewport `heightPx` tall.
    float worldPerPixelAtTarget(float heightPx) const;

private:
    glm::vec3 _target{0.0f};
    float _distance = 5.0f;
    glm::quat _orientation{1.0f, 0.0f, 0.0f, 0.0f};
    float _fovYDegrees = 40.0f;
    bool _orthographic = false;
    float _sceneRadius = 1.0f;
    UpAxis _upAxis = UpAxis::Z;
};

}  // namespace nb::viewer::input
