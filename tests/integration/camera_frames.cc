#include "camera_frames.h"

#include <chrono>
#include <cmath>

namespace sherlock::testing {

client::CameraFrame ToCameraFrame(const Frame& f) {
  client::CameraFrame c;
  c.sensor_id = "head_kinect";
  c.width = static_cast<uint32_t>(f.rgb.width());
  c.height = static_cast<uint32_t>(f.rgb.height());
  c.fx = f.intrinsics.fx;
  c.fy = f.intrinsics.fy;
  c.cx = f.intrinsics.cx;
  c.cy = f.intrinsics.cy;
  if (f.X_WC) {
    const Eigen::Quaterniond q(f.X_WC->rotation());
    const Eigen::Vector3d t = f.X_WC->translation();
    c.camera_pose_world = client::Pose{t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
  }
  const auto* rgb = reinterpret_cast<const uint8_t*>(f.rgb.data());
  c.rgb.assign(rgb, rgb + 3 * f.rgb.size());
  c.depth_mm.resize(f.depth_m.size());
  for (size_t i = 0; i < f.depth_m.size(); ++i) {
    const float d = f.depth_m[i];
    c.depth_mm[i] = std::isfinite(d) ? static_cast<uint16_t>(std::lround(d * 1000)) : 0;
  }
  return c;
}

uint64_t WallClockNs() {
  return static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                   std::chrono::system_clock::now().time_since_epoch())
                                   .count());
}

}  // namespace sherlock::testing
