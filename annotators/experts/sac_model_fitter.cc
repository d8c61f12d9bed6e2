#include "annotators/experts/sac_model_fitter.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "annotators/common/support_of.h"
#include "annotators/experts/hypothesis_points.h"
#include "engine/cas/annotations.h"

namespace sherlock {
namespace {

struct Fit {
  pcl::ModelCoefficients coefficients;
  size_t inliers = 0;
};

Fit RunSac(int model, const pcl::PointCloud<pcl::PointXYZ>::Ptr& points,
           const pcl::PointCloud<pcl::Normal>::Ptr& normals, double distance_m,
           double normal_weight, double min_radius_m, double max_radius_m, int iterations) {
  pcl::SACSegmentationFromNormals<pcl::PointXYZ, pcl::Normal> sac;
  sac.setOptimizeCoefficients(true);
  sac.setModelType(model);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setNormalDistanceWeight(normal_weight);
  sac.setMaxIterations(iterations);
  sac.setDistanceThreshold(distance_m);
  sac.setRadiusLimits(min_radius_m, max_radius_m);
  sac.setInputCloud(points);
  sac.setInputNormals(normals);
  pcl::PointIndices inliers;
  Fit fit;
  sac.segment(inliers, fit.coefficients);
  fit.inliers = inliers.indices.size();
  return fit;
}

// The share of `points` within `tolerance_m` of the model's surface; 0 for a failed fit or a
// radius outside the limits.
double SurfaceShare(const Fit& fit, bool sphere, const pcl::PointCloud<pcl::PointXYZ>& points,
                    double tolerance_m, double min_radius_m, double max_radius_m) {
  const std::vector<float>& c = fit.coefficients.values;
  if (points.empty() || c.size() != (sphere ? 4u : 7u)) return 0.0;
  const Eigen::Vector3d p0(c[0], c[1], c[2]);
  const Eigen::Vector3d axis =
      sphere ? Eigen::Vector3d::Zero() : Eigen::Vector3d(c[3], c[4], c[5]).normalized();
  const double radius = sphere ? c[3] : c[6];
  if (radius < min_radius_m || radius > max_radius_m) return 0.0;
  size_t near = 0;
  for (const auto& q : points.points) {
    Eigen::Vector3d d = Eigen::Vector3d(q.x, q.y, q.z) - p0;
    if (!sphere) d -= axis * d.dot(axis);
    near += std::abs(d.norm() - radius) <= tolerance_m;
  }
  return static_cast<double>(near) / static_cast<double>(points.size());
}

// The q-quantile of `values` (0 <= q <= 1), which it reorders.
double Quantile(std::vector<double>& values, double q) {
  const size_t k = std::min(values.size() - 1, static_cast<size_t>(q * (values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

const AnnotatorDescriptor& SacModelFitterAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "SacModelFitter",
      .doc = "fits cylinders and spheres (PCL RANSAC with normals): radius, height, volume",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView, kPlanesView},
      .input_annotations = {"Cluster"},
      .outputs = {{"ModelFit", false, {"cylinder", "sphere"}}},
      .capabilities = {"depth"},
      .parameters =
          {{"distance_m", ParameterType::kDouble, 0.006, "inlier distance from the model surface"},
           {"normal_weight", ParameterType::kDouble, 0.1,
            "weight of the normal's angular distance against the point's distance"},
           {"min_radius_m", ParameterType::kDouble, 0.005, "smallest radius fitted"},
           {"max_radius_m", ParameterType::kDouble, 0.2, "largest radius fitted"},
           {"min_inlier_ratio", ParameterType::kDouble, 0.6,
            "share of the points the model must explain"},
           {"max_points", ParameterType::kInt, int64_t{1500}, "points per hypothesis fitted"},
           {"iterations", ParameterType::kInt, int64_t{400}, "RANSAC iterations per model"},
           {"max_foot_gap_m", ParameterType::kDouble, 0.03,
            "a support at most this far below the lowest point is where the cylinder stands"}},
      .cost_ms = 130.0,  // experts_bench: ~26 ms CPU per hypothesis
  };
  return d;
}

SacModelFitterAnnotator::SacModelFitterAnnotator(const ParameterMap& params)
    : distance_m_(params.GetDouble("distance_m")),
      normal_weight_(params.GetDouble("normal_weight")),
      min_radius_m_(params.GetDouble("min_radius_m")),
      max_radius_m_(params.GetDouble("max_radius_m")),
      min_inlier_ratio_(params.GetDouble("min_inlier_ratio")),
      max_points_(static_cast<int>(params.GetInt("max_points"))),
      iterations_(static_cast<int>(params.GetInt("iterations"))),
      max_foot_gap_m_(params.GetDouble("max_foot_gap_m")) {}

Status SacModelFitterAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || normals == nullptr) {
    return FailedPrecondition("SacModelFitter: needs the cloud and normals views");
  }
  const Eigen::Vector3d up_C =
      planes ? planes->up_C.cast<double>().normalized() : Eigen::Vector3d(0, -1, 0);
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr point_normals(new pcl::PointCloud<pcl::Normal>);
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("SacModelFitter: told to stop");
    experts::HypothesisPoints(hyp, *cloud, normals.get(), static_cast<size_t>(max_points_), *points,
                              point_normals.get());
    if (points->size() < 30) continue;
    const Fit cylinder = RunSac(pcl::SACMODEL_CYLINDER, points, point_normals, distance_m_,
                                normal_weight_, min_radius_m_, max_radius_m_, iterations_);
    const Fit sphere = RunSac(pcl::SACMODEL_NORMAL_SPHERE, points, point_normals, distance_m_,
                              normal_weight_, min_radius_m_, max_radius_m_, iterations_);
    // RANSAC's own inlier count mixes in the normals' noise; judge both models by the share of
    // points within `distance_m` of their surfaces (twice the RANSAC threshold) alone.
    // PCL does not hold every model to the radius limits; they are checked here too.
    const double cylinder_ratio =
        SurfaceShare(cylinder, false, *points, 2 * distance_m_, min_radius_m_, max_radius_m_);
    const double sphere_ratio =
        SurfaceShare(sphere, true, *points, 2 * distance_m_, min_radius_m_, max_radius_m_);
    const bool is_sphere = sphere_ratio > cylinder_ratio;
    const Fit& best = is_sphere ? sphere : cylinder;
    const double ratio = std::max(sphere_ratio, cylinder_ratio);
    if (ratio < min_inlier_ratio_) continue;
    const std::vector<float>& c = best.coefficients.values;
    ModelFit fit;
    fit.source = "SacModelFitter";
    fit.inlier_ratio = ratio;
    fit.confidence = ratio;
    if (is_sphere) {
      fit.model = "sphere";
      fit.center_C = Eigen::Vector3d(c[0], c[1], c[2]);
      fit.radius_m = c[3];
      fit.axis_C = up_C;
      fit.height_m = 2 * fit.radius_m;
      fit.volume_m3 = 4.0 / 3.0 * std::numbers::pi * std::pow(fit.radius_m, 3);
    } else {
      if (c.size() != 7) continue;
      const Eigen::Vector3d on_axis(c[0], c[1], c[2]);
      Eigen::Vector3d axis = Eigen::Vector3d(c[3], c[4], c[5]).normalized();
      if (axis.dot(up_C) < 0) axis = -axis;
      // Extent along the axis of every point of the hypothesis, robust to a few stray ones.
      std::vector<double> t;
      t.reserve(points->size());
      for (const auto& p : points->points) {
        t.push_back((Eigen::Vector3d(p.x, p.y, p.z) - on_axis).dot(axis));
      }
      const double top = Quantile(t, 0.99);
      double bottom = Quantile(t, 0.01);
      // Standing on a support: the bottom is where the axis meets it (the foot is often hidden).
      if (planes != nullptr) {
        if (const SupportPlane* plane = SupportOf(hyp, *planes)) {
          const Eigen::Vector3d n = plane->normal_C.cast<double>();
          if (std::abs(n.dot(axis)) > 0.9) {
            const double t_plane = -(n.dot(on_axis) + plane->offset_m) / n.dot(axis);
            if (t_plane < top && bottom - t_plane < max_foot_gap_m_) {
              bottom = std::min(bottom, t_plane);
            }
          }
        }
      }
      fit.model = "cylinder";
      fit.axis_C = axis;
      fit.radius_m = c[6];
      fit.height_m = top - bottom;
      fit.center_C = on_axis + axis * (top + bottom) / 2;
      fit.volume_m3 = std::numbers::pi * fit.radius_m * fit.radius_m * fit.height_m;
    }
    hyp.Add(std::move(fit));
  }
  return Status::Ok();
}

}  // namespace sherlock
