#include "annotators/experts/facing_count.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "annotators/experts/shelf_floors.h"
#include "engine/cas/annotations.h"

namespace sherlock {
namespace {

// The farthest depth behind the front (within max_depth) with enough camera-facing pixels.
std::optional<float> BackPanelDepth(const Cas& cas, const experts::ShelfFront& front,
                                    const FacingCountOptions& o) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const experts::ShelfAxes& a = front.axes;
  std::map<int, std::vector<float>> bins;
  for (int y = 0; y < cloud->height; y += 2) {
    for (int x = 0; x < cloud->width; x += 2) {
      const int32_t i = y * cloud->width + x;
      const Eigen::Vector3f& p = cloud->points_C[i];
      const Eigen::Vector3f& n = normals->normals_C[i];
      if (!OrganizedCloud::Valid(p) || !(n.z() == n.z())) continue;
      if (-n.dot(a.forward_C) < o.front.facing_min) continue;
      const float behind = a.Depth(p) - front.depth_m;
      const float along = a.Along(p);
      if (behind < 0.1f || behind > o.max_shelf_depth_m) continue;
      if (along < front.along_min_m || along > front.along_max_m) continue;
      bins[static_cast<int>(std::floor(behind / 0.01f))].push_back(behind);
    }
  }
  for (auto it = bins.rbegin(); it != bins.rend(); ++it) {
    std::vector<float> near = it->second;
    if (auto next = std::next(it); next != bins.rend() && next->first == it->first - 1) {
      near.insert(near.end(), next->second.begin(), next->second.end());
    }
    if (static_cast<int>(near.size()) < o.min_back_points) continue;
    std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
    return near[near.size() / 2];
  }
  return std::nullopt;
}

}  // namespace

Result<FacingCount> CountFacing(const Cas& cas, const FacingSpec& facing,
                                const FacingCountOptions& o) {
  if (!cas.frame().X_WC) {
    return FailedPrecondition(
        "FacingCount: needs the camera pose (the facing is given in the world frame)");
  }
  if (!(facing.width_m > 0) || !(facing.product_size_m.minCoeff() > 0)) {
    return InvalidArgument("FacingCount: the facing's width and the product's size must be > 0");
  }
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr || cas.View<NormalMap>(kNormalsView) == nullptr) {
    return FailedPrecondition("FacingCount: needs the cloud and normals views");
  }
  SHERLOCK_ASSIGN_OR_RETURN(experts::ShelfFront front, experts::FindShelfFront(cas, o.front));
  const experts::ShelfAxes& a = front.axes;
  const Eigen::Isometry3d& X_WC = *cas.frame().X_WC;
  const Eigen::Vector3f p_C = (X_WC.inverse() * facing.front_W).cast<float>();
  const float along_c = a.Along(p_C);
  if (along_c < front.along_min_m || along_c > front.along_max_m) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "FacingCount: the facing at (%.3f %.3f %.3f) is not in view (the shelf front "
                  "seen spans %.3f m to %.3f m along it, the facing is at %.3f m)",
                  facing.front_W.x(), facing.front_W.y(), facing.front_W.z(), front.along_min_m,
                  front.along_max_m, along_c);
    return NotFound(what);
  }
  // The floor: the fitted edge nearest the facing's height, if one is near enough.
  float floor_h = a.Height(p_C);
  float best = static_cast<float>(o.floor_snap_m);
  for (const experts::FloorEdge& e : experts::FindFloorEdges(cas, front, o.front, o.edges)) {
    const float d = std::abs(e.HeightAt(along_c) - a.Height(p_C));
    if (d < best) best = d, floor_h = e.HeightAt(along_c);
  }
  const auto back = BackPanelDepth(cas, front, o);
  if (!back) {
    return NotFound("FacingCount: no back panel seen within " +
                    std::to_string(o.max_shelf_depth_m) + " m behind the shelf front");
  }
  // The facing's pixels above its floor and behind the front plane (not the separators, tags).
  const float half = static_cast<float>(facing.width_m * o.inner_share / 2);
  const float top = static_cast<float>(std::min(facing.product_size_m.z() * 0.9, 0.35));
  std::vector<float> behind;
  for (int32_t i = 0; i < cloud->width * cloud->height; ++i) {
    const Eigen::Vector3f& p = cloud->points_C[i];
    if (!OrganizedCloud::Valid(p)) continue;
    if (std::abs(a.Along(p) - along_c) > half) continue;
    const float h = a.Height(p) - floor_h;
    if (h < 0.015f || h > top) continue;
    const float b = a.Depth(p) - front.depth_m;
    if (b < o.front.plane_tolerance_m || b > *back + 0.03f) continue;
    behind.push_back(b);
  }
  FacingCount out;
  out.shelf_depth_m = *back;
  out.points = static_cast<int>(behind.size());
  if (out.points >= o.min_points) {
    std::nth_element(behind.begin(), behind.begin() + behind.size() / 10, behind.end());
    out.first_front_m = behind[behind.size() / 10];
  } else {
    out.first_front_m = *back;  // nothing stands in it
  }
  out.occupied_m = std::max(0.0, out.shelf_depth_m - out.first_front_m);
  out.count = static_cast<int>(std::lround(out.occupied_m / facing.product_size_m.y()));
  const Eigen::Vector3f front_C = a.Point(front.depth_m, along_c, floor_h);
  Eigen::Isometry3d X_CF = Eigen::Isometry3d::Identity();
  X_CF.linear().col(0) = a.along_C.cast<double>();
  X_CF.linear().col(1) = a.forward_C.cast<double>();
  X_CF.linear().col(2) = a.up_C.cast<double>();
  X_CF.translation() = front_C.cast<double>();
  out.X_WF = X_WC * X_CF;
  out.floor_height_W = out.X_WF.translation().z();
  return out;
}

