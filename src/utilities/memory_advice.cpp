#include "geometrycentral/utilities/memory_advice.h"

#include <omp.h>

#include <algorithm>
#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace geometrycentral {

namespace {
constexpr uintptr_t kHugePage = uintptr_t(2) << 20;
constexpr uintptr_t kSmallPage = uintptr_t(4) << 10;
// Each thread populates pieces of this many bytes (two huge pages) as it becomes free, so a
// thread whose core another process holds populates fewer of them.
constexpr uintptr_t kPopulatePiece = 2 * kHugePage;
} // namespace

void adviseHugePages(void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (data == nullptr || bytes < 2 * kHugePage) return;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHugePage - 1) & ~(kHugePage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes) & ~(kHugePage - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

void prepareFreshMemory(void* data, size_t bytes) {
  adviseHugePages(data, bytes);
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  if (data == nullptr || bytes < 2 * kHugePage) return;
  // The whole small pages the buffer covers (the first and last may hold allocator headers or a
  // neighbour's data: populating keeps contents), in pieces on a grid of kPopulatePiece, so that
  // no huge page is split between two threads.
  const uintptr_t begin = reinterpret_cast<uintptr_t>(data) & ~(kSmallPage - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + bytes + kSmallPage - 1) & ~(kSmallPage - 1);
  const uintptr_t grid = begin & ~(kPopulatePiece - 1);
  const long long nPieces = static_cast<long long>((end - grid + kPopulatePiece - 1) / kPopulatePiece);
#pragma omp parallel for schedule(dynamic, 1) if (nPieces >= 2 && !omp_in_parallel())
  for (long long i = 0; i < nPieces; i++) {
    const uintptr_t from = std::max(begin, grid + static_cast<uintptr_t>(i) * kPopulatePiece);
    const uintptr_t to = std::min(end, grid + static_cast<uintptr_t>(i + 1) * kPopulatePiece);
    // A kernel without MADV_POPULATE_WRITE (before Linux 5.14) refuses it: the pages are then
    // faulted in by the first write, as without this call.
    madvise(reinterpret_cast<void*>(from), to - from, MADV_POPULATE_WRITE);
  }
#endif
}

} // namespace geometrycentral
