/// \file
/// Conversion of CGAL coordinates to Nubuck positions, exact where the kernel is exact.
/// Opt-in: includes CGAL.
/// \ingroup cgal_adapters
#pragma once

#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Lazy.h>
#include <CGAL/number_utils.h>

#include <optional>
#include <sstream>
#include <type_traits>
#include <utility>

#include "nb/cgal/graph_sync.h"
#include "nb/rational.h"

namespace nb::cgal {

/// \addtogroup cgal_adapters
/// @{

/// True for number types whose values are exact (Epeck's lazy rationals, Gmpq, ...):
/// their coordinates travel as exact rational text.
template <class FT>
inline constexpr bool kIsExactNumberType =
    !std::is_floating_point_v<FT> &&
    std::is_same_v<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>;

/// The exact rational value of `x`, or nothing when `FT` is inexact or its text is not a
/// rational (e.g. an algebraic number). For Epeck this is CGAL::exact(x) written as "p/q":
/// every digit reaches nb::Rational.
template <class FT>
std::optional<Rational> exactRational(const FT& x) {
    if constexpr (!kIsExactNumberType<FT>) {
        return std::nullopt;
    } else {
        // The interval of a number always holds its value: a point interval is a double,
        // written exactly without computing (or printing) the exact value.
        if constexpr (requires { CGAL::to_interval(x); }) {
            const std::pair<double, double> interval = CGAL::to_interval(x);
            if (interval.first == interval.second) {
                if (auto r = Rational::fromDouble(interval.first)) {
                    return r.value();
                }
            }
        }
        std::ostringstream text;
        if constexpr (requires { CGAL::exact(x); }) {
            text << CGAL::exact(x);
        } else {
            text << x;
        }
        auto parsed = Rational::parse(text.str());
        if (!parsed) {
            return std::nullopt;
        }
        return parsed.value();
    }
}

/// The position of a CGAL 3-D point (anything with x(), y(), z()).
template <class Point3>
adapters::VertexPosition position3(const Point3& p) {
    adapters::VertexPosition out;
    out.drawn = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
    auto x = exactRational(p.x());
    if (x) {
        auto y = exactRational(p.y());
        auto z = exactRational(p.z());
        if (y && z) {
            out.exact = ExactPoint3{*x, *y, *z};
        }
    }
    return out;
}

/// The position of a CGAL 2-D point in the plane z = 0 (z exactly 0 when exact).
template <class Point2>
adapters::VertexPosition position2(const Point2& p) {
    adapters::VertexPosition out;
    out.drawn = {CGAL::to_double(p.x()), CGAL::to_double(p.y()), 0.0};
    auto x = exactRational(p.x());
    if (x) {
        if (auto y = exactRational(p.y())) {
            out.exact = ExactPoint3{*x, *y, Rational(0)};
        }
    }
    return out;
}

/// @}

}  // namespace nb::cgal
