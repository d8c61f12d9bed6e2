#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/base/result.h"
#include "engine/sources/frame_source.h"

namespace sherlock {

/// Opens a frame source from a name, as given on a command line or in the daemon config:
///   scene:<name>         a built-in scene's episode (breakfast, chemistry-lab, supermarket-shelf)
///   scene:<path>.yaml    the episode of a scene description file
///   <file>.pcd           one PCD frame
///   <file>.rec           a recording, replayed at its recorded rate (`loop` repeats it)
///   <folder>             the TUM RGB-D layout (rgb.txt, depth.txt), or a RoboSherlock folder
///                        (rgb_<stamp>.png, depth_<stamp>.png) as one frame
/// With `loop`, single frames repeat, and episodes and recordings start over. Errors name the input
/// and what is wrong; an input of none of these layouts is InvalidArgument ("unknown layout").
Result<std::unique_ptr<FrameSource>> OpenFrameSource(const std::string& input, bool loop = false);

/// Loads one frame from any input OpenFrameSource takes: the first frame of a sequence or
/// recording, the default view of a scene (not the episode's first frame: the scene's own
/// camera, with its ground truth), rendered with `seed` when given (else the scene's own), as
/// `sherlock evaluate --synthetic --seeds` renders it. A seed for any other input is
/// InvalidArgument.
Result<std::shared_ptr<const Frame>> LoadOneFrame(const std::string& input,
                                                  std::optional<uint64_t> seed = std::nullopt);

}  // namespace sherlock
