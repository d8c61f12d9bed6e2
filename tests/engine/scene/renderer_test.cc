#include "engine/scene/renderer.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "engine/scene/builtin_scenes.h"

namespace sherlock {
namespace {

Scene Breakfast() {
  auto scene = LoadBuiltinScene("breakfast");
  EXPECT_TRUE(scene.ok()) << scene.status();
  return *scene;
}

std::map<uint16_t, int> PixelsPerLabel(const LabelImage& labels) {
  std::map<uint16_t, int> count;
  for (uint16_t l : labels.pixels()) ++count[l];
  return count;
}

TEST(SceneRenderer, LabelsAgreeWithTheObjectList) {
  const Scene scene = Breakfast();
  const Frame frame = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 1);
  ASSERT_EQ(FrameInconsistency(frame), "");
  ASSERT_NE(frame.ground_truth, nullptr);
  ASSERT_TRUE(frame.X_WC.has_value());
  const auto count = PixelsPerLabel(frame.ground_truth->labels);
  std::set<uint16_t> listed;
  for (const auto& o : frame.ground_truth->objects) listed.insert(o.label);
  for (const auto& [label, n] : count) {
    if (label != 0) {
      EXPECT_TRUE(listed.count(label)) << "label " << label << " is not listed";
    }
  }
  // From the default viewpoint every object on the counter is in view.
  for (const auto& o : frame.ground_truth->objects) {
    if (o.label >= kFurnitureLabelBase) continue;
    EXPECT_GT(count.count(o.label) ? count.at(o.label) : 0, 60) << o.class_name;
  }
  // The absent milk carton is neither listed nor drawn.
  for (const auto& o : frame.ground_truth->objects) {
    EXPECT_NE(o.class_name, "MilkCarton");
  }
}

TEST(SceneRenderer, DepthOnABoxMatchesItsPose) {
  const Scene scene = Breakfast();
  const Frame frame = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 3);
  for (const auto& o : frame.ground_truth->objects) {
    if (o.shape != "box" || o.label >= kFurnitureLabelBase) continue;
    // The box's visible centre: the mean pixel of its label.
    double su = 0, sv = 0;
    int n = 0;
    const LabelImage& labels = frame.ground_truth->labels;
    for (int v = 0; v < labels.height(); ++v) {
      for (int u = 0; u < labels.width(); ++u) {
        if (labels.at(u, v) == o.label) su += u, sv += v, ++n;
      }
    }
    ASSERT_GT(n, 100) << o.class_name;
    const int uc = static_cast<int>(su / n), vc = static_cast<int>(sv / n);
    // Every valid point near that centre lies on the surface of the box given by its pose.
    int checked = 0;
    for (int v = vc - 3; v <= vc + 3; ++v) {
      for (int u = uc - 3; u <= uc + 3; ++u) {
        const float z = frame.depth_m.at(u, v);
        if (!(z == z) || labels.at(u, v) != o.label) continue;
        const Eigen::Vector3d p_W =
            *frame.X_WC * frame.intrinsics.Unproject(u, v, z).cast<double>();
        const Eigen::Vector3d p_O = o.X_WO.inverse() * p_W;
        const Eigen::Vector3d half = o.extent_m / 2;
        const double tolerance_m = 4 * 0.0016 * z * z + 0.003;  // noise and quantisation
        const double outside = (p_O.cwiseAbs() - half).maxCoeff();
        EXPECT_LT(std::abs(outside), tolerance_m) << o.class_name << " at " << u << "," << v;
        ++checked;
      }
    }
    EXPECT_GT(checked, 30) << o.class_name;
  }
}

// A scene of one wall facing the camera at `distance_m`.
Scene Wall(double distance_m) {
  Scene scene;
  scene.name = "wall";
  SceneFurniture wall;
  wall.class_name = "Wall";
  wall.albedo = {200, 200, 200};
  wall.X_WF.translation() = Eigen::Vector3d(0, distance_m + 0.05, 1.0);
  wall.extent_m = {20, 0.1, 20};
  scene.furniture.push_back(wall);
  scene.camera_position_W = {0, 0, 1.0};
  scene.camera_look_at_W = {0, 1, 1.0};
  return scene;
}

// Standard deviation of the residuals of a least-squares plane z = a u + b v + c.
double PlaneNoiseM(const Frame& frame) {
  std::vector<Eigen::Vector3d> rows;
  std::vector<double> z;
  for (int v = 40; v < 440; v += 2) {
    for (int u = 40; u < 600; u += 2) {
      const float d = frame.depth_m.at(u, v);
      if (d == d) rows.emplace_back(u, v, 1.0), z.push_back(d);
    }
  }
  Eigen::MatrixXd a(rows.size(), 3);
  Eigen::VectorXd b(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) a.row(i) = rows[i].transpose(), b[i] = z[i];
  const Eigen::Vector3d x = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd r = a * x - b;
  return std::sqrt(r.squaredNorm() / static_cast<double>(r.size()));
}

