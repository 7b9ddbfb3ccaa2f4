// nb::Rational, implemented with GMP (kept out of the public header).
#include "nb/rational.h"

#include <gmp.h>

#include <cctype>
#include <cmath>
#include <string>
#include <utility>

namespace nb {

/// Converts between nb::Rational and GMP values; the only code that sees both.
class RationalAccess {
public:
    // RAII wrapper: mpq_t has no destructor of its own.
    struct Mpq {
        mpq_t value;
        Mpq() { mpq_init(value); }
        ~Mpq() { mpq_clear(value); }
        Mpq(const Mpq&) = delete;
        Mpq& operator=(const Mpq&) = delete;
    };

    static void load(const Rational& r, Mpq& out) {
        // Canonical text always parses.
        mpq_set_str(out.value, r._text.c_str(), 10);
    }

    static Rational make(Mpq& q) {
        mpq_canonicalize(q.value);
        char* text = mpq_get_str(nullptr, 10, q.value);
        std::string s(text);
        void (*freeFunction)(void*, size_t);
        mp_get_memory_functions(nullptr, nullptr, &freeFunction);
        freeFunction(text, s.size() + 1);
        return Rational(Rational::Canonical{}, std::move(s), mpq_get_d(q.value));
    }
};

namespace {

using Mpq = RationalAccess::Mpq;

Error parseError(std::string_view text, const char* why) {
    return Error{ErrorCode::InvalidArgument,
                 "not a rational number \"" + std::string(text.substr(0, 64)) + "\": " + why,
                 {},
                 0};
}

bool isInteger(std::string_view s) {
    if (!s.empty() && (s[0] == '-' || s[0] == '+'))
        s.remove_prefix(1);
    if (s.empty())
        return false;
    for (char c : s) {
        if (!std::isdigit(static_cast<unsigned char>(c)))
            return false;
    }
    return true;
}

}  // namespace

Rational::Rational() : _text("0"), _approx(0.0) {}

Rational::Rational(std::int64_t value)
    : _text(std::to_string(value)), _approx(static_cast<double>(value)) {}

Rational::Rational(std::int64_t numerator, std::int64_t denominator) {
    if (denominator == 0) {
        throw Exception(Error{ErrorCode::InvalidArgument, "rational with denominator 0", {}, 0});
    }
    *this = parse(std::to_string(numerator) + "/" + std::to_string(denominator)).value();
}

Rational::Rational(Canonical, std::string text, double approx)
    : _text(std::move(text)), _approx(approx) {}

Result<Rational> Rational::parse(std::string_view text) {
    auto slash = text.find('/');
    std::string_view num = text.substr(0, slash);
    std::string_view den =
        slash == std::string_view::npos ? std::string_view{"1"} : text.substr(slash + 1);
    if (!isInteger(num))
        return parseError(text, "the numerator is not a decimal integer");
    if (!isInteger(den) || den[0] == '-' || den[0] == '+') {
        return parseError(text, "the denominator is not a positive decimal integer");
    }
    // GMP rejects a leading '+'.
    std::string clean(num[0] == '+' ? num.substr(1) : num);
    clean += '/';
    clean += den;
    Mpq q;
    if (mpq_set_str(q.value, clean.c_str(), 10) != 0)
        return parseError(text, "unreadable");
    if (mpz_sgn(mpq_denref(q.value)) == 0)
        return parseError(text, "the denominator is 0");
    return RationalAccess::make(q);
}

Result<Rational> Rational::fromDouble(double value) {
    if (!std::isfinite(value)) {
        return Error{
            ErrorCode::NotFinite, "a rational must be finite (got NaN or infinity)", {}, 0};
    }
    Mpq q;
    mpq_set_d(q.value, value);  // exact: every finite double is a dyadic rational
    return RationalAccess::make(q);
}

int Rational::sign() const {
    if (_text == "0")
        return 0;
    return _text[0] == '-' ? -1 : 1;
}

namespace {

template <class Op>
Rational binary(const Rational& a, const Rational& b, Op op) {
    Mpq x, y, r;
    RationalAccess::load(a, x);
    RationalAccess::load(b, y);
    op(r.value, x.value, y.value);
    return RationalAccess::make(r);
}

}  // namespace

Rational operator+(const Rational& a, const Rational& b) {
    return binary(a, b, mpq_add);
}
Rational operator-(const Rational& a, const Rational& b) {
    return binary(a, b, mpq_sub);
}
Rational operator*(const Rational& a, const Rational& b) {
    return binary(a, b, mpq_mul);
}
Rational operator/(const Rational& a, const Rational& b) {
    if (b.isZero()) {
        throw Exception(Error{ErrorCode::InvalidArgument, "rational division by zero", {}, 0});
    }
    return binary(a, b, mpq_div);
}

Rational Rational::operator-() const {
    if (isZero())
        return *this;
    std::string text = _text[0] == '-' ? _text.substr(1) : "-" + _text;
    return Rational(Canonical{}, std::move(text), -_approx);
}

bool operator<(const Rational& a, const Rational& b) {
    Mpq x, y;
    RationalAccess::load(a, x);
    RationalAccess::load(b, y);
    return mpq_cmp(x.value, y.value) < 0;
}

}  // namespace nb
