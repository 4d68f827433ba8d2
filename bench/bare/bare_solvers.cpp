// bare-solver/{factor-solve,resolve}: CHOLMOD called directly on the same matrix as the solver/
// cases (bench/solver_cases.h): cholmod_analyze + cholmod_factorize + cholmod_solve with CHOLMOD's
// defaults, the matrix's upper triangle read in place. meshq build with SuiteSparse only.

#include "bare/bare_solvers.h"

#ifdef MESHQ_BENCH_HAVE_SUITESPARSE

#include "bench_meshes.h"
#include "bench_support.h"
#include "solver_cases.h"

#include <cholmod.h>

#include <memory>
#include <stdexcept>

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
    cholmod_dense B{};
    B.nrow = n;
    B.ncol = 1;
    B.nzmax = n;
    B.d = n;
    B.x = const_cast<double*>(b.data());
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_dense* X = cholmod_solve(CHOLMOD_A, factor, &B, &common);
    if (X == nullptr) throw std::runtime_error("bare CHOLMOD solve failed");
    x = Eigen::Map<Vector<double>>(static_cast<double*>(X->x), n);
    cholmod_free_dense(&X, &common);
  }

private:
  Eigen::Index n;
  cholmod_common common;
  cholmod_factor* factor = nullptr;
};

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
}

} // namespace bench

#else

namespace bench {
void registerBareSolverBenchmarks(const std::string&) {}
} // namespace bench

#endif
