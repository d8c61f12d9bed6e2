#include "engine/belief/observation.h"

#include <cmath>
#include <limits>
#include <variant>

#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

// Histogram, extent and mean point of the hypothesis's pixels; extent in the world frame.
struct PixelStats {
  std::vector<double> histogram;
  Eigen::Vector3d extent_W = Eigen::Vector3d::Zero();
  double bottom_z_W = std::numeric_limits<double>::quiet_NaN();
  Eigen::Vector3d mean_C = Eigen::Vector3d::Zero();
  bool has_points = false;
};

PixelStats StatsOf(const Hypothesis& hypothesis, const Frame& frame, const OrganizedCloud* cloud,
                   const Eigen::Isometry3d& X_WC) {
  PixelStats stats;
  stats.histogram.assign(kFallbackHistogramBins, 0.0);
  const bool has_rgb = !frame.rgb.empty();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  int points = 0, colours = 0;
  const size_t pixel_count = cloud ? cloud->points_C.size() : 0;
  for (int32_t index : hypothesis.pixels()) {
    if (has_rgb) {
      const Rgb8 c = frame.rgb.data()[index];
      stats.histogram[(c.r >> 6) * 16 + (c.g >> 6) * 4 + (c.b >> 6)] += 1.0;
      ++colours;
    }
    if (cloud != nullptr && static_cast<size_t>(index) < pixel_count) {
      const Eigen::Vector3f& p = cloud->points_C[index];
      if (!OrganizedCloud::Valid(p)) continue;
      const Eigen::Vector3d p_C = p.cast<double>();
      const Eigen::Vector3d p_W = X_WC * p_C;
      lo = lo.cwiseMin(p_W);
      hi = hi.cwiseMax(p_W);
      stats.mean_C += p_C;
      ++points;
    }
  }
  if (colours > 0) {
    for (double& bin : stats.histogram) bin /= colours;
  } else {
    stats.histogram.clear();
  }
  if (points > 0) {
    stats.has_points = true;
    stats.mean_C /= points;
    stats.extent_W = hi - lo;
    stats.bottom_z_W = lo.z();
  }
  return stats;
}

}  // namespace

std::vector<Observation> ObservationsOf(const Cas& cas) {
  const Frame& frame = cas.frame();
  const Eigen::Isometry3d X_WC = frame.X_WC.value_or(Eigen::Isometry3d::Identity());
  const std::shared_ptr<const OrganizedCloud> cloud = cas.View<OrganizedCloud>(kCloudView);
  std::vector<Observation> out;
  out.reserve(cas.hypotheses().size());
  for (const Hypothesis& hypothesis : cas.hypotheses()) {
    Observation obs;
    obs.hypothesis_id = hypothesis.id();
    const PixelStats stats = StatsOf(hypothesis, frame, cloud.get(), X_WC);
    if (const auto* pose = hypothesis.Get<Pose>(); pose != nullptr) {
      obs.position_W = pose->has_world ? pose->X_WO.translation() : X_WC * pose->X_CO.translation();
    } else if (const auto* geometry = hypothesis.Get<Geometry>(); geometry != nullptr) {
      obs.position_W = X_WC * geometry->center_C;
    } else if (stats.has_points) {
      obs.position_W = X_WC * stats.mean_C;
    } else if (const auto* cluster = hypothesis.Get<Cluster>(); cluster != nullptr) {
      obs.position_W = X_WC * cluster->centroid_C;
    } else {
      continue;  // nowhere in space: nothing to match it by
    }
    obs.extent_m = stats.extent_W;
    obs.bottom_z_W = stats.bottom_z_W;
    if (const auto* histogram = hypothesis.Get<ColorHistogram>();
        histogram != nullptr && !histogram->bins.empty()) {
      obs.histogram = histogram->bins;
    } else {
      obs.histogram = stats.histogram;
    }
    for (const auto& annotation : hypothesis.annotations().All()) {
      for (const auto& [name, value] : annotation->Fields()) {
        if (const auto* word = std::get_if<std::string>(&value); word != nullptr) {
          if (!word->empty()) {
            obs.votes.push_back({std::string(annotation->type_name()), annotation->source, *word,
                                 annotation->confidence});
          }
          break;  // the first word field is the attribute's value
        }
      }
    }
    out.push_back(std::move(obs));
  }
  return out;
}

double HistogramDistance(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) return 0.5;
  double coefficient = 0.0;
  for (size_t i = 0; i < a.size(); ++i) coefficient += std::sqrt(a[i] * b[i]);
  return std::clamp(1.0 - coefficient, 0.0, 1.0);
}

}  // namespace sherlock
