// The descriptor experts: VfhDescriptor (PCL VFH) on the true regions of built-in scene objects
// at render seeds never used while building it, and OrbKeypoints (OpenCV ORB) on the real mOSD
// scenes' textured objects.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>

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

}  // namespace
}  // namespace sherlock
