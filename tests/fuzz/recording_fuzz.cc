// Fuzzes the recording reader: no file may crash it; it yields whole frames and then ends with
// OutOfRange (clean end) or DataLoss (damage) within a bounded number of reads, never loops.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "engine/recording/recording_reader.h"
#include "fuzz_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = sherlock::fuzz::FuzzPath("input.rec");
  sherlock::fuzz::WriteFile(path, data, size);
  auto reader = sherlock::RecordingReader::Open(path);
  if (!reader.ok()) return 0;
  for (std::size_t i = 0; i <= size; ++i) {  // every frame takes at least one byte
    auto frame = (*reader)->Next();
    if (frame.ok()) continue;
    const auto code = frame.status().code();
    if (code != sherlock::StatusCode::kOutOfRange && code != sherlock::StatusCode::kDataLoss) {
      std::fprintf(stderr, "recording_fuzz: unexpected error %s\n",
                   frame.status().ToString().c_str());
      std::abort();
    }
    return 0;
  }
  std::fprintf(stderr, "recording_fuzz: more frames than bytes\n");
  std::abort();
}
