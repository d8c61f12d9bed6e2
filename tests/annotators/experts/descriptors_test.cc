// The descriptor experts: VfhDescriptor (PCL VFH) on the true regions of built-in scene objects
// at render seeds never used while building it, and OrbKeypoints (OpenCV ORB, a shifted view)
// and SiftKeypoints (OpenCV SIFT, a rotated and scaled view) on the real mOSD scenes' objects.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <opencv2/imgproc.hpp>

#include "engine/cas/annotations.h"
#include "engine/sources/pcd_file.h"
#include "tests/annotators/experts/expert_scene.h"

namespace sherlock {
namespace {

double ChiSquare(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] + b[i] > 0) d += (a[i] - b[i]) * (a[i] - b[i]) / (a[i] + b[i]);
  }
  return d;
}

const std::vector<std::string> kBreakfast = {"CerealBox", "JuiceCarton", "Plate", "Bowl", "Cup"};

// Each object's VFH in one frame is nearest to its own VFH in another frame of other noise.
TEST(VfhDescriptor, EachObjectIsNearestToItselfInAnotherFrame) {
  auto a = testing::RunExpertsOnTruth("breakfast", 6301, kBreakfast, {"VfhDescriptor"});
  auto b = testing::RunExpertsOnTruth("breakfast", 6302, kBreakfast, {"VfhDescriptor"});
  ASSERT_NE(a, nullptr);
  ASSERT_NE(b, nullptr);
  ASSERT_EQ(a->hypotheses().size(), kBreakfast.size());
  ASSERT_EQ(b->hypotheses().size(), kBreakfast.size());
  for (const Hypothesis& ha : a->hypotheses()) {
    const VfhDescriptor* da = ha.Get<VfhDescriptor>();
    ASSERT_NE(da, nullptr);
    ASSERT_EQ(da->histogram.size(), 308u);
    double sum = 0;
    for (double v : da->histogram) sum += v;
    EXPECT_NEAR(sum, 1.0, 1e-9);
    const uint16_t label = testing::MajorityLabel(*a, ha);
    uint16_t nearest = 0;
    double best = 1e9, own = -1;
    for (const Hypothesis& hb : b->hypotheses()) {
      const double d = ChiSquare(da->histogram, hb.Get<VfhDescriptor>()->histogram);
      if (testing::MajorityLabel(*b, hb) == label) own = d;
      if (d < best) best = d, nearest = testing::MajorityLabel(*b, hb);
    }
    std::printf("VFH %s: own %.3f, nearest %.3f\n", testing::TruthOf(*a, label)->class_name.c_str(),
                own, best);
    EXPECT_EQ(nearest, label) << testing::TruthOf(*a, label)->class_name;
  }
}

TEST(VfhDescriptor, TooFewPointsGiveNoDescriptor) {
  auto cas = testing::RunExpertsOnTruth("breakfast", 6303, {"CerealBox"}, {});
  ASSERT_NE(cas, nullptr);
  ASSERT_EQ(cas->hypotheses().size(), 1u);
  testing::RunAnnotator(*cas, "VfhDescriptor", {{"min_points", int64_t{1000000}}});
  EXPECT_EQ(cas->hypotheses()[0].Get<VfhDescriptor>(), nullptr);
}

