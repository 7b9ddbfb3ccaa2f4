#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace nb::viewer {

/// Exact arithmetic on the world's rational coordinate texts ("p" or "p/q", as
/// MeshGraph::exact keeps them), for moves the user types: a decimal such as "-0.25"
/// becomes the rational "-1/4", and start + offset stays exact, so a cube's corner moved
/// by a typed 0.1 lands on exactly 11/10, not on the double nearest to it.
class ExactOffset {
public:
    /// Reads a decimal the user typed: an optional sign, digits with at most one '.', no
    /// exponent ("1", "-0.25", ".5", "3."). Nothing when it is not such a number.
    static std::optional<ExactOffset> fromDecimal(std::string_view decimal);
    /// The exact value of a finite double (every double is a dyadic rational).
    static ExactOffset fromDouble(double value);

    /// Canonical rational text, e.g. "-1/4" or "2".
    const std::string& text() const { return _text; }
    /// The double nearest to the value.
    double toDouble() const { return _approx; }

    /// `start` + this offset, exactly: `startText` is the coordinate's exact text, or empty
    /// when it has none, in which case the double `start` is taken as exact. Nothing when
    /// `startText` is not a rational.
    std::optional<ExactOffset> addedTo(std::string_view startText, double start) const;
    /// This value divided by a finite non-zero double, exactly; nothing for 0 or NaN.
    std::optional<ExactOffset> dividedBy(double divisor) const;
    /// A coordinate as an exact value: its exact text, or the double `value` when the text
    /// is empty. Nothing when the text is not a rational.
    static std::optional<ExactOffset> ofCoordinate(std::string_view text, double value);
    /// Exact arithmetic.
    ExactOffset plus(const ExactOffset& other) const;
    ExactOffset minus(const ExactOffset& other) const;
    ExactOffset times(const ExactOffset& other) const;

private:
    enum class Operation { Add, Subtract, Multiply };
    ExactOffset combined(const ExactOffset& other, Operation operation) const;
    ExactOffset(std::string text, double approx) : _text(std::move(text)), _approx(approx) {}

    std::string _text;
    double _approx = 0.0;
};

}  // namespace nb::viewer
