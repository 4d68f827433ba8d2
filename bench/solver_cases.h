#pragma once
// The sparse-solver benchmarks of one mesh, on A = cotanLaplacian + 1e-8 · vertexLumpedMassMatrix
// (assembled untimed), through numerical/linear_solvers.h, so they build against meshq and against
// geometry-central alike:
//   solver/factor-solve        PositiveDefiniteSolver(A) then one solve: a fresh solve
//   solver/resolve             one more solve with the kept factorisation
//   solver/eigenvectors-10     smallestKEigenvectorsPositiveDefinite(A, M, 10), default iterations
// The meshq build adds bare-solver/{factor-solve,resolve} (CHOLMOD called directly on the same A,
// bare/bare_solvers.cpp) when it has SuiteSparse.

#include "bench_api.h"
#include "geometrycentral/numerical/linear_algebra_types.h"

#include <string>

namespace bench {

// A = L + 1e-8 M, M and the right-hand side M·(vertex z coordinate) of the loaded manifold mesh,
// assembled once per mesh; shared with the bare CHOLMOD baseline.
struct SolverInputs {
  SparseMatrix<double> A, M;
  Vector<double> rhs;
};
SolverInputs& solverInputs(const std::string& meshName);

void registerSolverBenchmarks(const std::string& meshName);

} // namespace bench
