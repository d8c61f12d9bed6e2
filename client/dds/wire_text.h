#pragma once

#include <cstddef>
#include <cstring>
#include <string_view>

namespace sherlock::dds {

/// Copies `text` into a bounded IDL string (a char array of N = bound + 1), cutting it at the
/// bound on a UTF-8 boundary so that the receiver gets valid text.
template <size_t N>
void CopyText(char (&dst)[N], std::string_view text) {
  size_t n = text.size() < N - 1 ? text.size() : N - 1;
  if (n < text.size()) {
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
  }
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
}

}  // namespace sherlock::dds
