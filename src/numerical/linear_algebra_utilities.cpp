// Complex ↔ real expansion of linear systems.

#include "geometrycentral/numerical/linear_algebra_utilities.h"

namespace geometrycentral {

// Entry (i, j) = a+ib becomes rows 2i, 2i+1 × columns 2j, 2j+1 holding [[a, −b], [b, a]], so that
// complexToReal(m) · complexToReal(x) = complexToReal(m·x).
SparseMatrix<double> complexToReal(const SparseMatrix<std::complex<double>>& m) {
  using ComplexIt = SparseMatrix<std::complex<double>>::InnerIterator;
  SparseMatrix<double> real(2 * m.rows(), 2 * m.cols());
  real.reserve(4 * m.nonZeros());
  for (Eigen::Index j = 0; j < m.outerSize(); j++) {
    real.startVec(2 * j);
    for (ComplexIt it(m, j); it; ++it) {
      real.insertBack(2 * it.row(), 2 * j) = it.value().real();
      real.insertBack(2 * it.row() + 1, 2 * j) = it.value().imag();
    }
    real.startVec(2 * j + 1);
    for (ComplexIt it(m, j); it; ++it) {
      real.insertBack(2 * it.row(), 2 * j + 1) = -it.value().imag();
      real.insertBack(2 * it.row() + 1, 2 * j + 1) = it.value().real();
    }
  }
  real.finalize();
  return real;
}

Vector<double> complexToReal(const Vector<std::complex<double>>& v) {
  Vector<double> real(2 * v.size());
  for (Eigen::Index i = 0; i < v.size(); i++) {
    real[2 * i] = v[i].real();
    real[2 * i + 1] = v[i].imag();
  }
  return real;
}

Vector<std::complex<double>> realToComplex(const Vector<double>& v) {
  Vector<std::complex<double>> complex(v.size() / 2);
  for (Eigen::Index i = 0; i < complex.size(); i++) complex[i] = {v[2 * i], v[2 * i + 1]};
  return complex;
}

} // namespace geometrycentral
