#pragma once

/// Feeds camera frames to sherlockd over DDS (a daemon configured with `source: {type: dds}`):
/// what a robot's camera driver links. Standard C++ only.
///
///   auto publisher = sherlock::client::FramePublisher::Create();
///   sherlock::client::CameraFrame f;  // fill sensor_id, stamp, size, intrinsics, rgb, depth
///   auto sent = publisher.value()->Publish(f);
///   if (!sent.ok()) { /* sent.error().message names the field that is wrong */ }

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sherlock/client.h"
#include "sherlock/expected.h"
#include "sherlock/types.h"

namespace sherlock::client {

/// One registered RGB-D frame. Depth is registered to RGB and has the same size.
struct CameraFrame {
  std::string sensor_id;                  // e.g. "head_kinect"
  std::uint64_t stamp_ns = 0;             // acquisition time, ns since the epoch
  std::uint32_t width = 0;                // at most 640
  std::uint32_t height = 0;               // at most 480
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pinhole intrinsics, pixels
  std::optional<Pose> camera_pose_world;  // pose of the camera in the world, when known
  std::vector<std::uint8_t> rgb;          // width*height*3 bytes, row-major R G B
  std::vector<std::uint16_t> depth_mm;    // width*height, millimetres, 0 = no reading
};

/// Publishes CameraFrames on the Frame topic (reliable, keep-last 1: a slow daemon gets the
/// newest frame, never a backlog). Thread-safety: Publish() may be called from any thread.
class FramePublisher {
 public:
  /// Creates the DDS writer; it does not wait for a daemon (frames sent before one is there are
  /// dropped). `options.dds_config_xml` empty means loopback with the large-sample settings VGA
  /// frames need; a process that also connects a Client to the same domain must create the
  /// FramePublisher first (a domain is configured by the first participant of the process).
  static Expected<std::unique_ptr<FramePublisher>> Create(const ClientOptions& options = {});
  ~FramePublisher();
  FramePublisher(const FramePublisher&) = delete;
  FramePublisher& operator=(const FramePublisher&) = delete;

  /// Sends one frame. Errors name what is wrong (sizes, intrinsics, DDS); returns the number of
  /// frames sent so far.
  Expected<std::uint64_t> Publish(const CameraFrame& frame);

  /// Waits until a daemon's frame reader is matched; false after `timeout`.
  bool WaitForSubscriber(std::chrono::milliseconds timeout);

 private:
  struct Impl;
  explicit FramePublisher(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sherlock::client
