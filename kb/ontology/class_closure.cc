#include "kb/ontology/class_closure.h"

#include <algorithm>
#include <bit>
#include <limits>

namespace sherlock::kb {
namespace {

constexpr uint32_t kUnvisited = std::numeric_limits<uint32_t>::max();

// Tarjan's strongly connected components, iterative so that deep hierarchies cannot overflow
// the stack. Components come out in reverse topological order: every component reachable from
// one is emitted before it.
std::vector<std::vector<uint32_t>> StronglyConnected(
    const std::vector<std::vector<uint32_t>>& edges) {
  const uint32_t n = static_cast<uint32_t>(edges.size());
  std::vector<uint32_t> index(n, kUnvisited), low(n, 0);
  std::vector<char> on_stack(n, 0);
  std::vector<uint32_t> stack;
  std::vector<std::pair<uint32_t, size_t>> call;  // node, next edge to follow
  std::vector<std::vector<uint32_t>> components;
  uint32_t next_index = 0;
  for (uint32_t root = 0; root < n; ++root) {
    if (index[root] != kUnvisited) continue;
    call.push_back({root, 0});
    index[root] = low[root] = next_index++;
    stack.push_back(root);
    on_stack[root] = 1;
    while (!call.empty()) {
      auto& [v, e] = call.back();
      if (e < edges[v].size()) {
        const uint32_t w = edges[v][e++];
        if (index[w] == kUnvisited) {
          index[w] = low[w] = next_index++;
          stack.push_back(w);
          on_stack[w] = 1;
          call.push_back({w, 0});
        } else if (on_stack[w]) {
          low[v] = std::min(low[v], index[w]);
        }
        continue;
      }
      const uint32_t done = v;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] == index[done]) {
        std::vector<uint32_t> component;
        uint32_t w;
        do {
          w = stack.back();
          stack.pop_back();
          on_stack[w] = 0;
          component.push_back(w);
        } while (w != done);
        components.push_back(std::move(component));
      }
    }
  }
  return components;
}

}  // namespace

void ClassClosure::Compute(const std::vector<std::vector<uint32_t>>& edges) {
  n_ = static_cast<uint32_t>(edges.size());
  words_ = (static_cast<size_t>(n_) + 63) / 64;
  bits_.assign(static_cast<size_t>(n_) * words_, 0);
  for (const auto& component : StronglyConnected(edges)) {
    // Every member reaches the same set: the members plus what their successors reach, all of
    // which are finished already.
    std::vector<uint64_t> row(words_, 0);
    for (uint32_t v : component) {
      row[v >> 6] |= uint64_t{1} << (v & 63);
      for (uint32_t w : edges[v]) {
        const uint64_t* other = &bits_[static_cast<size_t>(w) * words_];
        for (size_t i = 0; i < words_; ++i) row[i] |= other[i];
      }
    }
    for (uint32_t v : component) {
      std::copy(row.begin(), row.end(), bits_.begin() + static_cast<std::ptrdiff_t>(v * words_));
    }
  }
}

size_t ClassClosure::CountReachable(uint32_t a) const {
  size_t count = 0;
  for (size_t i = 0; i < words_; ++i) count += std::popcount(bits_[a * words_ + i]);
  return count;
}

}  // namespace sherlock::kb
