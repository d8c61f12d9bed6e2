#pragma once

#include <Eigen/Core>
#include <string>

namespace sherlock {

/// Pinhole intrinsics of an organized frame, in pixels.
struct Intrinsics {
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
  int width = 640;
  int height = 480;

  /// Point in the camera frame (x right, y down, z forward; metres) of pixel (u, v) at depth z.
  Eigen::Vector3f Unproject(float u, float v, float z_m) const {
    return {static_cast<float>((u - cx) * z_m / fx), static_cast<float>((v - cy) * z_m / fy), z_m};
  }
  /// Pixel coordinates of p_CP (camera frame). REQUIRES: p_CP.z() > 0.
  Eigen::Vector2f Project(const Eigen::Vector3f& p_CP) const {
    return {static_cast<float>(fx * p_CP.x() / p_CP.z() + cx),
            static_cast<float>(fy * p_CP.y() / p_CP.z() + cy)};
  }
  friend bool operator==(const Intrinsics&, const Intrinsics&) = default;
};

}  // namespace sherlock
