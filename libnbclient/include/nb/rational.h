/// \file
/// nb::Rational: an exact rational number that keeps every digit.
/// \ingroup graph
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "nb/result.h"

namespace nb {

/// \addtogroup graph
/// @{

/// An exact rational number stored as canonical decimal text ("p" or "p/q", q > 1,
/// lowest terms) plus the nearest-below double for drawing. The text is what goes on
/// the wire, so an exact coordinate survives encode/decode unchanged. Arithmetic is
/// exact (done with GMP inside the library; GMP does not appear in this header).
/// A value type: copy freely; distinct objects may be used from distinct threads.
class Rational {
public:
    /// Zero.
    Rational();
    /// The integer `value`, exactly.
    Rational(std::int64_t value);  // NOLINT(google-explicit-constructor): exact
    /// Expects `denominator != 0`; throws `nb::Exception` otherwise.
    Rational(std::int64_t numerator, std::int64_t denominator);

    /// Parses "p", "-p", "p/q" (decimal digits, q != 0, any terms) and canonicalizes it.
    static Result<Rational> parse(std::string_view text);
    /// The exact value of a finite double (every double is a dyadic rational).
    static Result<Rational> fromDouble(double value);

    /// Canonical text, e.g. "-3/4" or "12".
    const std::string& text() const { return _text; }
    /// A double close to the value (for drawing); exact when the value is a double.
    double toDouble() const { return _approx; }

    /// True for 0.
    bool isZero() const { return _text == "0"; }
    /// -1, 0 or 1.
    int sign() const;

    /// Exact sum.
    friend Rational operator+(const Rational& a, const Rational& b);
    /// Exact difference.
    friend Rational operator-(const Rational& a, const Rational& b);
    /// Exact product.
    friend Rational operator*(const Rational& a, const Rational& b);
    /// Expects `!b.isZero()`; throws `nb::Exception` otherwise.
    friend Rational operator/(const Rational& a, const Rational& b);
    /// Exact negation.
    Rational operator-() const;

    /// Adds `other` exactly.
    Rational& operator+=(const Rational& other) { return *this = *this + other; }
    /// Subtracts `other` exactly.
    Rational& operator-=(const Rational& other) { return *this = *this - other; }
    /// Multiplies by `other` exactly.
    Rational& operator*=(const Rational& other) { return *this = *this * other; }
    /// Divides by `other` exactly; expects `!other.isZero()`.
    Rational& operator/=(const Rational& other) { return *this = *this / other; }

    /// Canonical text makes equality textual.
    friend bool operator==(const Rational& a, const Rational& b) { return a._text == b._text; }
    /// Exact comparison.
    friend bool operator<(const Rational& a, const Rational& b);
    /// Exact comparison.
    friend bool operator>(const Rational& a, const Rational& b) { return b < a; }
    /// Exact comparison.
    friend bool operator<=(const Rational& a, const Rational& b) { return !(b < a); }
    /// Exact comparison.
    friend bool operator>=(const Rational& a, const Rational& b) { return !(a < b); }

private:
    struct Canonical {};
    Rational(Canonical, std::string text, double approx);
    friend class RationalAccess;

    std::string _text;
    double _approx = 0.0;
};

/// @}

}  // namespace nb
