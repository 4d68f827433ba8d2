#pragma once
// Diagonal sparse matrices (mass matrices and Hodge stars), written straight into compressed
// storage. All n diagonal entries are stored, zeros included, as when Eigen converts a diagonal
// to a sparse matrix.

#include "operators/sparse_storage.h"
#include "utilities/parallel_for.h"

#include <Eigen/SparseCore>

#include <cstddef>

namespace geometrycentral {
namespace surface {

// matrix = diag(entry(0), …, entry(n − 1)).
template <typename EntryF>
void diagonalMatrixFrom(size_t n, EntryF entry, Eigen::SparseMatrix<double>& matrix) {
  using StorageIndex = Eigen::SparseMatrix<double>::StorageIndex;
  matrix.resize(n, n);
  resizeNonZerosForAssembly(matrix, n);
  StorageIndex* outer = matrix.outerIndexPtr();
  StorageIndex* inner = matrix.innerIndexPtr();
  double* values = matrix.valuePtr();
  MESHQ_PARALLEL_FOR(n)
  for (size_t i = 0; i < n; i++) {
    outer[i] = inner[i] = static_cast<StorageIndex>(i);
    values[i] = entry(i);
  }
  outer[n] = static_cast<StorageIndex>(n);
}

// matrix = diag(values[0 .. n)).
inline void diagonalMatrix(const double* values, size_t n, Eigen::SparseMatrix<double>& matrix) {
  diagonalMatrixFrom(
      n, [values](size_t i) { return values[i]; }, matrix);
}

// matrix = diag(1 / values[i]): a zero gives inf (the inverse Hodge stars).
inline void reciprocalDiagonalMatrix(const double* values, size_t n, Eigen::SparseMatrix<double>& matrix) {
  diagonalMatrixFrom(
      n, [values](size_t i) { return 1. / values[i]; }, matrix);
}

// The same, returned (assigning the result copies it: Eigen 3.4 sparse matrices have no move).
inline Eigen::SparseMatrix<double> diagonalMatrix(const double* values, size_t n) {
  Eigen::SparseMatrix<double> matrix;
  diagonalMatrix(values, n, matrix);
  return matrix;
}
inline Eigen::SparseMatrix<double> reciprocalDiagonalMatrix(const double* values, size_t n) {
  Eigen::SparseMatrix<double> matrix;
  reciprocalDiagonalMatrix(values, n, matrix);
  return matrix;
}

} // namespace surface
} // namespace geometrycentral
