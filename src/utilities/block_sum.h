#pragma once
// sumInBlocks: Σ x_i for the length scales, in parallel and in an order that does not depend on the
// thread count. The items are cut into blocks of kParallelChunk; each block is summed with four
// interleaved partial sums, s_k = Σ x_{4j+k}, as (s0 + s1) + (s2 + s3), and the block sums are
// added in block order.
// Besides the speed its error bound is smaller than one running sum's: it grows with about
// 1,024 + n / 4,096 additions in a row instead of n. It differs from the reference's running sum
// in the last bits.

#include "utilities/parallel_for.h"

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <vector>

namespace geometrycentral {

inline double sumInBlocks(const double* x, size_t n) {
  const size_t nBlocks = (n + kParallelChunk - 1) / kParallelChunk;
  std::vector<double> blockSum(nBlocks);
  MESHQ_PARALLEL_FOR_BLOCKS(n, kParallelChunk)
  for (size_t b = 0; b < nBlocks; b++) {
    const size_t begin = b * kParallelChunk, end = std::min(n, begin + kParallelChunk);
    double s0 = 0., s1 = 0., s2 = 0., s3 = 0.;
    size_t i = begin;
    for (; i + 4 <= end; i += 4) {
      s0 += x[i];
      s1 += x[i + 1];
      s2 += x[i + 2];
      s3 += x[i + 3];
    }
    for (; i < end; i++) s0 += x[i]; // the last block's remainder
    blockSum[b] = (s0 + s1) + (s2 + s3);
  }
  return std::accumulate(blockSum.begin(), blockSum.end(), 0.);
}

} // namespace geometrycentral
