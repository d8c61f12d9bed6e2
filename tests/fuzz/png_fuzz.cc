// Fuzzes the PNG pair reader (LoadPngPair, through OpenCV's decoder). The input is the RGB PNG
// and the depth PNG, split at the first 4 bytes' little-endian length of the RGB part. No input
// may crash it; what it accepts has depth and colour of the intrinsics' size.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/sources/png_pair.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string rgb_path = sherlock::fuzz::FuzzPath("rgb.png");
  static const std::string depth_path = sherlock::fuzz::FuzzPath("depth.png");
  if (size < 4) return 0;
  std::size_t rgb_size = data[0] | data[1] << 8 | data[2] << 16 | std::size_t{data[3]} << 24;
  if (rgb_size > size - 4) rgb_size = size - 4;
  sherlock::fuzz::WriteFile(rgb_path, data + 4, rgb_size);
  sherlock::fuzz::WriteFile(depth_path, data + 4 + rgb_size, size - 4 - rgb_size);
  sherlock::Intrinsics intrinsics{4, 4, 2, 2, 4, 4};  // the size of the seed images
  const auto frame = sherlock::LoadPngPair(rgb_path, depth_path, intrinsics);
  if (frame.ok()) {
    if (frame->depth_m.width() != 4 || frame->depth_m.height() != 4 || frame->rgb.width() != 4 ||
        frame->rgb.height() != 4) {
      std::fprintf(stderr, "png_fuzz: accepted images that do not match the intrinsics\n");
      std::abort();
    }
  } else if (frame.status().message().find(".png") == std::string::npos) {
    std::fprintf(stderr, "png_fuzz: an error without the file name: %s\n",
                 frame.status().ToString().c_str());
    std::abort();
  }
  return 0;
}
