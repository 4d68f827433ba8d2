// Eigenproblems E x = λ M x of numerical/linear_solvers.h, by inverse (or, for the largest
// eigenvalue, direct) iteration on the factorisations of linear_solvers.cpp.
//
// smallestKEigenvectorsPositiveDefinite is block inverse iteration with Rayleigh–Ritz projection
// (subspace iteration; Y. Saad, "Numerical Methods for Large Eigenvalue Problems", 2nd ed., SIAM
// 2011, §5.2): X ← E⁻¹ M X solved for all k columns at once, M-orthonormalised, then rotated to the
// Ritz vectors of the k×k problem Xᴴ E X. The orthonormalisation is Cholesky QR applied twice
// (CholeskyQR2: Y. Yamamoto et al., "Roundoff error analysis of the CholeskyQR2 algorithm", ETNA 44,
// 2015; the second pass only when the first one's κ calls for it), which reads the tall blocks a
// few times instead of k² times, with the columns scaled to unit M-norm first so that the very
// different eigenvalue scales of the columns do not matter;
// blocks whose columns are too close to dependent for it (the first step from the random start)
// fall back to modified Gram–Schmidt in two passes. Column j converges at the rate λ_j / λ_{k+1} per step, at least
// as fast as the one-vector-at-a-time deflated iteration, and one block solve costs much less than k
// single solves (the factor is read once).

#include "geometrycentral/numerical/linear_solvers.h"

#include "geometrycentral/numerical/linear_algebra_utilities.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <complex>
#include <random>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace geometrycentral {
namespace {

constexpr size_t kMaxTolIterations = 10000;
constexpr std::uint64_t kStartSeed = 0x6d65736871ull; // fixed: reproducible start vectors

template <typename T>
using RealOf = typename Eigen::NumTraits<T>::Real;

template <typename T>
void checkPencil(const std::string& who, const SparseMatrix<T>& E, const SparseMatrix<T>& M) {
  if (E.rows() != E.cols() || M.rows() != M.cols() || E.rows() != M.rows()) {
    throw std::logic_error(who + ": energy (" + std::to_string(E.rows()) + "×" + std::to_string(E.cols()) +
                           ") and mass (" + std::to_string(M.rows()) + "×" + std::to_string(M.cols()) +
                           ") matrices must be square and of the same size");
  }
  if (E.rows() == 0) throw std::logic_error(who + ": matrices are empty");
}

// N×k pseudo-random entries, uniform in [-1, 1] (real and imaginary parts for complex T).
template <typename T>
DenseMatrix<T> randomStart(Eigen::Index N, Eigen::Index k, std::uint64_t seed = kStartSeed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1., 1.);
  DenseMatrix<T> X(N, k);
  for (Eigen::Index j = 0; j < k; j++) {
    for (Eigen::Index i = 0; i < N; i++) {
      if constexpr (Eigen::NumTraits<T>::IsComplex) {
        double re = u(rng);
        X(i, j) = T(re, u(rng));
      } else {
        X(i, j) = static_cast<T>(u(rng));
      }
    }
  }
  return X;
}

// ‖x‖_M = sqrt(|xᴴ M x|) from x and Mx.
template <typename T, typename A, typename B>
double massNorm(const A& x, const B& Mx) {
  return std::sqrt(std::abs(static_cast<std::complex<double>>(x.dot(Mx))));
}

template <typename T>
void throwMassNotDefinite(const std::string& who) {
  throw std::runtime_error(who + ": xᴴ M x is zero or not finite; the mass matrix must be positive definite");
}

// Scales x (with Mx) to ‖x‖_M = 1.
template <typename T>
void massNormalize(const std::string& who, Vector<T>& x, const SparseMatrix<T>& M) {
  Vector<T> Mx = M * x;
  double s = massNorm<T>(x, Mx);
  if (!(s > 0) || !std::isfinite(s)) throwMassNotDefinite<T>(who);
  x /= static_cast<RealOf<T>>(s);
}

