#include "bare/bare_triplet_assembly.h"

#include <vector>

namespace bench {

namespace {

using Complex = std::complex<double>;

double conjugate(double x) { return x; }
Complex conjugate(const Complex& z) { return std::conj(z); }

// Per edge (i, j) = (tail, tip) of 2e with weight w and rotation r (the tail's frame to the tip's):
// L_ii += w, L_jj += w, L_ij = −w·conj(r), L_ji = −w·r. r = 1 gives the cotan Laplacian.
template <typename T, typename RotationF>
Eigen::SparseMatrix<T> vertexEdgeMatrix(const BareMesh& m, const double* edgeWeights, RotationF rotation) {
  std::vector<Eigen::Triplet<T>> triplets;
  triplets.reserve(4 * size_t(m.nEdges));
  for (int e = 0; e < m.nEdges; e++) {
    const int i = m.vertex[2 * e], j = m.tip(2 * e);
    const double w = edgeWeights[e];
    const T r = rotation(2 * e);
    triplets.emplace_back(i, i, w);
    triplets.emplace_back(j, j, w);
    triplets.emplace_back(i, j, -w * conjugate(r));
    triplets.emplace_back(j, i, -w * r);
  }
  Eigen::SparseMatrix<T> matrix(m.nVertices, m.nVertices);
  matrix.setFromTriplets(triplets.begin(), triplets.end());
  return matrix;
}

template <typename T>
BareCsc<T> toBareCsc(const Eigen::SparseMatrix<T>& matrix) {
  BareCsc<T> csc;
  csc.rows = static_cast<int>(matrix.rows());
  csc.cols = static_cast<int>(matrix.cols());
  csc.outer.assign(matrix.outerIndexPtr(), matrix.outerIndexPtr() + matrix.cols() + 1);
  csc.inner.assign(matrix.innerIndexPtr(), matrix.innerIndexPtr() + matrix.nonZeros());
  csc.values.assign(matrix.valuePtr(), matrix.valuePtr() + matrix.nonZeros());
  return csc;
}

} // namespace

Eigen::SparseMatrix<double> cotanLaplacianThroughTriplets(const BareMesh& m, const BareInputs& inputs) {
  return vertexEdgeMatrix<double>(m, input(inputs, "edgeCotanWeights"), [](int) { return 1.; });
}

Eigen::SparseMatrix<Complex> vertexConnectionLaplacianThroughTriplets(const BareMesh& m, const BareInputs& inputs) {
  const double* along = input(inputs, "transportVectorsAlongHalfedge");
  return vertexEdgeMatrix<Complex>(m, input(inputs, "edgeCotanWeights"),
                                   [&](int h) { return Complex(along[2 * h], along[2 * h + 1]); });
}

BareValue toBareValue(const Eigen::SparseMatrix<double>& matrix) {
  BareValue value;
  value.real.push_back(toBareCsc(matrix));
  return value;
}

BareValue toBareValue(const Eigen::SparseMatrix<Complex>& matrix) {
  BareValue value;
  value.complex.push_back(toBareCsc(matrix));
  return value;
}

} // namespace bench
