#include "server/daemon/frame_wire.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "client/dds/frame_checks.h"
#include "client/dds/wire_text.h"

namespace sherlock {
namespace {

constexpr size_t kMaxPixels = 640 * 480;  // the bound of Frame.depth_mm in idl/sherlock.idl

}  // namespace

Result<std::shared_ptr<const Frame>> FrameFromWire(const sherlock_wire_Frame& w) {
  const std::string who = "frame from sensor '" + std::string(w.sensor_id) + "'";
  if (w.protocol_version == 0 || w.protocol_version > sherlock_wire_kProtocolVersion) {
    return InvalidArgument(who + ": protocol version " + std::to_string(w.protocol_version) +
                           " is not understood (this daemon speaks " +
                           std::to_string(sherlock_wire_kProtocolVersion) + ")");
  }
  const size_t pixels = static_cast<size_t>(w.width) * w.height;
  if (w.width == 0 || w.height == 0 || pixels > kMaxPixels) {
    return InvalidArgument(who + ": size " + std::to_string(w.width) + "x" +
                           std::to_string(w.height) + " is empty or larger than 640x480");
  }
  if (w.rgb._length != 3 * pixels) {
    return InvalidArgument(who + ": rgb has " + std::to_string(w.rgb._length) +
                           " bytes; width*height*3 = " + std::to_string(3 * pixels));
  }
  if (w.depth_mm._length != pixels) {
    return InvalidArgument(who + ": depth_mm has " + std::to_string(w.depth_mm._length) +
                           " values; width*height = " + std::to_string(pixels));
  }
  if (const std::string problem = dds::IntrinsicsProblem(w.fx, w.fy, w.cx, w.cy);
      !problem.empty()) {
    return InvalidArgument(who + ": " + problem);
  }
  auto f = std::make_shared<Frame>();
  f->rgb = RgbImage(static_cast<int>(w.width), static_cast<int>(w.height));
  std::memcpy(f->rgb.data(), w.rgb._buffer, 3 * pixels);
  f->depth_m = DepthImage(static_cast<int>(w.width), static_cast<int>(w.height));
  for (size_t i = 0; i < pixels; ++i) {
    const uint16_t mm = w.depth_mm._buffer[i];
    f->depth_m[i] = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : mm * 0.001f;
  }
  f->intrinsics = {w.fx, w.fy, w.cx, w.cy, static_cast<int>(w.width), static_cast<int>(w.height)};
  if (w.has_pose) {
    const auto& p = w.camera_pose_world;
    if (const std::string problem = dds::PoseProblem(p.x, p.y, p.z, p.qx, p.qy, p.qz, p.qw);
        !problem.empty()) {
      return InvalidArgument(who + ": " + problem);
    }
    const Eigen::Quaterniond q(p.qw, p.qx, p.qy, p.qz);
    Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
    X_WC.linear() = q.normalized().toRotationMatrix();
    X_WC.translation() = Eigen::Vector3d(p.x, p.y, p.z);
    f->X_WC = X_WC;
  }
  f->stamp_ns = static_cast<int64_t>(w.stamp_ns);
  f->sensor_id = w.sensor_id;
  return std::shared_ptr<const Frame>(std::move(f));
}

Result<std::unique_ptr<WireFrame>> FrameToWire(const Frame& frame) {
  const size_t pixels = frame.rgb.size();
  if (pixels == 0 || pixels > kMaxPixels || frame.depth_m.size() != pixels) {
    return InvalidArgument("frame of " + std::to_string(frame.rgb.width()) + "x" +
                           std::to_string(frame.rgb.height()) +
                           " cannot be sent: it must be non-empty, at most 640x480, with depth "
                           "of the same size");
  }
  auto out = std::make_unique<WireFrame>();
  out->rgb.resize(3 * pixels);
  std::memcpy(out->rgb.data(), frame.rgb.data(), 3 * pixels);
  out->depth_mm.resize(pixels);
  for (size_t i = 0; i < pixels; ++i) {
    const float d = frame.depth_m[i];
    out->depth_mm[i] =
        (std::isfinite(d) && d > 0 && d < 65.0f) ? static_cast<uint16_t>(std::lround(d * 1000)) : 0;
  }
  sherlock_wire_Frame& w = out->frame;
  w.protocol_version = sherlock_wire_kProtocolVersion;
  dds::CopyText(w.sensor_id, frame.sensor_id);
  w.stamp_ns = static_cast<uint64_t>(frame.stamp_ns);
  w.width = static_cast<uint32_t>(frame.rgb.width());
  w.height = static_cast<uint32_t>(frame.rgb.height());
  w.fx = frame.intrinsics.fx;
  w.fy = frame.intrinsics.fy;
  w.cx = frame.intrinsics.cx;
  w.cy = frame.intrinsics.cy;
  w.has_pose = frame.X_WC.has_value();
  if (frame.X_WC) {
    const Eigen::Quaterniond q(frame.X_WC->rotation());
    const Eigen::Vector3d t = frame.X_WC->translation();
    w.camera_pose_world = {t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w()};
  }
  w.rgb._maximum = w.rgb._length = static_cast<uint32_t>(out->rgb.size());
  w.rgb._buffer = out->rgb.data();
  w.rgb._release = false;
  w.depth_mm._maximum = w.depth_mm._length = static_cast<uint32_t>(pixels);
  w.depth_mm._buffer = out->depth_mm.data();
  w.depth_mm._release = false;
  return out;
}

}  // namespace sherlock
