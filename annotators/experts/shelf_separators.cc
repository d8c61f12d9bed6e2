#include "annotators/experts/shelf_separators.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "annotators/experts/shelf_floors.h"
#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& ShelfSeparatorsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ShelfSeparators",
      .doc = "product separators: thin vertical structures on the shelf front above a floor edge",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView},
      .outputs = {{"Cluster", false, {}},
                  {"Pose", false, {}},
                  {"Detection", false, {"separator"}},
                  {"Classification", false, {"Separator"}}},
      .capabilities = {"depth"},
      .parameters =
          [] {
            auto p = ShelfFrontParameters();
            p.push_back({"min_above_m", ParameterType::kDouble, 0.012,
                         "lowest separator pixel over the floor edge"});
            p.push_back({"max_above_m", ParameterType::kDouble, 0.09,
                         "highest separator pixel over the floor edge"});
            p.push_back({"clear_above_m", ParameterType::kDouble, 0.14,
                         "front pixels from here up over the edge make a column a side panel"});
            p.push_back({"max_width_m", ParameterType::kDouble, 0.025, "widest separator"});
            p.push_back({"min_pixels", ParameterType::kInt, int64_t{12},
                         "pixels of a separator's front face"});
            return p;
          }(),
      .cost_ms = 16.0,
  };
  return d;
}

ShelfSeparatorsAnnotator::ShelfSeparatorsAnnotator(const ParameterMap& params)
    : front_(ShelfFrontOptionsOf(params)),
      edges_(FloorEdgeOptionsOf(params)),
      min_above_m_(params.GetDouble("min_above_m")),
      max_above_m_(params.GetDouble("max_above_m")),
      clear_above_m_(params.GetDouble("clear_above_m")),
      max_width_m_(params.GetDouble("max_width_m")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))) {}

Status ShelfSeparatorsAnnotator::Process(Cas& cas, const RunContext& context) {
  auto front = experts::FindShelfFront(cas, front_);
  if (!front.ok()) {
    if (front.status().code() == StatusCode::kNotFound) return Status::Ok();
    return front.status().WithContext("ShelfSeparators");
  }
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const experts::ShelfAxes& a = front->axes;
  constexpr float kColumn = 0.005f;
  for (const experts::FloorEdge& edge : experts::FindFloorEdges(cas, *front, front_, edges_)) {
    if (context.ShouldStop()) return Cancelled("ShelfSeparators: told to stop");
    std::map<int, std::vector<int32_t>> columns;  // 5 mm column -> its separator-high pixels
    std::map<int, int> higher;                    // 5 mm column -> front pixels above that
    for (int32_t i = 0; i < cloud->width * cloud->height; ++i) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (!OrganizedCloud::Valid(p)) continue;
      if (std::abs(a.Depth(p) - front->depth_m) >= front_.plane_tolerance_m) continue;
      const float along = a.Along(p);
      if (along < edge.along_min_m || along > edge.along_max_m) continue;
      const float above = a.Height(p) - edge.HeightAt(along);
      const int c = static_cast<int>(std::floor(along / kColumn));
      if (above >= min_above_m_ && above <= max_above_m_) columns[c].push_back(i);
      if (above >= clear_above_m_ && above <= clear_above_m_ + 0.15) ++higher[c];
    }
    // Runs of neighbouring occupied columns.
    std::vector<std::vector<int>> runs;
    for (const auto& [c, pixels] : columns) {
      if (static_cast<int>(pixels.size()) < 2) continue;
      if (!runs.empty() && c - runs.back().back() <= 1) {
        runs.back().push_back(c);
      } else {
        runs.push_back({c});
      }
    }
    for (const std::vector<int>& run : runs) {
      std::vector<int32_t> pixels;
      int high = 0;
      for (int c : run) {
        pixels.insert(pixels.end(), columns[c].begin(), columns[c].end());
        for (int k = -1; k <= 1; ++k) high += higher.count(c + k) ? higher[c + k] : 0;
      }
      const float width = run.size() * kColumn;
      if (static_cast<int>(pixels.size()) < min_pixels_ || width > max_width_m_) continue;
      if (high > static_cast<int>(pixels.size()) / 4) continue;  // a side panel
      float along = 0;
      for (int32_t i : pixels) along += a.Along(cloud->points_C[i]);
      along /= static_cast<float>(pixels.size());
      const Eigen::Vector3f p_C =
          a.Point(front->depth_m, along, edge.HeightAt(along) + static_cast<float>(min_above_m_));
      std::sort(pixels.begin(), pixels.end());
      const size_t n = pixels.size();
      Hypothesis& hyp = cas.AddHypothesis(std::move(pixels));
      Cluster cluster;
      cluster.source = "ShelfSeparators";
      cluster.centroid_C = p_C.cast<double>();
      hyp.Add(std::move(cluster));
      experts::SetShelfPose(cas, a, p_C, hyp, "ShelfSeparators");
      Detection detection;
      detection.source = "ShelfSeparators";
      detection.name = "separator";
      hyp.Add(std::move(detection));
      Classification cls;
      cls.source = "ShelfSeparators";
      cls.class_name = "Separator";
      cls.confidence = std::min(1.0, static_cast<double>(n) / 40.0);
      hyp.Add(std::move(cls));
    }
  }
  return Status::Ok();
}

}  // namespace sherlock
