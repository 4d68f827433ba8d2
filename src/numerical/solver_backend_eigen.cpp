// Eigen's sparse solvers behind numerical/linear_solvers.h: the fallback when SuiteSparse is not
// compiled in, and the second backend the tests compare against it.
//   Cholesky: SimplicialLLT with AMD ordering (LLᴴ rather than LDLᴴ, because a failed square root
//             is how a non-positive-definite matrix is detected);
//   LU:       SparseLU with COLAMD ordering;
//   QR:       SparseQR with COLAMD ordering and Eigen's default rank-revealing pivot threshold; a wide
//             A (rows < cols) is solved through the QR factorisation of A^H (see WideQR).

#include "numerical/solver_backend.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/SparseQR>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace geometrycentral {
namespace solvers {
namespace {

template <typename T>
using DenseMap = Eigen::Map<DenseMatrix<T>>;
template <typename T>
using ConstDenseMap = Eigen::Map<const DenseMatrix<T>>;

template <typename T>
class EigenCholesky final : public Factorization<T> {
public:
  EigenCholesky(const SparseMatrix<T>& A, const std::string& who) : n(A.rows()) {
    llt.compute(A);
    if (llt.info() != Eigen::Success) {
      throwSolverError(who, "matrix is not positive definite (Cholesky pivot ≤ 0)", A.rows(), A.cols());
    }
    // The factor's diagonal: the first stored entry of each column of the lower-triangular L.
    const SparseMatrix<T>& L = llt.matrixL().nestedExpression();
    double minDiag = std::numeric_limits<double>::infinity(), maxDiag = 0;
    for (Eigen::Index j = 0; j < L.outerSize(); j++) {
      typename SparseMatrix<T>::InnerIterator it(L, j);
      double d = it ? std::abs(it.value()) : 0.;
      minDiag = std::min(minDiag, d);
      maxDiag = std::max(maxDiag, d);
    }
    if (n > 0 && !(minDiag * minDiag >= kSingularPivotRatio * maxDiag * maxDiag)) {
      throwSolverError(who, "matrix is singular to working precision (Cholesky pivot ratio below 1e-14)", A.rows(),
                       A.cols());
    }
  }
  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    DenseMap<T>(x, n, nRhs) = llt.solve(ConstDenseMap<T>(b, n, nRhs));
  }

private:
  Eigen::Index n;
  Eigen::SimplicialLLT<SparseMatrix<T>, Eigen::Lower, Eigen::AMDOrdering<int>> llt;
};

// SparseLU keeps U's diagonal inside its supernodal L storage (m_Lstore); the subclass reads it.
template <typename T>
class InspectableLU : public Eigen::SparseLU<SparseMatrix<T>, Eigen::COLAMDOrdering<int>> {
public:
  // Smallest and largest |U_jj|.
  std::pair<double, double> pivotRange() const {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (Eigen::Index j = 0; j < this->cols(); ++j) {
      double d = 0;
      for (typename decltype(this->m_Lstore)::InnerIterator it(this->m_Lstore, j); it; ++it) {
        if (it.index() == j) {
          d = std::abs(it.value());
          break;
        }
      }
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    return {lo, hi};
  }
};

template <typename T>
class EigenLU final : public Factorization<T> {
public:
  EigenLU(const SparseMatrix<T>& A, const std::string& who) : n(A.rows()) {
    lu.compute(A);
    if (lu.info() != Eigen::Success) {
      throwSolverError(who, "matrix is singular (" + lu.lastErrorMessage() + ")", A.rows(), A.cols());
    }
    std::pair<double, double> range = lu.pivotRange();
    if (n > 0 && !(range.first >= kSingularPivotRatio * range.second)) {
      throwSolverError(who, "matrix is singular to working precision (LU pivot ratio below 1e-14)", A.rows(),
                       A.cols());
    }
  }
  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    DenseMap<T>(x, n, nRhs) = lu.solve(ConstDenseMap<T>(b, n, nRhs));
  }

private:
  Eigen::Index n;
  InspectableLU<T> lu;
};

using QRType = Eigen::COLAMDOrdering<int>;

// rows ≥ cols: x = argmin ‖A x − b‖, Eigen's basic solution.
template <typename T>
class TallQR final : public QRFactorization<T> {
public:
  TallQR(const SparseMatrix<T>& A, const std::string& who) : m(A.rows()), n(A.cols()) {
    qr.compute(A);
    if (qr.info() != Eigen::Success) throwSolverError(who, "QR factorisation failed", A.rows(), A.cols());
  }
  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    DenseMatrix<T> solution = qr.solve(ConstDenseMap<T>(b, m, nRhs)); // SparseQR cannot write into a Map
    DenseMap<T>(x, n, nRhs) = solution;
  }
  size_t rank() const override { return const_cast<Eigen::SparseQR<SparseMatrix<T>, QRType>&>(qr).rank(); }

private:
  Eigen::Index m, n;
  Eigen::SparseQR<SparseMatrix<T>, QRType> qr;
};

