#pragma once
// The generic way to assemble a sparse operator, for comparison with direct compressed-column
// assembly (issue 5): one Eigen::Triplet per contribution, then setFromTriplets, which sorts the
// list and sums duplicates. Same inputs and arithmetic as the bare direct kernels; benchmarked as
// "bare-triplets/<case>" beside "bare-quantity/<case>" and meshq's "quantity/<case>".

#include "bare/bare_kernels.h"

#include <Eigen/SparseCore>

#include <complex>

namespace bench {

Eigen::SparseMatrix<double> cotanLaplacianThroughTriplets(const BareMesh& mesh, const BareInputs& inputs);
Eigen::SparseMatrix<std::complex<double>> vertexConnectionLaplacianThroughTriplets(const BareMesh& mesh,
                                                                                   const BareInputs& inputs);

// The matrix as a bare result, to check it against meshq.
BareValue toBareValue(const Eigen::SparseMatrix<double>& matrix);
BareValue toBareValue(const Eigen::SparseMatrix<std::complex<double>>& matrix);

} // namespace bench
