#pragma once

#include <dds/dds.h>

#include <chrono>
#include <memory>

#include "server/service/client_writers.h"
#include "server/service/query_handler.h"

namespace sherlock {

/// Streams one query's answers to its client: one sample per object, then a final one.
/// Not thread-safe: one handler uses it.
class DdsAnswerSink final : public AnswerSink {
 public:
  DdsAnswerSink(std::shared_ptr<ClientWriter> writer, const IncomingQuery& query,
                bool reader_matched);
  ~DdsAnswerSink() override;

  bool Send(const AnswerObjectData& object) override;
  void Finish(const Status& status) override;
  bool ClientPresent() const override;
  void SetFreshness(const AnswerFreshness& freshness) override { freshness_ = freshness; }
  bool finished() const { return finished_; }
  /// How many objects reached the writer.
  uint32_t sent() const { return sequence_; }

 private:
  std::shared_ptr<ClientWriter> writer_;
  std::string client_id_;
  uint64_t query_id_;
  bool reader_matched_;
  uint32_t sequence_ = 0;
  bool finished_ = false;
  AnswerFreshness freshness_;
};

}  // namespace sherlock
