// Fuzzes what sherlockd does with a received Frame sample (FrameFromWire, then the organized
// cloud the pipeline derives first), without DDS: the sample is built from the input within
// the IDL's bounds, as Cyclone delivers one. No sample may crash it; an accepted frame must be
// one the pipeline can take: the sizes agree, intrinsics and camera pose are finite, every
// depth is NaN or in (0, 65.535] m, and every cloud point is finite or NaN.
//
// Input: 2 bytes protocol version, 2 width, 2 height, 4 doubles fx fy cx cy, 1 has_pose,
// 7 doubles pose, 4 rgb length, 4 depth length, then the bytes the two buffers repeat.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/cas/cas.h"
#include "engine/cas/views.h"
#include "server/daemon/frame_wire.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using sherlock::fuzz::Take;

void Fail(const char* what) {
  std::fprintf(stderr, "frame_sample_fuzz: %s\n", what);
  std::abort();
}

// The payload repeated up to n bytes (zeros when there is none).
template <typename T>
std::vector<T> Fill(const std::uint8_t* data, std::size_t size, std::size_t n) {
  std::vector<T> out(n);
  auto* bytes = reinterpret_cast<std::uint8_t*>(out.data());
  for (std::size_t i = 0; size > 0 && i < n * sizeof(T); ++i) bytes[i] = data[i % size];
  return out;
}

bool Finite(const Eigen::Isometry3d& X) { return X.matrix().allFinite(); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  sherlock_wire_Frame w{};
  w.protocol_version = Take<std::uint16_t>(data, size);
  w.width = Take<std::uint16_t>(data, size);
  w.height = Take<std::uint16_t>(data, size);
  w.fx = Take<double>(data, size);
  w.fy = Take<double>(data, size);
  w.cx = Take<double>(data, size);
  w.cy = Take<double>(data, size);
  w.has_pose = Take<std::uint8_t>(data, size) & 1;
  w.camera_pose_world = {Take<double>(data, size), Take<double>(data, size),
                         Take<double>(data, size), Take<double>(data, size),
                         Take<double>(data, size), Take<double>(data, size),
                         Take<double>(data, size)};
  // The IDL's bounds: Cyclone drops longer sequences before the daemon sees them.
  const std::size_t rgb_length = Take<std::uint32_t>(data, size) % (921600 + 1);
  const std::size_t depth_length = Take<std::uint32_t>(data, size) % (307200 + 1);
  auto rgb = Fill<std::uint8_t>(data, size, rgb_length);
  auto depth = Fill<std::uint16_t>(data, size, depth_length);
  std::strcpy(w.sensor_id, "fuzz");
  w.rgb = {static_cast<std::uint32_t>(rgb.size()), static_cast<std::uint32_t>(rgb.size()),
           rgb.data(), false};
  w.depth_mm = {static_cast<std::uint32_t>(depth.size()), static_cast<std::uint32_t>(depth.size()),
                depth.data(), false};

  const auto frame = sherlock::FrameFromWire(w);
  if (!frame.ok()) {
    if (frame.status().message().find("frame from sensor 'fuzz'") == std::string::npos) {
      Fail("an error that does not name the sensor");
    }
    return 0;
  }
  const sherlock::Frame& f = **frame;
  if (f.rgb.size() != f.depth_m.size() || f.rgb.width() != static_cast<int>(w.width)) {
    Fail("sizes disagree");
  }
  const auto& k = f.intrinsics;
  if (!std::isfinite(k.fx) || !std::isfinite(k.fy) || !std::isfinite(k.cx) ||
      !std::isfinite(k.cy) || !(k.fx > 0) || !(k.fy > 0)) {
    Fail("accepted intrinsics that are not finite and positive");
  }
  if (f.X_WC && !Finite(*f.X_WC)) Fail("accepted a camera pose that is not finite");
  for (std::size_t i = 0; i < f.depth_m.size(); ++i) {
    const float d = f.depth_m[i];
    if (!std::isnan(d) && !(d > 0 && d <= 65.535f)) Fail("depth out of range");
  }
  sherlock::Cas cas(*frame);
  const auto cloud = cas.View<sherlock::OrganizedCloud>(sherlock::kCloudView);
  if (cloud == nullptr) Fail("no cloud for an accepted frame");
  for (const auto& p : cloud->points_C) {
    if (sherlock::OrganizedCloud::Valid(p) && !p.allFinite()) Fail("a point that is not finite");
  }
  return 0;
}
