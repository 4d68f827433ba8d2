#pragma once
// BlockScan: exclusive prefix sums of per-item weights, computed in parallel with a result that
// does not depend on the thread count. The items are cut into blocks of kParallelChunk; a first
// parallel pass sums each block, a serial pass turns the block sums into block offsets, and
// forEach() hands every item its offset in a second parallel pass.

#include "utilities/parallel_for.h"

#include <cstddef>
#include <vector>

namespace geometrycentral {
namespace surface {
namespace detail {

template <typename Weight>
class BlockScan {
public:
  // weight(i) for 0 <= i < n; it is called once here and once more in forEach().
  BlockScan(size_t n, Weight weight) : n_(n), weight_(weight), blockOffset_(blockCount() + 1, 0) {
    const size_t nBlocks = blockCount();
#pragma omp parallel for schedule(dynamic, 1) if (n_ >= kMinParallelIterations)
    for (size_t b = 0; b < nBlocks; b++) {
      size_t sum = 0;
      for (size_t i = blockBegin(b); i < blockEnd(b); i++) sum += weight_(i);
      blockOffset_[b + 1] = sum;
    }
    for (size_t b = 0; b < nBlocks; b++) blockOffset_[b + 1] += blockOffset_[b];
  }

  size_t total() const { return blockOffset_.back(); }

  // Calls visit(i, weight(0) + ... + weight(i - 1)) for every item i, in parallel.
  template <typename Visit>
  void forEach(Visit visit) const {
    const size_t nBlocks = blockCount();
#pragma omp parallel for schedule(dynamic, 1) if (n_ >= kMinParallelIterations)
    for (size_t b = 0; b < nBlocks; b++) {
      size_t offset = blockOffset_[b];
      for (size_t i = blockBegin(b); i < blockEnd(b); i++) {
        const size_t w = weight_(i); // before visit(), which may change what weight() reads
        visit(i, offset);
        offset += w;
      }
    }
  }

private:
  size_t blockCount() const { return (n_ + kParallelChunk - 1) / kParallelChunk; }
  size_t blockBegin(size_t b) const { return b * kParallelChunk; }
  size_t blockEnd(size_t b) const { return b + 1 < blockCount() ? (b + 1) * kParallelChunk : n_; }

  size_t n_;
  Weight weight_;
  std::vector<size_t> blockOffset_; // blockCount() + 1
};

} // namespace detail
} // namespace surface
} // namespace geometrycentral
