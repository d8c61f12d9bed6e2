// The file sources on ../shared/data, checked against its human labels and known calibration.
// These tests fail (never skip) when the data is missing.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <filesystem>
#include <set>

#include "engine/sources/pcd_file.h"
#include "engine/sources/png_pair.h"

namespace sherlock {
namespace {

const std::string kData = SHERLOCK_DATA_DIR;

TEST(RealData, EveryMosdSceneLoadsWithItsHumanLabels) {
  const std::string dir = kData + "/mosd-learn";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << "missing shared data: " << dir;
  for (int i = 0; i <= 44; ++i) {
    const std::string path = dir + "/learn" + std::to_string(i) + ".pcd";
    auto frame = LoadPcdFrame(path);
    ASSERT_TRUE(frame.ok()) << frame.status();
    EXPECT_EQ(FrameInconsistency(*frame), "") << path;
    EXPECT_EQ(frame->intrinsics.width, 640) << path;
    EXPECT_EQ(frame->intrinsics.height, 480) << path;
    ASSERT_NE(frame->ground_truth, nullptr) << path;
    const LabelImage& labels = frame->ground_truth->labels;
    ASSERT_EQ(labels.width(), 640);
    std::set<int> objects;
    size_t table = 0, unlabelled_valid = 0, valid = 0;
    for (size_t p = 0; p < labels.size(); ++p) {
      const uint16_t l = labels[p];
      const bool has_depth = frame->depth_m[p] == frame->depth_m[p];
      valid += has_depth;
      if (l >= 1 && l <= 9) ++table;
      if (l >= 20) objects.insert(l / 10);
      if (l == 0 && has_depth) ++unlabelled_valid;
    }
    EXPECT_GT(table, 10000u) << path << ": the table is labelled 1..9";
    EXPECT_GE(objects.size(), 1u) << path;
    EXPECT_LE(objects.size(), 20u) << path;
    // Label 0 marks the points without depth (MOSD-README.md).
    EXPECT_LT(unlabelled_valid, valid / 100) << path;
  }
}

TEST(RealData, RoboSherlockSampleHasItsIntrinsicsAndUpDirection) {
  const std::string dir = kData + "/robosherlock-sample";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << "missing shared data: " << dir;
  auto frame = LoadRoboSherlockFolder(dir);
  ASSERT_TRUE(frame.ok()) << frame.status();
  EXPECT_EQ(FrameInconsistency(*frame), "");
  EXPECT_EQ(frame->intrinsics.fx, 525.0);
  EXPECT_EQ(frame->intrinsics.fy, 525.0);
  EXPECT_EQ(frame->intrinsics.cx, 319.75);
  EXPECT_EQ(frame->intrinsics.cy, 239.75);
  ASSERT_TRUE(frame->X_WC.has_value());
  // An empty patch of the counter, right of the knife: its plane's normal in the world is up.
  std::vector<Eigen::Vector3d> points_W;
  for (int v = 230; v < 330; v += 2) {
    for (int u = 470; u < 600; u += 2) {
      const float z = frame->depth_m.at(u, v);
      if (z == z)
        points_W.push_back(*frame->X_WC * frame->intrinsics.Unproject(u, v, z).cast<double>());
    }
  }
  ASSERT_GT(points_W.size(), 2000u);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points_W) mean += p;
  mean /= static_cast<double>(points_W.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : points_W) cov += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  Eigen::Vector3d normal = eig.eigenvectors().col(0);
  if (normal.z() < 0) normal = -normal;
  EXPECT_GT(normal.z(), std::cos(10 * M_PI / 180)) << normal.transpose();
  // A kitchen counter: its top is between 0.7 m and 1.1 m above the floor of the map.
  EXPECT_GT(mean.z(), 0.7);
  EXPECT_LT(mean.z(), 1.1);
}

TEST(RealData, PclMugSceneLoads) {
  const std::string path = kData + "/pcl/table_scene_mug_stereo_textured.pcd";
  auto frame = LoadPcdFrame(path);
  ASSERT_TRUE(frame.ok()) << frame.status();
  EXPECT_EQ(frame->depth_m.width(), 640);
  EXPECT_EQ(frame->depth_m.height(), 480);
}

}  // namespace
}  // namespace sherlock
