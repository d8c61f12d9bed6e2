#pragma once

#include <chrono>
#include <functional>
#include <stop_token>

#include "engine/base/status.h"
#include "engine/cas/cas.h"
#include "engine/pipeline/parallel_for.h"

namespace sherlock {

/// What an annotator gets besides the Cas: when it must be done, a stop token it checks in its
/// loops, and the workers it may share a loop with. An annotator that sees ShouldStop() returns
/// Cancelled promptly; what it added stays.
struct RunContext {
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  std::stop_token stop;
  /// The executor's workers (nullptr: none, ParallelFor runs on the calling thread).
  ThreadPool* pool = nullptr;

  bool ShouldStop() const {
    return stop.stop_requested() || std::chrono::steady_clock::now() > deadline;
  }
  /// A loop over [begin, end) in chunks of `grain`, shared with idle workers (see parallel_for.h).
  /// The pipeline's critical path (normals, supports, clusters) is one annotator after another;
  /// this is how it uses the second core.
  void ParallelFor(int begin, int end, int grain, const std::function<void(int, int)>& body) const {
    sherlock::ParallelFor(pool, begin, end, grain, body);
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
