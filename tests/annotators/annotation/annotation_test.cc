// Unit tests of the per-hypothesis annotators' pure parts: colour words, shape fits, size words,
// semantic-map parsing; and the geometry's heights on a support fitted off level, alone and on
// the synthetic shelf scene.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "annotators/annotation/color_annotator.h"
#include "annotators/annotation/geometry_annotator.h"
#include "annotators/annotation/shape_annotator.h"
#include "annotators/evaluation/synthetic_evaluation.h"
#include "annotators/register.h"
#include "engine/cas/annotations.h"
#include "engine/cas/cas.h"
#include "engine/cas/views.h"
#include "engine/map/semantic_map.h"
#include "engine/pipeline/pipeline_spec.h"
#include "engine/scene/builtin_scenes.h"
#include "tests/annotators/synthetic_tuning.h"

namespace sherlock {
namespace {

std::string Word(uint8_t r, uint8_t g, uint8_t b) {
  return std::string(ColorAnnotator::kWords[ColorAnnotator::WordOf(Rgb8{r, g, b})]);
}

TEST(ColorAnnotator, NamesTheSyntheticAlbedos) {
  // The albedos of engine/scene/color_words.h, shaded by up to 15%.
  for (double shade : {1.0, 0.85}) {
    auto s = [&](int v) { return static_cast<uint8_t>(v * shade); };
    EXPECT_EQ(Word(s(200), s(30), s(30)), "red");
    EXPECT_EQ(Word(s(235), s(125), s(20)), "orange");
    EXPECT_EQ(Word(s(225), s(205), s(30)), "yellow");
    EXPECT_EQ(Word(s(35), s(160), s(50)), "green");
    EXPECT_EQ(Word(s(30), s(185), s(200)), "cyan");
    EXPECT_EQ(Word(s(30), s(60), s(200)), "blue");
    EXPECT_EQ(Word(s(190), s(40), s(180)), "magenta");
    EXPECT_EQ(Word(s(125), s(80), s(45)), "brown");
    EXPECT_EQ(Word(s(128), s(128), s(128)), "grey");
    EXPECT_EQ(Word(s(25), s(25), s(28)), "black");
  }
  EXPECT_EQ(Word(240, 240, 235), "white");
}

TEST(ColorAnnotator, WhiteBalanceTurnsATintedWhiteGrey) {
  RgbImage image(64, 48, Rgb8{230, 220, 170});  // a warm lamp on a white counter
  const Eigen::Vector3f gains = ColorAnnotator::WhiteBalanceGains(image);
  EXPECT_NEAR(230 * gains.x(), 170 * gains.z(), 1.0);
  RgbImage red(64, 48, Rgb8{220, 30, 30});  // a saturated bright patch is an object, not white
  EXPECT_EQ(ColorAnnotator::WhiteBalanceGains(red), Eigen::Vector3f::Ones());
}

// WhiteBalanceGains picks the brightest 3% of every 7th pixel from a histogram of r + g + b; the
// gains are bit for bit those of selecting the (r + g + b, index) pairs with nth_element, ties
// going to later pixels, on images full of equal brightnesses of different tints.
TEST(ColorAnnotator, WhiteBalanceGainsEqualAnExactSelectionOfTheBrightest) {
  auto reference = [](const RgbImage& rgb) {
    std::vector<std::pair<int, int>> luminance;
    for (size_t i = 0; i < rgb.size(); i += 7) {
      luminance.emplace_back(rgb[i].r + rgb[i].g + rgb[i].b, static_cast<int>(i));
    }
    const size_t top = std::max<size_t>(1, luminance.size() * 3 / 100);
    std::nth_element(luminance.begin(), luminance.begin() + top, luminance.end(), std::greater<>());
    Eigen::Vector3f mean = Eigen::Vector3f::Zero();
    for (size_t k = 0; k < top; ++k) {
      const Rgb8& p = rgb[luminance[k].second];
      mean += Eigen::Vector3f(p.r, p.g, p.b);
    }
    mean /= static_cast<float>(top);
    const float mx = mean.maxCoeff(), mn = mean.minCoeff();
    if (mx <= 0.f || (mx - mn) / mx > 0.3f) return Eigen::Vector3f::Ones().eval();
    return Eigen::Vector3f(mx / std::max(1.f, mean.x()), mx / std::max(1.f, mean.y()),
                           mx / std::max(1.f, mean.z()));
  };
  std::mt19937 rng(11);
  int tinted = 0;
  for (int trial = 0; trial < 30; ++trial) {
    RgbImage image(97 + trial, 61, Rgb8{0, 0, 0});
    std::uniform_int_distribution<int> level(150 + 3 * trial, 160 + 3 * trial), tint(-25, 25);
    for (size_t i = 0; i < image.size(); ++i) {
      // Few brightness levels, so the 3% cut falls inside a run of equal r + g + b.
      const int v = level(rng), t = tint(rng);
      image[i] = Rgb8{static_cast<uint8_t>(v + t), static_cast<uint8_t>(v),
                      static_cast<uint8_t>(std::clamp(v - t + trial, 0, 255))};
    }
    const Eigen::Vector3f gains = ColorAnnotator::WhiteBalanceGains(image);
    EXPECT_EQ(gains, reference(image)) << "trial " << trial;
    tinted += gains != Eigen::Vector3f::Ones();
  }
  EXPECT_GT(tinted, 10);  // the gains were computed, not given up on
  RgbImage tiny(3, 1, Rgb8{200, 190, 180});
  EXPECT_EQ(ColorAnnotator::WhiteBalanceGains(tiny), reference(tiny));
}

TEST(ShapeAnnotator, CircleExplainsAnArcAndLinesExplainAnL) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.001f);
  std::vector<Eigen::Vector2f> arc, corner;
  for (int i = 0; i < 200; ++i) {
    const float a = static_cast<float>(M_PI) * (0.2f + 0.6f * i / 200.f);  // the visible half
    arc.emplace_back(0.04f * std::cos(a) + noise(rng), 0.04f * std::sin(a) + noise(rng));
    const float t = 0.1f * i / 200.f;
    corner.emplace_back(i % 2 ? Eigen::Vector2f(t + noise(rng), noise(rng))
                              : Eigen::Vector2f(noise(rng), t + noise(rng)));
  }
  const auto round = ShapeAnnotator::FitPrimitives(arc, {}, 0.004, 100, 1);
  EXPECT_GT(round.circle, 0.9);
  EXPECT_NEAR(round.circle_radius_m, 0.04, 0.005);
  EXPECT_GT(round.circle, round.lines + 0.05);
  const auto box = ShapeAnnotator::FitPrimitives(corner, {}, 0.004, 100, 1);
  EXPECT_GT(box.lines, 0.9);
  EXPECT_GT(box.lines, box.circle);
}

