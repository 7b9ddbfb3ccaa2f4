// nb::Vec3: a point or direction in doubles (drawing precision).
#pragma once

#include <cmath>

namespace nb {

struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

}  // namespace nb
