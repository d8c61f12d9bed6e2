// Unit tests of the per-hypothesis annotators' pure parts: colour words, shape fits, size words,
// semantic-map parsing.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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
