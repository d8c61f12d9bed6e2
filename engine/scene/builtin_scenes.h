#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/base/result.h"
#include "engine/scene/scene.h"

namespace sherlock {

/// Names of the scenes built into the binary: breakfast, chemistry-lab, supermarket-shelf. Their
/// descriptions are copies of config/scenes/<name>.yaml (a test keeps them equal), so the daemon
/// runs with no files at all.
const std::vector<std::string>& BuiltinSceneNames();

/// The embedded YAML of a built-in scene; NotFound naming the known scenes otherwise.
Result<std::string_view> BuiltinSceneYaml(std::string_view name);

/// The built-in scene `name`, parsed.
Result<Scene> LoadBuiltinScene(std::string_view name);

}  // namespace sherlock
