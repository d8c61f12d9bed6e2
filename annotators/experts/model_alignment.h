#pragma once

#include <memory>
#include <string>

#include "engine/annotator/annotator.h"
#include "engine/annotator/descriptor.h"

namespace sherlock {

/// Aligns a 3D point model of the object to each hypothesis's points by ICP (PCL's
/// IterativeClosestPoint, in stages of shrinking correspondence distance), giving a 6-DoF Pose
/// of the model's frame (centre of its bounding box, z up) in the camera frame.
///
/// The models are the object shapes of the built-in scenes named by `models`. The hypothesis's
/// Classification picks the models of its class (one per size) when there are any; otherwise every
/// model whose size matches the Geometry box (each extent within `size_tolerance` of it) is tried.
/// The start is the hypothesis's best Pose (Geometry's box), also turned by a quarter, half and
/// three quarter turn about its up axis when `quarter_turns` (a box's axes are named by its
/// extents, not by the model's). The alignment with the smallest mean residual is kept if at most
/// `max_residual_m`; confidence is the share of points within `inlier_m` of the model.
/// The scene's points are moved onto the model (not the model onto them): every seen point has
/// its true place on the model, while most of the model is unseen.
///
/// Task-specific: in the registry, planned for inspect :pose of an object with a model.
/// Inputs: views cloud; Geometry (its Pose). Outputs: Pose.
/// Thread-safety: Process() is reentrant (the models are immutable once built).
class ModelAlignmentAnnotator final : public Annotator {
 public:
  static const AnnotatorDescriptor& Descriptor();
  explicit ModelAlignmentAnnotator(const ParameterMap& params);
  ~ModelAlignmentAnnotator() override;
  Status Process(Cas& cas, const RunContext& context) override;

  struct Models;

 private:
  std::shared_ptr<const Models> models_;
  Status load_status_;
  int max_points_;
  double max_residual_m_;
  double inlier_m_;
  double size_tolerance_;
  bool quarter_turns_;
};

}  // namespace sherlock
