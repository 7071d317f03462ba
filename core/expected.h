// Input errors as values (docs/architecture.md: programmer errors abort, input errors are values carrying a
// message and where in the input they were found; only cli/ turns them into exit codes). Owns: Error and
// Expected<T>. A minimal stand-in for C++23 std::expected, which this C++20 toolchain does not ship.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace xs::core {

struct Error {
  std::string message;  // one line, names the offending input (file, argument, line)
};

template <typename T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}      // NOLINT: implicit like std::expected
  Expected(Error error) : state_(std::move(error)) {}  // NOLINT

  bool has_value() const { return state_.index() == 0; }
  explicit operator bool() const { return has_value(); }

  const T& value() const& {
    CheckHasValue();
    return std::get<0>(state_);
  }
  T& value() & {
    CheckHasValue();
    return std::get<0>(state_);
  }
  T&& value() && {
    CheckHasValue();
    return std::get<0>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  const Error& error() const { return std::get<1>(state_); }

 private:
  void CheckHasValue() const {
    if (!has_value()) {
      std::fprintf(stderr, "xenoscope: internal error: value() on an error: %s\n", error().message.c_str());
      std::abort();
    }
  }
  std::variant<T, Error> state_;
};

inline Error MakeError(std::string message) { return Error{std::move(message)}; }

}  // namespace xs::core
