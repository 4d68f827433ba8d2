#pragma once
// What every benchmark here shares: manual timing of only the call under test (setup and teardown
// stay outside; wall-clock time, plus the CPU time as a counter), exceptions (e.g. "not
// implemented yet") turned into skipped benchmarks, and one configuration (manual time,
// milliseconds, a fixed iteration count or a minimum time per repetition).

#include "bench_meshes.h"
#include "time_iteration.h"

#include <benchmark/benchmark.h>

#include <exception>
#include <string>

namespace bench {

// Registers body(state) under name; an exception skips the benchmark with its message.
template <typename Body>
void addBenchmark(const std::string& name, Body body) {
  benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark(name.c_str(), [body](benchmark::State& state) {
    try {
      body(state);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
    }
  });
  b->UseManualTime()->Unit(benchmark::kMillisecond);
  // A fixed count by default: the untimed setup of a cold require (a fresh geometry and its
  // dependencies) would otherwise be repeated until a microsecond kernel fills minTime.
  if (settings().iterations > 0) {
    b->Iterations(settings().iterations);
  } else {
    b->MinTime(settings().minTime);
  }
}

} // namespace bench
