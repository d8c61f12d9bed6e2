// Fuzzes the PCD reader (LoadPcdFrame, through PCL's reader): no file may crash it; what it
// accepts is a consistent frame (depth, colour and intrinsics of one size).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/sources/pcd_file.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = sherlock::fuzz::FuzzPath("input.pcd");
  sherlock::fuzz::WriteFile(path, data, size);
  const auto frame = sherlock::LoadPcdFrame(path);
  if (frame.ok()) {
    const auto& f = *frame;
    if (f.depth_m.width() != f.intrinsics.width || f.depth_m.height() != f.intrinsics.height ||
        f.rgb.width() != f.depth_m.width() || f.rgb.height() != f.depth_m.height()) {
      std::fprintf(stderr, "pcd_fuzz: accepted a frame whose images and intrinsics disagree\n");
      std::abort();
    }
  } else if (frame.status().message().find(path) == std::string::npos) {
    std::fprintf(stderr, "pcd_fuzz: an error without the file name: %s\n",
                 frame.status().ToString().c_str());
    std::abort();
  }
  return 0;
}
