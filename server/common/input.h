#pragma once

#include <memory>
#include <string>

#include "engine/base/result.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// Loads one frame from a path given on a command line: `scene:<name>` (a built-in scene, or
/// `scene:<file>.yaml`, rendered from its default camera with ground truth), a .pcd file, a .rec
/// recording (its frame `frame_index`, counted from 0), a TUM RGB-D folder (its frame
/// `frame_index`) or a folder laid out like the RoboSherlock sample. Errors name the path and
/// what is wrong.
Result<std::shared_ptr<const Frame>> LoadInputFrame(const std::string& path, int frame_index = 0);

}  // namespace sherlock
