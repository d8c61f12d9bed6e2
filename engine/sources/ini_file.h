#pragma once

#include <map>
#include <string>

#include "engine/base/result.h"

namespace sherlock {

/// "section.key" -> value from an INI file (';' and '#' start comments; spaces trimmed).
Result<std::map<std::string, std::string>> ReadIniFile(const std::string& path);

}  // namespace sherlock
