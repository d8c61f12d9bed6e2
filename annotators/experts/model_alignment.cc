#include "annotators/experts/model_alignment.h"

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/registration/icp.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>

#include "annotators/experts/hypothesis_points.h"
#include "annotators/experts/model_alignment_models.h"
#include "engine/cas/annotations.h"

namespace sherlock {

struct ModelAlignmentAnnotator::Models {
  struct Entry {
    experts::PointModel model;
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree;
  };
  std::vector<Entry> entries;
};

namespace {

// Correspondence distances of the ICP stages: a coarse pull from 3-5 cm off, then refinement.
// Every start turn of a model gets the coarse stages only; the model's best one is refined.
constexpr double kCoarseStages_m[] = {0.06, 0.025};
constexpr double kFineStages_m[] = {0.01, 0.005};
constexpr int kCoarseIterations = 15;
constexpr int kFineIterations = 40;

struct Alignment {
  Eigen::Isometry3d X_CO = Eigen::Isometry3d::Identity();
  double residual_m = std::numeric_limits<double>::infinity();
  double inlier_share = 0.0;
};

// ICP of the scene points (moved into the model frame by the start pose) onto the model.
Alignment Align(const ModelAlignmentAnnotator::Models::Entry& entry,
                const pcl::PointCloud<pcl::PointXYZ>& points_C, const Eigen::Isometry3d& X_CO0,
                double inlier_m, std::span<const double> stages_m, int iterations) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr source(new pcl::PointCloud<pcl::PointXYZ>);
  const Eigen::Isometry3f X_OC0 = X_CO0.inverse().cast<float>();
  for (const auto& p : points_C.points) {
    const Eigen::Vector3f q = X_OC0 * Eigen::Vector3f(p.x, p.y, p.z);
    source->push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputTarget(entry.cloud);
  icp.setSearchMethodTarget(entry.tree, true);
  icp.setInputSource(source);
  icp.setMaximumIterations(iterations);
  icp.setTransformationEpsilon(1e-10);
  icp.setEuclideanFitnessEpsilon(1e-12);
  Eigen::Matrix4f T = Eigen::Matrix4f::Identity();
  pcl::PointCloud<pcl::PointXYZ> aligned;
  for (double distance : stages_m) {
    icp.setMaxCorrespondenceDistance(distance);
    icp.align(aligned, T);
    if (!icp.hasConverged()) break;
    T = icp.getFinalTransformation();
  }
  Alignment out;
  Eigen::Isometry3d T_d(T.cast<double>());
  out.X_CO = X_CO0 * T_d.inverse();
  // Mean distance of the moved points to the model, and the share close to it.
  std::vector<int> index(1);
  std::vector<float> squared(1);
  double total = 0.0;
  int near = 0;
  for (const auto& p : source->points) {
    const Eigen::Vector3f q =
        T.topLeftCorner<3, 3>() * p.getVector3fMap() + T.topRightCorner<3, 1>();
    if (entry.tree->nearestKSearch(pcl::PointXYZ(q.x(), q.y(), q.z()), 1, index, squared) != 1) {
      continue;
    }
    const double d = std::sqrt(squared[0]);
    total += d;
    near += d <= inlier_m;
  }
  if (!source->empty()) {
    out.residual_m = total / static_cast<double>(source->size());
    out.inlier_share = static_cast<double>(near) / static_cast<double>(source->size());
  }
  return out;
}

// Whether the sorted extents of the model and the box agree within `tolerance` each.
bool SizeMatches(const Eigen::Vector3d& model_m, const Eigen::Vector3d& box_m, double tolerance) {
  std::array<double, 3> a{model_m.x(), model_m.y(), model_m.z()};
  std::array<double, 3> b{box_m.x(), box_m.y(), box_m.z()};
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (int i = 0; i < 3; ++i) {
    if (std::abs(a[i] - b[i]) > tolerance * std::max(a[i], b[i])) return false;
  }
  return true;
}

}  // namespace

const AnnotatorDescriptor& ModelAlignmentAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "ModelAlignment",
      .doc = "6-DoF pose by ICP (PCL) of a 3D point model of the object to its points",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView},
      .input_annotations = {"Geometry"},
      .outputs = {{"Pose", false, {}}},
      .capabilities = {"depth"},
      .parameters =
          {{"models", ParameterType::kString,
            std::string("breakfast,chemistry-lab,supermarket-shelf"),
            "built-in scenes whose object shapes are the point models (comma-separated)"},
           {"model_spacing_m", ParameterType::kDouble, 0.003, "point spacing on the models"},
           {"max_points", ParameterType::kInt, int64_t{800}, "hypothesis points aligned"},
           {"max_residual_m", ParameterType::kDouble, 0.006,
            "largest mean distance to the model of an accepted alignment"},
           {"inlier_m", ParameterType::kDouble, 0.005, "a point this close to the model fits it"},
           {"size_tolerance", ParameterType::kDouble, 0.35,
            "share by which a model's extents may differ from an unclassified Geometry box's"},
           {"quarter_turns", ParameterType::kBool, true,
            "also start turned by 90, 180 and 270 degrees about the up axis"}},
      .cost_ms = 1800.0,  // experts_bench: ~1.8 s CPU per unclassified hypothesis (every model)
  };
  return d;
}

