#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/frame/camera.h"
#include "engine/frame/image.h"

namespace sherlock {

/// What a human label or a renderer says about one object in a frame. Only tests, evaluations and
/// training read it; nothing on the perception path does.
struct GroundTruthObject {
  uint16_t label = 0;      // its value in GroundTruth::labels
  std::string class_name;  // e.g. "CerealBox", or "object" when a dataset does not say
  std::string color;       // semantic colour word, empty when unknown
  std::string shape;       // box, round or flat, empty when unknown
  std::string size;        // small, medium or big, empty when unknown
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();  // pose of the object in the world
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();      // full size along its own axes
};

struct GroundTruth {
  LabelImage labels;  // same size as the frame; 0 = background or unlabelled
  std::vector<GroundTruthObject> objects;
};

/// One RGB-D observation. Immutable once made; shared as std::shared_ptr<const Frame> across
/// threads. Depth is registered to RGB; both have the intrinsics' size.
struct Frame {
  RgbImage rgb;
  DepthImage depth_m;  // metres, NaN for invalid
  Intrinsics intrinsics;
  std::optional<Eigen::Isometry3d> X_WC;  // pose of the camera in the world; unknown if empty
  int64_t stamp_ns = 0;                   // acquisition time, nanoseconds since the epoch
  std::string sensor_id;
  std::shared_ptr<const GroundTruth> ground_truth;  // null unless the source has labels
};

/// Checks that the images agree with each other and with the intrinsics; names what is wrong.
/// Returns an empty string when the frame is consistent.
std::string FrameInconsistency(const Frame& frame);

}  // namespace sherlock
