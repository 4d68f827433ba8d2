#pragma once
// Union-find over 0..n-1 with path halving (no ranks: merge() hangs a onto b). Used for component
// counts and for grouping corners into vertex fans.

#include <cstddef>
#include <numeric>
#include <vector>

namespace geometrycentral {
namespace surface {

struct DisjointSets {
  std::vector<size_t> parent;
  explicit DisjointSets(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), size_t(0)); }
  size_t find(size_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void merge(size_t a, size_t b) { parent[find(a)] = find(b); }
};

} // namespace surface
} // namespace geometrycentral
