#include "engine/scene/color_words.h"

namespace sherlock {

const std::vector<ColorWord>& ColorWords() {
  static const std::vector<ColorWord> words{
      {"red", {200, 30, 30}},      {"orange", {235, 125, 20}}, {"yellow", {225, 205, 30}},
      {"green", {35, 160, 50}},    {"cyan", {30, 185, 200}},   {"blue", {30, 60, 200}},
      {"magenta", {190, 40, 180}}, {"brown", {125, 80, 45}},   {"white", {240, 240, 235}},
      {"grey", {128, 128, 128}},   {"black", {25, 25, 28}},
  };
  return words;
}

Result<Rgb8> ColorOfWord(std::string_view word) {
  std::string known;
  for (const ColorWord& c : ColorWords()) {
    if (c.word == word) return c.rgb;
    known += known.empty() ? "" : ", ";
    known += c.word;
  }
  return InvalidArgument("unknown colour word '" + std::string(word) + "' (known: " + known + ")");
}

}  // namespace sherlock
