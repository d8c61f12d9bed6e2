#pragma once

#include <string>

#include "engine/base/result.h"
#include "engine/scene/scene.h"

namespace sherlock {

/// Builds a Scene from its YAML description (the format is documented in config/scenes/README.md).
/// `origin` names the text in errors (a file path, or "builtin:breakfast"); every error names the
/// key and what is wrong with it. Thread-safety: pure function.
Result<Scene> ParseSceneYaml(const std::string& yaml_text, const std::string& origin);

/// Reads and parses a scene description file. NotFound when it does not exist.
Result<Scene> LoadSceneFile(const std::string& path);

}  // namespace sherlock