// A real frame and the same frame shifted 7 px right and 5 px down: the ORB keypoints of each
// labelled object are found again, shifted, with nearly the same descriptors.
TEST(OrbKeypoints, RealObjectsKeepTheirKeypointsInAShiftedImage) {
  const std::string path = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn/learn3.pcd";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the real mOSD data is missing: " << path;
  auto loaded = LoadPcdFrame(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  constexpr int dx = 7, dy = 5;
  const Frame& original = *loaded;
  Frame shifted = original;
  const int w = original.rgb.width(), h = original.rgb.height();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      shifted.rgb.at(x, y) = (x >= dx && y >= dy) ? original.rgb.at(x - dx, y - dy) : Rgb8{};
    }
  }
  auto make = [&](const Frame& frame, int sx, int sy) {
    auto cas = std::make_unique<Cas>(std::make_shared<const Frame>(frame));
    std::map<uint16_t, std::vector<int32_t>> objects;
    for (int y = 0; y < h - dy; ++y) {
      for (int x = 0; x < w - dx; ++x) {
        const uint16_t l = original.ground_truth->labels.at(x, y);
        if (l >= 20) objects[l / 10].push_back((y + sy) * w + x + sx);
      }
    }
    for (auto& [label, pixels] : objects) {
      std::sort(pixels.begin(), pixels.end());
      cas->AddHypothesis(std::move(pixels));
    }
    testing::RunAnnotator(*cas, "OrbKeypoints");
    return cas;
  };
  auto a = make(original, 0, 0);
  auto b = make(shifted, dx, dy);
  ASSERT_EQ(a->hypotheses().size(), b->hypotheses().size());
  ASSERT_GE(a->hypotheses().size(), 2u);
  int total = 0, found_again = 0;
  for (size_t i = 0; i < a->hypotheses().size(); ++i) {
    const Keypoints* ka = a->hypotheses()[i].Get<Keypoints>();
    const Keypoints* kb = b->hypotheses()[i].Get<Keypoints>();
    ASSERT_NE(ka, nullptr);
    ASSERT_NE(kb, nullptr);
    EXPECT_EQ(ka->descriptor_bytes, 32);
    ASSERT_EQ(ka->descriptors.size(), ka->points_px.size() * 32);
    // Every keypoint lies on the object's own pixels.
    const auto& pixels = a->hypotheses()[i].pixels();
    for (const Eigen::Vector2f& p : ka->points_px) {
      const int32_t index =
          static_cast<int32_t>(std::lround(p.y())) * w + static_cast<int32_t>(std::lround(p.x()));
      const bool near_own = std::any_of(pixels.begin(), pixels.end(), [&](int32_t q) {
        return std::abs(q % w - index % w) <= 1 && std::abs(q / w - index / w) <= 1;
      });
      EXPECT_TRUE(near_own) << p.transpose();
    }
    for (size_t k = 0; k < ka->points_px.size(); ++k) {
      ++total;
      for (size_t m = 0; m < kb->points_px.size(); ++m) {
        if ((kb->points_px[m] - ka->points_px[k] - Eigen::Vector2f(dx, dy)).norm() > 1.5f) continue;
        int bits = 0;
        for (int j = 0; j < 32; ++j) {
          bits += std::popcount(
              static_cast<unsigned>(ka->descriptors[k * 32 + j] ^ kb->descriptors[m * 32 + j]));
        }
        if (bits <= 40) {
          ++found_again;
          break;
        }
      }
    }
  }
  std::printf("ORB on mOSD learn3: %d keypoints, %d found again after the shift\n", total,
              found_again);
  EXPECT_GE(total, 50);
  EXPECT_GE(found_again, total * 7 / 10);
}

