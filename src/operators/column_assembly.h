#pragma once
// Direct compressed-column (CSC) assembly of a sparse matrix described column by column.
//
// entries(c, emit) calls emit(row, value) for every contribution to column c, rows in any order.
// Contributions to the same row are summed in the order emitted; zeros are stored. Two passes over
// the columns: the first counts each column's distinct rows in a small per-thread buffer
// (detail::reduceColumn) and ignores the values, so the compiler can drop their computation; the
// second inserts each contribution straight into its column's final storage, kept sorted by row
// (detail::insertOrAdd), or, for a long column, reduces it in the buffer first. Columns are
// independent and processed in parallel, so the result is bitwise identical for any thread count.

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

// Adds value to row's entry among the sorted entries [begin, end) of a column, or inserts the entry
// in its place (end grows by one).
template <typename StorageIndex, typename T>
void insertOrAdd(StorageIndex* inner, T* values, StorageIndex begin, StorageIndex& end, StorageIndex row,
                 const T& value) {
  StorageIndex j = end;
  while (j > begin && inner[j - 1] > row) j--;
  if (j > begin && inner[j - 1] == row) {
    values[j - 1] += value;
    return;
  }
  for (StorageIndex k = end; k > j; k--) {
    inner[k] = inner[k - 1];
    values[k] = values[k - 1];
  }
  inner[j] = row;
  values[j] = value;
  end++;
}

// Columns with at most this many distinct rows are filled in place; longer ones through the buffer.
constexpr size_t kInPlaceColumnRows = 64;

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
      if (size_t(outer[c + 1] - outer[c]) <= detail::kInPlaceColumnRows) {
        StorageIndex filled = outer[c];
        entries(static_cast<size_t>(c), [&](size_t row, const T& value) {
          detail::insertOrAdd(inner, values, outer[c], filled, static_cast<StorageIndex>(row), value);
        });
        continue;
      }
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
