#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "engine/cas/cas.h"
#include "engine/frame/frame.h"

namespace sherlock {

/// A labelled object of a frame's ground truth: all its labelled pixels together.
struct LabelledObject {
  int object_id = 0;                                     // label / 10 for mOSD
  Eigen::Vector3d centroid_C = Eigen::Vector3d::Zero();  // mean of its valid points, camera frame
  size_t pixel_count = 0;
};

/// The objects of an mOSD-style label image: label 0 invalid, 1..9 the table, 10*k+j part j of
/// object k (k >= 2). Objects with fewer than `min_pixels` valid pixels are left out.
std::vector<LabelledObject> MosdObjects(const Frame& frame, size_t min_pixels = 1);

/// The centroid of every hypothesis of the Cas (its Cluster annotation, else its pixels' mean).
std::vector<Eigen::Vector3d> HypothesisCentroids(const Cas& cas);

/// Outcome of matching hypotheses to labelled objects.
struct MatchCounts {
  int truth = 0;
  int hypotheses = 0;
  int matched = 0;
  MatchCounts& operator+=(const MatchCounts& o) {
    truth += o.truth;
    hypotheses += o.hypotheses;
    matched += o.matched;
    return *this;
  }
  double recall() const { return truth == 0 ? 1.0 : static_cast<double>(matched) / truth; }
  double precision() const {
    return hypotheses == 0 ? (truth == 0 ? 1.0 : 0.0) : static_cast<double>(matched) / hypotheses;
  }
};

/// One-to-one matching of centroids closer than `max_distance_m`, closest pairs first. When
/// `hypothesis_of_truth` is given it receives, per truth centroid, the index of its hypothesis
/// or -1.
MatchCounts MatchCentroids(const std::vector<Eigen::Vector3d>& truth,
                           const std::vector<Eigen::Vector3d>& hypotheses, double max_distance_m,
                           std::vector<int>* hypothesis_of_truth = nullptr);

}  // namespace sherlock
