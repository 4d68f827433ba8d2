#pragma once
// MESHQ_PARALLEL_FOR(n): the OpenMP pragma for a loop of n independent iterations. Loops of fewer
// than kMinParallelIterations iterations run serially: waking the thread team costs more than such
// a loop saves, and far more when other processes occupy the cores.
//
// Threads take chunks of kParallelChunk consecutive iterations as they become free
// (MESHQ_OMP_FOR_CHUNKS inside a parallel region): on a shared machine a thread whose core is
// taken by another process then does fewer chunks, where a static split would make the loop as
// slow as its slowest half. The only reductions across iterations are exact (the mesh checks take
// the min of a problem index), so the results do not depend on the schedule.

#include <cstddef>

namespace geometrycentral {
constexpr size_t kMinParallelIterations = 20000;
constexpr size_t kParallelChunk = 4096;
} // namespace geometrycentral

#define MESHQ_PRAGMA(text) _Pragma(#text)
#define MESHQ_PARALLEL_FOR(n)                                                                                          \
  MESHQ_PRAGMA(omp parallel for schedule(dynamic, ::geometrycentral::kParallelChunk)                                                                \
                   if (static_cast<size_t>(n) >= ::geometrycentral::kMinParallelIterations))
// MESHQ_PARALLEL_FOR_BLOCKS(n, block): the same for a loop over the blocks of `block` consecutive
// items out of n (block divides kParallelChunk), in chunks of the same kParallelChunk items.
#define MESHQ_PARALLEL_FOR_BLOCKS(n, block)                                                                            \
  MESHQ_PRAGMA(omp parallel for schedule(dynamic, ::geometrycentral::kParallelChunk / (block))                         \
                   if (static_cast<size_t>(n) >= ::geometrycentral::kMinParallelIterations))
#define MESHQ_OMP_FOR_CHUNKS MESHQ_PRAGMA(omp for schedule(dynamic, ::geometrycentral::kParallelChunk))
