#pragma once
// Eigen aliases used throughout the public API.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <complex>
#include <cstddef>

namespace geometrycentral {

template <typename T>
using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <typename T>
using SparseMatrix = Eigen::SparseMatrix<T>;

template <typename T>
using DenseMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

// Maps of a raw buffer as an N×k matrix (see utilities/eigen_interop_helpers.h).
template <typename T, std::size_t k, int Options = Eigen::ColMajor, int Alignment = Eigen::AlignedMax>
using EigenVectorMap_T = Eigen::Map<Eigen::Matrix<T, Eigen::Dynamic, k, Options>, Alignment>;
template <typename T, std::size_t k, int Options = Eigen::ColMajor, int Alignment = Eigen::AlignedMax>
using ConstEigenVectorMap_T = Eigen::Map<const Eigen::Matrix<T, Eigen::Dynamic, k, Options>, Alignment>;

} // namespace geometrycentral
