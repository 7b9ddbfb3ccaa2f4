// nb::ExactPoint3: a point with exact rational coordinates.
#pragma once

#include "nb/rational.h"
#include "nb/vec3.h"

namespace nb {

struct ExactPoint3 {
    Rational x;
    Rational y;
    Rational z;

    /// The drawing position.
    Vec3 toVec3() const { return {x.toDouble(), y.toDouble(), z.toDouble()}; }
    friend bool operator==(const ExactPoint3&, const ExactPoint3&) = default;
};

}  // namespace nb
