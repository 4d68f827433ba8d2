#pragma once
// What every benchmark here shares: manual timing of only the call under test (setup and teardown
// stay outside; wall-clock time, plus the CPU time as a counter), exceptions (e.g. "not
// implemented yet") turned into skipped benchmarks, and one configuration (manual time,
// milliseconds, a fixed iteration count or a minimum time per repetition).

#include "bench_meshes.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <exception>
#include <string>

namespace bench {

// Times work() as this iteration's (wall-clock) time, and adds the process CPU time it used to
// the counter cpu_ms (per iteration). With one thread the CPU time is the work itself even when
// other processes compete for the cores; with several it also counts the threads' waiting.
template <typename Work>
void timeIteration(benchmark::State& state, Work&& work) {
  timespec cpuStart, cpuEnd;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpuStart);
  auto start = std::chrono::steady_clock::now();
  work();
  auto end = std::chrono::steady_clock::now();
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpuEnd);
  state.SetIterationTime(std::chrono::duration<double>(end - start).count());
  benchmark::Counter& cpu = state.counters["cpu_ms"];
  cpu.flags = benchmark::Counter::kAvgIterations;
  cpu.value += (cpuEnd.tv_sec - cpuStart.tv_sec) * 1e3 + (cpuEnd.tv_nsec - cpuStart.tv_nsec) * 1e-6;
}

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
