#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/frame/frame.h"
#include "engine/scene/kinect_model.h"
#include "engine/scene/primitive.h"
#include "engine/scene/scene.h"

namespace sherlock {

/// A noiseless render: colour, depth (metres along the camera z axis, NaN where nothing was
/// hit), instance labels and the PixelFlag bits the sensor model needs.
struct CleanRender {
  RgbImage rgb;
  DepthImage depth_m;
  LabelImage labels;
  std::vector<uint8_t> flags;
};

struct RenderOptions {
  /// Default true: apply `kinect`. False gives the clean depth, still without depth inside
  /// transparent outlines and where motion blur mixed surfaces.
  bool sensor_noise = true;
  KinectModel kinect;
};

/// Renders scenes by ray casting each primitive over its projected bounding box, with a z-buffer.
/// Transparent primitives are cast after the opaque ones and only mark pixels in front of them.
/// Thread-safety: stateless; every function may run concurrently.
class SceneRenderer {
 public:
  /// The noiseless view of `primitives` (world frame) from camera pose X_WC (camera z forward,
  /// x right, y down) through `intrinsics`.
  static CleanRender RenderClean(const std::vector<Primitive>& primitives,
                                 const Eigen::Isometry3f& X_WC, const Intrinsics& intrinsics);

  /// A frame of `scene` seen from X_WC, with ground truth (labels and the present objects),
  /// stamp 0 and sensor id "scene:<name>". Deterministic in (scene, X_WC, seed).
  static Frame Render(const Scene& scene, const Eigen::Isometry3d& X_WC, uint64_t seed,
                      const RenderOptions& options = {});

  /// Like Render, with motion blur: the colour is the mean of sub-frames rendered at each pose of
  /// `X_WC_subframes` (in time order, the last one at the frame's stamp, which gives the depth,
  /// labels and X_WC). Pixels whose depth differs by more than 3 cm between the first and last
  /// sub-frame get no depth, as a moving Kinect loses them. REQUIRES: not empty.
  static Frame RenderBlurred(const Scene& scene, std::span<const Eigen::Isometry3d> X_WC_subframes,
                             uint64_t seed, const RenderOptions& options = {});
};

}  // namespace sherlock
