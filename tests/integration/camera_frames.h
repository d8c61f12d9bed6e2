#pragma once

// Frames as a robot's camera driver hands them to the client library's FramePublisher, for the
// tests that feed sherlockd over the Frame topic.

#include <cstdint>

#include "engine/frame/frame.h"
#include "sherlock/frame_publisher.h"

namespace sherlock::testing {

/// A rendered frame as bytes and millimetres (sensor "head_kinect"; stamp left 0).
client::CameraFrame ToCameraFrame(const Frame& f);

/// Now on the system clock, in ns: the stamp a driver gives a frame it sends.
uint64_t WallClockNs();

}  // namespace sherlock::testing
