#pragma once

#include <chrono>
#include <stop_token>

#include "engine/base/status.h"
#include "engine/cas/cas.h"

namespace sherlock {

/// What an annotator gets besides the Cas: when it must be done, and a stop token it checks in its
/// loops. An annotator that sees ShouldStop() returns Cancelled promptly; what it added stays.
struct RunContext {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::stop_token stop;

  bool ShouldStop() const {
    return stop.stop_requested() || std::chrono::steady_clock::now() > deadline;
  }
};

/// A primitive analysis engine. Each concrete annotator also has
/// `static const AnnotatorDescriptor& Descriptor()` and a constructor from `const ParameterMap&`
/// (see registry.h). Thread-safety: Process() may run concurrently on distinct Cas objects; an
/// instance holds no per-frame state across calls unless its descriptor says so.
class Annotator {
 public:
  virtual ~Annotator() = default;
  virtual Status Process(Cas& cas, const RunContext& context) = 0;
};

}  // namespace sherlock
