#pragma once
// Sizing an Eigen::SparseMatrix's compressed storage for direct assembly.

#include "geometrycentral/utilities/memory_advice.h"

#include <Eigen/SparseCore>

#include <cstddef>
#include <type_traits>

namespace geometrycentral {
namespace surface {

// resizeNonZeros(nnz), with the value and row-index arrays prepared for the assembly's writes
// (huge pages, faulted in from all threads: prepareFreshMemory in memory_advice.h). Eigen
// value-initialises an array of a type with a constructor (std::complex zeroes every entry on one
// thread as it allocates), so such a value array is already touched and is left as it is.
template <typename T>
void resizeNonZerosForAssembly(Eigen::SparseMatrix<T>& matrix, size_t nnz) {
  using StorageIndex = typename Eigen::SparseMatrix<T>::StorageIndex;
  matrix.resizeNonZeros(static_cast<Eigen::Index>(nnz));
  if (std::is_trivially_default_constructible<T>::value) prepareFreshMemory(matrix.valuePtr(), nnz * sizeof(T));
  prepareFreshMemory(matrix.innerIndexPtr(), nnz * sizeof(StorageIndex));
}

} // namespace surface
} // namespace geometrycentral
