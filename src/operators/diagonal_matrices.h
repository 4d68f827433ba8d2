#pragma once
// Diagonal sparse matrices (mass matrices and Hodge stars), written straight into compressed
// storage. All n diagonal entries are stored, zeros included, as when Eigen converts a diagonal
// to a sparse matrix.

#include <Eigen/SparseCore>

#include <cstddef>

namespace geometrycentral {
namespace surface {

// diag(entry(0), …, entry(n − 1)).
template <typename EntryF>
Eigen::SparseMatrix<double> diagonalMatrixFrom(size_t n, EntryF entry) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  Eigen::SparseMatrix<double> matrix(n, n);
  matrix.resizeNonZeros(n);
  StorageIndex* outer = matrix.outerIndexPtr();
  StorageIndex* inner = matrix.innerIndexPtr();
  double* values = matrix.valuePtr();
#pragma omp parallel for schedule(static)
  for (size_t i = 0; i < n; i++) {
    outer[i] = inner[i] = static_cast<StorageIndex>(i);
    values[i] = entry(i);
  }
  outer[n] = static_cast<StorageIndex>(n);
  return matrix;
}

// diag(values[0 .. n)).
inline Eigen::SparseMatrix<double> diagonalMatrix(const double* values, size_t n) {
  return diagonalMatrixFrom(n, [values](size_t i) { return values[i]; });
}

// diag(1 / values[i]): a zero gives inf (the inverse Hodge stars).
inline Eigen::SparseMatrix<double> reciprocalDiagonalMatrix(const double* values, size_t n) {
  return diagonalMatrixFrom(n, [values](size_t i) { return 1. / values[i]; });
}

} // namespace surface
} // namespace geometrycentral