const AnnotatorDescriptor& FacingCountAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "FacingCount",
      .doc =
          "volumetric count of the products of a known size in a facing: occupied depth "
          "behind the facing's front over the product's depth",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView},
      .outputs = {{"Pose", false, {}},
                  {"Detection", false, {"counted by volume"}},
                  {"Classification", false, {}}},
      .capabilities = {"depth"},
      .parameters =
          [] {
            auto p = ShelfFrontParameters();
            p.push_back({"facing_x", ParameterType::kDouble, 0.0, "facing front, world x (m)"});
            p.push_back({"facing_y", ParameterType::kDouble, 0.0, "facing front, world y (m)"});
            p.push_back({"facing_z", ParameterType::kDouble, 0.0, "facing floor, world z (m)"});
            p.push_back({"width_m", ParameterType::kDouble, 0.1, "facing width"});
            p.push_back({"product_width_m", ParameterType::kDouble, 0.07, "across the front"});
            p.push_back({"product_depth_m", ParameterType::kDouble, 0.07, "into the shelf"});
            p.push_back({"product_height_m", ParameterType::kDouble, 0.12, "up"});
            p.push_back({"product_class", ParameterType::kString, std::string("Product"),
                         "class of the products counted"});
            return p;
          }(),
      .cost_ms = 20.0,
  };
  return d;
}

FacingCountAnnotator::FacingCountAnnotator(const ParameterMap& params)
    : product_class_(params.GetString("product_class")) {
  facing_.front_W = {params.GetDouble("facing_x"), params.GetDouble("facing_y"),
                     params.GetDouble("facing_z")};
  facing_.width_m = params.GetDouble("width_m");
  facing_.product_size_m = {params.GetDouble("product_width_m"),
                            params.GetDouble("product_depth_m"),
                            params.GetDouble("product_height_m")};
  options_.front = ShelfFrontOptionsOf(params);
  options_.edges = FloorEdgeOptionsOf(params);
}

Status FacingCountAnnotator::Process(Cas& cas, const RunContext& context) {
  // A facing the frame does not show is an error naming what is missing (a count then says
  // why, instead of 0).
  SHERLOCK_ASSIGN_OR_RETURN(const FacingCount counted_facing, CountFacing(cas, facing_, options_));
  const FacingCount* counted = &counted_facing;
  if (context.ShouldStop()) return Cancelled("FacingCount: told to stop");
  // The facing's image region: the pixels whose rays pass through its front opening.
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const Eigen::Isometry3d X_CF = cas.frame().X_WC->inverse() * counted->X_WF;
  experts::ShelfAxes a;
  a.along_C = X_CF.linear().col(0).cast<float>();
  a.forward_C = X_CF.linear().col(1).cast<float>();
  a.up_C = X_CF.linear().col(2).cast<float>();
  const float along_c = a.Along(X_CF.translation().cast<float>());
  const float floor_h = a.Height(X_CF.translation().cast<float>());
  std::vector<int32_t> pixels;
  for (int32_t i = 0; i < cloud->width * cloud->height; ++i) {
    const Eigen::Vector3f& p = cloud->points_C[i];
    if (!OrganizedCloud::Valid(p)) continue;
    const float h = a.Height(p) - floor_h;
    if (std::abs(a.Along(p) - along_c) <= facing_.width_m / 2 && h > 0.015f &&
        h < facing_.product_size_m.z()) {
      pixels.push_back(i);
    }
  }
  if (pixels.empty()) return Status::Ok();
  for (int k = 0; k < counted->count; ++k) {
    Hypothesis& hyp = cas.AddHypothesis(pixels);
    // Product k stands k product depths behind the first one's face, on the floor.
    const double y = counted->first_front_m + (k + 0.5) * facing_.product_size_m.y();
    const Eigen::Vector3d p_F(0, y, facing_.product_size_m.z() / 2);
    Pose pose;
    pose.source = "FacingCount";
    pose.X_CO = X_CF;
    pose.X_CO.translation() = X_CF * p_F;
    pose.has_world = true;
    pose.X_WO = *cas.frame().X_WC * pose.X_CO;
    hyp.Add(std::move(pose));
    Detection detection;
    detection.source = "FacingCount";
    detection.name = "counted by volume";
    hyp.Add(std::move(detection));
    Classification cls;
    cls.source = "FacingCount";
    cls.class_name = product_class_;
    hyp.Add(std::move(cls));
  }
  return Status::Ok();
}

}  // namespace sherlock