// A can on a shelf seen from the front shows a quarter of its side: two lines at a shallow angle
// follow that arc within the inlier distance, but no box shows two faces at such an angle.
TEST(ShapeAnnotator, TheShortArcOfACanSeenFromTheFrontIsRound) {
  std::mt19937 rng(11);
  std::normal_distribution<float> noise(0.f, 0.0015f);
  std::vector<Eigen::Vector2f> arc;
  for (int i = 0; i < 200; ++i) {
    const float a = static_cast<float>(M_PI) * (0.25f + 0.5f * i / 200.f);  // 90 degrees
    arc.emplace_back(0.033f * std::cos(a) + noise(rng), 0.033f * std::sin(a) + noise(rng));
  }
  const auto fits = ShapeAnnotator::FitPrimitives(arc, {}, 0.004, 100, 1);
  EXPECT_NEAR(fits.circle_radius_m, 0.033, 0.005);
  EXPECT_GT(fits.circle, 0.95);
  // Two lines at any angle explain 0.945 of this arc; an L (a box's corner) explains far less.
  EXPECT_LT(fits.lines, 0.85);
}

// With the points' normals, a fit counts only the points whose normal agrees with it: the
// normals of a can's arc turn with the arc, so no chord of it counts them, and the faces of a
// box's corner keep theirs, so no circle follows both faces. The shelf's can#4 showed its front
// arc as circle 0.73 against lines 0.72 without normals (box, by the round margin).
TEST(ShapeAnnotator, NormalsKeepChordsOffAnArcAndCirclesOffACorner) {
  std::mt19937 rng(13);
  std::normal_distribution<float> noise(0.f, 0.0015f), turn(0.f, 0.1f);  // radians
  std::vector<Eigen::Vector2f> arc, arc_normals, corner, corner_normals;
  auto rotated = [&](Eigen::Vector2f n) {
    const float a = turn(rng);
    return Eigen::Vector2f(std::cos(a) * n.x() - std::sin(a) * n.y(),
                           std::sin(a) * n.x() + std::cos(a) * n.y());
  };
  for (int i = 0; i < 200; ++i) {
    const float a = static_cast<float>(M_PI) * (0.2f + 0.6f * i / 200.f);
    const Eigen::Vector2f radial(std::cos(a), std::sin(a));
    arc.push_back(0.033f * radial + Eigen::Vector2f(noise(rng), noise(rng)));
    arc_normals.push_back(rotated(radial));
    const float t = 0.1f * i / 200.f;
    corner.push_back(i % 2 ? Eigen::Vector2f(t + noise(rng), noise(rng))
                           : Eigen::Vector2f(noise(rng), t + noise(rng)));
    corner_normals.push_back(
        rotated(i % 2 ? Eigen::Vector2f(0.f, -1.f) : Eigen::Vector2f(-1.f, 0.f)));
  }
  const auto without = ShapeAnnotator::FitPrimitives(arc, {}, 0.004, 100, 1);
  const auto with = ShapeAnnotator::FitPrimitives(arc, arc_normals, 0.004, 100, 1);
  // Each line keeps only the 40 degrees of the arc's 108 whose normals face it: 0.705 of the
  // points against 0.855 without normals; the circle keeps them all.
  EXPECT_GT(with.circle, 0.9);
  EXPECT_LT(with.lines, without.lines - 0.1) << without.lines;
  EXPECT_GT(with.circle, with.lines + 0.15);
  // A large circle still follows one face (its radius there is nearly the face's normal), never
  // both.
  const auto box = ShapeAnnotator::FitPrimitives(corner, corner_normals, 0.004, 100, 1);
  EXPECT_GT(box.lines, 0.9);
  EXPECT_LT(box.circle, 0.6);
}

