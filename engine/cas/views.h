#pragma once

// View types of the Cas that the engine itself provides. Annotators add their own view types
// (normals, planes, ...) next to their code and register them in the TypeSystem.

#include <Eigen/Core>
#include <vector>

namespace sherlock {

/// Names of the engine's views.
inline constexpr char kRgbView[] = "rgb";      // RgbImage, from the frame
inline constexpr char kDepthView[] = "depth";  // DepthImage in metres, from the frame
inline constexpr char kCloudView[] = "cloud";  // OrganizedCloud, derived on first use

/// Organized point cloud in the camera frame: one point per pixel, NaN where depth is invalid.
struct OrganizedCloud {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> points_C;  // metres, camera frame (x right, y down, z forward)

  const Eigen::Vector3f& at(int x, int y) const {
    return points_C[static_cast<size_t>(y) * width + x];
  }
  static bool Valid(const Eigen::Vector3f& p) { return p.z() == p.z(); }  // false for NaN
};

}  // namespace sherlock

namespace sherlock {

inline constexpr char kNormalsView[] = "normals";  // NormalMap, made by a normal estimator

/// Unit surface normals per pixel in the camera frame, pointing towards the camera; NaN where no
/// normal could be estimated.
struct NormalMap {
  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> normals_C;
};

}  // namespace sherlock
