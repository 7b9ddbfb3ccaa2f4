/// \file
/// nb::Camera: the viewer's view.
/// \ingroup entities
#pragma once

#include "nb/vec3.h"

namespace nb {

/// \addtogroup entities
/// @{

/// The viewer's camera: where it is, where it looks and how it projects.
struct Camera {
    /// The camera's position in world space.
    Vec3 eye{0.0, 0.0, 5.0};
    /// The point it looks at (the orbit centre).
    Vec3 target{0.0, 0.0, 0.0};
    /// The world direction that is up in the view.
    Vec3 up{0.0, 1.0, 0.0};
    /// Vertical field of view of the perspective projection, in degrees.
    double fovYDegrees = 45.0;
    /// Orthographic instead of perspective projection.
    bool orthographic = false;
    friend bool operator==(const Camera&, const Camera&) = default;
};

/// @}

}  // namespace nb