TEST(GeometryAnnotator, SizeWordsFollowTheDocumentedThresholds) {
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.10), "small");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.12), "medium");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.25), "medium");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.26), "big");
}

// A shelf floor is seen as a strip under its products, and the plane fitted to it came out 2.3
// degrees off level (the shelf scene's third floor: normal (0.001, -0.040, 0.999) in the world).
// Measured from that plane, a can standing 30 cm behind the strip's centroid lost 12 mm of its
// height (0.12 m cans measured 0.112, "small"). With the pose's up and the support's level
// around the can, the height is the can's.
TEST(GeometryAnnotator, HeightIsFromTheSupportUnderTheObjectWhenItsPlaneIsFittedOffLevel) {
  constexpr int kWidth = 120, kHeight = 100;
  constexpr float kCanHeight_m = 0.13f, kRadius_m = 0.033f, kCanZ_m = 1.3f;
  const Eigen::Vector3f up_C(0.f, -1.f, 0.f);  // camera y points down
  auto frame = std::make_shared<Frame>();
  Cas cas(frame);
  auto cloud = std::make_shared<OrganizedCloud>();
  auto normals = std::make_shared<NormalMap>();
  cloud->width = normals->width = kWidth;
  cloud->height = normals->height = kHeight;
  cloud->points_C.resize(kWidth * kHeight);
  normals->normals_C.resize(kWidth * kHeight);
  // The can's front half (columns 54..65, rows 30..69) on a level floor (y = 0) that runs from
  // 1.0 m (the bottom row) to 1.4 m (the top row) away.
  std::vector<int32_t> can, floor;
  Eigen::Vector3f centroid_C = Eigen::Vector3f::Zero();
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int32_t i = y * kWidth + x;
      if (x >= 54 && x <= 65 && y >= 30 && y <= 69) {
        const float t = (static_cast<float>(x - 54) / 11.f - 0.5f) * 2.f * 1.05f;  // +-60 deg
        cloud->points_C[i] = {kRadius_m * std::sin(t), -kCanHeight_m * (69 - y) / 39.f,
                              kCanZ_m - kRadius_m * std::cos(t)};
        normals->normals_C[i] = {std::sin(t), 0.f, -std::cos(t)};
        centroid_C += cloud->points_C[i];
        can.push_back(i);
      } else {
        cloud->points_C[i] = {0.005f * (x - 60), 0.f, 1.0f + 0.004f * (kHeight - 1 - y)};
        normals->normals_C[i] = up_C;
        floor.push_back(i);
      }
    }
  }
  auto planes = std::make_shared<SupportPlanes>();
  planes->up_C = up_C;
  planes->up_from_pose = true;
  SupportPlane plane;
  const float tilt = 0.04f;  // radians; the fitted plane rises towards the back
  plane.normal_C = Eigen::Vector3f(0.f, -std::cos(tilt), -std::sin(tilt));
  plane.centroid_C = Eigen::Vector3f(0.f, 0.f, 1.0f);  // where most of the strip is seen
  plane.offset_m = -plane.normal_C.dot(plane.centroid_C);
  plane.axis_u_C = Eigen::Vector3f::UnitX();
  plane.axis_v_C = plane.normal_C.cross(plane.axis_u_C);
  plane.inlier_pixels = floor;
  planes->planes.push_back(plane);
  cas.SetView<OrganizedCloud>(kCloudView, cloud);
  cas.SetView<NormalMap>(kNormalsView, normals);
  cas.SetView<SupportPlanes>(kPlanesView, planes);
  Hypothesis& hyp = cas.AddHypothesis(can);
  Cluster cluster;
  cluster.centroid_C = (centroid_C / static_cast<float>(can.size())).cast<double>();
  cluster.support_index = 0;
  hyp.Add(std::move(cluster));

  GeometryAnnotator geometry{ParameterMap()};
  ASSERT_TRUE(geometry.Process(cas, RunContext{}).ok());
  const Geometry* box = cas.hypotheses().front().Get<Geometry>();
  ASSERT_NE(box, nullptr);
  EXPECT_NEAR(box->extent_m.z(), kCanHeight_m, 0.001);  // 0.119 from the tilted plane
  EXPECT_EQ(cas.hypotheses().front().Get<SemanticSize>()->size, "medium");  // "small" from it
  // The box stands on the floor: its centre is half the can's height above it.
  EXPECT_NEAR(up_C.cast<double>().dot(box->center_C), kCanHeight_m / 2, 0.001);
}

