#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace sherlock {

class Cas;

/// What one expert said about one attribute of a hypothesis: the first word-valued field of one
/// of its annotations. Generic over annotation types, so classifiers plug in without changes.
struct ExpertVote {
  std::string type;    // annotation type name, e.g. "SemanticColor"
  std::string source;  // the annotator that made it
  std::string value;   // e.g. "red"
  double confidence = 1.0;
};

/// One frame hypothesis as the identity resolver sees it.
struct Observation {
  int hypothesis_id = -1;  // index of the hypothesis in its Cas
  /// Centre in the world frame (metres); the camera frame when the frame had no pose.
  Eigen::Vector3d position_W = Eigen::Vector3d::Zero();
  /// Extent along the world axes (metres) of the hypothesis's 3D points.
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();
  /// Height (world z, metres) of the hypothesis's lowest 3D point; NaN when unknown. The region
  /// of interest is judged at the object's centre but at this height: where it stands, so that a
  /// held object above a region is not in it (its Geometry box reaches down to the support).
  double bottom_z_W = std::numeric_limits<double>::quiet_NaN();
  /// Normalised colour histogram (the ColorHistogram annotation when present, else a coarse RGB
  /// histogram of the hypothesis's pixels); sums to 1.
  std::vector<double> histogram;
  std::vector<ExpertVote> votes;
};

/// The observations of every hypothesis with a 3D position (from Pose, Geometry, Cluster, or the
/// mean of its valid cloud points, in that order of preference). Uses the frame's X_WC when it is
/// known. Reads only perception results: never the frame's ground truth.
std::vector<Observation> ObservationsOf(const Cas& cas);

/// Bins of the fallback histogram (4 x 4 x 4 over R, G, B).
inline constexpr int kFallbackHistogramBins = 64;

/// 1 - Bhattacharyya coefficient of two normalised histograms in [0, 1]; 0.5 when they have
/// different bin counts or one is empty (nothing known).
double HistogramDistance(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace sherlock
