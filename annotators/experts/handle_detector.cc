#include "annotators/experts/handle_detector.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/cas/views.h"

namespace sherlock {
namespace {

struct Front {
  Eigen::Vector3f normal_C;  // towards the camera
  float offset_m = 0.f;      // distance towards the camera: normal_C.dot(p) + offset_m
  Roi roi;
};

// The spread of `values` between its 2nd and 98th percentiles (reorders it).
double Spread(std::vector<double>& values) {
  std::sort(values.begin(), values.end());
  const size_t lo = values.size() / 50, hi = values.size() - 1 - values.size() / 50;
  return values[hi] - values[lo];
}

}  // namespace

const AnnotatorDescriptor& HandleDetectorAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "HandleDetector",
      .doc = "drawer and cupboard handles: long thin protrusions in front of vertical planes",
      .kind = AnnotatorKind::kHypothesisGenerator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView, kPlanesView},
      .outputs = {{"Cluster", false, {}},
                  {"Detection", false, {"handle"}},
                  {"Classification", false, {"Handle"}},
                  {"GraspPoints", false, {"handle"}}},
      .capabilities = {"depth"},
      .parameters =
          {{"vertical_tolerance", ParameterType::kDouble, 0.25,
            "largest |normal . up| of a pixel on a vertical surface"},
           {"max_planes", ParameterType::kInt, int64_t{4}, "vertical planes tried"},
           {"min_plane_points", ParameterType::kInt, int64_t{3000}, "pixels of a front"},
           {"plane_distance_m", ParameterType::kDouble, 0.008, "inlier distance of a front"},
           {"min_protrusion_m", ParameterType::kDouble, 0.012, "nearest a handle stands out"},
           {"max_protrusion_m", ParameterType::kDouble, 0.08, "farthest a handle stands out"},
           {"min_length_m", ParameterType::kDouble, 0.05, "shortest handle"},
           {"max_length_m", ParameterType::kDouble, 0.7, "longest handle"},
           {"max_width_m", ParameterType::kDouble, 0.03, "widest handle across its length"},
           {"min_pixels", ParameterType::kInt, int64_t{40}, "smallest handle in pixels"},
           {"up_facing", ParameterType::kDouble, 0.8,
            "pixels whose |normal . up| exceeds this face up and are no handle's front"},
           {"min_on_front", ParameterType::kDouble, 0.82,
            "share of the valid pixels around a handle, those facing up left out, that must lie "
            "on its front"}},
      .cost_ms = 50.0,  // experts_bench, breakfast scene
  };
  return d;
}

HandleDetectorAnnotator::HandleDetectorAnnotator(const ParameterMap& params)
    : vertical_tolerance_(params.GetDouble("vertical_tolerance")),
      max_planes_(static_cast<int>(params.GetInt("max_planes"))),
      min_plane_points_(static_cast<int>(params.GetInt("min_plane_points"))),
      plane_distance_m_(params.GetDouble("plane_distance_m")),
      min_protrusion_m_(params.GetDouble("min_protrusion_m")),
      max_protrusion_m_(params.GetDouble("max_protrusion_m")),
      min_length_m_(params.GetDouble("min_length_m")),
      max_length_m_(params.GetDouble("max_length_m")),
      max_width_m_(params.GetDouble("max_width_m")),
      min_pixels_(static_cast<int>(params.GetInt("min_pixels"))),
      up_facing_(params.GetDouble("up_facing")),
      min_on_front_(params.GetDouble("min_on_front")) {}