// rows < cols: the minimum-norm solution. With A^H P = Q R (P the column permutation, R r×r upper
// triangular in its leading block, r the rank), A = P R^H Q^H, and the minimum-norm x lies in
// range(A^H) = span of Q's first r columns: x = Q [z; 0] with R₁₁^H z = (P^T b)₁..r.
template <typename T>
class WideQR final : public QRFactorization<T> {
public:
  WideQR(const SparseMatrix<T>& A, const std::string& who) : m(A.rows()), n(A.cols()) {
    SparseMatrix<T> AH = A.adjoint();
    AH.makeCompressed();
    qr.compute(AH);
    if (qr.info() != Eigen::Success) throwSolverError(who, "QR factorisation failed", A.rows(), A.cols());
    Eigen::Index r = rank();
    // SparseQR leaves R's row indices unsorted within a column, which a block copy requires sorted:
    // a round trip through row-major storage sorts them.
    SparseMatrix<T> R = Eigen::SparseMatrix<T, Eigen::RowMajor>(qr.matrixR());
    R11H = SparseMatrix<T>(R.topLeftCorner(r, r)).adjoint();
  }
  void solve(T* x, const T* b, Eigen::Index nRhs) override {
    Eigen::Index r = rank();
    DenseMatrix<T> Pb = qr.colsPermutation().transpose() * ConstDenseMap<T>(b, m, nRhs);
    DenseMatrix<T> y = DenseMatrix<T>::Zero(n, nRhs);
    y.topRows(r) = R11H.template triangularView<Eigen::Lower>().solve(Pb.topRows(r));
    DenseMatrix<T> solution = qr.matrixQ() * y;
    DenseMap<T>(x, n, nRhs) = solution;
  }
  size_t rank() const override { return const_cast<Eigen::SparseQR<SparseMatrix<T>, QRType>&>(qr).rank(); }

private:
  Eigen::Index m, n;
  Eigen::SparseQR<SparseMatrix<T>, QRType> qr;
  SparseMatrix<T> R11H; // R₁₁^H, lower triangular
};

} // namespace

template <typename T>
std::unique_ptr<Factorization<T>> eigenCholesky(const SparseMatrix<T>& A, const std::string& who) {
  return std::make_unique<EigenCholesky<T>>(A, who);
}
template <typename T>
std::unique_ptr<Factorization<T>> eigenLU(const SparseMatrix<T>& A, const std::string& who) {
  return std::make_unique<EigenLU<T>>(A, who);
}
template <typename T>
std::unique_ptr<QRFactorization<T>> eigenQR(const SparseMatrix<T>& A, const std::string& who) {
  if (A.rows() >= A.cols()) return std::make_unique<TallQR<T>>(A, who);
  return std::make_unique<WideQR<T>>(A, who);
}

#define MESHQ_INSTANTIATE_EIGEN_BACKEND(T)                                                                             \
  template std::unique_ptr<Factorization<T>> eigenCholesky(const SparseMatrix<T>&, const std::string&);                \
  template std::unique_ptr<Factorization<T>> eigenLU(const SparseMatrix<T>&, const std::string&);                      \
  template std::unique_ptr<QRFactorization<T>> eigenQR(const SparseMatrix<T>&, const std::string&);
MESHQ_INSTANTIATE_EIGEN_BACKEND(float)
MESHQ_INSTANTIATE_EIGEN_BACKEND(double)
MESHQ_INSTANTIATE_EIGEN_BACKEND(std::complex<double>)
#undef MESHQ_INSTANTIATE_EIGEN_BACKEND

} // namespace solvers
} // namespace geometrycentral
