#include "engine/cas/hypothesis.h"

#include <algorithm>
#include <limits>

namespace sherlock {

Roi RoiOfPixels(const std::vector<int32_t>& pixels, int width) {
  if (pixels.empty() || width <= 0) return {};
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  for (int32_t i : pixels) {
    const int x = i % width, y = i / width;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace sherlock
