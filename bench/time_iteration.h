#pragma once
// The timing of one benchmark iteration, shared by the suite (bench_support.h) and the peer
// programs (bench/peers/), which link no geometry library of the suite.

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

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

} // namespace bench
