#pragma once

#include "server/service/query_handler.h"

namespace sherlock {

class ContinuousLoop;

/// Answers queries from what the daemon perceives: parses the text (syntax errors come back with
/// line and column), then serves each verb.
/// Thread-safety: Handle() runs concurrently on the query pool; it only reads snapshots.
class PerceptionHandler final : public QueryHandler {
 public:
  explicit PerceptionHandler(const ContinuousLoop& loop) : loop_(loop) {}
  void Handle(const IncomingQuery& query, AnswerSink& sink) override;

 private:
  const ContinuousLoop& loop_;
};

}  // namespace sherlock
