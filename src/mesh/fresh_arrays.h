#pragma once
// Connectivity arrays filled for the first time during construction.

#include "geometrycentral/utilities/memory_advice.h"

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <vector>

namespace geometrycentral {
namespace surface {

// array = n copies of value, in a fresh allocation advised for huge pages before its first write
// (see memory_advice.h: on a 1.5M-face mesh each halfedge array is 36 MB of page faults otherwise).
template <typename T>
void fillFresh(std::vector<T>& array, size_t n, const T& value = T()) {
  std::vector<T>().swap(array);
  array.reserve(n);
  adviseHugePages(array.data(), n * sizeof(T));
  array.assign(n, value);
}

// Runs the fills (fillFresh calls on different arrays), concurrently when `large`, one per thread
// at a time: filling a fresh array is a serial pass of page faults and zeroing over its memory, so
// the threads fill different arrays. Listing the largest first balances the threads.
inline void fillConcurrently(bool large, std::initializer_list<std::function<void()>> fills) {
  const std::vector<std::function<void()>> jobs(fills);
#pragma omp parallel for schedule(dynamic, 1) if (large)
  for (size_t i = 0; i < jobs.size(); i++) jobs[i]();
}

} // namespace surface
} // namespace geometrycentral
