// wbgrasp (base, the lowest layer): errors at the edges of the library as values.
//
// Everything that reads or writes a file, and every entry point that checks an input it cannot
// trust (an object to rank, a template to add), returns a Result: the value, or an Error whose
// message is one line naming the source, the place in it and the bad value, e.g.
//
//   mug.json: primitives[1].radius: must be from 0.0005 to 0.6 m, got -0.01
//
// C++20 has no std::expected; Result is the small part of it the library needs. Nothing throws
// for bad input; a Result asked for the value it does not hold throws BadResultAccess (a
// programming error, not an input error). The io module spells them io::Result and io::Error.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace wbgrasp {

/// What went wrong with an input or an output: a one-line message, "<file>: <path>: <problem>, got <value>".
struct Error {
  std::string message;
};

/// Thrown by Result::value() on a Result that holds an Error, and by Result::error() on one that
/// does not: a bug in the caller, never a report about the input.
class BadResultAccess : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Either a T or an Error.
/// @tparam T the value type (use Result<void> for an operation that returns nothing).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}      // NOLINT: implicit on purpose
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}  // NOLINT: implicit on purpose

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  /// The value; throws BadResultAccess (with the error's message) if this holds an Error.
  [[nodiscard]] T& value() & {
    check();
    return std::get<0>(v_);
  }
  [[nodiscard]] const T& value() const& {
    check();
    return std::get<0>(v_);
  }
  [[nodiscard]] T&& value() && {
    check();
    return std::get<0>(std::move(v_));
  }

  /// The error; throws BadResultAccess if this holds a value.
  [[nodiscard]] const Error& error() const {
    if (ok()) throw BadResultAccess("wbgrasp::Result::error() called on a value");
    return std::get<1>(v_);
  }

 private:
  void check() const {
    if (!ok()) throw BadResultAccess("wbgrasp::Result::value() called on an error: " + std::get<1>(v_).message);
  }
  std::variant<T, Error> v_;
};

/// Success, or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)) {}  // NOLINT: implicit on purpose

  [[nodiscard]] bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }

  /// Throws BadResultAccess (with the error's message) if this holds an Error.
  void value() const {
    if (error_) throw BadResultAccess("wbgrasp::Result::value() called on an error: " + error_->message);
  }
  /// The error; throws BadResultAccess if this is a success.
  [[nodiscard]] const Error& error() const {
    if (!error_) throw BadResultAccess("wbgrasp::Result::error() called on a success");
    return *error_;
  }

 private:
  std::optional<Error> error_;
};

}  // namespace wbgrasp
