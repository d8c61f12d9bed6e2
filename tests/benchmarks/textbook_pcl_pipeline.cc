#include "tests/benchmarks/textbook_pcl_pipeline.h"

#include <pcl/filters/extract_indices.h>
#include <pcl/filters/project_inliers.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>
#include <pcl/segmentation/extract_polygonal_prism_data.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/convex_hull.h>

namespace sherlock::bench {

std::vector<TextbookCluster> RunTextbookPclPipeline(const Frame& frame) {
  using Cloud = pcl::PointCloud<pcl::PointXYZRGB>;
  auto cloud = std::make_shared<Cloud>();
  const Intrinsics& k = frame.intrinsics;
  cloud->width = k.width;
  cloud->height = k.height;
  cloud->is_dense = false;
  cloud->points.resize(static_cast<size_t>(k.width) * k.height);
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      pcl::PointXYZRGB& p = cloud->points[static_cast<size_t>(y) * k.width + x];
      const float z = frame.depth_m.at(x, y);
      const Rgb8& c = frame.rgb.at(x, y);
      p.r = c.r;
      p.g = c.g;
      p.b = c.b;
      if (z > 0.f) {
        const Eigen::Vector3f q = k.Unproject(static_cast<float>(x), static_cast<float>(y), z);
        p.x = q.x();
        p.y = q.y();
        p.z = q.z();
      } else {
        p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
      }
    }
  }
  auto voxels = std::make_shared<Cloud>();
  pcl::VoxelGrid<pcl::PointXYZRGB> grid;
  grid.setInputCloud(cloud);
  grid.setLeafSize(0.01f, 0.01f, 0.01f);
  grid.filter(*voxels);

  auto coefficients = std::make_shared<pcl::ModelCoefficients>();
  auto inliers = std::make_shared<pcl::PointIndices>();
  pcl::SACSegmentation<pcl::PointXYZRGB> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(100);
  sac.setDistanceThreshold(0.02);
  sac.setInputCloud(voxels);
  sac.segment(*inliers, *coefficients);
  if (inliers->indices.size() < 3) return {};

  auto projected = std::make_shared<Cloud>();
  pcl::ProjectInliers<pcl::PointXYZRGB> project;
  project.setModelType(pcl::SACMODEL_PLANE);
  project.setInputCloud(voxels);
  project.setIndices(inliers);
  project.setModelCoefficients(coefficients);
  project.filter(*projected);
  auto hull = std::make_shared<Cloud>();
  pcl::ConvexHull<pcl::PointXYZRGB> chull;
  chull.setInputCloud(projected);
  chull.setDimension(2);
  chull.reconstruct(*hull);
  if (hull->size() < 3) return {};

  auto above = std::make_shared<pcl::PointIndices>();
  pcl::ExtractPolygonalPrismData<pcl::PointXYZRGB> prism;
  prism.setInputCloud(voxels);
  prism.setInputPlanarHull(hull);
  prism.setHeightLimits(0.01, 0.5);
  prism.segment(*above);

  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZRGB>>();
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZRGB> ec;
  ec.setClusterTolerance(0.02);
  ec.setMinClusterSize(50);
  ec.setMaxClusterSize(25000);
  ec.setSearchMethod(tree);
  ec.setInputCloud(voxels);
  ec.setIndices(above);
  ec.extract(clusters);

  std::vector<TextbookCluster> out;
  for (const auto& c : clusters) {
    TextbookCluster t{Eigen::Vector3f::Zero(), Eigen::Vector3f::Zero(),
                      static_cast<int>(c.indices.size())};
    for (int i : c.indices) {
      const auto& p = voxels->points[i];
      t.centroid_C += Eigen::Vector3f(p.x, p.y, p.z);
      t.mean_rgb += Eigen::Vector3f(p.r, p.g, p.b);
    }
    t.centroid_C /= static_cast<float>(c.indices.size());
    t.mean_rgb /= static_cast<float>(c.indices.size());
    out.push_back(t);
  }
  return out;
}

}  // namespace sherlock::bench
