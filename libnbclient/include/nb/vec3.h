/// \file
/// nb::Vec3: a point or direction in doubles (drawing precision).
/// \ingroup graph
#pragma once

#include <cmath>

namespace nb {

/// \addtogroup graph
/// @{

/// A point or a direction in doubles, the drawing precision; exact positions are nb::ExactPoint3.
struct Vec3 {
    /// The x coordinate.
    double x = 0.0;
    /// The y coordinate.
    double y = 0.0;
    /// The z coordinate.
    double z = 0.0;

    /// False when a coordinate is NaN or infinite (the graph rejects such positions).
    bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(z); }
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// @}

}  // namespace nb
