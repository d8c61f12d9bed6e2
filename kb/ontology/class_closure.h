#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sherlock::kb {

/// The reflexive-transitive closure of a directed graph over dense ids 0..n-1 as one bit per
/// pair: Test(a, b) is true when b is reachable from a. Cycles are allowed (equivalent classes).
/// Memory: n * ceil(n / 64) * 8 bytes (12.5 MB for 10,000 classes).
/// Thread-safety: const methods are safe from any thread.
class ClassClosure {
 public:
  /// `edges[a]` lists the direct successors of a (its direct superclasses).
  void Compute(const std::vector<std::vector<uint32_t>>& edges);

  bool Test(uint32_t a, uint32_t b) const {
    return (bits_[static_cast<size_t>(a) * words_ + (b >> 6)] >> (b & 63)) & 1u;
  }
  uint32_t size() const { return n_; }
  /// How many ids `a` reaches, itself included.
  size_t CountReachable(uint32_t a) const;

 private:
  uint32_t n_ = 0;
  size_t words_ = 0;
  std::vector<uint64_t> bits_;
};

}  // namespace sherlock::kb