// The same on the shelf scene, with the continuous pipeline (tuning seeds): the cans (12 cm) and
// tea boxes (8 cm) of the third floor, whose tops are in view, measured 0.112-0.118 m and
// 0.071-0.073 m from the floor's fitted plane; from the floor around them, within 3 mm.
TEST(GeometryAnnotator, ShelfProductsAreAsTallAsTheyAreOnTheirFittedOffLevelFloor) {
  auto scene = LoadBuiltinScene("supermarket-shelf");
  ASSERT_TRUE(scene.ok()) << scene.status();
  std::map<uint16_t, const SceneObject*> by_label;
  for (const SceneObject& o : scene->objects) by_label[o.label] = &o;
  int measured = 0;
  auto inspect = [&](const std::string&, uint64_t seed, const Cas& cas) {
    const LabelImage& labels = cas.frame().ground_truth->labels;
    for (const Hypothesis& hyp : cas.hypotheses()) {
      std::map<uint16_t, int> count;
      for (int32_t i : hyp.pixels()) ++count[labels.data()[i]];
      const auto most = std::max_element(count.begin(), count.end(),
                                         [](auto& a, auto& b) { return a.second < b.second; });
      const auto object = by_label.find(most->first);
      if (object == by_label.end() || 2 * most->second < static_cast<int>(hyp.pixels().size())) {
        continue;
      }
      const std::string& id = object->second->id;
      if (id.rfind("can#", 0) != 0 && id.rfind("tea#", 0) != 0) continue;
      const Geometry* box = hyp.Get<Geometry>();
      ASSERT_NE(box, nullptr) << id << " seed " << seed;
      EXPECT_NEAR(box->extent_m.z(), object->second->extent_m.z(), 0.003) << id << " seed " << seed;
      ++measured;
    }
  };
  auto report = testing::OnTuningSeeds({"supermarket-shelf"}, inspect);
  ASSERT_TRUE(report.ok()) << report.status();
  EXPECT_GE(measured, 24);  // 8 cans and 3 tea boxes in view on each seed, most found
}

