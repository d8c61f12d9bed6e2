// Unit tests of the second colour and shape experts (the ones fused with Color and Shape).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "annotators/annotation/color_prototype_annotator.h"
#include "annotators/annotation/footprint_shape_annotator.h"
#include "engine/scene/color_words.h"

namespace sherlock {
namespace {

// L*a*b* of an sRGB colour (D65), the textbook formulas, to feed NearestWord independently of
// the OpenCV conversion the annotator uses.
Eigen::Vector3d Lab(const Rgb8& c) {
  auto linear = [](double v) {
    v /= 255.0;
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  const double r = linear(c.r), g = linear(c.g), b = linear(c.b);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
  return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

TEST(ColorPrototypeAnnotator, NamesEverySyntheticAlbedoEvenShaded) {
  for (const ColorWord& word : ColorWords()) {
    for (double shade : {1.0, 0.85}) {
      const Rgb8 c{static_cast<uint8_t>(word.rgb.r * shade),
                   static_cast<uint8_t>(word.rgb.g * shade),
                   static_cast<uint8_t>(word.rgb.b * shade)};
      const Eigen::Vector3d lab = Lab(c);
      EXPECT_EQ(ColorPrototypeAnnotator::NearestWord(lab.x(), lab.y(), lab.z(), 0.5), word.word)
          << "shade " << shade;
    }
  }
}

TEST(FootprintShapeAnnotator, DiscFillsAQuarterPiAndABoxAll) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::vector<Eigen::Vector2f> disc, box;
  for (int i = 0; i < 2000; ++i) {
    const float a = 2.f * static_cast<float>(M_PI) * unit(rng), r = 0.04f * std::sqrt(unit(rng));
    disc.emplace_back(0.3f + r * std::cos(a), 0.1f + r * std::sin(a));
    // A 8 x 5 cm box turned by 20 degrees.
    const Eigen::Vector2f p(0.08f * (unit(rng) - 0.5f), 0.05f * (unit(rng) - 0.5f));
    box.push_back(Eigen::Rotation2Df(0.35f) * p);
  }
  EXPECT_NEAR(FootprintShapeAnnotator::FootprintFill(disc), M_PI / 4, 0.03);
  EXPECT_GT(FootprintShapeAnnotator::FootprintFill(box), 0.95);
  EXPECT_EQ(FootprintShapeAnnotator::FootprintFill({{0, 0}, {1, 1}}), 0.0);
}

}  // namespace
}  // namespace sherlock
