#include "annotators/preprocessing/depth_to_cloud.h"

#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& DepthToCloudAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "DepthToCloud",
      .doc = "organized XYZ cloud in the camera frame from depth and intrinsics",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = false,
      .input_views = {kDepthView},
      .outputs = {{kCloudView, true, {}}},
      .capabilities = {"depth"},
      .cost_ms = 1.0,
  };
  return d;
}

DepthToCloudAnnotator::DepthToCloudAnnotator(const ParameterMap& /*params*/) {}

Status DepthToCloudAnnotator::Process(Cas& cas, const RunContext& /*context*/) {
  if (cas.View<OrganizedCloud>(kCloudView) == nullptr) {
    return FailedPrecondition("DepthToCloud: the frame's depth does not match its intrinsics");
  }
  return Status::Ok();
}

}  // namespace sherlock
