#pragma once

// Reading a fuzzer's bytes as the fields of a wire sample, for the sample-handler targets.

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace sherlock::fuzz {

/// The next sizeof(T) bytes as a T (zero-filled past the end of the input), consumed.
template <typename T>
T Take(const std::uint8_t*& data, std::size_t& size) {
  T v{};
  const std::size_t n = size < sizeof(T) ? size : sizeof(T);
  std::memcpy(&v, data, n);
  data += n;
  size -= n;
  return v;
}

}  // namespace sherlock::fuzz
