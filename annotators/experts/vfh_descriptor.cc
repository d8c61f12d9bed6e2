#include "annotators/experts/vfh_descriptor.h"

#include <pcl/features/vfh.h>
#include <pcl/search/kdtree.h>

#include "annotators/experts/hypothesis_points.h"
#include "engine/cas/annotations.h"

namespace sherlock {

const AnnotatorDescriptor& VfhDescriptorAnnotator::Descriptor() {
  static const AnnotatorDescriptor d{
      .name = "VfhDescriptor",
      .doc = "viewpoint feature histogram (PCL VFH) of each hypothesis's points with normals",
      .kind = AnnotatorKind::kAnnotator,
      .per_hypothesis = true,
      .input_views = {kCloudView, kNormalsView},
      .input_annotations = {"Cluster"},
      .outputs = {{"VfhDescriptor", false, {}}},
      .capabilities = {"depth"},
      .parameters = {{"max_points", ParameterType::kInt, int64_t{2000},
                      "points per hypothesis described (an even subsample)"},
                     {"min_points", ParameterType::kInt, int64_t{50},
                      "fewest valid points a hypothesis needs"}},
      .cost_ms = 2.0,  // experts_bench: ~0.4 ms CPU per hypothesis
  };
  return d;
}

VfhDescriptorAnnotator::VfhDescriptorAnnotator(const ParameterMap& params)
    : max_points_(static_cast<int>(params.GetInt("max_points"))),
      min_points_(static_cast<int>(params.GetInt("min_points"))) {}

Status VfhDescriptorAnnotator::Process(Cas& cas, const RunContext& context) {
  const auto cloud = cas.View<OrganizedCloud>(kCloudView);
  const auto normals = cas.View<NormalMap>(kNormalsView);
  if (cloud == nullptr || normals == nullptr) {
    return FailedPrecondition("VfhDescriptor: needs the cloud and normals views");
  }
  pcl::PointCloud<pcl::PointXYZ>::Ptr points(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr point_normals(new pcl::PointCloud<pcl::Normal>);
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  for (Hypothesis& hyp : cas.hypotheses()) {
    if (context.ShouldStop()) return Cancelled("VfhDescriptor: told to stop");
    experts::HypothesisPoints(hyp, *cloud, normals.get(), static_cast<size_t>(max_points_), *points,
                              point_normals.get());
    if (static_cast<int>(points->size()) < min_points_) continue;
    pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
    vfh.setInputCloud(points);
    vfh.setInputNormals(point_normals);
    vfh.setSearchMethod(tree);
    pcl::PointCloud<pcl::VFHSignature308> signature;
    vfh.compute(signature);
    if (signature.size() != 1) continue;
    VfhDescriptor out;
    out.source = "VfhDescriptor";
    out.histogram.assign(std::begin(signature[0].histogram), std::end(signature[0].histogram));
    double total = 0.0;
    for (double b : out.histogram) total += b;
    if (!(total > 0.0)) continue;
    for (double& b : out.histogram) b /= total;
    hyp.Add(std::move(out));
  }
  return Status::Ok();
}

}  // namespace sherlock
