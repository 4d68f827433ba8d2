// bare-solver/{factor-solve,resolve,eigenvectors-10}: CHOLMOD called directly on the same matrices
// as the solver/ cases (bench/solver_cases.h): cholmod_analyze + cholmod_factorize + cholmod_solve
// with CHOLMOD's defaults, the matrix's upper triangle read in place. The eigenvectors are the
// textbook subspace iteration around it (Saad 2011, §5.2), 50 steps on 10 vectors from the same
// start as meshq: X ← A⁻¹ M X (one solve of 10 right-hand sides), M-orthonormalised by a Cholesky
// factor of Xᵀ M X, rotated to the Ritz vectors of Xᵀ A X; Eigen's dense products. meshq build
// with SuiteSparse only.

#include "bare/bare_solvers.h"

#ifdef MESHQ_BENCH_HAVE_SUITESPARSE

#include "bench_meshes.h"
#include "bench_support.h"
#include "solver_cases.h"

#include "geometrycentral/numerical/linear_solvers.h" // eigenvectorResidual, for the counters only

#include <cholmod.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

namespace bench {
namespace {

// One CHOLMOD session: the factor of A and the solve of A x = b.
class BareCholmod {
public:
  explicit BareCholmod(const SparseMatrix<double>& A) : n(A.rows()) {
    cholmod_start(&common);
    cholmod_sparse s{};
    s.nrow = A.rows();
    s.ncol = A.cols();
    s.nzmax = A.nonZeros();
    s.p = const_cast<int*>(A.outerIndexPtr());
    s.i = const_cast<int*>(A.innerIndexPtr());
    s.x = const_cast<double*>(A.valuePtr());
    s.stype = 1;
    s.itype = CHOLMOD_INT;
    s.xtype = CHOLMOD_REAL;
    s.dtype = CHOLMOD_DOUBLE;
    s.packed = 1;
    factor = cholmod_analyze(&s, &common);
    if (factor == nullptr || !cholmod_factorize(&s, factor, &common) || common.status != CHOLMOD_OK) {
      throw std::runtime_error("bare CHOLMOD factorisation failed");
    }
  }
  ~BareCholmod() {
    cholmod_free_factor(&factor, &common);
    cholmod_finish(&common);
  }
  void solve(const Vector<double>& b, Vector<double>& x) {
    DenseMatrix<double> X;
    solve(DenseMatrix<double>(b), X);
    x = X.col(0);
  }
  void solve(const DenseMatrix<double>& b, DenseMatrix<double>& x) {
    cholmod_dense B{};
    B.nrow = n;
    B.ncol = b.cols();
    B.nzmax = n * b.cols();
    B.d = n;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, factor, &B, &common);
    if (X == nullptr) throw std::runtime_error("bare CHOLMOD solve failed");
    x = Eigen::Map<DenseMatrix<double>>(static_cast<double*>(X->x), n, b.cols());
    cholmod_free_dense(&X, &common);
  }

private:
  Eigen::Index n;
  cholmod_common common;
  cholmod_factor* factor = nullptr;
};

// The k eigenvectors of A x = λ M x of smallest λ after `steps` steps of subspace iteration.
std::vector<Vector<double>> bareSubspaceIteration(const SparseMatrix<double>& A, const SparseMatrix<double>& M,
                                                  Eigen::Index k, int steps) {
  BareCholmod cholmod(A);
  std::mt19937_64 rng(0x6d65736871ull);
  std::uniform_real_distribution<double> u(-1., 1.);
  DenseMatrix<double> X(A.rows(), k), Y;
  for (Eigen::Index j = 0; j < k; j++) {
    for (Eigen::Index i = 0; i < A.rows(); i++) X(i, j) = u(rng);
  }
  auto orthonormalize = [&](DenseMatrix<double>& Z) {
    const DenseMatrix<double> G = Z.transpose() * (M * Z);
    const DenseMatrix<double> R = Eigen::LLT<DenseMatrix<double>>(G).matrixU();
    Z = R.triangularView<Eigen::Upper>().solve<Eigen::OnTheRight>(Z);
  };
  orthonormalize(X);
  for (int step = 0; step < steps; step++) {
    cholmod.solve(DenseMatrix<double>(M * X), Y);
    orthonormalize(Y);
    Eigen::SelfAdjointEigenSolver<DenseMatrix<double>> ritz(Y.transpose() * (A * Y));
    X = Y * ritz.eigenvectors();
  }
  std::vector<Vector<double>> out;
  for (Eigen::Index j = 0; j < k; j++) out.push_back(X.col(j));
  return out;
}

} // namespace

void registerBareSolverBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("bare-solver/factor-solve" + suffix, [=](benchmark::State& state) {
    const SolverInputs& sys = solverInputs(meshName);
    state.counters["rows"] = static_cast<double>(sys.A.rows());
    for (auto _ : state) {
      Vector<double> x;
      timeIteration(state, [&] { BareCholmod(sys.A).solve(sys.rhs, x); });
      state.counters["residual"] = (sys.A * x - sys.rhs).norm();
    }
  });
  addBenchmark("bare-solver/resolve" + suffix, [=](benchmark::State& state) {
    const SolverInputs& sys = solverInputs(meshName);
    state.counters["rows"] = static_cast<double>(sys.A.rows());
    BareCholmod cholmod(sys.A);
    Vector<double> x;
    for (auto _ : state) {
      timeIteration(state, [&] { cholmod.solve(sys.rhs, x); });
    }
    state.counters["residual"] = (sys.A * x - sys.rhs).norm();
  });
  addBenchmark("bare-solver/eigenvectors-10" + suffix, [=](benchmark::State& state) {
    SolverInputs& sys = solverInputs(meshName);
    state.counters["rows"] = static_cast<double>(sys.A.rows());
    for (auto _ : state) {
      std::vector<Vector<double>> v;
      timeIteration(state, [&] { v = bareSubspaceIteration(sys.A, sys.M, 10, 50); });
      double worst = 0;
      for (const Vector<double>& x : v) worst = std::max(worst, eigenvectorResidual(sys.A, sys.M, x));
      state.counters["maxEigenResidual"] = worst;
      state.counters["lambda9"] = v.back().dot(sys.A * v.back());
    }
  });
}

} // namespace bench

#else

namespace bench {
void registerBareSolverBenchmarks(const std::string&) {}
} // namespace bench

#endif
