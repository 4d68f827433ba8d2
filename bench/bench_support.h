#pragma once
// What every benchmark here shares: manual timing of only the call under test (setup and teardown
// stay outside), exceptions (e.g. "not implemented yet") turned into skipped benchmarks, and one
// configuration (manual time, milliseconds, the configured minimum time per repetition).

#include "bench_meshes.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <exception>
#include <string>

namespace bench {

template <typename Work>
double secondsOf(Work&& work) {
  auto start = std::chrono::steady_clock::now();
  work();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Registers body(state) under name; an exception skips the benchmark with its message.
template <typename Body>
void addBenchmark(const std::string& name, Body body) {
  benchmark::RegisterBenchmark(name.c_str(),
                               [body](benchmark::State& state) {
                                 try {
                                   body(state);
                                 } catch (const std::exception& e) {
                                   state.SkipWithError(e.what());
                                 }
                               })
      ->UseManualTime()
      ->Unit(benchmark::kMillisecond)
      ->MinTime(settings().minTime);
}

} // namespace bench
