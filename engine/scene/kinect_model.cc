#include "engine/scene/kinect_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sherlock {
namespace {

uint64_t SplitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// A standard normal sample from four 16-bit uniforms of `bits` (Irwin-Hall: their sum has the
// right mean and variance and is close enough to a Gaussian for sensor noise, and much cheaper).
float NormalFromBits(uint64_t bits) {
  float sum = 0;
  for (int k = 0; k < 4; ++k) sum += static_cast<float>((bits >> (16 * k)) & 0xffff);
  constexpr float kScale = 1.0f / 65536.0f;
  return (sum * kScale - 2.0f) * 1.7320508f;  // sqrt(12 / 4)
}

}  // namespace

void ApplyKinectModel(const KinectModel& model, uint64_t seed, const DepthImage& clean_depth,
                      const std::vector<uint8_t>& flags, DepthImage* depth_m, RgbImage* rgb) {
  const int w = clean_depth.width(), h = clean_depth.height();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float bf = static_cast<float>(model.baseline_focal_m_px);
  const float sigma_d = static_cast<float>(model.disparity_sigma_px);
  const float step = static_cast<float>(model.disparity_step_px);
  const float inv_step = step > 0 ? 1.0f / step : 0.0f;
  const uint32_t dark_threshold = static_cast<uint32_t>(model.dark_dropout * 65536.0);
  const uint32_t shiny_threshold = static_cast<uint32_t>(model.shiny_dropout * 65536.0);
  const uint64_t seed_mix = SplitMix64(seed);
  const int rgb_span = 2 * model.rgb_noise + 1;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const uint64_t bits = SplitMix64(seed_mix ^ (i * 0xd1b54a32d192ed03ULL));
      if (rgb != nullptr && rgb_span > 1) {
        Rgb8& c = (*rgb)[i];
        const uint64_t cb = SplitMix64(bits);
        const auto jitter = [&](uint8_t v, int k) {
          // A uniform integer in [0, span) by multiply and shift (no division per pixel).
          const auto u16 = static_cast<uint32_t>((cb >> (16 * k)) & 0xffff);
          const int n =
              static_cast<int>((u16 * static_cast<uint32_t>(rgb_span)) >> 16) - model.rgb_noise;
          return static_cast<uint8_t>(std::clamp(v + n, 0, 255));
        };
        c = {jitter(c.r, 0), jitter(c.g, 1), jitter(c.b, 2)};
      }
      const float z = clean_depth[i];
      float& out = (*depth_m)[i];
      if (!(z == z) || z < model.min_range_m || z > model.max_range_m ||
          (flags[i] & (kPixelSpecular | kPixelTransparent | kPixelMixed)) != 0) {
        out = nan;
        continue;
      }
      if ((flags[i] & kPixelDark) != 0 && (SplitMix64(bits + 1) >> 48) < dark_threshold) {
        out = nan;
        continue;
      }
      if ((flags[i] & kPixelShiny) != 0 && (SplitMix64(bits + 2) >> 48) < shiny_threshold) {
        out = nan;
        continue;
      }
      // In the shadow of a depth edge: a neighbour is much nearer.
      const float jump = std::max(static_cast<float>(model.edge_jump_m),
                                  static_cast<float>(model.edge_jump_rel) * z);
      const auto nearer = [&](int xn, int yn) {
        if (xn < 0 || yn < 0 || xn >= w || yn >= h) return false;
        const float zn = clean_depth.at(xn, yn);
        return zn == zn && zn < z - jump;
      };
      if (nearer(x - 1, y) || nearer(x + 1, y) || nearer(x, y - 1) || nearer(x, y + 1)) {
        out = nan;
        continue;
      }
      float d = bf / z + sigma_d * NormalFromBits(bits);
      if (inv_step > 0) d = std::round(d * inv_step) * step;
      out = d > 0 ? bf / d : nan;
    }
  }
}

}  // namespace sherlock
