#include "annotators/segmentation/support_inliers.h"

#include <cstddef>

namespace sherlock {

bool MostlyOnAnotherSupport(const std::vector<int32_t>& pixels, int support,
                            const std::vector<int8_t>& inlier_of) {
  std::size_t on_another = 0;
  for (int32_t i : pixels) {
    const int8_t s = inlier_of[static_cast<size_t>(i)];
    if (s >= 0 && s != support) ++on_another;
  }
  return 2 * on_another > pixels.size();
}

}  // namespace sherlock
