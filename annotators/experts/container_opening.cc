#include "annotators/experts/container_opening.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {

const AnnotatorDescriptor& ContainerOpeningAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ContainerOpening",
      .doc = "the opening of a cylindrical container: a circle fit at the top of its cylinder",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView},
      .input_annotations = {"ModelFit"},
      .outputs = {{"Opening", false, {}}},
      .capabilities = {"depth"},
      .parameters = {{"band_m", ParameterType::kDouble, 0.008,
                      "depth of the band below the top whose points make the rim"},
                     {"distance_m", ParameterType::kDouble, 0.002,
                      "inlier distance from the circle"},
                     {"min_points", ParameterType::kInt, int64_t{12}, "fewest rim points fitted"}},
      .cost_ms = 0.2,
  };
  return d;
}

ContainerOpeningAnnotator::ContainerOpeningAnnotator(const ParameterMap& params)
    : band_m_(params.GetDouble("band_m")),
      distance_m_(params.GetDouble("distance_m")),
      min_points_(static_cast<int>(params.GetInt("min_points"))) {}

Status ContainerOpeningAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("ContainerOpening: needs the cloud view");
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("ContainerOpening: told to stop");
    const ModelFit* fit = hyp.Get<ModelFit>();
    if (fit == nullptr || fit->model != "cylinder") continue;
    const Eigen::Vector3d axis = fit->axis_C.normalized();
    // A frame across the axis: e1, e2 span the plane of the opening.
    const Eigen::Vector3d e1 = axis.unitOrthogonal();
    const Eigen::Vector3d e2 = axis.cross(e1);
    double top = -1e9;
    for (int32_t i : hyp.pixels()) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (OrganizedCloud::Valid(p))
        top = std::max(top, (p.cast<double>() - fit->center_C).dot(axis));
    }
    pcl::PointCloud<pcl::PointXYZ>::Ptr rim(new pcl::PointCloud<pcl::PointXYZ>);
    for (int32_t i : hyp.pixels()) {
      const Eigen::Vector3f& p = cloud->points_C[i];
      if (!OrganizedCloud::Valid(p)) continue;
      const Eigen::Vector3d d = p.cast<double>() - fit->center_C;
      if (d.dot(axis) < top - band_m_) continue;
      rim->push_back(
          pcl::PointXYZ(static_cast<float>(d.dot(e1)), static_cast<float>(d.dot(e2)), 0.f));
    }
    if (static_cast<int>(rim->size()) < min_points_) continue;
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setOptimizeCoefficients(true);
    sac.setModelType(pcl::SACMODEL_CIRCLE2D);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setMaxIterations(300);
    sac.setDistanceThreshold(distance_m_);
    sac.setRadiusLimits(0.002, fit->radius_m * 1.2);
    sac.setInputCloud(rim);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients circle;
    sac.segment(inliers, circle);
    if (circle.values.size() != 3 || static_cast<int>(inliers.indices.size()) < min_points_) {
      continue;
    }
    Opening opening;
    opening.source = "ContainerOpening";
    opening.confidence = static_cast<double>(inliers.indices.size()) / rim->size();
    opening.center_C = fit->center_C + axis * top + e1 * circle.values[0] + e2 * circle.values[1];
    opening.normal_C = axis;
    opening.radius_m = circle.values[2];
    hyp.Add(std::move(opening));
  }
  return Status::Ok();
}

}  // namespace sherlock
