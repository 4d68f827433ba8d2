#pragma once
// Direct compressed-column (CSC) assembly of the square sparse operators from "couplings".
//
// Their nonzeros are the diagonal plus, for each coupling k between two indices a_k and b_k, the
// entries (a_k, b_k) and (b_k, a_k): a vertex and its neighbours (couplings = edges), the edges
// sharing a face (couplings = corners), the faces sharing an edge (couplings = interior edges).
//
// No triplet list: the couplings are bucketed by column with a counting sort (or, where each
// column can list its own incidences, listed per column: assembleCoupledMatrixByColumn), each
// column's few entries are sorted by row, and the values are then gathered column by column in
// parallel, each column summing every contribution it receives in row order. A thread writes only its own
// columns, so the result is bitwise identical for any thread count. As with Eigen's
// setFromTriplets, couplings that land on the same entry add up (multi-edges of a Δ-complex), a
// coupling with a_k == b_k lands on the diagonal, zeros are stored, and every diagonal entry is
// stored, even in a column without couplings.

#include "geometrycentral/utilities/utilities.h"
#include "operators/column_assembly.h"
#include "operators/sparse_storage.h"
#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"
#include "utilities/short_sort.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {

// What coupling k adds to the column of one of its ends c: `diagonal` at (c, c) and
// `offDiagonal` at (other end, c).
template <typename T>
struct CouplingContribution {
  T diagonal;
  T offDiagonal;
};

// The incidences of each column: key = (row << 32) | (2k + side), where column ends[2k + side]
// meets coupling k and row is the other end; sorted by row, then coupling, within a column.
struct CouplingColumns {
  std::vector<uint32_t> start;                                  // column c: keys[start[c] .. start[c + 1])
  FreshBuffer<uint64_t> keys;                                   // uninitialised until bucketed
  std::vector<Eigen::SparseMatrix<double>::StorageIndex> outer; // the CSC column starts
};

// Sorts each column's keys and computes the CSC column starts (the distinct rows, diagonal included).
void finishCouplingColumns(CouplingColumns& columns);

// outer[1 .. n] hold the column sizes; makes them the column starts (outer[0] = 0), or throws when
// the total exceeds Eigen's 32-bit indices.
void columnSizesToStarts(Eigen::SparseMatrix<double>::StorageIndex* outer, size_t n);

// Throws unless n columns fit Eigen's 32-bit indices and every incidence 2k + side a key's low 32 bits.
inline void checkCouplingCounts(size_t n, size_t nCouplings) {
  if (n >= (uint64_t(1) << 31) || 2 * nCouplings >= (uint64_t(1) << 32)) {
    throw std::runtime_error("sparse operator: the mesh is too large for Eigen's 32-bit indices");
  }
}

// The stored entries of column c whose sorted keys are [first, last): its distinct rows, diagonal included.
size_t coupledColumnSize(size_t c, const uint64_t* first, const uint64_t* last);

// Writes column c from its sorted keys at inner/values[pos ..]: its rows in increasing order, the
// diagonal among them, each entry the sum of its contributions in key order.
template <typename T, typename StorageIndex, typename ContributionF>
void fillCoupledColumn(size_t c, const uint64_t* first, const uint64_t* last, ContributionF& contribution,
                       StorageIndex pos, StorageIndex* inner, T* values) {
  StorageIndex diagonalPos = -1;
  T diagonal = T(0);
  uint64_t previousRow = UINT64_MAX;
  for (const uint64_t* it = first; it != last; ++it) {
    const uint64_t key = *it, row = key >> 32;
    const uint32_t incidence = static_cast<uint32_t>(key);
    CouplingContribution<T> add = contribution(incidence / 2, static_cast<int>(incidence % 2));
    diagonal += add.diagonal;
    if (diagonalPos < 0 && row >= c) {
      inner[pos] = static_cast<StorageIndex>(c);
      diagonalPos = pos++;
    }
    if (row == c) {
      diagonal += add.offDiagonal;
    } else if (row == previousRow) {
      values[pos - 1] += add.offDiagonal;
    } else {
      inner[pos] = static_cast<StorageIndex>(row);
      values[pos++] = add.offDiagonal;
      previousRow = row;
    }
  }
  if (diagonalPos < 0) {
    inner[pos] = static_cast<StorageIndex>(c);
    diagonalPos = pos++;
  }
  values[diagonalPos] = diagonal;
}


