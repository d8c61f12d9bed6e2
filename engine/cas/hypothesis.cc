#include "engine/cas/hypothesis.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace sherlock {

Roi RoiOfPixels(const std::vector<int32_t>& pixels, int width) {
  if (pixels.empty() || width <= 0) return {};
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = -1, y1 = -1;
  // A list in scan order (support inliers, cluster pixels) has each row's extremes at the ends of
  // its run of that row: one binary search per row instead of a look at every pixel.
  if (pixels.front() >= 0 && std::is_sorted(pixels.begin(), pixels.end())) {
    y0 = pixels.front() / width;
    y1 = pixels.back() / width;
    for (auto it = pixels.begin(); it != pixels.end();) {
      const int64_t row_start = static_cast<int64_t>(*it / width) * width;
      const auto row_end = std::lower_bound(it, pixels.end(), row_start + width);
      x0 = std::min(x0, static_cast<int>(*it - row_start));
      x1 = std::max(x1, static_cast<int>(*(row_end - 1) - row_start));
      it = row_end;
    }
    return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  }
  // Other lists are mostly in scan order: the row is divided out only when a pixel leaves the
  // previous pixel's row (a division per pixel cost more than the rest of the loop).
  int y = 0;
  int64_t row_start = 1, row_end = 0;  // empty: the first pixel divides
  for (int32_t i : pixels) {
    if (i < row_start || i >= row_end) {
      y = i / width;
      row_start = static_cast<int64_t>(y) * width;
      row_end = row_start + width;
      if (i < row_start) row_end = row_start;  // a negative index: never reused
    }
    const int x = static_cast<int>(i - row_start);
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  }
  return {x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

}  // namespace sherlock
