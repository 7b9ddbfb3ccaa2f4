#include "nb/ops/rational_text.h"

#include <gmpxx.h>

#include <cctype>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace nb::ops::rational {
namespace {

bool isDigits(std::string_view s) {
    if (s.empty()) {
        return false;
    }
    for (char c : s) {
        if (!std::isdigit(static_cast<unsigned char>(c))) {
            return false;
        }
    }
    return true;
}

// Parses validated text; mpq_set_str does not reduce, so canonicalize before any
// arithmetic (GMP's operations expect canonical operands).
mpq_class parse(std::string_view text) {
    if (!isValid(text)) {
        throw std::invalid_argument("not rational text: '" + std::string(text) + "'");
    }
    mpq_class q;
    q.set_str(std::string(text), 10);
    q.canonicalize();
    return q;
}

std::string print(const mpq_class& q) {
    return q.get_str(10);
}

}  // namespace

bool isValid(std::string_view text) {
    if (!text.empty() && text.front() == '-') {
        text.remove_prefix(1);
    }
    const auto slash = text.find('/');
    if (slash == std::string_view::npos) {
        return isDigits(text);
    }
    const auto num = text.substr(0, slash);
    const auto den = text.substr(slash + 1);
    if (!isDigits(num) || !isDigits(den)) {
        return false;
    }
    return den.find_first_not_of('0') != std::string_view::npos;
}

std::optional<std::string> canonical(std::string_view text) {
    if (!isValid(text)) {
        return std::nullopt;
    }
    return print(parse(text));
}

std::string fromDouble(double value) {
    if (!std::isfinite(value)) {
        throw std::invalid_argument("fromDouble expects a finite value");
    }
    // Fast path without GMP for the common case m * 2^e with a 64-bit denominator: random
    // points of a unit domain all take it, and generators make millions of them.
    int exponent = 0;
    const double mantissa = std::frexp(value, &exponent);  // value = mantissa * 2^exponent
    if (value == 0.0) {
        return "0";
    }
    auto m = static_cast<std::int64_t>(std::ldexp(mantissa, 53));  // exact: 53-bit integer
    exponent -= 53;
    while ((m & 1) == 0) {
        m /= 2;
        ++exponent;
    }
    if (exponent >= 0 && exponent < 10) {
        return std::to_string(m * (std::int64_t{1} << exponent));
    }
    if (exponent < 0 && exponent > -64) {
        return std::to_string(m) + "/" + std::to_string(std::uint64_t{1} << -exponent);
    }
    mpq_class q(value);  // mpq_set_d is exact
    return print(q);
}

std::optional<std::string> fromDecimal(std::string_view text) {
    std::size_t i = 0;
    bool negative = false;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
        negative = text[i] == '-';
        ++i;
    }
    std::string digits;
    long exponent = 0;
    bool seenDigit = false;
    bool seenPoint = false;
    for (; i < text.size(); ++i) {
        const char c = text[i];
        if (std::isdigit(static_cast<unsigned char>(c))) {
            digits.push_back(c);
            seenDigit = true;
            if (seenPoint) {
                --exponent;
            }
        } else if (c == '.' && !seenPoint) {
            seenPoint = true;
        } else {
            break;
        }
    }
    if (!seenDigit) {
        return std::nullopt;
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        bool expNegative = false;
        if (i < text.size() && (text[i] == '-' || text[i] == '+')) {
            expNegative = text[i] == '-';
            ++i;
        }
        const auto expText = text.substr(i);
        if (!isDigits(expText) || expText.size() > 6) {
            return std::nullopt;
        }
        const long e = std::stol(std::string(expText));
        exponent += expNegative ? -e : e;
        i = text.size();
    }
    if (i != text.size()) {
        return std::nullopt;
    }
    mpz_class mantissa(digits, 10);
    mpz_class power;
    mpz_ui_pow_ui(power.get_mpz_t(), 10, static_cast<unsigned long>(std::labs(exponent)));
    mpq_class q = exponent >= 0 ? mpq_class(mantissa * power) : mpq_class(mantissa, power);
    q.canonicalize();
    if (negative) {
        q = -q;
    }
    return print(q);
}

double toDouble(std::string_view text) {
    return parse(text).get_d();
}

std::string multiply(std::string_view a, std::string_view b) {
    return print(mpq_class(parse(a) * parse(b)));
}

std::string add(std::string_view a, std::string_view b) {
    return print(mpq_class(parse(a) + parse(b)));
}

std::string subtract(std::string_view a, std::string_view b) {
    return print(mpq_class(parse(a) - parse(b)));
}

std::string divide(std::string_view a, std::string_view b) {
    const mpq_class divisor = parse(b);
    if (divisor == 0) {
        throw std::invalid_argument("division by zero");
    }
    return print(mpq_class(parse(a) / divisor));
}

int compare(std::string_view a, std::string_view b) {
    return cmp(parse(a), parse(b));
}

ExactPoint3 exactFromDoubles(const Vec3& p) {
    return {fromDouble(p.x), fromDouble(p.y), fromDouble(p.z)};
}

Vec3 doublesFromExact(const ExactPoint3& p) {
    return {toDouble(p.x), toDouble(p.y), toDouble(p.z)};
}

}  // namespace nb::ops::rational
