#pragma once
// Eigen aliases used throughout the public API.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <complex>

namespace geometrycentral {

template <typename T>
using Vector = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <typename T>
using SparseMatrix = Eigen::SparseMatrix<T>;

template <typename T>
using DenseMatrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;

} // namespace geometrycentral
