#pragma once

/// The latest frame sherlockd analysed, with its hypotheses and their labels drawn, as
/// Client::TakeSnapshot() returns it. Standard C++ only.

#include <cstdint>
#include <vector>

namespace sherlock::client {

struct Snapshot {
  std::vector<std::uint8_t> png;  // a PNG file's bytes
  std::uint32_t width = 0, height = 0;
  std::uint64_t stamp_ns = 0;    // acquisition time of the frame
  std::uint32_t hypotheses = 0;  // how many were drawn
};

}  // namespace sherlock::client
