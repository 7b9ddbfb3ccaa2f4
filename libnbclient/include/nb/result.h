/// \file
/// nb::Result<T>: a value or an nb::Error, returned by every `try...` call.
/// \ingroup session
#pragma once

#include <utility>
#include <variant>

#include "nb/error.h"

namespace nb {

/// \addtogroup session
/// @{

/// Holds either a `T` or an `nb::Error`. `value()` on an error throws `nb::Exception`;
/// check `ok()` (or `if (result)`) first.
template <class T>
class [[nodiscard]] Result {
public:
    /// A successful result holding `value`.
    Result(T value) : _state(std::in_place_index<0>, std::move(value)) {}
    /// A failed result holding `error`.
    Result(Error error) : _state(std::in_place_index<1>, std::move(error)) {}

    /// True when it holds a value.
    bool ok() const { return _state.index() == 0; }
    /// Same as ok().
    explicit operator bool() const { return ok(); }

    /// The value; throws nb::Exception holding the error when `!ok()`.
    const T& value() const& {
        throwIfError();
        return std::get<0>(_state);
    }
    /// The value; throws nb::Exception holding the error when `!ok()`.
    T& value() & {
        throwIfError();
        return std::get<0>(_state);
    }
    /// By value, so `for (auto& x : f().value())` does not dangle.
    T value() && {
        throwIfError();
        return std::get<0>(std::move(_state));
    }
    /// Member access to the value; throws like value().
    const T* operator->() const { return &value(); }
    /// Member access to the value; throws like value().
    T* operator->() { return &value(); }
    /// The value; throws like value().
    const T& operator*() const& { return value(); }
    /// The value; throws like value().
    T& operator*() & { return value(); }

    /// Expects `!ok()`.
    const Error& error() const { return std::get<1>(_state); }

    /// The value, or `fallback` when `!ok()`.
    T valueOr(T fallback) const { return ok() ? std::get<0>(_state) : std::move(fallback); }

private:
    void throwIfError() const {
        if (!ok())
            throw Exception(std::get<1>(_state));
    }
    std::variant<T, Error> _state;
};

/// The result of a call that returns nothing on success.
template <>
class [[nodiscard]] Result<void> {
public:
    /// Success.
    Result() = default;
    /// Failure with `error`.
    Result(Error error) : _error(std::move(error)), _ok(false) {}

    /// True on success.
    bool ok() const { return _ok; }
    /// Same as ok().
    explicit operator bool() const { return _ok; }
    /// Throws nb::Exception holding the error when `!ok()`; does nothing otherwise.
    void value() const {
        if (!_ok)
            throw Exception(_error);
    }
    /// Expects `!ok()`.
    const Error& error() const { return _error; }

private:
    Error _error;
    bool _ok = true;
};

/// @}

}  // namespace nb