ModelAlignmentAnnotator::ModelAlignmentAnnotator(const ParameterMap& params)
    : max_points_(static_cast<int>(params.GetInt("max_points"))),
      max_residual_m_(params.GetDouble("max_residual_m")),
      inlier_m_(params.GetDouble("inlier_m")),
      size_tolerance_(params.GetDouble("size_tolerance")),
      quarter_turns_(params.GetBool("quarter_turns")) {
  auto loaded =
      experts::BuiltinPointModels(params.GetString("models"), params.GetDouble("model_spacing_m"));
  if (!loaded.ok()) {
    load_status_ = loaded.status().WithContext("ModelAlignment: models");
    return;
  }
  auto models = std::make_shared<Models>();
  for (experts::PointModel& model : *loaded) {
    Models::Entry entry;
    entry.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
    for (const Eigen::Vector3f& p : model.points_O) entry.cloud->push_back({p.x(), p.y(), p.z()});
    entry.tree.reset(new pcl::search::KdTree<pcl::PointXYZ>);
    entry.tree->setInputCloud(entry.cloud);
    entry.model = std::move(model);
    models->entries.push_back(std::move(entry));
  }
  models_ = std::move(models);
}

ModelAlignmentAnnotator::~ModelAlignmentAnnotator() = default;

Status ModelAlignmentAnnotator::Process(Cas& cas, const RunContext& context) {
  if (models_ == nullptr) return load_status_;
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  if (cloud == nullptr) return FailedPrecondition("ModelAlignment: needs the cloud view");
  const std::optional<Eigen::Isometry3d>& X_WC = cas.frame().X_WC;
  pcl::PointCloud<pcl::PointXYZ> points;
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("ModelAlignment: told to stop");
    // The start: the best pose another annotator gave (Geometry's box).
    const Pose* start = nullptr;
    for (const Pose* p : hyp.annotations().GetAll<Pose>()) {
      if (p->source != "ModelAlignment" &&
          (start == nullptr || p->confidence > start->confidence)) {
        start = p;
      }
    }
    if (start == nullptr) continue;
    experts::HypothesisPoints(hyp, *cloud, nullptr, static_cast<size_t>(max_points_), points,
                              nullptr);
    if (points.size() < 30) continue;
    const Classification* cls = hyp.Get<Classification>();
    const Geometry* box = hyp.Get<Geometry>();
    std::vector<const Models::Entry*> candidates;
    for (const Models::Entry& e : models_->entries) {
      if (cls != nullptr && e.model.class_name == cls->class_name) candidates.push_back(&e);
    }
    if (candidates.empty()) {
      for (const Models::Entry& e : models_->entries) {
        if (box == nullptr || SizeMatches(e.model.extent_m, box->extent_m, size_tolerance_)) {
          candidates.push_back(&e);
        }
      }
    }
    // Per model: the best start turn after the coarse stages, refined; the model with the
    // smallest refined residual wins (a larger model of the class also holds the seen faces
    // after the coarse stages alone).
    Alignment best;
    for (const Models::Entry* e : candidates) {
      Alignment coarse;
      for (int turn = 0; turn < (quarter_turns_ ? 4 : 1); ++turn) {
        const Eigen::Isometry3d X_CO0 =
            start->X_CO * Eigen::AngleAxisd(turn * std::numbers::pi / 2, Eigen::Vector3d::UnitZ());
        Alignment a = Align(*e, points, X_CO0, inlier_m_, kCoarseStages_m, kCoarseIterations);
        if (a.residual_m < coarse.residual_m) coarse = a;
      }
      if (!std::isfinite(coarse.residual_m)) continue;
      Alignment fine = Align(*e, points, coarse.X_CO, inlier_m_, kFineStages_m, kFineIterations);
      if (fine.residual_m < best.residual_m) best = fine;
    }
    if (!(best.residual_m <= max_residual_m_)) continue;
    Pose pose;
    pose.source = "ModelAlignment";
    pose.confidence = best.inlier_share;
    pose.X_CO = best.X_CO;
    if (X_WC) {
      pose.has_world = true;
      pose.X_WO = *X_WC * best.X_CO;
    }
    hyp.Add(std::move(pose));
  }
  return Status::Ok();
}

}  // namespace sherlock
