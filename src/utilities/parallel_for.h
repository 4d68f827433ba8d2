#pragma once
// MESHQ_PARALLEL_FOR(n): the OpenMP pragma for a loop of n independent iterations (static
// schedule, so each thread owns one contiguous block). Loops of fewer than
// kMinParallelIterations iterations run serially: waking the thread team costs more than such a
// loop saves, and far more when other processes occupy the cores.

#include <cstddef>

namespace geometrycentral {
constexpr size_t kMinParallelIterations = 20000;
} // namespace geometrycentral

#define MESHQ_PRAGMA(text) _Pragma(#text)
#define MESHQ_PARALLEL_FOR(n)                                                                                          \
  MESHQ_PRAGMA(omp parallel for schedule(static) if (static_cast<size_t>(n) >= ::geometrycentral::kMinParallelIterations))
