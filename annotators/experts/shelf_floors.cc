#include "annotators/experts/shelf_floors.h"

#include "engine/cas/annotations.h"

namespace sherlock {

std::vector<ParameterSpec> ShelfFrontParameters() {
  return {{"min_front_points", ParameterType::kInt, int64_t{150},
           "camera-facing vertical pixels (every 2nd row and column) that make the shelf front"},
          {"plane_tolerance_m", ParameterType::kDouble, 0.015,
           "pixels nearer the front plane than this lie on it"},
          {"min_coverage", ParameterType::kDouble, 0.35,
           "share of the front's width a floor front's height row covers"},
          {"max_band_m", ParameterType::kDouble, 0.06, "tallest floor front (face and tags)"}};
}

experts::ShelfFrontOptions ShelfFrontOptionsOf(const ParameterMap& params) {
  experts::ShelfFrontOptions o;
  o.min_points = static_cast<int>(params.GetInt("min_front_points"));
  o.plane_tolerance_m = static_cast<float>(params.GetDouble("plane_tolerance_m"));
  return o;
}

experts::FloorEdgeOptions FloorEdgeOptionsOf(const ParameterMap& params) {
  experts::FloorEdgeOptions o;
  o.min_coverage = static_cast<float>(params.GetDouble("min_coverage"));
  o.max_band_m = static_cast<float>(params.GetDouble("max_band_m"));
  return o;
}

const AnnotatorDescriptor& ShelfFloorsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ShelfFloors",
      .doc =
          "shelf floors: lines fitted to the top edges of the horizontal bands on the shelf "
          "front",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView},
      .outputs = {{"Cluster", false, {}},
                  {"Pose", false, {}},
                  {"Detection", false, {"shelf floor"}},
                  {"Classification", false, {"ShelfFloor"}}},
      .capabilities = {"depth"},
      .parameters = ShelfFrontParameters(),
      .cost_ms = 15.0,  // experts_bench, supermarket scene
  };
  return d;
}

ShelfFloorsAnnotator::ShelfFloorsAnnotator(const ParameterMap& params)
    : front_(ShelfFrontOptionsOf(params)), edges_(FloorEdgeOptionsOf(params)) {}

Status ShelfFloorsAnnotator::Process(Cas& cas, const RunContext& context) {
  auto front = experts::FindShelfFront(cas, front_);
  if (!front.ok()) {
    if (front.status().code() == StatusCode::kNotFound) return Status::Ok();  // no shelf here
    return front.status().WithContext("ShelfFloors");
  }
  if (context.ShouldStop()) return Cancelled("ShelfFloors: told to stop");
  for (experts::FloorEdge& edge : experts::FindFloorEdges(cas, *front, front_, edges_)) {
    const float mid = (edge.along_min_m + edge.along_max_m) / 2;
    const Eigen::Vector3f p_C = front->axes.Point(front->depth_m, mid, edge.height_m);
    const size_t pixels = edge.pixels.size();
    Hypothesis& hyp = cas.AddHypothesis(std::move(edge.pixels));
    Cluster cluster;
    cluster.source = "ShelfFloors";
    cluster.centroid_C = p_C.cast<double>();
    hyp.Add(std::move(cluster));
    experts::SetShelfPose(cas, front->axes, p_C, hyp, "ShelfFloors");
    Detection detection;
    detection.source = "ShelfFloors";
    detection.name = "shelf floor";
    hyp.Add(std::move(detection));
    Classification cls;
    cls.source = "ShelfFloors";
    cls.class_name = "ShelfFloor";
    cls.confidence = std::min(1.0, static_cast<double>(pixels) / 2000.0);
    hyp.Add(std::move(cls));
  }
  return Status::Ok();
}

}  // namespace sherlock
