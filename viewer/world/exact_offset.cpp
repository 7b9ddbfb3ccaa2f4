#include "viewer/world/exact_offset.h"

#include <gmp.h>

#include <cmath>
#include <string>

namespace nb::viewer {
namespace {

// One GMP rational for the length of a scope.
class Mpq {
public:
    Mpq() { mpq_init(_value); }
    ~Mpq() { mpq_clear(_value); }
    Mpq(const Mpq&) = delete;
    Mpq& operator=(const Mpq&) = delete;

    mpq_ptr get() { return _value; }
    mpq_srcptr get() const { return _value; }

    // Reads "p" or "p/q" (a leading '+' too, which GMP does not accept); false otherwise.
    bool read(std::string_view text) {
        if (!text.empty() && text[0] == '+') {
            text.remove_prefix(1);
        }
        const std::string copy(text);
        if (copy.empty() || mpq_set_str(_value, copy.c_str(), 10) != 0 ||
            mpz_sgn(mpq_denref(_value)) == 0) {
            return false;
        }
        mpq_canonicalize(_value);
        return true;
    }

    std::string text() const {
        char* str = mpq_get_str(nullptr, 10, _value);
        std::string out(str);
        void (*freeFunc)(void*, size_t);
        mp_get_memory_functions(nullptr, nullptr, &freeFunc);
        freeFunc(str, out.size() + 1);
        return out;
    }

    // The nearest double (mpq_get_d truncates towards zero; the neighbour away from zero
    // may be nearer).
    double toDouble() const {
        const double truncated = mpq_get_d(_value);
        const double away = std::nextafter(truncated, mpq_sgn(_value) < 0 ? -HUGE_VAL : HUGE_VAL);
        if (!std::isfinite(away)) {
            return truncated;
        }
        Mpq a, b;
        mpq_set_d(a.get(), truncated);
        mpq_set_d(b.get(), away);
        mpq_sub(a.get(), _value, a.get());
        mpq_sub(b.get(), b.get(), _value);
        mpq_abs(a.get(), a.get());
        mpq_abs(b.get(), b.get());
        return mpq_cmp(b.get(), a.get()) < 0 ? away : truncated;
    }

private:
    mpq_t _value;
};

}  // namespace

std::optional<ExactOffset> ExactOffset::fromDecimal(std::string_view decimal) {
    std::string digits;
    bool negative = false;
    if (!decimal.empty() && (decimal[0] == '-' || decimal[0] == '+')) {
        negative = decimal[0] == '-';
        decimal.remove_prefix(1);
    }
    std::size_t fraction = 0;
    bool point = false;
    for (const char c : decimal) {
        if (c == '.' && !point) {
            point = true;
        } else if (c >= '0' && c <= '9') {
            digits.push_back(c);
            fraction += point ? 1 : 0;
        } else {
            return std::nullopt;
        }
    }
    if (digits.empty()) {
        return std::nullopt;
    }
    // digits / 10^fraction, canonicalized by GMP.
    Mpq value;
    if (!value.read((negative ? "-" : "") + digits + "/1" + std::string(fraction, '0'))) {
        return std::nullopt;
    }
    return ExactOffset(value.text(), value.toDouble());
}

ExactOffset ExactOffset::fromDouble(double value) {
    Mpq exact;
    mpq_set_d(exact.get(), std::isfinite(value) ? value : 0.0);
    return ExactOffset(exact.text(), value);
}

std::optional<ExactOffset> ExactOffset::addedTo(std::string_view startText, double start) const {
    Mpq sum;
    if (startText.empty()) {
        mpq_set_d(sum.get(), start);
    } else if (!sum.read(startText)) {
        return std::nullopt;
    }
    Mpq offset;
    offset.read(_text);
    mpq_add(sum.get(), sum.get(), offset.get());
    return ExactOffset(sum.text(), sum.toDouble());
}

std::optional<ExactOffset> ExactOffset::ofCoordinate(std::string_view text, double value) {
    if (text.empty()) {
        return fromDouble(value);
    }
    Mpq exact;
    if (!exact.read(text)) {
        return std::nullopt;
    }
    return ExactOffset(exact.text(), exact.toDouble());
}

ExactOffset ExactOffset::plus(const ExactOffset& other) const {
    return combined(other, Operation::Add);
}

ExactOffset ExactOffset::minus(const ExactOffset& other) const {
    return combined(other, Operation::Subtract);
}

ExactOffset ExactOffset::times(const ExactOffset& other) const {
    return combined(other, Operation::Multiply);
}

ExactOffset ExactOffset::combined(const ExactOffset& other, Operation operation) const {
    Mpq a, b;
    a.read(_text);
    b.read(other._text);
    switch (operation) {
        case Operation::Add:
            mpq_add(a.get(), a.get(), b.get());
            break;
        case Operation::Subtract:
            mpq_sub(a.get(), a.get(), b.get());
            break;
        case Operation::Multiply:
            mpq_mul(a.get(), a.get(), b.get());
            break;
    }
    return ExactOffset(a.text(), a.toDouble());
}

std::optional<ExactOffset> ExactOffset::dividedBy(double divisor) const {
    if (!std::isfinite(divisor) || divisor == 0.0) {
        return std::nullopt;
    }
    Mpq quotient;
    quotient.read(_text);
    Mpq by;
    mpq_set_d(by.get(), divisor);
    mpq_div(quotient.get(), quotient.get(), by.get());
    return ExactOffset(quotient.text(), quotient.toDouble());
}

}  // namespace nb::viewer
