// Exterior derivatives (see dec_operators.h), written straight into compressed columns.

#include "operators/dec_operators.h"

#include "operators/edge_walks.h"
#include "operators/sparse_storage.h"

#include <algorithm>
#include <utility>

namespace geometrycentral {
namespace surface {

namespace {
using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;

// The nRows×nCols matrix whose row r holds perRow entries entry(r, s) = {column, value}, s < perRow.
// A counting sort of the entries by column, visiting rows in increasing order, leaves each
// column's rows sorted. The column starts double as the insertion cursors, which spares a cursor
// array of fresh memory: the sizes are counted one slot ahead (outer[c + 2] = the size of column
// c), so that after the prefix sum outer[c + 1] is column c's start; each insertion into column c
// advances outer[c + 1], which therefore ends at column c's end, the start of column c + 1.
template <typename EntryF>
void fromRows(size_t nRows, size_t nCols, size_t perRow, EntryF entry, Eigen::SparseMatrix<double>& matrix) {
  matrix.resize(nRows, nCols);
  resizeNonZerosForAssembly(matrix, nRows * perRow);
  StorageIndex* outer = matrix.outerIndexPtr();
  StorageIndex* inner = matrix.innerIndexPtr();
  double* values = matrix.valuePtr();
  std::fill(outer, outer + nCols + 1, 0);
  for (size_t r = 0; r < nRows; r++) {
    for (size_t s = 0; s < perRow; s++) {
      const size_t c = entry(r, s).first;
      if (c + 2 <= nCols) outer[c + 2]++;
    }
  }
  for (size_t c = 2; c <= nCols; c++) outer[c] += outer[c - 1];
  for (size_t r = 0; r < nRows; r++) {
    for (size_t s = 0; s < perRow; s++) {
      std::pair<size_t, double> e = entry(r, s);
      StorageIndex pos = outer[e.first + 1]++;
      inner[pos] = static_cast<StorageIndex>(r);
      values[pos] = e.second;
    }
  }
}
} // namespace

void assembleD0(const MeshView& m, Eigen::SparseMatrix<double>& d0) {
  auto entry = [&](size_t e, size_t s) {
    size_t h = m.edgeHalfedge(e);
    return s == 0 ? std::make_pair(m.tail(h), -1.) : std::make_pair(m.tip(h), 1.);
  };
  fromRows(m.nEdges, m.nVertices, 2, entry, d0);
}

void assembleD1(const MeshView& m, Eigen::SparseMatrix<double>& d1) {
  auto entry = [&](size_t f, size_t s) {
    size_t h = m.fHalfedge[f];
    for (; s > 0; s--) h = m.heNext[h];
    return std::make_pair(m.edge(h), halfedgeOrientation(m, h) ? 1. : -1.);
  };
  fromRows(m.nFaces, m.nEdges, 3, entry, d1);
}

} // namespace surface
} // namespace geometrycentral
