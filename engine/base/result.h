#pragma once

#include <cassert>
#include <optional>
#include <utility>

#include "engine/base/status.h"

namespace sherlock {

/// Either a value or the non-ok Status that explains why there is none.
/// Accessing value() of an error Result is a programmer error (asserted).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}         // NOLINT(google-explicit-constructor)
  Result(Status status) : status_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    assert(!status_.ok() && "a Result built from a Status needs an error");
    if (status_.ok()) status_ = Internal("Result built from an ok Status without a value");
  }

  bool ok() const { return value_.has_value(); }
  const Status& status() const { return status_; }

  T& value() & {
    assert(ok());
    return *value_;
  }
  const T& value() const& {
    assert(ok());
    return *value_;
  }
  T&& value() && {
    assert(ok());
    return std::move(*value_);
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

 private:
  std::optional<T> value_;
  Status status_;
};

}  // namespace sherlock

#define SHERLOCK_CONCAT_INNER_(a, b) a##b
#define SHERLOCK_CONCAT_(a, b) SHERLOCK_CONCAT_INNER_(a, b)
#define SHERLOCK_ASSIGN_OR_RETURN_IMPL_(tmp, lhs, expr) \
  auto tmp = (expr);                                    \
  if (!tmp.ok()) return tmp.status();                   \
  lhs = std::move(tmp).value()

/// `SHERLOCK_ASSIGN_OR_RETURN(auto x, MakeX());` returns the error of MakeX() if it failed.
#define SHERLOCK_ASSIGN_OR_RETURN(lhs, expr) \
  SHERLOCK_ASSIGN_OR_RETURN_IMPL_(SHERLOCK_CONCAT_(sherlock_result_, __LINE__), lhs, expr)
