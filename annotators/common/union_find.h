#pragma once

#include <numeric>
#include <vector>

namespace sherlock {

/// Disjoint sets over 0..n-1 with path halving and union by index (the smaller root wins, so a
/// component's root is its first element in scan order, whatever the order of the joins).
/// Thread-safety: Root() may run concurrently with itself; everything else needs one owner. Joins
/// of disjoint sets of elements, never joined to each other meanwhile, touch disjoint entries.
class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<size_t>(n)) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  int Find(int i) {
    while (parent_[i] != i) {
      parent_[i] = parent_[parent_[i]];
      i = parent_[i];
    }
    return i;
  }
  /// The root of i without shortening the path: only reads, so several threads may call it at
  /// once while nobody joins.
  int Root(int i) const {
    while (parent_[i] != i) i = parent_[i];
    return i;
  }
  void Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a < b) {
      parent_[b] = a;
    } else if (b < a) {
      parent_[a] = b;
    }
  }

 private:
  std::vector<int> parent_;
};

}  // namespace sherlock
