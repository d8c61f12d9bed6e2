#include "annotators/experts/shelf_front.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"

namespace sherlock::experts {
namespace {

constexpr int kStep = 2;  // the front search samples every 2nd row and column

float Median(std::vector<float> v) {
  if (v.empty()) return 0.f;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

ShelfAxes AxesOf(const Cas& cas) {
  ShelfAxes axes;
  const Frame& frame = cas.frame();
  if (frame.X_WC) {
    axes.up_C = (frame.X_WC->linear().transpose() * Eigen::Vector3d::UnitZ()).cast<float>();
  } else if (const auto planes = cas.View<SupportPlanes>(kPlanesView)) {
    axes.up_C = planes->up_C;
  }
  axes.up_C.normalize();
  Eigen::Vector3f f = Eigen::Vector3f::UnitZ();
  f -= axes.up_C * f.dot(axes.up_C);
  axes.forward_C = f.normalized();
  axes.along_C = axes.forward_C.cross(axes.up_C).normalized();
  return axes;
}

Result<ShelfFront> FindShelfFront(const Cas& cas, const ShelfFrontOptions& options) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  if (cloud == nullptr || normals == nullptr) {
    return FailedPrecondition("needs the cloud and normals views");
  }
  ShelfFront front;
  front.axes = AxesOf(cas);
  ShelfAxes& a = front.axes;
  // The camera-facing vertical pixels; their mean normal, made horizontal, is the front's (the
  // camera need not look square at the shelf).
  std::vector<Eigen::Vector3f> facing;
  Eigen::Vector3f mean_normal = Eigen::Vector3f::Zero();
  for (int y = 0; y < cloud->height; y += kStep) {
    for (int x = 0; x < cloud->width; x += kStep) {
      const int32_t i = y * cloud->width + x;
      const Eigen::Vector3f& p = cloud->points_C[i];
      const Eigen::Vector3f& n = normals->normals_C[i];
      if (!OrganizedCloud::Valid(p) || !(n.z() == n.z())) continue;
      if (-n.dot(a.forward_C) < options.facing_min || std::abs(n.dot(a.up_C)) > 0.3f) continue;
      facing.push_back(p);
      mean_normal += n;
    }
  }
  mean_normal -= a.up_C * mean_normal.dot(a.up_C);
  if (mean_normal.norm() > 1e-6f) {
    a.forward_C = -mean_normal.normalized();
    a.along_C = a.forward_C.cross(a.up_C).normalized();
  }
  // Their depths along the front's normal, in 1 cm bins.
  std::map<int, std::vector<float>> bins;
  for (const Eigen::Vector3f& p : facing) {
    const float d = a.Depth(p);
    bins[static_cast<int>(std::floor(d / 0.01f))].push_back(d);
  }
  // The nearest depth with enough pixels within 1 cm (this bin and the next).
  for (auto it = bins.begin(); it != bins.end(); ++it) {
    std::vector<float> near = it->second;
    if (auto next = std::next(it); next != bins.end() && next->first == it->first + 1) {
      near.insert(near.end(), next->second.begin(), next->second.end());
    }
    if (static_cast<int>(near.size()) < options.min_points) continue;
    front.depth_m = Median(std::move(near));
    // The lateral extent: the 2nd to 98th percentile of the on-plane pixels' `along`.
    std::vector<float> along;
    for (int y = 0; y < cloud->height; y += kStep) {
      for (int x = 0; x < cloud->width; x += kStep) {
        const Eigen::Vector3f& p = cloud->at(x, y);
        if (OrganizedCloud::Valid(p) &&
            std::abs(a.Depth(p) - front.depth_m) < options.plane_tolerance_m) {
          along.push_back(a.Along(p));
        }
      }
    }
    std::sort(along.begin(), along.end());
    front.along_min_m = along[along.size() / 50];
    front.along_max_m = along[along.size() - 1 - along.size() / 50];
    return front;
  }
  return NotFound("no shelf front: fewer than " + std::to_string(options.min_points) +
                  " camera-facing vertical pixels at any one depth");
}

std::vector<FloorEdge> FindFloorEdges(const Cas& cas, const ShelfFront& front,
                                      const ShelfFrontOptions& front_options,
                                      const FloorEdgeOptions& options) {
  std::vector<FloorEdge> out;
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return out;
  const ShelfAxes& a = front.axes;
  // Every pixel on the front plane, with its height and lateral position.
  struct OnFront {
    int32_t pixel;
    float along, height;
  };
  std::vector<OnFront> on;
  for (int32_t i = 0; i < cloud->width * cloud->height; ++i) {
    const Eigen::Vector3f& p = cloud->points_C[i];
    if (!OrganizedCloud::Valid(p)) continue;
    if (std::abs(a.Depth(p) - front.depth_m) >= front_options.plane_tolerance_m) continue;
    on.push_back({i, a.Along(p), a.Height(p)});
  }
  if (on.empty()) return out;
  // Coverage of each height row: the share of 1 cm columns across the front it has pixels in.
  const float width = std::max(0.05f, front.along_max_m - front.along_min_m);
  const int columns = static_cast<int>(std::ceil(width / 0.01f));
  std::map<int, std::vector<char>> rows;
  for (const OnFront& o : on) {
    const int c = static_cast<int>((o.along - front.along_min_m) / 0.01f);
    if (c < 0 || c >= columns) continue;
    auto& row = rows[static_cast<int>(std::floor(o.height / options.bin_m))];
    if (row.empty()) row.assign(columns, 0);
    row[c] = 1;
  }
  std::vector<int> covered;
  for (const auto& [r, cols] : rows) {
    const int n = static_cast<int>(std::count(cols.begin(), cols.end(), 1));
    if (n >= options.min_coverage * columns) covered.push_back(r);
  }
  // Runs of covered rows (gaps of one row allowed) are bands; too tall a run is a wall.
  std::vector<std::pair<int, int>> bands;
  for (int r : covered) {
    if (!bands.empty() && r - bands.back().second <= 2) {
      bands.back().second = r;
    } else {
      bands.push_back({r, r});
    }
  }
  for (const auto& [lo, hi] : bands) {
    const float bottom = lo * options.bin_m, top = (hi + 1) * options.bin_m;
    if (top - bottom > options.max_band_m) continue;
    FloorEdge edge;
    edge.bottom_m = bottom;
    // The top edge: the highest pixel of the band in each 1 cm column, fitted as a line.
    std::map<int, float> top_of;
    std::vector<float> alongs;
    for (const OnFront& o : on) {
      if (o.height < bottom - options.bin_m || o.height > top + options.bin_m) continue;
      edge.pixels.push_back(o.pixel);
      alongs.push_back(o.along);
      const int c = static_cast<int>(std::floor(o.along / 0.01f));
      auto [it, inserted] = top_of.try_emplace(c, o.height);
      if (!inserted) it->second = std::max(it->second, o.height);
    }
    if (static_cast<int>(top_of.size()) < options.min_top_points) continue;
    std::vector<cv::Point2f> points;
    for (const auto& [c, h] : top_of) points.emplace_back((c + 0.5f) * 0.01f, h);
    cv::Vec4f line;
    cv::fitLine(points, line, cv::DIST_HUBER, 0, 0.01, 0.01);
    std::sort(alongs.begin(), alongs.end());
    edge.along_min_m = alongs[alongs.size() / 100];
    edge.along_max_m = alongs[alongs.size() - 1 - alongs.size() / 100];
    const float mid = (edge.along_min_m + edge.along_max_m) / 2;
    edge.slope = std::abs(line[0]) > 1e-6f ? line[1] / line[0] : 0.f;
    edge.height_m = line[3] + edge.slope * (mid - line[2]);
    std::sort(edge.pixels.begin(), edge.pixels.end());
    out.push_back(std::move(edge));
  }
  return out;
}

void SetShelfPose(const Cas& cas, const ShelfAxes& axes, const Eigen::Vector3f& p_C,
                  Hypothesis& hyp, const std::string& source) {
  Pose pose;
  pose.source = source;
  Eigen::Matrix3d R;
  R.col(0) = axes.along_C.cast<double>();
  R.col(1) = axes.forward_C.cast<double>();
  R.col(2) = axes.up_C.cast<double>();
  pose.X_CO.linear() = R;
  pose.X_CO.translation() = p_C.cast<double>();
  if (cas.frame().X_WC) {
    pose.has_world = true;
    pose.X_WO = *cas.frame().X_WC * pose.X_CO;
  }
  hyp.Add(std::move(pose));
}

}  // namespace sherlock::experts
