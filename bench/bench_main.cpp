// The benchmark suite's entry point. Options of its own (before Google Benchmark's --benchmark_*):
//   --meshes=a,b,...   mesh names (generated dir, then ../shared/meshes) or paths without ".obj"
//   --iterations=N     iterations per repetition (default 1); 0: as many as --min-time needs
//   --min-time=S       timed seconds per repetition with --iterations=0 (default 0.05)
//   --threads=N        meshq only: setNumThreads(N) (default: OMP_NUM_THREADS or all cores)
//   --no-bare          meshq only: leave out the bare-array baselines
//   --generated-mesh-dir=D, --shared-mesh-dir=D
// The context of the JSON output records the implementation, the thread count and the allocator
// setting (GLIBC_TUNABLES).

#include "bench_cases.h"
#include "bench_meshes.h"
#include "mutation_cases.h"
#include "robust_cases.h"
#include "solver_cases.h"

#ifdef MESHQ_BENCH_MESHQ
#include "bare/bare_benchmarks.h"
#include "bare/bare_solvers.h"
#include "machine_ceiling.h"
#endif

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::vector<std::string> splitCommas(const std::string& list) {
  std::vector<std::string> out;
  std::istringstream in(list);
  for (std::string item; std::getline(in, item, ',');) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// Consumes the suite's own options, leaving Google Benchmark's in argv.
void parseOwnOptions(int& argc, char** argv) {
  bench::BenchSettings& s = bench::settings();
  int kept = 1;
  for (int i = 1; i < argc; i++) {
    std::string arg = argv[i];
    auto value = [&](const char* option) -> const char* {
      size_t n = std::strlen(option);
      return arg.compare(0, n, option) == 0 ? argv[i] + n : nullptr;
    };
    if (const char* meshes = value("--meshes=")) {
      s.meshes = splitCommas(meshes);
    } else if (const char* iterations = value("--iterations=")) {
      s.iterations = std::atoi(iterations);
    } else if (const char* minTime = value("--min-time=")) {
      s.minTime = std::atof(minTime);
    } else if (const char* threads = value("--threads=")) {
      s.threads = std::atoi(threads);
    } else if (arg == "--no-bare") {
      s.bareBaselines = false;
    } else if (const char* generated = value("--generated-mesh-dir=")) {
      s.generatedMeshDir = generated;
    } else if (const char* shared = value("--shared-mesh-dir=")) {
      s.sharedMeshDir = shared;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
}

} // namespace

int main(int argc, char** argv) {
  parseOwnOptions(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  bench::BenchSettings& s = bench::settings();
  int threads = 1;
#ifdef MESHQ_BENCH_MESHQ
  if (s.threads != 0) geometrycentral::setNumThreads(s.threads);
  threads = geometrycentral::getNumThreads();
#else
  if (s.threads > 1) std::cerr << "--threads ignored: geometry-central is single-threaded\n";
#endif
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  benchmark::AddCustomContext("implementation", bench::implementationName());
  benchmark::AddCustomContext("threads", std::to_string(threads));
  benchmark::AddCustomContext("allocator", tunables ? std::string("GLIBC_TUNABLES=") + tunables : "default");

  for (const std::string& mesh : s.meshes) {
    bench::registerMeshBenchmarks(mesh);
    bench::registerSolverBenchmarks(mesh);
    bench::registerMutationBenchmarks(mesh);
    bench::registerRobustBenchmarks(mesh);
#ifdef MESHQ_BENCH_MESHQ
    if (s.bareBaselines) {
      bench::registerBareBenchmarks(mesh);
      bench::registerBareSolverBenchmarks(mesh);
      bench::registerBareMutationBenchmarks(mesh);
      bench::registerBareRobustBenchmarks(mesh);
    }
    bench::registerMachineCeilingBenchmarks(mesh);
#endif
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
