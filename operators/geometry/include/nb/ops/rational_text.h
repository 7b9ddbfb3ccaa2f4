#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "nb/ops/poly_mesh.h"

// Helpers for exact rational text ("p" or "p/q"). Implemented with GMP, which the
// geometry library links anyway; the interface is plain text so callers need no GMP.
namespace nb::ops::rational {

// True when `text` is an integer or a fraction of integers with a positive denominator.
bool isValid(std::string_view text);

// The canonical lowest-terms form of valid text ("4/2" -> "2", "-0" -> "0"); nullopt when
// `text` is not valid rational text.
std::optional<std::string> canonical(std::string_view text);

// The exact value of a finite double as rational text (every double is a dyadic rational).
// Expects a finite value.
std::string fromDouble(double value);

// Decimal text ("1.25", "-3", "2e-3") to exact rational text; nullopt when malformed.
std::optional<std::string> fromDecimal(std::string_view text);

// The double nearest to the rational (GMP rounds toward zero; close enough for drawing).
// Expects valid text.
double toDouble(std::string_view text);

// Exact arithmetic on text, for generators that scale or offset exact points.
std::string multiply(std::string_view a, std::string_view b);
std::string add(std::string_view a, std::string_view b);
std::string subtract(std::string_view a, std::string_view b);
// Expects b != 0.
std::string divide(std::string_view a, std::string_view b);
int compare(std::string_view a, std::string_view b);

// All three coordinates of a double point, exactly.
ExactPoint3 exactFromDoubles(const Vec3& p);
Vec3 doublesFromExact(const ExactPoint3& p);

}  // namespace nb::ops::rational
