#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/frame/frame.h"

namespace sherlock::bench {

/// One cluster of the textbook pipeline: centroid (camera frame, metres) and mean colour (0..255).
struct TextbookCluster {
  Eigen::Vector3f centroid_C;
  Eigen::Vector3f mean_rgb;
  int points = 0;
};

/// The textbook PCL table-top pipeline with pinned parameters, the speed baseline of the
/// continuous pipeline: Frame -> pcl::PointCloud<PointXYZRGB> -> 1 cm VoxelGrid -> RANSAC plane
/// (100 iterations, 2 cm, no axis constraint) -> projected inliers -> convex hull -> prism 1-50 cm
/// above it -> Euclidean clustering at 2 cm (50 to 25,000 points) -> centroid and mean colour.
std::vector<TextbookCluster> RunTextbookPclPipeline(const Frame& frame);

}  // namespace sherlock::bench
