#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace sherlock {

/// Whether two points of neighbouring pixels (one apart in the image) lie on one surface: their
/// depths differ by less than 6 mm, or by less than 1.5 cm at 1 m, growing with the square of the
/// depth (the sensor's depth step). Used where a walk follows one surface pixel by pixel.
inline bool NeighboursContinuous(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  const float z = a.z();
  return std::abs(a.z() - b.z()) < std::max(0.006f, 0.015f * z * z);
}

}  // namespace sherlock
