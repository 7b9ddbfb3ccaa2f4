/// \file
/// LEDA rational points -> Nubuck positions. Opt-in: includes LEDA (commercial; built
/// only when LEDA is found, see libnbclient/include/nb/leda/README.md).
/// \ingroup leda_adapters
#pragma once

#include <LEDA/geo/d3_rat_point.h>

#include <sstream>

#include "nb/cgal/graph_sync.h"
#include "nb/rational.h"

namespace nb::leda {

/// \addtogroup leda_adapters
/// @{

/// The exact rational of a LEDA integer quotient (homogeneous coordinate / W).
inline Rational ratioOf(const ::leda::integer& numerator, const ::leda::integer& denominator) {
    std::ostringstream n, d;
    n << numerator;
    d << denominator;
    // Rational::parse takes "p" text for each part; the division reduces and fixes signs.
    return Rational::parse(n.str()).value() / Rational::parse(d.str()).value();
}

/// A d3_rat_point's exact position (X/W, Y/W, Z/W) with its drawing doubles.
inline adapters::VertexPosition position(const ::leda::d3_rat_point& p) {
    ExactPoint3 exact{ratioOf(p.X(), p.W()), ratioOf(p.Y(), p.W()), ratioOf(p.Z(), p.W())};
    return {exact.toVec3(), exact};
}

/// @}

}  // namespace nb::leda
