// sketchform/core/result.hpp: the value-or-error type returned by everything that reads user input.
//
// Who may include: every module. Header-only, no dependencies beyond the standard library.
//
// Contract (see STYLE.md, "Errors: detect here, handle there"): functions that can fail because of
// data (a stroke, a slider, a file, a command-line argument) return Result<T>. The error is one human
// sentence that names what was wrong and, where it helps, how to fix it. Asserts are only for
// programmer mistakes, and no exception crosses a module boundary.
#pragma once

#include <cassert>
#include <charconv>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>

namespace sf {

struct Error {
    std::string message;
};

// Makes an Error; `return fail("profile has ", n, " points")` reads as the sentence it produces.
template <class... Parts>
[[nodiscard]] Error fail(Parts&&... parts) {
    std::string message;
    auto append = [&message](const auto& part) {
        using Part = std::decay_t<decltype(part)>;
        if constexpr (std::is_floating_point_v<Part>) {
            // Shortest form that reads back the same ("0.1", "1e-07", "nan"), not to_string's "0.100000".
            char buffer[32];
            const auto end = std::to_chars(buffer, buffer + sizeof buffer, part).ptr;
            message.append(buffer, end);
        } else if constexpr (std::is_arithmetic_v<Part>) {
            message += std::to_string(part);
        } else {
            message += part;
        }
    };
    (append(parts), ...);
    return Error{std::move(message)};
}

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
    Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

    [[nodiscard]] bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    // Precondition: ok().
    T& value() & {
        assert(ok());
        return std::get<0>(state_);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(state_);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(state_));
    }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }

    // Precondition: !ok().
    [[nodiscard]] const Error& error() const {
        assert(!ok());
        return std::get<1>(state_);
    }

private:
    std::variant<T, Error> state_;
};

template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : error_(std::move(error)), failed_(true) {}  // NOLINT(google-explicit-constructor)

    [[nodiscard]] bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    [[nodiscard]] const Error& error() const {
        assert(failed_);
        return error_;
    }

private:
    Error error_;
    bool failed_ = false;
};

}  // namespace sf
