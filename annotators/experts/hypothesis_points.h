#pragma once

// Helpers the experts share: a hypothesis's valid 3D points (and normals) as PCL clouds.

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "engine/cas/hypothesis.h"
#include "engine/cas/views.h"

namespace sherlock::experts {

/// The hypothesis's pixels with valid depth (and, when `normals` is given, a valid normal), at
/// most about `max_points` of them taken at an even stride, camera frame.
inline void HypothesisPoints(const Hypothesis& hyp, const OrganizedCloud& cloud,
                             const NormalMap* normals, size_t max_points,
                             pcl::PointCloud<pcl::PointXYZ>& points,
                             pcl::PointCloud<pcl::Normal>* point_normals) {
  points.clear();
  if (point_normals != nullptr) point_normals->clear();
  size_t valid = 0;
  for (int32_t i : hyp.pixels()) valid += OrganizedCloud::Valid(cloud.points_C[i]);
  const size_t stride =
      std::max<size_t>(1, (valid + max_points - 1) / std::max<size_t>(1, max_points));
  size_t k = 0;
  for (int32_t i : hyp.pixels()) {
    const Eigen::Vector3f& p = cloud.points_C[i];
    if (!OrganizedCloud::Valid(p)) continue;
    if (k++ % stride != 0) continue;
    if (normals != nullptr) {
      const Eigen::Vector3f& n = normals->normals_C[i];
      if (!(n.z() == n.z())) continue;
      if (point_normals != nullptr) point_normals->push_back(pcl::Normal(n.x(), n.y(), n.z()));
    }
    points.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
}

}  // namespace sherlock::experts
