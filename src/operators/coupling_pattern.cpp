// The column structure of a coupled matrix (see coupling_pattern.h).

#include "operators/coupling_pattern.h"
#include "utilities/parallel_for.h"
#include "utilities/short_sort.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace geometrycentral {
namespace surface {

size_t coupledColumnSize(size_t c, const uint64_t* first, const uint64_t* last) {
  size_t distinct = 1; // the diagonal
  uint64_t previousRow = UINT64_MAX;
  for (const uint64_t* it = first; it != last; ++it) {
    const uint64_t row = *it >> 32;
    if (row != c && row != previousRow) distinct++;
    previousRow = row;
  }
  return distinct;
}

void finishCouplingColumns(CouplingColumns& columns) {
  const size_t n = columns.start.size() - 1;
  columns.outer.resize(n + 1);
  // Sort each column by row (then coupling, which fixes the summation order) and size it.
  MESHQ_PARALLEL_FOR(n)
  for (size_t c = 0; c < n; c++) {
    uint64_t *first = columns.keys.get() + columns.start[c], *last = columns.keys.get() + columns.start[c + 1];
    sortShort(first, last);
    columns.outer[c + 1] = static_cast<Eigen::SparseMatrix<double>::StorageIndex>(coupledColumnSize(c, first, last)); // size for now
  }
  columns.outer[0] = 0;
  columnSizesToStarts(columns.outer.data(), n);
}

void columnSizesToStarts(Eigen::SparseMatrix<double>::StorageIndex* outer, size_t n) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  size_t total = 0;
  for (size_t c = 1; c <= n; c++) {
    total += static_cast<size_t>(outer[c]);
    if (total > size_t(std::numeric_limits<StorageIndex>::max())) {
      throw std::runtime_error("sparse operator: more nonzeros than Eigen's 32-bit indices can hold");
    }
    outer[c] = static_cast<StorageIndex>(total);
  }
}

} // namespace surface
} // namespace geometrycentral
