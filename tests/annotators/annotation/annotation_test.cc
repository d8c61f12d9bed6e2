// Unit tests of the per-hypothesis annotators' pure parts: colour words, shape fits, size words,
// semantic-map parsing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "annotators/annotation/color_annotator.h"
#include "annotators/annotation/geometry_annotator.h"
#include "annotators/annotation/shape_annotator.h"
#include "engine/map/semantic_map.h"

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
  const auto round = ShapeAnnotator::FitPrimitives(arc, 0.004, 100, 1);
  EXPECT_GT(round.circle, 0.9);
  EXPECT_NEAR(round.circle_radius_m, 0.04, 0.005);
  EXPECT_GT(round.circle, round.lines + 0.05);
  const auto box = ShapeAnnotator::FitPrimitives(corner, 0.004, 100, 1);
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
  const auto fits = ShapeAnnotator::FitPrimitives(arc, 0.004, 100, 1);
  EXPECT_NEAR(fits.circle_radius_m, 0.033, 0.005);
  EXPECT_GT(fits.circle, 0.95);
  // Two lines at any angle explain 0.945 of this arc; an L (a box's corner) explains far less.
  EXPECT_LT(fits.lines, 0.85);
}

TEST(GeometryAnnotator, SizeWordsFollowTheDocumentedThresholds) {
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.10), "small");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.12), "medium");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.25), "medium");
  EXPECT_EQ(GeometryAnnotator::SizeOf(0.26), "big");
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
