#pragma once

#include <memory>
#include <string>

#include "engine/base/result.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// A collection reader: produces frames one after another.
/// Thread-safety: not thread-safe; one consumer calls Next().
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame; OutOfRange at the end of a finite source; other errors name the input.
  virtual Result<std::shared_ptr<const Frame>> Next() = 0;
  /// What the source reads, for logs and health ("png pair rgb_1.png", "scene breakfast").
  virtual std::string Describe() const = 0;
};

}  // namespace sherlock
