#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <utility>

namespace sherlock {

/// What went wrong, coarse enough for a caller (or a remote client) to act on.
enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // bad input from the caller: a malformed query, a bad config value
  kNotFound,         // a file, annotator, object or view that does not exist
  kAlreadyExists,
  kFailedPrecondition,  // the request is valid but the system is not in a state to serve it
  kOutOfRange,
  kDeadlineExceeded,
  kCancelled,          // told to stop through a stop token
  kResourceExhausted,  // busy: a full queue, a limit reached
  kUnavailable,        // a peer or a sensor is not there
  kDataLoss,           // a corrupt or truncated file
  kUnimplemented,
  kPermissionDenied,
  kInternal,  // a bug, or an annotator that threw
};

std::string_view StatusCodeName(StatusCode code);

/// The outcome of an operation whose failure is normal (files, queries, config, DDS).
/// Cheap to copy when ok. Thread-safety: a value type; distinct objects are independent.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return {}; }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  /// "code: message", or "ok".
  std::string ToString() const;

  /// Returns a copy whose message is prefixed with `context`: "context: message".
  Status WithContext(std::string_view context) const;

  friend bool operator==(const Status& a, const Status& b) {
    return a.code_ == b.code_ && a.message_ == b.message_;
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

std::ostream& operator<<(std::ostream& os, const Status& status);

inline Status InvalidArgument(std::string m) {
  return {StatusCode::kInvalidArgument, std::move(m)};
}
inline Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status FailedPrecondition(std::string m) {
  return {StatusCode::kFailedPrecondition, std::move(m)};
}
inline Status DataLoss(std::string m) { return {StatusCode::kDataLoss, std::move(m)}; }
inline Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }
inline Status Unavailable(std::string m) { return {StatusCode::kUnavailable, std::move(m)}; }
inline Status Unimplemented(std::string m) { return {StatusCode::kUnimplemented, std::move(m)}; }
inline Status DeadlineExceeded(std::string m) {
  return {StatusCode::kDeadlineExceeded, std::move(m)};
}
inline Status Cancelled(std::string m) { return {StatusCode::kCancelled, std::move(m)}; }
inline Status ResourceExhausted(std::string m) {
  return {StatusCode::kResourceExhausted, std::move(m)};
}
inline Status OutOfRange(std::string m) { return {StatusCode::kOutOfRange, std::move(m)}; }
inline Status AlreadyExists(std::string m) { return {StatusCode::kAlreadyExists, std::move(m)}; }
inline Status PermissionDenied(std::string m) {
  return {StatusCode::kPermissionDenied, std::move(m)};
}

}  // namespace sherlock

/// Returns from the enclosing function if `expr` (a Status) is not ok.
#define SHERLOCK_RETURN_IF_ERROR(expr)                   \
  do {                                                   \
    ::sherlock::Status sherlock_status_ = (expr);        \
    if (!sherlock_status_.ok()) return sherlock_status_; \
  } while (false)
