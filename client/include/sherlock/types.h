#pragma once

/// Value types shared by the client library's headers. Standard C++ only.

#include <string>

namespace sherlock::client {

/// Pose of an object in the world frame: metres and a unit quaternion.
struct Pose {
  double x = 0, y = 0, z = 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
};

/// One annotation of an object: "SemanticColor.color" = "green" with its confidence in [0, 1].
struct Annotation {
  std::string name;
  std::string value;
  double confidence = 1.0;
};

}  // namespace sherlock::client
