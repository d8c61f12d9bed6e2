#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/status.h"

namespace sherlock {

/// One annotation of an answered object, in the wire's textual form.
struct AnswerAnnotation {
  std::string name;   // "SemanticColor.color"
  std::string value;  // "green"
  double confidence = 1.0;
};

/// One object of an answer. Pose is in the world frame: x y z qx qy qz qw.
struct AnswerObjectData {
  std::string id;
  std::string class_name;
  double confidence = 0.0;
  std::optional<std::vector<double>> pose_world;
  std::vector<AnswerAnnotation> annotations;
  std::vector<AnswerAnnotation> inspected;
};

/// A query as the service received it.
struct IncomingQuery {
  std::string client_id;
  uint64_t query_id = 0;
  std::string text;
  std::chrono::steady_clock::time_point deadline;
};

/// How fresh the perception behind an answer is: every answer sample carries it, so that a client
/// can tell an answer from an aging belief state (the sensor stalled or its source ended).
struct AnswerFreshness {
  double frame_age_s = -1;   // since the latest analysed frame; -1: none yet
  bool stale = false;        // the source is not delivering, or that frame is too old
  std::string source_state;  // the loop's source state ("running", "stalled: ...", "ended")
};

/// Where a handler streams its answers. Send() returns false once the client is gone, so that a
/// long answer stops early. Finish() sends the final answer; the sink sends one itself (an
/// internal error) if a handler returns without finishing.
class AnswerSink {
 public:
  virtual ~AnswerSink() = default;
  virtual bool Send(const AnswerObjectData& object) = 0;
  virtual void Finish(const Status& status) = 0;
  /// Whether the client is still there to receive answers (a long task asks between sends).
  virtual bool ClientPresent() const { return true; }
  /// Stamps the answers sent from now on (a sink without the notion ignores it).
  virtual void SetFreshness(const AnswerFreshness& /*freshness*/) {}
};

/// Answers queries. Thread-safety: Handle() runs concurrently on the service's query pool.
class QueryHandler {
 public:
  virtual ~QueryHandler() = default;
  virtual void Handle(const IncomingQuery& query, AnswerSink& sink) = 0;
};

}  // namespace sherlock
