#pragma once

#include <set>
#include <string>

#include "engine/base/result.h"

namespace sherlock {

/// What a robot's perception hardware can do; the planner refuses annotators whose capabilities
/// the robot lacks. Loaded from config/robots/*.yaml:
///
///   name: pr2
///   capabilities: [depth, color]
struct RobotDescription {
  std::string name;
  std::set<std::string> capabilities;  // "depth", "color", "localization"

  bool Has(const std::string& capability) const { return capabilities.count(capability) != 0; }
};

/// The capabilities Sherlock knows; a robot file naming another is an error.
const std::set<std::string>& KnownCapabilities();

Result<RobotDescription> ParseRobotDescription(const std::string& yaml_text,
                                               const std::string& source);
Result<RobotDescription> LoadRobotDescription(const std::string& path);

}  // namespace sherlock
