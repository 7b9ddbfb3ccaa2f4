// nb::Camera: the viewer's view.
#pragma once

#include "nb/vec3.h"

namespace nb {

struct Camera {
    Vec3 eye{0.0, 0.0, 5.0};
    Vec3 target{0.0, 0.0, 0.0};
    Vec3 up{0.0, 1.0, 0.0};
    double fovYDegrees = 45.0;
    bool orthographic = false;
    friend bool operator==(const Camera&, const Camera&) = default;
};

}  // namespace nb
