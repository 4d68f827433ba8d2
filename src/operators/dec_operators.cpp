// Exterior derivatives (see dec_operators.h), written row by row and converted to column storage.

#include "operators/dec_operators.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace {
using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;

// A matrix with `perRow` entries in each row, given as (column, value) pairs row after row; Eigen's
// change of storage order transposes it into compressed columns with increasing rows.
Eigen::SparseMatrix<double> fromRows(size_t nRows, size_t nCols, size_t perRow,
                                     std::vector<std::pair<StorageIndex, double>>& entries) {
  std::vector<StorageIndex> rowStart(nRows + 1), cols(entries.size());
  std::vector<double> values(entries.size());
#pragma omp parallel for schedule(static)
  for (size_t r = 0; r < nRows; r++) {
    auto first = entries.begin() + r * perRow;
    std::sort(first, first + perRow);
    for (size_t k = r * perRow; k < (r + 1) * perRow; k++) {
      cols[k] = entries[k].first;
      values[k] = entries[k].second;
    }
    rowStart[r + 1] = static_cast<StorageIndex>((r + 1) * perRow);
  }
  Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> rowMajor(
      nRows, nCols, static_cast<Eigen::Index>(entries.size()), rowStart.data(), cols.data(), values.data());
  return Eigen::SparseMatrix<double>(rowMajor);
}
} // namespace

Eigen::SparseMatrix<double> assembleD0(const MeshView& m) {
  std::vector<std::pair<StorageIndex, double>> entries(2 * m.nEdges);
#pragma omp parallel for schedule(static)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t h = m.edgeHalfedge(e);
    entries[2 * e] = {static_cast<StorageIndex>(m.tail(h)), -1.};
    entries[2 * e + 1] = {static_cast<StorageIndex>(m.tip(h)), 1.};
  }
  return fromRows(m.nEdges, m.nVertices, 2, entries);
}

Eigen::SparseMatrix<double> assembleD1(const MeshView& m) {
  std::vector<std::pair<StorageIndex, double>> entries(3 * m.nFaces);
#pragma omp parallel for schedule(static)
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h = m.fHalfedge[f];
    for (size_t side = 0; side < 3; side++, h = m.heNext[h]) {
      size_t e = m.edge(h);
      entries[3 * f + side] = {static_cast<StorageIndex>(e), m.edgeHalfedge(e) == h ? 1. : -1.};
    }
  }
  return fromRows(m.nFaces, m.nEdges, 3, entries);
}

} // namespace surface
} // namespace geometrycentral
