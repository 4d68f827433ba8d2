#pragma once
// Sizing an Eigen::SparseMatrix's compressed storage for direct assembly.

#include "geometrycentral/utilities/memory_advice.h"

#include <Eigen/SparseCore>

#include <cstddef>

namespace geometrycentral {
namespace surface {

// resizeNonZeros(nnz), with huge pages advised for the (still untouched) value and row-index
// arrays before the assembly writes them; see memory_advice.h.
template <typename T>
void resizeNonZerosForAssembly(Eigen::SparseMatrix<T>& matrix, size_t nnz) {
  using StorageIndex = typename Eigen::SparseMatrix<T>::StorageIndex;
  matrix.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  adviseHugePages(matrix.valuePtr(), nnz * sizeof(T));
  adviseHugePages(matrix.innerIndexPtr(), nnz * sizeof(StorageIndex));
}

} // namespace surface
} // namespace geometrycentral
