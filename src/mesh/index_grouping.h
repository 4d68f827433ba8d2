#pragma once
// Counting-sort grouping of items by an integer key (CSR layout), used by mesh construction in
// place of hash maps: items of key k are items[offsets[k] .. offsets[k+1]), in increasing item order.
//
// The counting sort runs in parallel on slices of consecutive items: each slice counts its items
// per key, and then writes its items of key k after those of all earlier slices, so the groups are
// in increasing item order whatever the number of slices.

#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <cstddef>
#include <numeric>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace geometrycentral {
namespace surface {
namespace detail {

// Items of type Item (an index, or a record describing it) grouped by key.
template <typename Item>
struct Groups {
  FreshBuffer<size_t> offsets; // nKeys + 1
  FreshBuffer<Item> items;

  size_t begin(size_t key) const { return offsets[key]; }
  size_t end(size_t key) const { return offsets[key + 1]; }
  Item* first(size_t key) const { return items.get() + begin(key); }
  Item* last(size_t key) const { return items.get() + end(key); }
};

using IndexGroups = Groups<size_t>;

// One slice per thread, but no more slices than items per key (the per-slice counts then take no
// more memory than the items) and none smaller than a parallel loop's minimum.
inline size_t groupingSliceCount(size_t nItems, size_t nKeys) {
  size_t threads = 1;
#ifdef _OPENMP
  threads = size_t(omp_get_max_threads());
#endif
  return std::max<size_t>(1, std::min({threads, nItems / std::max<size_t>(nKeys, 1), nItems / kMinParallelIterations}));
}

// Groups item i (0 <= i < nItems) under key keyOf(i) < nKeys, storing itemOf(i) for it.
template <typename KeyFn, typename ItemFn>
auto groupItemsByKey(size_t nItems, size_t nKeys, KeyFn keyOf, ItemFn itemOf) {
  using Item = decltype(itemOf(size_t(0)));
  const size_t nSlices = groupingSliceCount(nItems, nKeys);
  const size_t sliceSize = (nItems + nSlices - 1) / nSlices;
  auto sliceBegin = [&](size_t s) { return std::min(nItems, s * sliceSize); };
  // cursor[s * nKeys + k]: first the number of slice s's items of key k, then the position where
  // slice s writes its next item of key k.
  FreshBuffer<size_t> cursor = allocateFresh<size_t>(nSlices * nKeys);
#pragma omp parallel for schedule(dynamic, 1) if (nSlices > 1)
  for (size_t s = 0; s < nSlices; s++) {
    size_t* count = cursor.get() + s * nKeys;
    std::fill(count, count + nKeys, size_t(0));
    for (size_t i = sliceBegin(s); i < sliceBegin(s + 1); i++) count[keyOf(i)]++;
  }

  Groups<Item> g;
  g.offsets = allocateFresh<size_t>(nKeys + 1);
  g.offsets[0] = 0;
  MESHQ_PARALLEL_FOR(nKeys)
  for (size_t k = 0; k < nKeys; k++) {
    size_t sum = 0;
    for (size_t s = 0; s < nSlices; s++) {
      size_t& slot = cursor[s * nKeys + k];
      const size_t count = slot;
      slot = sum;
      sum += count;
    }
    g.offsets[k + 1] = sum;
  }
  std::partial_sum(g.offsets.get(), g.offsets.get() + nKeys + 1, g.offsets.get());

  g.items = allocateFresh<Item>(nItems);
#pragma omp parallel for schedule(dynamic, 1) if (nSlices > 1)
  for (size_t s = 0; s < nSlices; s++) {
    size_t* next = cursor.get() + s * nKeys;
    for (size_t i = sliceBegin(s); i < sliceBegin(s + 1); i++) {
      const size_t k = keyOf(i);
      g.items[g.offsets[k] + next[k]++] = itemOf(i);
    }
  }
  return g;
}

// Groups the indices i (0 <= i < nItems) themselves under key keyOf(i) < nKeys.
template <typename KeyFn>
IndexGroups groupByKey(size_t nItems, size_t nKeys, KeyFn keyOf) {
  return groupItemsByKey(nItems, nKeys, keyOf, [](size_t i) { return i; });
}

} // namespace detail
} // namespace surface
} // namespace geometrycentral
