#pragma once
// sortShort: std::sort for ranges that are usually a handful of items (a vertex's edge sides, a
// column's keys), where an insertion sort beats std::sort's setup; long ranges still get std::sort.

#include <algorithm>
#include <cstddef>

namespace geometrycentral {

template <typename T>
void sortShort(T* first, T* last) {
  constexpr ptrdiff_t kInsertionSortMax = 16;
  if (last - first > kInsertionSortMax) {
    std::sort(first, last);
    return;
  }
  for (T* it = first + 1; it < last; ++it) {
    const T item = *it;
    T* hole = it;
    for (; hole != first && item < *(hole - 1); --hole) *hole = *(hole - 1);
    *hole = item;
  }
}

} // namespace geometrycentral