TEST(SceneRenderer, DepthNoiseGrowsWithTheSquareOfDepth) {
  const Scene near = Wall(1.0), far = Wall(2.5);
  const double sigma_near = PlaneNoiseM(SceneRenderer::Render(near, near.DefaultCameraPose(), 5));
  const double sigma_far = PlaneNoiseM(SceneRenderer::Render(far, far.DefaultCameraPose(), 5));
  EXPECT_GT(sigma_near, 0.001);
  EXPECT_LT(sigma_near, 0.003);
  // sigma ~ z^2 predicts a ratio of 6.25; a linear growth would give 2.5.
  EXPECT_NEAR(sigma_far / sigma_near, 6.25, 1.0) << sigma_near << " " << sigma_far;
}

TEST(SceneRenderer, DeterministicBySeed) {
  const Scene scene = Breakfast();
  const Frame a = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 9);
  const Frame b = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 9);
  const Frame c = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 10);
  EXPECT_TRUE(a.rgb == b.rgb);
  EXPECT_EQ(0, std::memcmp(a.depth_m.data(), b.depth_m.data(), a.depth_m.size() * 4));
  EXPECT_FALSE(a.rgb == c.rgb);
}

TEST(SceneRenderer, GlassHasNoDepthAndDarkThingsLoseDepth) {
  Scene scene = Breakfast();
  scene.FindObject("juice")->albedo = {25, 25, 28};  // black
  const Frame frame = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 2);
  const uint16_t glass = scene.FindObject("glass")->label;
  const uint16_t juice = scene.FindObject("juice")->label;
  int glass_pixels = 0, glass_valid = 0, juice_pixels = 0, juice_valid = 0;
  for (size_t i = 0; i < frame.depth_m.size(); ++i) {
    const bool valid = frame.depth_m[i] == frame.depth_m[i];
    const uint16_t l = frame.ground_truth->labels[i];
    if (l == glass) ++glass_pixels, glass_valid += valid;
    if (l == juice) ++juice_pixels, juice_valid += valid;
  }
  EXPECT_GT(glass_pixels, 200);
  EXPECT_EQ(glass_valid, 0);
  EXPECT_GT(juice_pixels, 500);
  EXPECT_LT(juice_valid, juice_pixels / 2);
  EXPECT_GT(juice_valid, 0);
}

TEST(SceneRenderer, ColoursStayNearTheirWords) {
  const Scene scene = Breakfast();
  const Frame frame = SceneRenderer::Render(scene, scene.DefaultCameraPose(), 4);
  const uint16_t cereal = 1;  // green (35, 160, 50)
  ASSERT_EQ(frame.ground_truth->objects[0].color, "green");
  int n = 0, green = 0;
  for (size_t i = 0; i < frame.rgb.size(); ++i) {
    if (frame.ground_truth->labels[i] != cereal) continue;
    const Rgb8 c = frame.rgb[i];
    ++n;
    green += c.g > 120 && c.g > 2 * c.r && c.g > 2 * c.b;
  }
  EXPECT_GT(n, 500);
  EXPECT_GT(green, n * 95 / 100);
}

TEST(SceneRenderer, MotionBlurAveragesSubframes) {
  const Scene scene = Breakfast();
  const Eigen::Isometry3d X_WC = scene.DefaultCameraPose();
  Eigen::Isometry3d X_WC_moved = X_WC;
  X_WC_moved.rotate(Eigen::AngleAxisd(0.03, Eigen::Vector3d::UnitY()));  // 16 px of pan
  const std::vector<Eigen::Isometry3d> poses{X_WC, X_WC_moved};
  RenderOptions clean;
  clean.sensor_noise = false;
  const Frame sharp = SceneRenderer::Render(scene, X_WC_moved, 1, clean);
  const Frame blurred = SceneRenderer::RenderBlurred(scene, poses, 1, clean);
  // Blur changes colours near edges only, and loses depth where the surfaces changed.
  int changed = 0, lost = 0;
  for (size_t i = 0; i < sharp.rgb.size(); ++i) {
    changed += !(sharp.rgb[i] == blurred.rgb[i]);
    lost += (sharp.depth_m[i] == sharp.depth_m[i]) && !(blurred.depth_m[i] == blurred.depth_m[i]);
  }
  EXPECT_GT(changed, 5000);
  EXPECT_LT(changed, static_cast<int>(sharp.rgb.size()) / 2);
  EXPECT_GT(lost, 1000);
  EXPECT_TRUE(blurred.ground_truth->labels == sharp.ground_truth->labels);
}

}  // namespace
}  // namespace sherlock

namespace sherlock {
namespace {

TEST(SceneRenderer, ShinySurfacesFacingTheCameraLoseDepth) {
  Scene scene = Breakfast();
  const Eigen::Isometry3d X_WC = scene.DefaultCameraPose();
  const uint16_t plate = scene.FindObject("plate")->label;
  const auto valid_share = [&](const Frame& f) {
    int n = 0, valid = 0;
    for (size_t i = 0; i < f.depth_m.size(); ++i) {
      if (f.ground_truth->labels[i] != plate) continue;
      ++n;
      valid += f.depth_m[i] == f.depth_m[i];
    }
    return static_cast<double>(valid) / std::max(n, 1);
  };
  const double matte = valid_share(SceneRenderer::Render(scene, X_WC, 1));
  scene.FindObject("plate")->shiny = true;
  const double shiny = valid_share(SceneRenderer::Render(scene, X_WC, 1));
  EXPECT_GT(matte, 0.85);
  EXPECT_GT(shiny, 0.2);  // some depth survives
  EXPECT_LT(shiny, 0.6);
}

}  // namespace
}  // namespace sherlock
