// What the machine itself allows two threads to gain, measured beside the kernels (meshq build
// only; the thread count is the run's --threads). Both loops are embarrassingly parallel over
// preallocated arrays of one value per corner of the mesh, so their 1T / 2T ratio is the ceiling
// any kernel's 2-thread speed-up can reach here:
//   machine/compute  θ_i = acos(x_i), arithmetic-bound (the inner step of cornerAngles)
//   machine/stream   y_i = 2 x_i, memory-bound (the shape of the cheap per-element kernels)

#include "machine_ceiling.h"

#include "bench_support.h"

#include <cmath>
#include <vector>

namespace bench {
namespace {

template <typename Body>
void benchParallelLoop(benchmark::State& state, const std::string& meshName, Body body) {
  const size_t n = 3 * benchMesh(meshName).soup.nFaces();
  state.counters["faces"] = static_cast<double>(n / 3);
  std::vector<double> x(n), y(n);
  for (size_t i = 0; i < n; i++) x[i] = std::cos(1e-6 * static_cast<double>(i));
  for (auto _ : state) {
    timeIteration(state, [&] {
#pragma omp parallel for schedule(static)
      for (long long i = 0; i < static_cast<long long>(n); i++) y[i] = body(x[i]);
    });
    benchmark::DoNotOptimize(y.data());
  }
}

} // namespace

void registerMachineCeilingBenchmarks(const std::string& meshName) {
  addBenchmark("machine/compute/" + meshName,
               [=](benchmark::State& s) { benchParallelLoop(s, meshName, [](double v) { return std::acos(v); }); });
  addBenchmark("machine/stream/" + meshName,
               [=](benchmark::State& s) { benchParallelLoop(s, meshName, [](double v) { return 2. * v; }); });
}

} // namespace bench