// The tall N×k blocks are processed by row blocks of this height: each product sums block by block
// in a fixed order (the result does not depend on the thread count) while the block is in cache.
constexpr Eigen::Index kRowBlock = 2048;

// Aᴴ B for tall A and B of the same height: per row block and column of B, one matrix–vector
// product (vectorised, never threaded by Eigen).
template <typename T>
DenseMatrix<T> tallInnerProducts(const DenseMatrix<T>& A, const DenseMatrix<T>& B) {
  DenseMatrix<T> G = DenseMatrix<T>::Zero(A.cols(), B.cols());
  for (Eigen::Index r = 0; r < A.rows(); r += kRowBlock) {
    const Eigen::Index h = std::min(kRowBlock, A.rows() - r);
    for (Eigen::Index j = 0; j < B.cols(); j++) {
      G.col(j).noalias() += A.middleRows(r, h).adjoint() * B.col(j).segment(r, h);
    }
  }
  return G;
}

// out = A S for tall A and a small square S (out keeps its storage when it has A's shape): per row
// block and column of S, one matrix–vector product.
template <typename T>
void tallTimesSmall(const DenseMatrix<T>& A, const DenseMatrix<T>& S, DenseMatrix<T>& out) {
  out.resize(A.rows(), S.cols());
  for (Eigen::Index r = 0; r < A.rows(); r += kRowBlock) {
    const Eigen::Index h = std::min(kRowBlock, A.rows() - r);
    for (Eigen::Index j = 0; j < S.cols(); j++) {
      out.col(j).segment(r, h).noalias() = A.middleRows(r, h) * S.col(j);
    }
  }
}

// One Cholesky QR pass, computed but not applied: with D = diag(G)^(-1/2) for G = Yᴴ M Y and
// D G D = Uᴴ U (U upper triangular), Y · transform for transform = D U⁻¹ is M-orthonormal up to
// rounding of order ε κ(U)², κ(U) = κ(Y D). Returns κ(U) (from its singular values), or 0 when G
// has a non-positive or non-finite diagonal or U's smallest pivot is below 1e-6 (κ above ~1e6: two
// passes would not reach working precision).
template <typename T>
double choleskyQrTransform(const DenseMatrix<T>& Y, const DenseMatrix<T>& MY, DenseMatrix<T>& transform) {
  const Eigen::Index k = Y.cols();
  DenseMatrix<T> G = tallInnerProducts(Y, MY);
  Vector<T> d(k);
  for (Eigen::Index j = 0; j < k; j++) {
    const double g = std::real(static_cast<std::complex<double>>(G(j, j)));
    if (!(g > 0) || !std::isfinite(g)) return 0;
    d(j) = static_cast<T>(1 / std::sqrt(g));
  }
  G = d.asDiagonal() * G * d.asDiagonal();
  G = (0.5 * (G + G.adjoint())).eval();
  Eigen::LLT<DenseMatrix<T>> cholesky(G);
  if (cholesky.info() != Eigen::Success) return 0;
  DenseMatrix<T> U = cholesky.matrixU();
  for (Eigen::Index j = 0; j < k; j++) {
    if (!(std::abs(U(j, j)) >= 1e-6)) return 0;
  }
  const auto sigma = Eigen::JacobiSVD<DenseMatrix<T>>(U).singularValues();
  transform = d.asDiagonal() * U.template triangularView<Eigen::Upper>().solve(DenseMatrix<T>::Identity(k, k));
  return static_cast<double>(sigma(0) / sigma(k - 1));
}

// Y ← Y S and MY ← MY S.
template <typename T>
void transformBlocks(DenseMatrix<T>& Y, DenseMatrix<T>& MY, const DenseMatrix<T>& S, DenseMatrix<T>& scratch) {
  tallTimesSmall(Y, S, scratch);
  Y.swap(scratch);
  tallTimesSmall(MY, S, scratch);
  MY.swap(scratch);
}

