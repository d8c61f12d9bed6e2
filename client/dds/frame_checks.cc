#include "client/dds/frame_checks.h"

#include <cmath>

namespace sherlock::dds {

std::string IntrinsicsProblem(double fx, double fy, double cx, double cy) {
  constexpr double kMinFocalPx = 1.0, kMaxIntrinsicPx = 1e6;
  const auto in_range = [](double v, double lo, double hi) { return v >= lo && v <= hi; };
  if (in_range(fx, kMinFocalPx, kMaxIntrinsicPx) && in_range(fy, kMinFocalPx, kMaxIntrinsicPx) &&
      in_range(cx, -kMaxIntrinsicPx, kMaxIntrinsicPx) &&
      in_range(cy, -kMaxIntrinsicPx, kMaxIntrinsicPx)) {
    return {};
  }
  return "fx and fy must be in [1, 1e6] px, cx and cy in [-1e6, 1e6] px";
}

std::string PoseProblem(double x, double y, double z, double qx, double qy, double qz, double qw) {
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (!(std::abs(norm - 1.0) <= 1e-3))
    return "camera_pose_world's quaternion is not of unit length";
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
    return "camera_pose_world's position is not finite";
  }
  return {};
}

}  // namespace sherlock::dds