// Writes into `matrix` the n×n matrix of nCouplings couplings. ends(k) gives the pair {a_k, b_k}
// (a_k == INVALID_IND: no coupling); contribution(k, side) gives coupling k's
// CouplingContribution<T> to the column of its end a_k (side 0) or b_k (side 1).
template <typename T, typename EndsF, typename ContributionF>
void assembleCoupledMatrix(size_t n, size_t nCouplings, EndsF ends, ContributionF contribution,
                           Eigen::SparseMatrix<T>& matrix) {
  checkCouplingCounts(n, nCouplings);

  // Bucket the incidences by column (counting sort, couplings in increasing order). The column
  // starts double as the insertion cursors (no cursor array of fresh memory): the sizes are
  // counted one slot ahead (start[c + 2] = the size of column c), so that after the prefix sum
  // start[c + 1] is column c's start; each insertion into column c advances start[c + 1], which
  // therefore ends at the start of column c + 1.
  CouplingColumns columns;
  columns.start.assign(n + 2, 0);
  for (size_t k = 0; k < nCouplings; k++) {
    std::pair<size_t, size_t> ab = ends(k);
    if (ab.first == INVALID_IND) continue;
    columns.start[ab.first + 2]++;
    columns.start[ab.second + 2]++;
  }
  for (size_t c = 2; c <= n + 1; c++) columns.start[c] += columns.start[c - 1];
  columns.keys = allocateFresh<uint64_t>(columns.start[n + 1]);
  for (size_t k = 0; k < nCouplings; k++) {
    std::pair<size_t, size_t> ab = ends(k);
    if (ab.first == INVALID_IND) continue;
    columns.keys[columns.start[ab.first + 1]++] = (uint64_t(ab.second) << 32) | (2 * k);
    columns.keys[columns.start[ab.second + 1]++] = (uint64_t(ab.first) << 32) | (2 * k + 1);
  }
  columns.start.pop_back(); // start[0 .. n]: the column starts
  finishCouplingColumns(columns);

  // Gather each column: its rows in increasing order, the diagonal among them.
  matrix.resize(n, n);
  resizeNonZerosForAssembly(matrix, columns.outer[n]);
  std::copy(columns.outer.begin(), columns.outer.end(), matrix.outerIndexPtr());
  MESHQ_PARALLEL_FOR(n)
  for (size_t c = 0; c < n; c++) {
    const uint64_t* keys = columns.keys.get();
    fillCoupledColumn(c, keys + columns.start[c], keys + columns.start[c + 1], contribution, columns.outer[c],
                      matrix.innerIndexPtr(), matrix.valuePtr());
  }
}

// The same matrix when each column can list its own incidences: keysOf(c, push) calls push(key)
// for each of column c's keys (as above, in any order; couplings k < nCouplings). Two parallel passes
// over the columns (sizes, then entries) replace the serial counting sort.
template <typename T, typename KeysF, typename ContributionF>
void assembleCoupledMatrixByColumn(size_t n, size_t nCouplings, KeysF keysOf, ContributionF contribution,
                                   Eigen::SparseMatrix<T>& matrix) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  checkCouplingCounts(n, nCouplings);
  // Calls use(c, first, last) with column c's sorted keys, for every column, in parallel.
  auto forEachSortedColumn = [&](auto use) {
#pragma omp parallel if (n >= kMinParallelIterations)
    {
      detail::ColumnBuffer<uint64_t> keys;
MESHQ_OMP_FOR_CHUNKS
      for (long long c = 0; c < static_cast<long long>(n); c++) {
        keys.clear();
        keysOf(static_cast<size_t>(c), [&](uint64_t key) { keys.push(key); });
        sortShort(keys.data(), keys.data() + keys.size());
        use(static_cast<size_t>(c), keys.data(), keys.data() + keys.size());
      }
    }
  };
  matrix.resize(n, n);
  StorageIndex* outer = matrix.outerIndexPtr();
  outer[0] = 0;
  forEachSortedColumn([&](size_t c, const uint64_t* first, const uint64_t* last) {
    outer[c + 1] = static_cast<StorageIndex>(coupledColumnSize(c, first, last));
  });
  columnSizesToStarts(outer, n);
  resizeNonZerosForAssembly(matrix, outer[n]);
  forEachSortedColumn([&](size_t c, const uint64_t* first, const uint64_t* last) {
    fillCoupledColumn(c, first, last, contribution, outer[c], matrix.innerIndexPtr(), matrix.valuePtr());
  });
}

} // namespace surface
} // namespace geometrycentral