// A Cholesky QR pass whose κ(U) is at most this leaves Y M-orthonormal to ~κ² ε ≈ 1e-14; a second
// pass (CholeskyQR2) is made only above it. In the subspace iteration, Y = E⁻¹ M X of M-orthonormal
// Ritz vectors X is nearly M-orthogonal once the columns have converged in direction, so most steps
// need one pass.
constexpr double kOnePassCondition = 8;

// The orthonormalising transform of Y, as few tall products as it takes: on return Y · pending is
// M-orthonormal, with the first of two Cholesky QR passes applied to Y and MY when one pass is not
// enough (applied · pending is then the transform of the Y given). Returns false when the columns
// are too close to dependent for Cholesky QR (Y and MY as given, or after the first pass).
template <typename T>
bool orthonormalizingTransform(DenseMatrix<T>& Y, DenseMatrix<T>& MY, DenseMatrix<T>& applied,
                               DenseMatrix<T>& pending, DenseMatrix<T>& scratch) {
  applied = DenseMatrix<T>::Identity(Y.cols(), Y.cols());
  const double condition = choleskyQrTransform(Y, MY, pending);
  if (!(condition > kOnePassCondition)) return condition > 0;
  transformBlocks(Y, MY, pending, scratch);
  applied = pending;
  return choleskyQrTransform(Y, MY, pending) > 0;
}

// Makes the columns of Y M-orthonormal in place by modified Gram–Schmidt, keeping MY = M Y. A
// column that is numerically in the span of the previous ones (less than 1e-12 of its M-norm left after the projections, so that
// what is left is mostly rounding) is replaced by a fresh pseudo-random one and orthonormalised.
template <typename T>
void gramSchmidt(const std::string& who, DenseMatrix<T>& Y, DenseMatrix<T>& MY, const SparseMatrix<T>& M) {
  const Eigen::Index k = Y.cols();
  for (Eigen::Index j = 0; j < k; j++) {
    for (int attempt = 0;; attempt++) {
      double before = massNorm<T>(Y.col(j), MY.col(j));
      for (int pass = 0; pass < 2; pass++) {
        for (Eigen::Index i = 0; i < j; i++) {
          T c = Y.col(i).dot(MY.col(j)); // ⟨y_i, y_j⟩_M, y_i already M-unit
          Y.col(j) -= c * Y.col(i);
          MY.col(j) -= c * MY.col(i);
        }
      }
      double after = massNorm<T>(Y.col(j), MY.col(j));
      if (!std::isfinite(before)) throwMassNotDefinite<T>(who);
      if (after > 1e-12 * before && after > 0) {
        Y.col(j) /= static_cast<RealOf<T>>(after);
        MY.col(j) /= static_cast<RealOf<T>>(after);
        break;
      }
      if (attempt == 3) throwMassNotDefinite<T>(who);
      Y.col(j) = randomStart<T>(Y.rows(), 1, kStartSeed + 1 + 4 * j + attempt).col(0);
      MY.col(j) = M * Y.col(j);
    }
  }
}

// Makes the columns of Y M-orthonormal in place, keeping MY = M Y: one or two Cholesky QR passes, or
// Gram–Schmidt where the columns are too close to dependent for them.
template <typename T>
void massOrthonormalize(const std::string& who, DenseMatrix<T>& Y, DenseMatrix<T>& MY, const SparseMatrix<T>& M,
                        DenseMatrix<T>& scratch) {
  DenseMatrix<T> applied, pending;
  if (orthonormalizingTransform(Y, MY, applied, pending, scratch)) {
    transformBlocks(Y, MY, pending, scratch);
  } else {
    gramSchmidt(who, Y, MY, M);
  }
}

