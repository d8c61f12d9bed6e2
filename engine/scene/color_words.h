#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/base/result.h"
#include "engine/frame/image.h"

namespace sherlock {

/// The semantic colour words of the synthetic scenes and the albedo each one is rendered with.
/// The renderer shades a surface by at most 15% (lambertian, light from above), so a rendered
/// pixel keeps the hue and roughly the value of its word. A colour annotator can be checked
/// against a frame's ground-truth colour word. The words and their sRGB albedo:
///
///   red     (200,  30,  30)   hue   0
///   orange  (235, 125,  20)   hue  30
///   yellow  (225, 205,  30)   hue  55
///   green   ( 35, 160,  50)   hue 128
///   cyan    ( 30, 185, 200)   hue 185
///   blue    ( 30,  60, 200)   hue 230
///   magenta (190,  40, 180)   hue 305
///   brown   (125,  80,  45)   hue  26, dark
///   white   (240, 240, 235)   low saturation, high value
///   grey    (128, 128, 128)   low saturation, mid value
///   black   ( 25,  25,  28)   low value (and, as on a Kinect, often no depth)
struct ColorWord {
  std::string_view word;
  Rgb8 rgb;
};

/// All words, in the order above.
const std::vector<ColorWord>& ColorWords();

/// The albedo of `word`; InvalidArgument naming the word and the known ones otherwise.
Result<Rgb8> ColorOfWord(std::string_view word);

}  // namespace sherlock
