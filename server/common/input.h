#pragma once

#include <memory>
#include <string>

#include "engine/base/result.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// Loads one frame from a path given on a command line: a folder laid out like the RoboSherlock
/// sample. Errors name the path and what is wrong.
Result<std::shared_ptr<const Frame>> LoadInputFrame(const std::string& path);

}  // namespace sherlock
