#include "engine/frame/frame.h"

#include <cmath>
#include <sstream>

namespace sherlock {

std::string FrameInconsistency(const Frame& frame) {
  std::ostringstream why;
  const Intrinsics& k = frame.intrinsics;
  if (k.width <= 0 || k.height <= 0) {
    why << "intrinsics size " << k.width << "x" << k.height << " is not positive";
  } else if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.fx) || !std::isfinite(k.fy)) {
    why << "focal lengths fx=" << k.fx << " fy=" << k.fy << " must be positive";
  } else if (frame.depth_m.width() != k.width || frame.depth_m.height() != k.height) {
    why << "depth is " << frame.depth_m.width() << "x" << frame.depth_m.height()
        << " but the intrinsics say " << k.width << "x" << k.height;
  } else if (!frame.rgb.empty() &&
             (frame.rgb.width() != k.width || frame.rgb.height() != k.height)) {
    why << "rgb is " << frame.rgb.width() << "x" << frame.rgb.height() << " but depth is "
        << k.width << "x" << k.height;
  } else if (frame.X_WC && !frame.X_WC->matrix().allFinite()) {
    why << "camera pose X_WC is not finite";
  } else if (frame.ground_truth && !frame.ground_truth->labels.empty() &&
             (frame.ground_truth->labels.width() != k.width ||
              frame.ground_truth->labels.height() != k.height)) {
    why << "label image size differs from the frame";
  }
  return why.str();
}

}  // namespace sherlock
