#include "server/common/input.h"

#include <filesystem>

#include "engine/recording/replay_source.h"
#include "engine/sources/open_source.h"
#include "engine/sources/tum_sequence.h"

namespace sherlock {
namespace {

// Frame `index` of a sequence, read without pacing.
Result<std::shared_ptr<const Frame>> NthFrame(FrameSource& source, const std::string& path,
                                              int index) {
  for (int i = 0;; ++i) {
    Result<std::shared_ptr<const Frame>> frame = source.Next();
    if (!frame.ok()) {
      if (frame.status().code() == StatusCode::kOutOfRange) {
        return OutOfRange("input '" + path + "' has " + std::to_string(i) + " frames; frame " +
                          std::to_string(index) + " asked for");
      }
      return frame.status();
    }
    if (i == index) return frame;
  }
}

}  // namespace

Result<std::shared_ptr<const Frame>> LoadInputFrame(const std::string& path, int frame_index) {
  if (frame_index < 0) return InvalidArgument("frame index must not be negative");
  if (std::filesystem::path(path).extension() == ".rec") {
    ReplayOptions unpaced;
    unpaced.speed = 0;
    SHERLOCK_ASSIGN_OR_RETURN(auto replay, ReplaySource::Open(path, unpaced));
    return NthFrame(*replay, path, frame_index);
  }
  if (IsTumFolder(path)) {
    SHERLOCK_ASSIGN_OR_RETURN(auto tum, TumSequenceSource::Open(path));
    return NthFrame(*tum, path, frame_index);
  }
  if (frame_index != 0) {
    return InvalidArgument("input '" + path + "' holds one frame; frame " +
                           std::to_string(frame_index) + " asked for");
  }
  return LoadOneFrame(path);
}

}  // namespace sherlock
