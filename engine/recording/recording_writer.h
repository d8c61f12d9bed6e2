#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/base/result.h"
#include "engine/cas/cas.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// Writes frames (and optionally each frame's Cas annotations) to a recording file: length-
/// delimited Protobuf messages, a header and then one message per frame (engine/recording/
/// recording.proto). Images are stored raw, so a replay is bit-exact. Each frame is flushed as it
/// is written, so a crash loses at most the frame being written.
/// Thread-safety: not thread-safe; one thread writes.
class RecordingWriter {
 public:
  /// Creates (or truncates) `path` and writes the header. Errors name the file.
  static Result<std::unique_ptr<RecordingWriter>> Create(const std::string& path,
                                                         const std::string& description = "");
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  /// Appends `frame`; with a non-null `cas`, also its hypotheses and annotations in the generic
  /// form (type name, source, confidence, fields).
  Status Write(const Frame& frame, const Cas* cas = nullptr);
  /// Flushes and closes the file; later writes fail. The destructor closes too.
  Status Close();

  int64_t frames_written() const { return frames_written_; }
  const std::string& path() const { return path_; }

 private:
  struct File;
  RecordingWriter(std::string path, std::unique_ptr<File> file);

  std::string path_;
  std::unique_ptr<File> file_;
  int64_t frames_written_ = 0;
};

}  // namespace sherlock