Status HandleDetectorAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  const auto planes = cas.View<SupportPlanes>(kPlanesView);
  if (cloud == nullptr || normals == nullptr) {
    return FailedPrecondition("HandleDetector: needs the cloud and normals views");
  }
  const int w = cloud->width, h = cloud->height;
  const Eigen::Vector3f up_C = planes ? planes->up_C.normalized() : Eigen::Vector3f(0, -1, 0);
  // Pixels on vertical surfaces, every second row and column (a quarter of them).
  constexpr int kStep = 2;
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  std::vector<int32_t> pixel_of;
  for (int y = 0; y < h; y += kStep) {
    for (int x = 0; x < w; x += kStep) {
      const int32_t i = y * w + x;
      const Eigen::Vector3f& p = cloud->points_C[i];
      const Eigen::Vector3f& n = normals->normals_C[i];
      if (!OrganizedCloud::Valid(p) || !(n.z() == n.z())) continue;
      if (std::abs(n.dot(up_C)) > vertical_tolerance_) continue;
      points->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
      pixel_of.push_back(i);
    }
  }
  std::vector<Front> fronts;
  const size_t min_sampled = static_cast<size_t>(min_plane_points_ / (kStep * kStep));
  for (int k = 0; k < max_planes_ && points->size() >= min_sampled; ++k) {
    if (context.ShouldStop()) return Cancelled("HandleDetector: told to stop");
    pcl::SACSegmentation<pcl::PointXYZ> sac;
    sac.setOptimizeCoefficients(true);
    sac.setModelType(pcl::SACMODEL_PLANE);
    sac.setMethodType(pcl::SAC_RANSAC);
    sac.setMaxIterations(200);
    sac.setDistanceThreshold(plane_distance_m_);
    sac.setInputCloud(points);
    pcl::PointIndices inliers;
    pcl::ModelCoefficients plane;
    sac.segment(inliers, plane);
    if (inliers.indices.size() < min_sampled || plane.values.size() != 4) break;
    Front front;
    front.normal_C = Eigen::Vector3f(plane.values[0], plane.values[1], plane.values[2]);
    front.offset_m = plane.values[3];
    const float norm = front.normal_C.norm();
    front.normal_C /= norm;
    front.offset_m /= norm;
    if (front.offset_m < 0) front.normal_C = -front.normal_C, front.offset_m = -front.offset_m;
    std::vector<int32_t> inlier_pixels;
    for (int j : inliers.indices) inlier_pixels.push_back(pixel_of[j]);
    std::sort(inlier_pixels.begin(), inlier_pixels.end());
    front.roi = RoiOfPixels(inlier_pixels, w);
    if (std::abs(front.normal_C.dot(up_C)) < 0.2f) fronts.push_back(front);
    // Drop the inliers and fit the next plane to what is left.
    std::vector<char> drop(points->size(), 0);
    for (int j : inliers.indices) drop[j] = 1;
    pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<int32_t> rest_pixels;
    for (size_t j = 0; j < points->size(); ++j) {
      if (drop[j]) continue;
      rest->push_back(points->points[j]);
      rest_pixels.push_back(pixel_of[j]);
    }
    points = rest;
    pixel_of = std::move(rest_pixels);
  }
  // Pixels no handle can be on: the horizontal supports, surfaces facing up (the counter's edge
  // seen from above), and the handles already found on an earlier front (the cabinet and its
  // drawer fronts can be two planes a centimetre apart).
  cv::Mat excluded = cv::Mat::zeros(h, w, CV_8U);
  if (planes != nullptr) {
    for (const SupportPlane& support : planes->planes) {
      for (int32_t i : support.inlier_pixels) excluded.data[i] = 1;
    }
  }
  for (int32_t i = 0; i < w * h; ++i) {
    const Eigen::Vector3f& n = normals->normals_C[i];
    if (n.z() == n.z() && std::abs(n.dot(up_C)) > up_facing_) excluded.data[i] = 1;
  }
  for (const Front& front : fronts) {
    if (context.ShouldStop()) return Cancelled("HandleDetector: told to stop");
    const Roi& r = front.roi;
    cv::Mat mask = cv::Mat::zeros(h, w, CV_8U);
    cv::Mat on_front = cv::Mat::zeros(h, w, CV_8U);
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const Eigen::Vector3f& p = cloud->at(x, y);
        if (!OrganizedCloud::Valid(p)) continue;
        const float d = front.normal_C.dot(p) + front.offset_m;
        if (d >= min_protrusion_m_ && d <= max_protrusion_m_ && !excluded.at<uint8_t>(y, x)) {
          mask.at<uint8_t>(y, x) = 255;
        }
        if (std::abs(d) <= plane_distance_m_) on_front.at<uint8_t>(y, x) = 1;
      }
    }
    cv::Mat labels, stats, centroids;
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    std::vector<std::vector<int32_t>> components(count);
    for (int y = r.y; y < r.y + r.height; ++y) {
      for (int x = r.x; x < r.x + r.width; ++x) {
        const int l = labels.at<int32_t>(y, x);
        if (l > 0) components[l].push_back(y * w + x);
      }
    }
    // In-plane axes: across (horizontal) and along the up direction projected onto the front.
    const Eigen::Vector3f e1 = up_C.cross(front.normal_C).normalized();
    const Eigen::Vector3f e2 = front.normal_C.cross(e1);
    for (int l = 1; l < count; ++l) {
      if (stats.at<int32_t>(l, cv::CC_STAT_AREA) < min_pixels_) continue;
      std::vector<int32_t>& pixels = components[l];
      Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
      Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
      std::vector<Eigen::Vector2d> uv;
      for (int32_t i : pixels) {
        const Eigen::Vector3f& p = cloud->points_C[i];
        centroid += p.cast<double>();
        uv.emplace_back(p.dot(e1), p.dot(e2));
      }
      centroid /= static_cast<double>(pixels.size());
      Eigen::Vector2d mean = Eigen::Vector2d::Zero();
      for (const auto& q : uv) mean += q;
      mean /= static_cast<double>(uv.size());
      for (const auto& q : uv) covariance += (q - mean) * (q - mean).transpose();
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(covariance);
      const Eigen::Vector2d major = eig.eigenvectors().col(1), minor = eig.eigenvectors().col(0);
      std::vector<double> along, across;
      for (const auto& q : uv)
        along.push_back((q - mean).dot(major)), across.push_back((q - mean).dot(minor));
      const double length = Spread(along), width = Spread(across);
      if (length < min_length_m_ || length > max_length_m_ || width > max_width_m_ ||
          length < 2.5 * width) {
        continue;
      }
      // A handle stands on the front: most of the valid pixels around it lie on the plane. The
      // pixels that face up are left out: seen from above, a handle's own top face borders its
      // front face (half of the ring), while a counter's edge has the counter top above it and
      // the front only below.
      cv::Mat component = (labels == l);
      cv::Mat ring;
      cv::dilate(component, ring, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(9, 9)));
      ring &= ~component;
      int around = 0, on = 0;
      for (int y = 0; y < h; ++y) {
        const uint8_t* row = ring.ptr<uint8_t>(y);
        for (int x = 0; x < w; ++x) {
          if (!row[x] || !OrganizedCloud::Valid(cloud->at(x, y)) || excluded.at<uint8_t>(y, x)) {
            continue;
          }
          ++around;
          on += on_front.at<uint8_t>(y, x);
        }
      }
      if (around == 0 || on < min_on_front_ * around) continue;
      std::sort(pixels.begin(), pixels.end());
      for (int32_t i : pixels) excluded.data[i] = 1;
      Hypothesis& hyp = cas.AddHypothesis(std::move(pixels));
      Cluster cluster;
      cluster.source = "HandleDetector";
      cluster.centroid_C = centroid;
      hyp.Add(std::move(cluster));
      Detection detection;
      detection.source = "HandleDetector";
      detection.name = "handle";
      hyp.Add(std::move(detection));
      Classification cls;
      cls.source = "HandleDetector";
      cls.class_name = "Handle";
      cls.confidence = static_cast<double>(on) / around;
      hyp.Add(std::move(cls));
      GraspPoints grasp;
      grasp.source = "HandleDetector";
      grasp.on = "handle";
      grasp.points_C.push_back(centroid);
      grasp.approach_C.push_back(-front.normal_C.cast<double>());
      hyp.Add(std::move(grasp));
    }
  }
  return Status::Ok();
}

}  // namespace sherlock
