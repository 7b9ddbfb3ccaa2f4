/// \file
/// nb::ExactPoint3: a point with exact rational coordinates.
/// \ingroup graph
#pragma once

#include "nb/rational.h"
#include "nb/vec3.h"

namespace nb {

/// \addtogroup graph
/// @{

/// A point with exact rational coordinates; the viewer keeps them exact (Inspector, snapshots).
struct ExactPoint3 {
    /// The exact x coordinate.
    Rational x;
    /// The exact y coordinate.
    Rational y;
    /// The exact z coordinate.
    Rational z;

    /// The drawing position.
    Vec3 toVec3() const { return {x.toDouble(), y.toDouble(), z.toDouble()}; }
    friend bool operator==(const ExactPoint3&, const ExactPoint3&) = default;
};

/// @}

}  // namespace nb
