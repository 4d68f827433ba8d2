#pragma once
// Connectivity arrays filled for the first time during construction.

#include "geometrycentral/utilities/memory_advice.h"

#include <cstddef>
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

} // namespace surface
} // namespace geometrycentral
