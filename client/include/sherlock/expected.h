#pragma once

#include <optional>
#include <string>
#include <utility>

namespace sherlock::client {

/// Why a call failed: a code of sherlock::StatusCode and a message naming what was wrong.
struct Error {
  int code = 0;
  std::string message;
};

/// A value or an Error. Reading value() of an error is a programmer error.
template <typename T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Expected(Error error) : error_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return value_.has_value(); }
  T& value() { return *value_; }
  const T& value() const { return *value_; }
  const Error& error() const { return error_; }

 private:
  std::optional<T> value_;
  Error error_;
};

}  // namespace sherlock::client
