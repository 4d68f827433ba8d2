// The column structure of a coupled matrix (see coupling_pattern.h).

#include "operators/coupling_pattern.h"
#include "utilities/parallel_for.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace geometrycentral {
namespace surface {

void finishCouplingColumns(CouplingColumns& columns) {
  const size_t n = columns.start.size() - 1;
  columns.outer.resize(n + 1);
  // Sort each column by row (then coupling, which fixes the summation order) and count its
  // distinct rows other than the diagonal.
  MESHQ_PARALLEL_FOR(n)
  for (size_t c = 0; c < n; c++) {
    uint64_t *first = columns.keys.get() + columns.start[c], *last = columns.keys.get() + columns.start[c + 1];
    std::sort(first, last);
    size_t distinct = 1; // the diagonal
    uint64_t previousRow = UINT64_MAX;
    for (const uint64_t* it = first; it != last; ++it) {
      uint64_t row = *it >> 32;
      if (row != c && row != previousRow) distinct++;
      previousRow = row;
    }
    columns.outer[c + 1] = static_cast<Eigen::SparseMatrix<double>::StorageIndex>(distinct); // size for now
  }
  // Column starts: running sums of the column sizes.
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  size_t total = 0;
  columns.outer[0] = 0;
  for (size_t c = 1; c <= n; c++) {
    total += columns.outer[c];
    if (total > size_t(std::numeric_limits<StorageIndex>::max())) {
      throw std::runtime_error("sparse operator: more nonzeros than Eigen's 32-bit indices can hold");
    }
    columns.outer[c] = static_cast<StorageIndex>(total);
  }
}

} // namespace surface
} // namespace geometrycentral
