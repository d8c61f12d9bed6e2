#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <mutex>
#include <optional>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Frame fact: how far the camera moved since the previous frame this instance saw. With camera
/// poses on both frames, the translation and rotation angle of X_C0C1; the global image shift
/// (phase correlation of 160x120 grey images, scaled to full resolution) always. The first frame
/// reports zero motion.
///
/// Unlike most annotators it keeps state across frames (the previous frame's pose and small grey
/// image), so one instance belongs to one frame stream. Inputs: view rgb. Outputs: scene
/// CameraMotion. Thread-safety: Process() may be called from several threads; calls are
/// serialised by an internal mutex (frames are expected in stream order).
class CameraMotionAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit CameraMotionAnnotator(const ParameterMap& params);
  ~CameraMotionAnnotator() override;
  Status Process(Cas& cas, const RunContext& context) override;

 private:
  struct Previous;
  std::mutex mu_;
  std::unique_ptr<Previous> previous_;  // GUARDED_BY(mu_)
};

}  // namespace sherlock
