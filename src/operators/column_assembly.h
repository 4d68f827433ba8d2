#pragma once
// Direct compressed-column (CSC) assembly of a sparse matrix described column by column.
//
// entries(c, emit) calls emit(row, value) for every contribution to column c, rows in any order.
// Contributions to the same row are summed in the order emitted; zeros are stored. Each column is
// reduced to its distinct rows in a small per-thread buffer (detail::reduceColumn). Two passes over the
// columns, one sizing them and one filling them; the sizing pass ignores the values, so the
// compiler can drop their computation. Columns are independent and processed in parallel, so the
// result is bitwise identical for any thread count.

#include "operators/sparse_storage.h"
#include "utilities/parallel_for.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace detail {

// A per-thread column buffer, reused from column to column; appending is one compare and one store.
template <typename Item>
class ColumnBuffer {
public:
  void clear() { size_ = 0; }
  void push(const Item& item) {
    if (size_ == items_.size()) items_.resize(2 * items_.size() + 32);
    items_[size_++] = item;
  }
  Item* data() { return items_.data(); }
  size_t size() const { return size_; }

private:
  std::vector<Item> items_;
  size_t size_ = 0;
};

// Reduces one column's contributions (emission order) to its distinct rows, each with the sum of
// its contributions in emission order, sorted by row; returns the number of distinct rows, which
// are left at the front. rowOf(item) is the row; add(into, item) sums. Columns are usually a few
// dozen contributions to a handful of rows, so each one is matched by a linear search of the rows
// found so far; long columns (high-valence vertices) use a stable sort instead.
template <typename Item, typename RowF, typename AddF>
size_t reduceColumn(ColumnBuffer<Item>& column, RowF rowOf, AddF add) {
  Item* items = column.data();
  const size_t n = column.size();
  size_t distinct = 0;
  if (n <= 64) {
    for (size_t i = 0; i < n; i++) {
      size_t k = 0;
      while (k < distinct && rowOf(items[k]) != rowOf(items[i])) k++;
      if (k < distinct) {
        add(items[k], items[i]);
      } else {
        items[distinct++] = items[i];
      }
    }
    for (size_t i = 1; i < distinct; i++) { // insertion sort of the distinct rows
      Item item = items[i];
      size_t j = i;
      for (; j > 0 && rowOf(items[j - 1]) > rowOf(item); j--) items[j] = items[j - 1];
      items[j] = item;
    }
    return distinct;
  }
  std::stable_sort(items, items + n, [&](const Item& a, const Item& b) { return rowOf(a) < rowOf(b); });
  for (size_t i = 0; i < n; i++) {
    if (distinct > 0 && rowOf(items[distinct - 1]) == rowOf(items[i])) {
      add(items[distinct - 1], items[i]);
    } else {
      items[distinct++] = items[i];
    }
  }
  return distinct;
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
    detail::ColumnBuffer<size_t> rows;
MESHQ_OMP_FOR_CHUNKS
    for (long long c = 0; c < static_cast<long long>(nCols); c++) {
      rows.clear();
      entries(static_cast<size_t>(c), [&](size_t row, const T&) { rows.push(row); });
      outer[c + 1] = static_cast<StorageIndex>(
          detail::reduceColumn(rows, [](size_t row) { return row; }, [](size_t&, size_t) {}));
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
    detail::ColumnBuffer<std::pair<size_t, T>> column;
MESHQ_OMP_FOR_CHUNKS
    for (long long c = 0; c < static_cast<long long>(nCols); c++) {
      column.clear();
      entries(static_cast<size_t>(c), [&](size_t row, const T& value) { column.push({row, value}); });
      using Entry = std::pair<size_t, T>;
      const size_t distinct = detail::reduceColumn(
          column, [](const Entry& entry) { return entry.first; },
          [](Entry& into, const Entry& entry) { into.second += entry.second; });
      for (size_t i = 0; i < distinct; i++) {
        inner[outer[c] + i] = static_cast<StorageIndex>(column.data()[i].first);
        values[outer[c] + i] = column.data()[i].second;
      }
    }
  }
}

} // namespace surface
} // namespace geometrycentral
