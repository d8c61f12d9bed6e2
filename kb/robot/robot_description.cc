#include "kb/robot/robot_description.h"

#include <yaml-cpp/yaml.h>

#include "engine/base/text_file.h"

namespace sherlock {

const std::set<std::string>& KnownCapabilities() {
  static const std::set<std::string> known{"color", "depth", "localization"};
  return known;
}

Result<RobotDescription> ParseRobotDescription(const std::string& yaml_text,
                                               const std::string& source) {
  YAML::Node root;
  try {  // yaml-cpp reports syntax errors only by throwing
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return InvalidArgument(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap() || !root["name"] || !root["name"].IsScalar()) {
    return InvalidArgument(source + ": a robot description needs a 'name'");
  }
  RobotDescription robot;
  robot.name = root["name"].Scalar();
  const YAML::Node caps = root["capabilities"];
  if (!caps || !caps.IsSequence()) {
    return InvalidArgument(source + ": 'capabilities' must be a list (e.g. [depth, color])");
  }
  for (const auto& c : caps) {
    if (!c.IsScalar() || KnownCapabilities().count(c.Scalar()) == 0) {
      return InvalidArgument(source + ":" + std::to_string(c.Mark().line + 1) +
                             ": unknown capability '" + (c.IsScalar() ? c.Scalar() : "?") +
                             "' (known: color, depth, localization)");
    }
    robot.capabilities.insert(c.Scalar());
  }
  return robot;
}

Result<RobotDescription> LoadRobotDescription(const std::string& path) {
  SHERLOCK_ASSIGN_OR_RETURN(std::string text, ReadTextFile(path, "robot description"));
  return ParseRobotDescription(text, path);
}

}  // namespace sherlock
