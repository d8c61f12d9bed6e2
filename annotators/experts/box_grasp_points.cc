#include "annotators/experts/box_grasp_points.h"

#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& BoxGraspPointsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "BoxGraspPoints",
      .doc = "grasp points of a box: the centres of two opposite faces of its bounding box",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_annotations = {"Geometry"},
      .outputs = {{"GraspPoints", false, {"faces"}}},
      .parameters = {{"max_grasp_width_m", ParameterType::kDouble, 0.12, "widest a gripper opens"}},
      .cost_ms = 0.01,
  };
  return d;
}

BoxGraspPointsAnnotator::BoxGraspPointsAnnotator(const ParameterMap& params)
    : max_grasp_width_m_(params.GetDouble("max_grasp_width_m")) {}

Status BoxGraspPointsAnnotator::Process(Cas& cas, const RunContext& context) {
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("BoxGraspPoints: told to stop");
    const Geometry* g = hyp.Get<Geometry>();
    if (g == nullptr) continue;
    // The box's own x and y are horizontal (Geometry's z is the support's normal).
    const int across = g->extent_m.x() <= g->extent_m.y() ? 0 : 1;
    if (g->extent_m[across] > max_grasp_width_m_) continue;
    const Eigen::Matrix3d R_CB = g->orientation_C.toRotationMatrix();
    const Eigen::Vector3d axis_C = R_CB.col(across);
    const double half = g->extent_m[across] / 2;
    GraspPoints grasp;
    grasp.source = "BoxGraspPoints";
    grasp.on = "faces";
    grasp.points_C = {g->center_C + axis_C * half, g->center_C - axis_C * half};
    grasp.approach_C = {-axis_C, axis_C};
    hyp.Add(std::move(grasp));
  }
  return Status::Ok();
}

}  // namespace sherlock