// The block iteration shared by the fixed-count and the tolerance variants: runs steps until
// done(X) says so (X M-orthonormal Ritz vectors, ascending Ritz values).
template <typename T, typename Done>
std::vector<Vector<T>> subspaceIteration(const std::string& who, SparseMatrix<T>& E, SparseMatrix<T>& M, size_t k,
                                         Done done) {
  checkPencil(who, E, M);
  const Eigen::Index N = E.rows();
  if (k == 0 || k > static_cast<size_t>(N)) {
    throw std::logic_error(who + ": kEigenvalues = " + std::to_string(k) + " must be between 1 and the size " +
                           std::to_string(N));
  }
  PositiveDefiniteSolver<T> solver(E);
  try {
    checkHermitian(M);
  } catch (const std::logic_error& e) {
    throw std::logic_error(who + ": mass matrix: " + e.what());
  }

  // The N×k blocks are allocated once; the small products are matrix–vector products over row
  // blocks: Eigen's blocked GEMM would run on OpenMP threads, whose sums depend on the thread count,
  // and costs more than it saves at k ≤ ~50. Each step: Y = E⁻¹ M X; H = Yᴴ E Y taken as Yᴴ (M X),
  // the right-hand side just solved (K. J. Bathe, E. L. Wilson, "Solution methods for eigenvalue
  // problems in structural mechanics", IJNME 6, 1973: no product with E); the transform T that makes
  // Y M-orthonormal; the Ritz rotation V of Tᴴ H T; then X = Y T V and M X = (M Y) T V, in one tall
  // product each.
  DenseMatrix<T> X = randomStart<T>(N, k);
  DenseMatrix<T> MX(N, k), Y(N, k), MY(N, k), scratch(N, k);
  DenseMatrix<T> applied, pending;
  MX.noalias() = M * X;
  massOrthonormalize(who, X, MX, M, scratch);
  for (size_t step = 0; !done(X, step); step++) {
    solver.solve(Y, MX);
    const DenseMatrix<T> K = tallInnerProducts(Y, MX);
    MY.noalias() = M * Y;
    DenseMatrix<T> H;
    if (orthonormalizingTransform(Y, MY, applied, pending, scratch)) {
      const DenseMatrix<T> transform = applied * pending;
      H = transform.adjoint() * K * transform;
    } else { // Gram–Schmidt's replaced columns have no transform: E Y directly
      gramSchmidt(who, Y, MY, M);
      pending = DenseMatrix<T>::Identity(k, k);
      scratch.noalias() = E * Y;
      H = tallInnerProducts(Y, scratch);
    }
    H = (0.5 * (H + H.adjoint())).eval();
    Eigen::SelfAdjointEigenSolver<DenseMatrix<T>> ritz(H);
    if (ritz.info() != Eigen::Success) throw std::runtime_error(who + ": Rayleigh–Ritz eigensolver failed");
    const DenseMatrix<T> rotation = pending * ritz.eigenvectors();
    tallTimesSmall(Y, rotation, X);
    tallTimesSmall(MY, rotation, MX);
  }
  std::vector<Vector<T>> out(k);
  for (size_t j = 0; j < k; j++) out[j] = X.col(j);
  return out;
}

} // namespace

template <typename T>
std::vector<Vector<T>> smallestKEigenvectorsPositiveDefinite(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix,
                                                             size_t kEigenvalues, size_t nIterations) {
  return subspaceIteration("smallestKEigenvectorsPositiveDefinite", energyMatrix, massMatrix, kEigenvalues,
                           [&](const DenseMatrix<T>&, size_t step) { return step >= nIterations; });
}

template <typename T>
std::vector<Vector<T>> smallestKEigenvectorsPositiveDefiniteTol(SparseMatrix<T>& energyMatrix,
                                                                SparseMatrix<T>& massMatrix, size_t kEigenvalues,
                                                                double tol) {
  const std::string who = "smallestKEigenvectorsPositiveDefiniteTol";
  return subspaceIteration(who, energyMatrix, massMatrix, kEigenvalues, [&](const DenseMatrix<T>& X, size_t step) {
    if (step > 0) { // the start block is not yet an eigenvector estimate
      bool converged = true;
      for (Eigen::Index j = 0; j < X.cols() && converged; j++) {
        converged = eigenvectorResidual<T>(energyMatrix, massMatrix, X.col(j)) <= tol;
      }
      if (converged) return true;
    }
    if (step >= kMaxTolIterations) {
      throw std::runtime_error(who + ": no convergence to tol = " + std::to_string(tol) + " in " +
                               std::to_string(kMaxTolIterations) + " iterations");
    }
    return false;
  });
}

template <typename T>
Vector<T> smallestEigenvectorPositiveDefinite(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix,
                                              size_t nIterations) {
  return subspaceIteration("smallestEigenvectorPositiveDefinite", energyMatrix, massMatrix, 1,
                           [&](const DenseMatrix<T>&, size_t step) { return step >= nIterations; })[0];
}

// Power iteration x ← unit_M(solver⁻¹ (applied · x)) from the fixed start, nIterations times.
template <typename T, typename SolverT>
Vector<T> powerIteration(const std::string& who, SolverT& solver, const SparseMatrix<T>& applied,
                         const SparseMatrix<T>& massMatrix, size_t nIterations) {
  Vector<T> x = randomStart<T>(applied.rows(), 1).col(0);
  massNormalize(who, x, massMatrix);
  for (size_t i = 0; i < nIterations; i++) {
    x = solver.solve(applied * x);
    massNormalize(who, x, massMatrix);
  }
  return x;
}

// Inverse iteration on E x = λ M x: converges to the eigenvector of the smallest |λ|.
template <typename T>
Vector<T> smallestEigenvectorSquare(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix, size_t nIterations) {
  const std::string who = "smallestEigenvectorSquare";
  checkPencil(who, energyMatrix, massMatrix);
  SquareSolver<T> solver(energyMatrix);
  return powerIteration(who, solver, massMatrix, massMatrix, nIterations);
}

// Power iteration on M⁻¹ E: converges to the eigenvector of the largest |λ|.
template <typename T>
Vector<T> largestEigenvector(SparseMatrix<T>& energyMatrix, SparseMatrix<T>& massMatrix, size_t nIterations) {
  const std::string who = "largestEigenvector";
  checkPencil(who, energyMatrix, massMatrix);
  PositiveDefiniteSolver<T> solver(massMatrix);
  return powerIteration(who, solver, energyMatrix, massMatrix, nIterations);
}

template <typename T>
double eigenvectorResidual(const SparseMatrix<T>& energyMatrix, const SparseMatrix<T>& massMatrix, const Vector<T>& v) {
  checkPencil("eigenvectorResidual", energyMatrix, massMatrix);
  if (v.rows() != energyMatrix.rows()) {
    throw std::logic_error("eigenvectorResidual: vector has length " + std::to_string(v.rows()) + ", expected " +
                           std::to_string(energyMatrix.rows()));
  }
  Vector<T> Ev = energyMatrix * v;
  T lambda = v.dot(Ev);
  Vector<T> r = Ev - lambda * (massMatrix * v);
  return massNorm<T>(r, Vector<T>(massMatrix * r));
}

#define MESHQ_INSTANTIATE_EIGENPROBLEMS(T)                                                                             \
  template Vector<T> smallestEigenvectorPositiveDefinite(SparseMatrix<T>&, SparseMatrix<T>&, size_t);                  \
  template std::vector<Vector<T>> smallestKEigenvectorsPositiveDefinite(SparseMatrix<T>&, SparseMatrix<T>&, size_t,    \
                                                                        size_t);                                       \
  template std::vector<Vector<T>> smallestKEigenvectorsPositiveDefiniteTol(SparseMatrix<T>&, SparseMatrix<T>&, size_t, \
                                                                           double);                                    \
  template Vector<T> smallestEigenvectorSquare(SparseMatrix<T>&, SparseMatrix<T>&, size_t);                            \
  template Vector<T> largestEigenvector(SparseMatrix<T>&, SparseMatrix<T>&, size_t);                                   \
  template double eigenvectorResidual(const SparseMatrix<T>&, const SparseMatrix<T>&, const Vector<T>&);
MESHQ_INSTANTIATE_EIGENPROBLEMS(float)
MESHQ_INSTANTIATE_EIGENPROBLEMS(double)
MESHQ_INSTANTIATE_EIGENPROBLEMS(std::complex<double>)
#undef MESHQ_INSTANTIATE_EIGENPROBLEMS

} // namespace geometrycentral