// Stronger than the ORB test: a real frame and a view of it turned 30 degrees about the image
// centre and shrunk to 0.8 (bilinear), each labelled object a hypothesis in both. A SIFT keypoint
// is found again when its nearest descriptor (L2) among the object's keypoints in the other view
// passes Lowe's ratio test (0.8) and lies within 3 px of where the warp puts it, with its
// orientation turned by the warp's 30 degrees (within 20).
TEST(SiftKeypoints, RealObjectsKeepTheirKeypointsInARotatedScaledView) {
  const std::string path = std::string(SHERLOCK_DATA_DIR) + "/mosd-learn/learn3.pcd";
  ASSERT_TRUE(std::filesystem::exists(path)) << "the real mOSD data is missing: " << path;
  auto loaded = LoadPcdFrame(path);
  ASSERT_TRUE(loaded.ok()) << loaded.status();
  const Frame& original = *loaded;
  const int w = original.rgb.width(), h = original.rgb.height();
  constexpr double kAngle_deg = 30.0, kScale = 0.8;
  // p' = A p: rotation by kAngle_deg (counter-clockwise on screen) and scale about the centre.
  const cv::Mat A = cv::getRotationMatrix2D(cv::Point2f(w / 2.f, h / 2.f), kAngle_deg, kScale);
  cv::Mat A_inv;
  cv::invertAffineTransform(A, A_inv);
  const auto apply = [](const cv::Mat& m, float x, float y) {
    return Eigen::Vector2f(
        static_cast<float>(m.at<double>(0, 0) * x + m.at<double>(0, 1) * y + m.at<double>(0, 2)),
        static_cast<float>(m.at<double>(1, 0) * x + m.at<double>(1, 1) * y + m.at<double>(1, 2)));
  };
  cv::Mat src(h, w, CV_8UC3, const_cast<Rgb8*>(original.rgb.data()));
  Frame turned = original;
  cv::Mat dst(h, w, CV_8UC3, turned.rgb.data());
  cv::warpAffine(src, dst, A, dst.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  // The objects' pixels in each view: the labels, mapped back through the warp in the turned one.
  auto make = [&](const Frame& frame, bool warped) {
    auto cas = std::make_unique<Cas>(std::make_shared<const Frame>(frame));
    std::map<uint16_t, std::vector<int32_t>> objects;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        Eigen::Vector2f q(static_cast<float>(x), static_cast<float>(y));
        if (warped) q = apply(A_inv, q.x(), q.y());
        const int qx = static_cast<int>(std::lround(q.x())),
                  qy = static_cast<int>(std::lround(q.y()));
        if (qx < 0 || qy < 0 || qx >= w || qy >= h) continue;
        const uint16_t l = original.ground_truth->labels.at(qx, qy);
        if (l >= 20) objects[l / 10].push_back(y * w + x);
      }
    }
    for (auto& [label, pixels] : objects) cas->AddHypothesis(std::move(pixels));
    testing::RunAnnotator(*cas, "SiftKeypoints");
    return cas;
  };
  auto a = make(original, false);
  auto b = make(turned, true);
  ASSERT_EQ(a->hypotheses().size(), b->hypotheses().size());
  ASSERT_GE(a->hypotheses().size(), 2u);
  const auto distance = [](const Keypoints& ka, size_t k, const Keypoints& kb, size_t m) {
    double d = 0;
    for (int j = 0; j < 128; ++j) {
      const double e =
          static_cast<double>(ka.descriptors[k * 128 + j]) - kb.descriptors[m * 128 + j];
      d += e * e;
    }
    return std::sqrt(d);
  };
  int total = 0, found_again = 0;
  for (size_t i = 0; i < a->hypotheses().size(); ++i) {
    const Keypoints* ka = a->hypotheses()[i].Get<Keypoints>();
    const Keypoints* kb = b->hypotheses()[i].Get<Keypoints>();
    ASSERT_NE(ka, nullptr);
    ASSERT_NE(kb, nullptr);
    EXPECT_EQ(ka->source, "SiftKeypoints");
    EXPECT_EQ(ka->descriptor_bytes, 128);
    ASSERT_EQ(ka->descriptors.size(), ka->points_px.size() * 128);
    ASSERT_EQ(kb->descriptors.size(), kb->points_px.size() * 128);
    if (kb->points_px.size() < 2) continue;
    for (size_t k = 0; k < ka->points_px.size(); ++k) {
      ++total;
      size_t best = 0;
      double d1 = 1e18, d2 = 1e18;
      for (size_t m = 0; m < kb->points_px.size(); ++m) {
        const double d = distance(*ka, k, *kb, m);
        if (d < d1) {
          d2 = d1, d1 = d, best = m;
        } else if (d < d2) {
          d2 = d;
        }
      }
      if (!(d1 < 0.8 * d2)) continue;
      const Eigen::Vector2f where = apply(A, ka->points_px[k].x(), ka->points_px[k].y());
      if ((kb->points_px[best] - where).norm() > 3.0f) continue;
      // OpenCV's angles grow clockwise on screen (y down); the warp turns counter-clockwise.
      const double turn =
          std::remainder(ka->angles_deg[k] - kb->angles_deg[best] - kAngle_deg, 360.0);
      if (std::abs(turn) <= 20.0) ++found_again;
    }
  }
  std::printf("SIFT on mOSD learn3 turned %.0f deg and scaled %.1f: %d keypoints, %d found again\n",
              kAngle_deg, kScale, total, found_again);
  EXPECT_GE(total, 50);
  EXPECT_GE(found_again, total * 55 / 100);  // 161 of 234 (69%) when written
}

}  // namespace
}  // namespace sherlock
