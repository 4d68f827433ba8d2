#pragma once
// Counting-sort grouping of items by an integer key (CSR layout), used by mesh construction in
// place of hash maps: items of key k are items[offsets[k] .. offsets[k+1]), in increasing item order.

#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace detail {

struct IndexGroups {
  std::vector<size_t> offsets; // nKeys + 1
  std::vector<size_t> items;

  size_t begin(size_t key) const { return offsets[key]; }
  size_t end(size_t key) const { return offsets[key + 1]; }
};

// Groups item i (0 <= i < keyOf.size()) under key keyOf[i] < nKeys.
template <typename KeyFn>
IndexGroups groupByKey(size_t nItems, size_t nKeys, KeyFn keyOf) {
  IndexGroups g;
  g.offsets.assign(nKeys + 1, 0);
  for (size_t i = 0; i < nItems; i++) g.offsets[keyOf(i) + 1]++;
  for (size_t k = 0; k < nKeys; k++) g.offsets[k + 1] += g.offsets[k];
  g.items.resize(nItems);
  std::vector<size_t> fill(g.offsets.begin(), g.offsets.end() - 1);
  for (size_t i = 0; i < nItems; i++) g.items[fill[keyOf(i)]++] = i;
  return g;
}

} // namespace detail
} // namespace surface
} // namespace geometrycentral
