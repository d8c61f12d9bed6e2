#pragma once

#include <string>

#include "engine/base/result.h"

namespace sherlock {

/// The whole content of the file at `path`; NotFound("cannot open <what> '<path>'") when it
/// cannot be read. `what` names the file's role: "pipeline file", "config file", ...
Result<std::string> ReadTextFile(const std::string& path, const std::string& what);

}  // namespace sherlock
