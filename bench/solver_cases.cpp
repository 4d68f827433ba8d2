#include "solver_cases.h"

#include "bench_meshes.h"
#include "bench_support.h"

#include "geometrycentral/numerical/linear_solvers.h"

#include <memory>

namespace bench {

SolverInputs& solverInputs(const std::string& meshName) {
  static std::string cachedName;
  static std::unique_ptr<SolverInputs> cached;
  if (!cached || cachedName != meshName) {
    cached.reset();
    BenchMesh& mesh = benchMesh(meshName);
    VertexPositionGeometry geometry(mesh.mesh(true), mesh.positions(true));
    geometry.requireCotanLaplacian();
    geometry.requireVertexLumpedMassMatrix();
    cached = std::make_unique<SolverInputs>();
    cached->M = geometry.vertexLumpedMassMatrix;
    cached->A = geometry.cotanLaplacian + 1e-8 * cached->M;
    cached->A.makeCompressed();
    Vector<double> z(mesh.positions(true).size());
    for (size_t i = 0; i < mesh.positions(true).size(); i++) z[i] = mesh.positions(true)[i].z;
    cached->rhs = cached->M * z;
    cachedName = meshName;
  }
  return *cached;
}

namespace {

void setCounters(benchmark::State& state, const std::string& meshName, const SolverInputs& in) {
  state.counters["faces"] = static_cast<double>(benchMesh(meshName).soup.nFaces());
  state.counters["rows"] = static_cast<double>(in.A.rows());
}

} // namespace

void registerSolverBenchmarks(const std::string& meshName) {
  const std::string suffix = "/" + meshName;
  addBenchmark("solver/factor-solve" + suffix, [=](benchmark::State& state) {
    SolverInputs& in = solverInputs(meshName);
    setCounters(state, meshName, in);
    for (auto _ : state) {
      Vector<double> x;
      timeIteration(state, [&] {
        PositiveDefiniteSolver<double> solver(in.A);
        solver.solve(x, in.rhs);
      });
      state.counters["residual"] = residual(in.A, x, in.rhs);
    }
  });
  addBenchmark("solver/resolve" + suffix, [=](benchmark::State& state) {
    SolverInputs& in = solverInputs(meshName);
    setCounters(state, meshName, in);
    PositiveDefiniteSolver<double> solver(in.A);
    Vector<double> x;
    solver.solve(x, in.rhs);
    for (auto _ : state) {
      timeIteration(state, [&] { solver.solve(x, in.rhs); });
    }
    state.counters["residual"] = residual(in.A, x, in.rhs);
  });
  addBenchmark("solver/eigenvectors-10" + suffix, [=](benchmark::State& state) {
    SolverInputs& in = solverInputs(meshName);
    setCounters(state, meshName, in);
    for (auto _ : state) {
      std::vector<Vector<double>> v;
      timeIteration(state, [&] { v = smallestKEigenvectorsPositiveDefinite(in.A, in.M, 10); });
      double worst = 0;
      for (const Vector<double>& x : v) worst = std::max(worst, eigenvectorResidual(in.A, in.M, x));
      state.counters["maxEigenResidual"] = worst;
      state.counters["lambda9"] = v.back().dot(in.A * v.back());
    }
  });
}

} // namespace bench
