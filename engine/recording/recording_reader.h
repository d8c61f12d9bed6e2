#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/base/result.h"
#include "engine/recording/recorded_frame.h"

namespace sherlock {

/// Reads a recording written by RecordingWriter, frame by frame.
/// A truncated or corrupt recording yields every whole frame before the damage, then DataLoss
/// naming the file and the index of the damaged frame.
/// Thread-safety: not thread-safe; one thread reads.
class RecordingReader {
 public:
  /// Opens `path` and checks its header. NotFound when missing; DataLoss when it is not a
  /// recording (or its header is damaged); Unimplemented for a newer format version.
  static Result<std::unique_ptr<RecordingReader>> Open(const std::string& path);
  ~RecordingReader();
  RecordingReader(const RecordingReader&) = delete;
  RecordingReader& operator=(const RecordingReader&) = delete;

  /// The next frame; OutOfRange at the clean end of the file; DataLoss at damage.
  Result<RecordedFrame> Next();
  /// Goes back to the first frame.
  Status Rewind();

  /// Index of the frame Next() reads next.
  int64_t next_index() const { return next_index_; }
  const std::string& path() const { return path_; }
  const std::string& description() const { return description_; }

 private:
  struct File;
  RecordingReader(std::string path, std::unique_ptr<File> file);
  Status ReadHeader();

  std::string path_;
  std::string description_;
  std::unique_ptr<File> file_;
  int64_t next_index_ = 0;
  bool damaged_ = false;
  Status damage_;
};

}  // namespace sherlock
