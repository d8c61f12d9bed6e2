#pragma once

#include <memory>

#include "engine/base/result.h"
#include "server/daemon/daemon_config.h"

namespace sherlock {

/// sherlockd's parts wired together: the source and the continuous loop, the belief state (its
/// consumers run on the loop's thread after every frame, and every change is made durable
/// before it can be answered from), the knowledge base, planner and matcher, the query service
/// and the health publisher.
/// Thread-safety: Start() and the destructor from one thread.
class Daemon {
 public:
  /// Builds every part from `config` and starts serving. Errors name what is wrong.
  static Result<std::unique_ptr<Daemon>> Start(const DaemonConfig& config);
  /// Stops in order: no new queries (those in flight finish or are cancelled), the loop, the
  /// belief state made durable, then DDS.
  ~Daemon();

  /// One line for the log: domain, source, pipeline, rate, objects restored.
  std::string Describe() const;
  /// Iterations the continuous loop finished so far; it stops growing when the loop hangs.
  uint64_t LoopIterations() const;

 private:
  struct Impl;
  explicit Daemon(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock
