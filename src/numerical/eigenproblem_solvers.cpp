// Eigenproblems E x = λ M x of numerical/linear_solvers.h, by inverse (or, for the largest
// eigenvalue, direct) iteration on the factorisations of linear_solvers.cpp.
//
// smallestKEigenvectorsPositiveDefinite is block inverse iteration with Rayleigh–Ritz projection
// (subspace iteration; Y. Saad, "Numerical Methods for Large Eigenvalue Problems", 2nd ed., SIAM
// 2011, §5.2): X ← E⁻¹ M X solved for all k columns at once, M-orthonormalised, then rotated to the
// Ritz vectors of the k×k problem Xᴴ E X. The orthonormalisation is Cholesky QR applied twice
// (CholeskyQR2: Y. Yamamoto et al., "Roundoff error analysis of the CholeskyQR2 algorithm", ETNA 44,
// 2015), which reads the tall blocks a few times instead of k² times, with the columns scaled to
// unit M-norm first so that the very different eigenvalue scales of the columns do not matter;
// blocks whose columns are too close to dependent for it (the first step from the random start)
// fall back to modified Gram–Schmidt in two passes. Column j converges at the rate λ_j / λ_{k+1} per step, at least
// as fast as the one-vector-at-a-time deflated iteration, and one block solve costs much less than k
// single solves (the factor is read once).

#include "geometrycentral/numerical/linear_solvers.h"

#include <Eigen/Eigenvalues>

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

// Aᴴ B for tall A and B of the same height.
template <typename T>
DenseMatrix<T> tallInnerProducts(const DenseMatrix<T>& A, const DenseMatrix<T>& B) {
  DenseMatrix<T> G = DenseMatrix<T>::Zero(A.cols(), B.cols());
  for (Eigen::Index r = 0; r < A.rows(); r += kRowBlock) {
    const Eigen::Index h = std::min(kRowBlock, A.rows() - r);
    G.noalias() += A.middleRows(r, h).adjoint().lazyProduct(B.middleRows(r, h));
  }
  return G;
}

// out = A S for tall A and a small square S (out keeps its storage when it has A's shape).
template <typename T>
void tallTimesSmall(const DenseMatrix<T>& A, const DenseMatrix<T>& S, DenseMatrix<T>& out) {
  out.resize(A.rows(), S.cols());
  for (Eigen::Index r = 0; r < A.rows(); r += kRowBlock) {
    const Eigen::Index h = std::min(kRowBlock, A.rows() - r);
    out.middleRows(r, h).noalias() = A.middleRows(r, h).lazyProduct(S);
  }
}

// One Cholesky QR pass: with D = diag(G)^(-1/2) for G = Yᴴ M Y and D G D = Uᴴ U (U upper
// triangular), Y ← Y D U⁻¹ is M-orthonormal up to rounding of order ε κ(Y D)². Returns false and
// leaves Y and MY as they were when G has a non-positive or non-finite diagonal, or when U's smallest
// pivot is below 1e-6 (κ(Y D) above ~1e6: two passes would not reach working precision).
template <typename T>
bool choleskyQrPass(DenseMatrix<T>& Y, DenseMatrix<T>& MY, DenseMatrix<T>& scratch) {
  const Eigen::Index k = Y.cols();
  DenseMatrix<T> G = tallInnerProducts(Y, MY);
  Vector<T> d(k);
  for (Eigen::Index j = 0; j < k; j++) {
    const double g = std::real(static_cast<std::complex<double>>(G(j, j)));
    if (!(g > 0) || !std::isfinite(g)) return false;
    d(j) = static_cast<T>(1 / std::sqrt(g));
  }
  G = d.asDiagonal() * G * d.asDiagonal();
  G = (0.5 * (G + G.adjoint())).eval();
  Eigen::LLT<DenseMatrix<T>> cholesky(G);
  if (cholesky.info() != Eigen::Success) return false;
  DenseMatrix<T> U = cholesky.matrixU();
  for (Eigen::Index j = 0; j < k; j++) {
    if (!(std::abs(U(j, j)) >= 1e-6)) return false;
  }
  const DenseMatrix<T> transform = d.asDiagonal() * U.template triangularView<Eigen::Upper>().solve(
                                                         DenseMatrix<T>::Identity(k, k));
  tallTimesSmall(Y, transform, scratch);
  Y.swap(scratch);
  tallTimesSmall(MY, transform, scratch);
  MY.swap(scratch);
  return true;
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

// Makes the columns of Y M-orthonormal in place, keeping MY = M Y: two Cholesky QR passes, or
// Gram–Schmidt where the columns are too close to dependent for them.
template <typename T>
void massOrthonormalize(const std::string& who, DenseMatrix<T>& Y, DenseMatrix<T>& MY, const SparseMatrix<T>& M,
                        DenseMatrix<T>& scratch) {
  if (choleskyQrPass(Y, MY, scratch) && choleskyQrPass(Y, MY, scratch)) return;
  gramSchmidt(who, Y, MY, M);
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

  // The N×k blocks are allocated once; the small products are coefficient-wise (lazyProduct) over
  // row blocks: Eigen's blocked GEMM would run on OpenMP threads, whose sums depend on the thread
  // count, and costs more than it saves at k ≤ ~50.
  DenseMatrix<T> X = randomStart<T>(N, k);
  DenseMatrix<T> MX(N, k), Y(N, k), MY(N, k), EY(N, k), scratch(N, k);
  MX.noalias() = M * X;
  massOrthonormalize(who, X, MX, M, scratch);
  for (size_t step = 0; !done(X, step); step++) {
    solver.solve(Y, MX);
    MY.noalias() = M * Y;
    massOrthonormalize(who, Y, MY, M, scratch);
    // Rayleigh–Ritz: H = Yᴴ E Y (Hermitian up to rounding), H = V Λ Vᴴ, X = Y V.
    EY.noalias() = E * Y;
    DenseMatrix<T> H = tallInnerProducts(Y, EY);
    H = (0.5 * (H + H.adjoint())).eval();
    Eigen::SelfAdjointEigenSolver<DenseMatrix<T>> ritz(H);
    if (ritz.info() != Eigen::Success) throw std::runtime_error(who + ": Rayleigh–Ritz eigensolver failed");
    tallTimesSmall(Y, ritz.eigenvectors(), X);
    tallTimesSmall(MY, ritz.eigenvectors(), MX);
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
