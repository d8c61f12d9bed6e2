#include "annotators/evaluation/object_matching.h"

#include <algorithm>
#include <map>
#include <tuple>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

std::vector<LabelledObject> MosdObjects(const Frame& frame, size_t min_pixels) {
  std::vector<LabelledObject> out;
  if (frame.ground_truth == nullptr) return out;
  const LabelImage& labels = frame.ground_truth->labels;
  std::map<int, std::pair<Eigen::Vector3d, size_t>> sums;
  const Intrinsics& k = frame.intrinsics;
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const int object = labels.at(x, y) / 10;
      const float z = frame.depth_m.at(x, y);
      if (object < 2 || !(z > 0.f)) continue;
      auto& [sum, count] = sums[object];
      if (count == 0) sum.setZero();
      sum += k.Unproject(static_cast<float>(x), static_cast<float>(y), z).cast<double>();
      ++count;
    }
  }
  for (const auto& [object, acc] : sums) {
    if (acc.second < min_pixels) continue;
    out.push_back({object, acc.first / static_cast<double>(acc.second), acc.second});
  }
  return out;
}

std::vector<Eigen::Vector3d> HypothesisCentroids(const Cas& cas) {
  std::vector<Eigen::Vector3d> out;
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  for (const Hypothesis& hyp : cas.hypotheses()) {
    if (const Cluster* cluster = hyp.Get<Cluster>()) {
      out.push_back(cluster->centroid_C);
      continue;
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t count = 0;
    for (int32_t i : hyp.pixels()) {
      if (cloud == nullptr || !OrganizedCloud::Valid(cloud->points_C[i])) continue;
      sum += cloud->points_C[i].cast<double>();
      ++count;
    }
    if (count > 0) out.push_back(sum / static_cast<double>(count));
  }
  return out;
}

MatchCounts MatchCentroids(const std::vector<Eigen::Vector3d>& truth,
                           const std::vector<Eigen::Vector3d>& hypotheses, double max_distance_m,
                           std::vector<int>* hypothesis_of_truth) {
  std::vector<std::tuple<double, size_t, size_t>> pairs;
  for (size_t t = 0; t < truth.size(); ++t) {
    for (size_t h = 0; h < hypotheses.size(); ++h) {
      const double d = (truth[t] - hypotheses[h]).norm();
      if (d < max_distance_m) pairs.emplace_back(d, t, h);
    }
  }
  std::sort(pairs.begin(), pairs.end());
  std::vector<char> truth_used(truth.size(), 0), hyp_used(hypotheses.size(), 0);
  MatchCounts counts{static_cast<int>(truth.size()), static_cast<int>(hypotheses.size()), 0};
  if (hypothesis_of_truth != nullptr) hypothesis_of_truth->assign(truth.size(), -1);
  for (const auto& [d, t, h] : pairs) {
    if (truth_used[t] || hyp_used[h]) continue;
    truth_used[t] = hyp_used[h] = 1;
    if (hypothesis_of_truth != nullptr) (*hypothesis_of_truth)[t] = static_cast<int>(h);
    ++counts.matched;
  }
  return counts;
}

}  // namespace sherlock
