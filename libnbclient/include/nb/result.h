// nb::Result<T>: a value or an nb::Error, returned by every `try...` call.
#pragma once

#include <utility>
#include <variant>

#include "nb/error.h"

namespace nb {

/// Holds either a `T` or an `nb::Error`. `value()` on an error throws `nb::Exception`;
/// check `ok()` (or `if (result)`) first.
template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : _state(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : _state(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return _state.index() == 0; }
    explicit operator bool() const { return ok(); }

    const T& value() const& {
        throwIfError();
        return std::get<0>(_state);
    }
    T& value() & {
        throwIfError();
        return std::get<0>(_state);
    }
    /// By value, so `for (auto& x : f().value())` does not dangle.
    T value() && {
        throwIfError();
        return std::get<0>(std::move(_state));
    }
    const T* operator->() const { return &value(); }
    T* operator->() { return &value(); }
    const T& operator*() const& { return value(); }
    T& operator*() & { return value(); }

    /// Expects `!ok()`.
    const Error& error() const { return std::get<1>(_state); }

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
    Result() = default;
    Result(Error error) : _error(std::move(error)), _ok(false) {}

    bool ok() const { return _ok; }
    explicit operator bool() const { return _ok; }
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

}  // namespace nb