// TopOccluded on a made-up frame: an object's front (depth 1.0 m, rows 40..79 of a 60 x 100 image,
// camera y down, so up is -y) and what the image shows above it.
class TopOccludedTest : public ::testing::Test {
 protected:
  static constexpr int kWidth = 60, kHeight = 100;
  TopOccludedTest() {
    intrinsics_.fx = intrinsics_.fy = 500.0;
    intrinsics_.cx = 29.5;
    intrinsics_.cy = 49.5;
    intrinsics_.width = kWidth;
    intrinsics_.height = kHeight;
    cloud_.width = kWidth;
    cloud_.height = kHeight;
    cloud_.points_C.assign(kWidth * kHeight, Eigen::Vector3f::Constant(NAN));  // no depth
    Fill(0, kHeight, 2.0f);                                                    // a wall far behind
    Fill(40, 80, 1.0f);
    for (int y = 40; y < 80; ++y) {
      for (int x = 20; x < 40; ++x) object_.push_back(y * kWidth + x);
    }
  }
  // Rows [y0, y1) of the image show a surface facing the camera at `depth` (columns 10..49).
  void Fill(int y0, int y1, float depth) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 10; x < 50; ++x) {
        cloud_.points_C[y * kWidth + x] = intrinsics_.Unproject(x, y, depth);
      }
    }
  }
  bool Occluded() const {
    const float top = up_C_.dot(cloud_.at(30, 40));  // the object's top row
    return GeometryAnnotator::TopOccluded(object_, cloud_, intrinsics_, up_C_, top);
  }
  Intrinsics intrinsics_;
  OrganizedCloud cloud_;
  std::vector<int32_t> object_;
  const Eigen::Vector3f up_C_{0.f, -1.f, 0.f};
};

TEST_F(TopOccludedTest, OpenWhenWhatIsAboveTheTopIsFartherAway) { EXPECT_FALSE(Occluded()); }

TEST_F(TopOccludedTest, HiddenUnderANearerSurface) {
  Fill(0, 40, 0.6f);  // the front of a shelf floor above, 40 cm nearer
  EXPECT_TRUE(Occluded());
}

TEST_F(TopOccludedTest, HiddenPastTheRestOfItsOwnSurfaceAndADepthShadow) {
  Fill(36, 40, 1.0f);  // a neck the segmenter left out of the object, 4 px (0.8 cm) tall
  for (int y = 34; y < 36; ++y) {
    for (int x = 10; x < 50; ++x) cloud_.points_C[y * kWidth + x] = Eigen::Vector3f::Constant(NAN);
  }
  Fill(0, 34, 0.7f);  // then the floor above
  EXPECT_TRUE(Occluded());
}

TEST_F(TopOccludedTest, HiddenWhenTheFrameEndsAboveIt) {
  // The object reaches the image's top row: 6 cm higher is outside the frame.
  for (int y = 0; y < 40; ++y) {
    for (int x = 20; x < 40; ++x) object_.push_back(y * kWidth + x);
  }
  Fill(0, 80, 1.0f);
  const float top = up_C_.dot(cloud_.at(30, 0));
  EXPECT_TRUE(GeometryAnnotator::TopOccluded(object_, cloud_, intrinsics_, up_C_, top));
}

TEST_F(TopOccludedTest, UndecidedWhenAboveContinuesFurtherThanTheWalk) {
  Fill(0, 40, 1.0f);  // flush with a wall behind it: no jump within 6 cm, so not hidden
  EXPECT_FALSE(Occluded());
}

TEST(SemanticMap, ParsesRegionsAndNamesWhatIsWrong) {
  auto map = ParseSemanticMap(
      "regions:\n  - {name: counter_top, category: CounterTop, min: [0, 0, 0.8], max: [1, 1, 1]}\n"
      "  - {name: drawer, category: Drawer, relation: in, min: [0, 0, 0], max: [1, 1, 0.5]}\n",
      "kitchen.yaml");
  ASSERT_TRUE(map.ok()) << map.status();
  ASSERT_EQ(map->regions.size(), 2u);
  EXPECT_EQ(map->regions[0].relation, "on");
  EXPECT_EQ(map->regions[1].relation, "in");
  EXPECT_TRUE(map->regions[0].Contains({0.5, 0.5, 0.9}));
  EXPECT_FALSE(map->regions[0].Contains({0.5, 0.5, 0.7}));
  auto bad = ParseSemanticMap(
      "regions:\n  - {name: shelf, category: Shelf, min: [0, 0], max: [1, 1, 1]}\n", "shop.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(),
            "shop.yaml: region 'shelf': 'min': expected a list of three numbers (metres)");
  auto missing = LoadSemanticMap("/nonexistent/map.yaml");
  EXPECT_EQ(missing.status().message(), "semantic map '/nonexistent/map.yaml' not found");
  auto repo = LoadSemanticMap("maps/robosherlock-kitchen.yaml");
  ASSERT_TRUE(repo.ok()) << repo.status();
  EXPECT_NE(repo->Find("counter_top"), nullptr);
}

}  // namespace
}  // namespace sherlock
