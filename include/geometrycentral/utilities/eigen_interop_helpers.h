#pragma once
// Eigen views of MeshData buffers and raw arrays, without copying.
//
// EigenMap<T, k>(data) reads a container of POD values (e.g. VertexData<Vector3>) as a
// data.size() × k matrix of T, row i being slot i; FlattenedEigenMap<T, k>(data) reads the same
// memory as one column of k·data.size() values (x0 y0 z0 x1 …). Both span the whole buffer, i.e.
// size() = the mesh's capacity (equal to the element count on a compressed mesh), and alias it:
// writing through the map writes the container. sizeof(O) must be k·sizeof(T).

#include "geometrycentral/numerical/linear_algebra_types.h"
#include "geometrycentral/surface/surface_mesh.h"

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>
#include <vector>

namespace geometrycentral {

// Kept as in the reference: code that includes this header sees the surface names unqualified.
using namespace surface;

// Eigen's traits of a container's buffer type (for its alignment).
template <typename E, typename O>
using EigenTraits = Eigen::internal::traits<typename MeshData<E, O>::DATA_T>;

template <typename T>
using AlignedVector_T = std::vector<T, Eigen::aligned_allocator<T>>;

namespace detail {
// A one-column map must be column-major (Eigen rejects a row-major column vector).
constexpr int mapStorageOrder(std::size_t k, int options) { return k == 1 ? Eigen::ColMajor : options; }

template <typename T, typename O, std::size_t k>
constexpr void checkReinterpretable() {
  static_assert(std::is_standard_layout<T>::value && std::is_trivially_copyable<O>::value,
                "EigenMap needs plain-old-data values");
  static_assert(sizeof(O) == k * sizeof(T), "sizeof(O) must be k * sizeof(T)");
}
} // namespace detail

// ---- Raw buffers: `size` rows of k values.
template <typename T, std::size_t k, int Options = Eigen::RowMajor, int Alignment = Eigen::Unaligned>
EigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), Alignment> EigenMap(T* vec, std::size_t size) {
  return EigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), Alignment>(vec, size, k);
}
template <typename T, std::size_t k, int Options = Eigen::RowMajor, int Alignment = Eigen::Unaligned>
ConstEigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), Alignment> EigenMap(const T* vec, std::size_t size) {
  return ConstEigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), Alignment>(vec, size, k);
}

// ---- MeshData: size() rows of k values of type T.
template <typename T, std::size_t k, int Options = Eigen::RowMajor, typename E, typename O>
EigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), EigenTraits<E, O>::Alignment>
EigenMap(MeshData<E, O>& data) {
  detail::checkReinterpretable<T, O, k>();
  return EigenMap<T, k, Options, EigenTraits<E, O>::Alignment>(reinterpret_cast<T*>(data.raw().data()), data.size());
}
template <typename T, std::size_t k, int Options = Eigen::RowMajor, typename E, typename O>
ConstEigenVectorMap_T<T, k, detail::mapStorageOrder(k, Options), EigenTraits<E, O>::Alignment>
EigenMap(const MeshData<E, O>& data) {
  detail::checkReinterpretable<T, O, k>();
  return EigenMap<T, k, Options, EigenTraits<E, O>::Alignment>(reinterpret_cast<const T*>(data.raw().data()),
                                                               data.size());
}

// ---- MeshData as one column of k·size() values.
template <typename T, std::size_t k, typename E, typename O>
EigenVectorMap_T<T, 1, Eigen::ColMajor, EigenTraits<E, O>::Alignment> FlattenedEigenMap(MeshData<E, O>& data) {
  detail::checkReinterpretable<T, O, k>();
  return EigenVectorMap_T<T, 1, Eigen::ColMajor, EigenTraits<E, O>::Alignment>(reinterpret_cast<T*>(data.raw().data()),
                                                                               k * data.size());
}
template <typename T, std::size_t k, typename E, typename O>
ConstEigenVectorMap_T<T, 1, Eigen::ColMajor, EigenTraits<E, O>::Alignment>
FlattenedEigenMap(const MeshData<E, O>& data) {
  detail::checkReinterpretable<T, O, k>();
  return ConstEigenVectorMap_T<T, 1, Eigen::ColMajor, EigenTraits<E, O>::Alignment>(
      reinterpret_cast<const T*>(data.raw().data()), k * data.size());
}

} // namespace geometrycentral
