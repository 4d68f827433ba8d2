#pragma once
// The bytes a quantity's result occupies: the lower bound any implementation of the API pays to
// hold it (a MeshData's slots; a compressed sparse matrix's values, inner indices and outer
// starts). Shared by the memory probe and the cold pass.

#include "bench_api.h"

#include <cstddef>

namespace bench {

template <typename E, typename T>
size_t resultBytes(const MeshData<E, T>& data) {
  return data.size() * sizeof(T);
}
template <typename T>
size_t resultBytes(const Eigen::SparseMatrix<T>& A) {
  using Index = typename Eigen::SparseMatrix<T>::StorageIndex;
  return A.nonZeros() * (sizeof(T) + sizeof(Index)) + (A.outerSize() + 1) * sizeof(Index);
}
inline size_t resultBytes(double) { return sizeof(double); }

} // namespace bench
