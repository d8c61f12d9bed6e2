#include "server/common/paths.h"

#include <cstdlib>

namespace sherlock {

std::string ConfigDir() {
  if (const char* dir = std::getenv("SHERLOCK_CONFIG_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  return SHERLOCK_CONFIG_DIR;
}

std::string DataDir() {
  if (const char* dir = std::getenv("SHERLOCK_DATA_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  return SHERLOCK_DEFAULT_DATA_DIR;
}

std::string PipelinePath(const std::string& name) {
  if (name.find('/') != std::string::npos) return name;
  const bool has_extension = name.size() > 5 && name.substr(name.size() - 5) == ".yaml";
  return ConfigDir() + "/pipelines/" + name + (has_extension ? "" : ".yaml");
}

}  // namespace sherlock
