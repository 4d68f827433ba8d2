#pragma once
// Direct compressed-column (CSC) assembly of a sparse matrix described column by column.
//
// entries(c, emit) calls emit(row, value) for every contribution to column c, rows in any order.
// Contributions to the same row are summed in the order emitted; zeros are stored. Each column is
// sorted by row (stably, so that order is kept) in a small per-thread buffer. Two passes over the
// columns, one sizing them and one filling them; the sizing pass ignores the values, which the
// compiler then does not compute. Columns are independent and processed in parallel, so the
// result is bitwise identical for any thread count.

#include "operators/sparse_storage.h"
#include "utilities/parallel_for.h"

#include <Eigen/SparseCore>

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace detail {
// Stable insertion sort by `key`: columns hold a few dozen entries at most.
template <typename Item, typename Key>
void sortColumn(std::vector<Item>& items, Key key) {
  for (size_t i = 1; i < items.size(); i++) {
    Item item = items[i];
    size_t j = i;
    for (; j > 0 && key(items[j - 1]) > key(item); j--) items[j] = items[j - 1];
    items[j] = item;
  }
}
} // namespace detail

template <typename T, typename EntriesF>
void assembleByColumns(size_t nRows, size_t nCols, EntriesF entries, Eigen::SparseMatrix<T>& matrix) {
  using StorageIndex = typename Eigen::SparseMatrix<T>::StorageIndex;
  if (nRows > size_t(std::numeric_limits<StorageIndex>::max()) ||
      nCols > size_t(std::numeric_limits<StorageIndex>::max())) {
    throw std::runtime_error("sparse operator: the mesh is too large for Eigen's 32-bit indices");
  }
  matrix.resize(static_cast<Eigen::Index>(nRows), static_cast<Eigen::Index>(nCols));
  StorageIndex* outer = matrix.outerIndexPtr();

  // Sizes: the distinct rows of each column, stored in outer[c + 1] for now.
#pragma omp parallel if (nCols >= kMinParallelIterations)
  {
    std::vector<size_t> rows;
#pragma omp for schedule(static)
    for (long long c = 0; c < static_cast<long long>(nCols); c++) {
      rows.clear();
      entries(static_cast<size_t>(c), [&](size_t row, const T&) { rows.push_back(row); });
      detail::sortColumn(rows, [](size_t row) { return row; });
      StorageIndex distinct = 0;
      for (size_t i = 0; i < rows.size(); i++) distinct += (i == 0 || rows[i] != rows[i - 1]);
      outer[c + 1] = distinct;
    }
  }
  outer[0] = 0;
  size_t total = 0;
  for (size_t c = 1; c <= nCols; c++) {
    total += static_cast<size_t>(outer[c]);
    if (total > size_t(std::numeric_limits<StorageIndex>::max())) {
      throw std::runtime_error("sparse operator: more nonzeros than Eigen's 32-bit indices can hold");
    }
    outer[c] = static_cast<StorageIndex>(total);
  }

  resizeNonZerosForAssembly(matrix, total);
  StorageIndex* inner = matrix.innerIndexPtr();
  T* values = matrix.valuePtr();
#pragma omp parallel if (nCols >= kMinParallelIterations)
  {
    std::vector<std::pair<size_t, T>> column;
#pragma omp for schedule(static)
    for (long long c = 0; c < static_cast<long long>(nCols); c++) {
      column.clear();
      entries(static_cast<size_t>(c), [&](size_t row, const T& value) { column.emplace_back(row, value); });
      detail::sortColumn(column, [](const std::pair<size_t, T>& entry) { return entry.first; });
      StorageIndex pos = outer[c];
      for (size_t i = 0; i < column.size(); i++) {
        if (i > 0 && column[i].first == column[i - 1].first) {
          values[pos - 1] += column[i].second;
        } else {
          inner[pos] = static_cast<StorageIndex>(column[i].first);
          values[pos++] = column[i].second;
        }
      }
    }
  }
}

} // namespace surface
} // namespace geometrycentral
