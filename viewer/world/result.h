#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace nb::viewer {

/// The error of a failed Result, spelled out where a failure is returned:
/// `return Failure{"no such file"};`.
template <typename E>
struct Failure {
    E error;
};
template <typename E>
Failure(E) -> Failure<E>;
Failure(const char*)->Failure<std::string>;

/// The viewer's one error idiom: a value of T (nothing for T = void) or an error of E
/// (a sentence by default), truthy on success — a small std::expected, which C++20 lacks.
///
///     Result<RgbaImage> image = renderImage(...);
///     if (!image) { report(image.error()); return; }
///     use(*image);
///
/// A failure is made from Failure{error} (or, where it cannot be mistaken for a value, from
/// the error itself); success from the value, or from `{}` for Result<void>. value() and
/// error() expect the matching state. [[nodiscard]]: an ignored failure is a bug.
template <typename T = void, typename E = std::string>
class [[nodiscard]] Result {
public:
    Result(T value) : _state(std::in_place_index<0>, std::move(value)) {}
    template <typename F>
    Result(Failure<F> failure) : _state(std::in_place_index<1>, E(std::move(failure.error))) {}

    bool ok() const { return _state.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & {
        assert(ok());
        return std::get<0>(_state);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(_state);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(_state));
    }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    /// The value, or `fallback` on failure.
    T valueOr(T fallback) const& { return ok() ? value() : std::move(fallback); }

    const E& error() const {
        assert(!ok());
        return std::get<1>(_state);
    }
    E& error() {
        assert(!ok());
        return std::get<1>(_state);
    }

private:
    std::variant<T, E> _state;
};

/// Nothing on success, an E on failure.
template <typename E>
class [[nodiscard]] Result<void, E> {
public:
    /// Success.
    Result() = default;
    Result(E error) : _error(std::move(error)) {}
    template <typename F>
    Result(Failure<F> failure) : _error(E(std::move(failure.error))) {}

    bool ok() const { return !_error.has_value(); }
    explicit operator bool() const { return ok(); }

    const E& error() const {
        assert(_error.has_value());
        return *_error;
    }
    E& error() {
        assert(_error.has_value());
        return *_error;
    }

private:
    std::optional<E> _error;
};

}  // namespace nb::viewer
