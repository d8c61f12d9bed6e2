#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/base/result.h"

namespace sherlock {

/// The latest analysed frame drawn with its hypotheses and their labels, PNG-encoded.
struct SnapshotImage {
  std::vector<uint8_t> png;
  uint32_t width = 0, height = 0;
  int64_t stamp_ns = 0;  // the frame's acquisition time
  uint32_t hypotheses = 0;
};

/// Answers `sherlock snapshot`: reads SnapshotRequests and answers each with a Snapshot in the
/// asking client's partition, after the matched-reader check of DDS-NOTES.md (the reply is only
/// written once the requester's reply reader is matched). `render` makes the image; it runs on
/// the service's own thread, never on the continuous loop's.
/// Thread-safety: Create() and the destructor from one thread.
class SnapshotService {
 public:
  using Render = std::function<Result<SnapshotImage>()>;
  static Result<std::unique_ptr<SnapshotService>> Create(int participant, Render render);
  ~SnapshotService();

  /// Requests answered so far (with an image or an error).
  uint64_t answered() const;

 private:
  struct Impl;
  explicit SnapshotService(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock
