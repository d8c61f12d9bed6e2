#include "annotators/experts/shelf_label_strips.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "annotators/experts/shelf_floors.h"
#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& ShelfLabelStripsAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ShelfLabelStrips",
      .doc = "barcode strips: bright, barred runs of the band just under a shelf floor's edge",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kRgbView, kCloudView, kNormalsView},
      .outputs = {{"Cluster", false, {}},
                  {"Pose", false, {}},
                  {"Detection", false, {"price label"}},
                  {"Classification", false, {"Barcode"}}},
      .capabilities = {"depth", "color"},
      .parameters =
          [] {
            auto p = ShelfFrontParameters();
            p.push_back({"label_top_m", ParameterType::kDouble, 0.008,
                         "top of the barcode rows, under the floor edge"});
            p.push_back({"label_bottom_m", ParameterType::kDouble, 0.032,
                         "bottom of the barcode rows, under the floor edge"});
            p.push_back({"min_bright", ParameterType::kInt, int64_t{150},
                         "90th percentile grey level of a label column"});
            p.push_back({"min_contrast", ParameterType::kInt, int64_t{70},
                         "90th minus 10th percentile grey level of a label column"});
            p.push_back({"min_width_m", ParameterType::kDouble, 0.025, "narrowest label"});
            p.push_back({"max_width_m", ParameterType::kDouble, 0.12, "widest label"});
            return p;
          }(),
      .cost_ms = 16.0,
  };
  return d;
}

ShelfLabelStripsAnnotator::ShelfLabelStripsAnnotator(const ParameterMap& params)
    : front_(ShelfFrontOptionsOf(params)),
      edges_(FloorEdgeOptionsOf(params)),
      label_top_m_(params.GetDouble("label_top_m")),
      label_bottom_m_(params.GetDouble("label_bottom_m")),
      min_bright_(static_cast<int>(params.GetInt("min_bright"))),
      min_contrast_(static_cast<int>(params.GetInt("min_contrast"))),
      min_width_m_(params.GetDouble("min_width_m")),
      max_width_m_(params.GetDouble("max_width_m")) {}

Status ShelfLabelStripsAnnotator::Process(Cas& cas, const RunContext& context) {
  auto front = experts::FindShelfFront(cas, front_);
  if (!front.ok()) {
    if (front.status().code() == StatusCode::kNotFound) return Status::Ok();
    return front.status().WithContext("ShelfLabelStrips");
  }
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const RgbImage& rgb = cas.frame().rgb;
  if (rgb.width() != cloud->width || rgb.height() != cloud->height) {
    return FailedPrecondition("ShelfLabelStrips: the colour image and the cloud differ in size");
  }
  const experts::ShelfAxes& a = front->axes;
  constexpr float kColumn = 0.01f;
  for (const experts::FloorEdge& edge : experts::FindFloorEdges(cas, *front, front_, edges_)) {
    if (context.ShouldStop()) return Cancelled("ShelfLabelStrips: told to stop");
    std::map<int, std::vector<int32_t>> columns;
    for (int32_t i : edge.pixels) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      const float along = a.Along(p);
      const float below = edge.HeightAt(along) - a.Height(p);
      if (below < label_top_m_ || below > label_bottom_m_) continue;
      columns[static_cast<int>(std::floor(along / kColumn))].push_back(i);
    }
    std::vector<int> label_columns;
    for (auto& [c, pixels] : columns) {
      if (pixels.size() < 4) continue;
      std::vector<int> grey;
      for (int32_t i : pixels) {
        const Rgb8& px = rgb.data()[i];
        grey.push_back((px.r * 299 + px.g * 587 + px.b * 114) / 1000);
      }
      std::sort(grey.begin(), grey.end());
      const int lo = grey[grey.size() / 10], hi = grey[grey.size() - 1 - grey.size() / 10];
      if (hi >= min_bright_ && hi - lo >= min_contrast_) label_columns.push_back(c);
    }
    std::vector<std::pair<int, int>> runs;  // first, last column
    for (int c : label_columns) {
      if (!runs.empty() && c - runs.back().second <= 1) {
        runs.back().second = c;
      } else {
        runs.push_back({c, c});
      }
    }
    for (const auto& [first, last] : runs) {
      const double width = (last - first + 1) * kColumn;
      if (width < min_width_m_ || width > max_width_m_) continue;
      std::vector<int32_t> pixels;
      for (int c = first; c <= last; ++c) {
        pixels.insert(pixels.end(), columns[c].begin(), columns[c].end());
      }
      const float along = (first + last + 1) * kColumn / 2;
      const Eigen::Vector3f p_C =
          a.Point(front->depth_m, along,
                  edge.HeightAt(along) - static_cast<float>(label_top_m_ + label_bottom_m_) / 2);
      std::sort(pixels.begin(), pixels.end());
      Hypothesis& hyp = cas.AddHypothesis(std::move(pixels));
      Cluster cluster;
      cluster.source = "ShelfLabelStrips";
      cluster.centroid_C = p_C.cast<double>();
      hyp.Add(std::move(cluster));
      experts::SetShelfPose(cas, a, p_C, hyp, "ShelfLabelStrips");
      Detection detection;
      detection.source = "ShelfLabelStrips";
      detection.name = "price label";
      hyp.Add(std::move(detection));
      Classification cls;
      cls.source = "ShelfLabelStrips";
      cls.class_name = "Barcode";
      cls.confidence = 1.0;
      hyp.Add(std::move(cls));
    }
  }
  return Status::Ok();
}

}  // namespace sherlock
