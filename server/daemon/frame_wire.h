#pragma once

#include <memory>

#include "engine/base/result.h"
#include "engine/frame/frame.h"
#include "sherlock.h"  // generated from idl/sherlock.idl

namespace sherlock {

/// An engine Frame from a wire Frame: RGB as sent, depth from millimetres to metres (0 -> NaN),
/// intrinsics and camera pose as sent. InvalidArgument naming the field when the sizes disagree
/// or the protocol is unknown.
Result<std::shared_ptr<const Frame>> FrameFromWire(const sherlock_wire_Frame& wire);

/// Keeps the buffers of a wire Frame alive for as long as it is written.
struct WireFrame {
  std::vector<uint8_t> rgb;
  std::vector<uint16_t> depth_mm;
  sherlock_wire_Frame frame{};
};

/// A wire Frame from an engine Frame (depth rounded to mm; NaN and out of range -> 0).
/// InvalidArgument when the frame is larger than the wire's bound (VGA).
Result<std::unique_ptr<WireFrame>> FrameToWire(const Frame& frame);

}  // namespace sherlock
