// prepareFreshMemory (memory_advice.h): it faults in every page of a large buffer, from several
// threads, and never changes what the buffer (or its neighbours) hold.

#include "geometrycentral/utilities/memory_advice.h"

#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <vector>

using namespace geometrycentral;

namespace {

const size_t kMiB = size_t(1) << 20;

// A fresh anonymous mapping of `bytes` (no allocator involved, so no page of it is touched yet).
struct Mapping {
  explicit Mapping(size_t n) : bytes(n) {
    void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    data = p == MAP_FAILED ? nullptr : static_cast<unsigned char*>(p);
  }
  ~Mapping() {
    if (data != nullptr) munmap(data, bytes);
  }
  // Resident small pages among those covering [from, from + n) (mincore).
  size_t residentPages(size_t from, size_t n) const {
    const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
    const size_t first = from / page, last = (from + n + page - 1) / page;
    std::vector<unsigned char> resident(last - first);
    if (mincore(data + first * page, (last - first) * page, resident.data()) != 0) return SIZE_MAX;
    size_t count = 0;
    for (unsigned char r : resident) count += r & 1;
    return count;
  }
  size_t pages(size_t from, size_t n) const {
    const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
    return (from + n + page - 1) / page - from / page;
  }
  unsigned char* data;
  size_t bytes;
};

// Whether this kernel populates on request (MADV_POPULATE_WRITE, Linux 5.14).
bool kernelPopulates() {
#ifdef MADV_POPULATE_WRITE
  Mapping probe(kMiB);
  return probe.data != nullptr && madvise(probe.data, kMiB, MADV_POPULATE_WRITE) == 0;
#else
  return false;
#endif
}

TEST(PrepareFreshMemory, FaultsInEveryPageOfALargeUnalignedBuffer) {
  if (!kernelPopulates()) {
    GTEST_SKIP() << "skipped: the kernel has no MADV_POPULATE_WRITE (prepareFreshMemory only advises)";
  }
  Mapping mapping(40 * kMiB);
  ASSERT_NE(mapping.data, nullptr);
  // Starts mid-page and ends mid-page, spans several populate pieces.
  const size_t from = 3 * kMiB + 1234, n = 29 * kMiB + 777;
  ASSERT_EQ(mapping.residentPages(0, mapping.bytes), 0u);
  prepareFreshMemory(mapping.data + from, n);
  EXPECT_EQ(mapping.residentPages(from, n), mapping.pages(from, n));
  // Nothing before or after the covering pages.
  const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  const size_t coveredBegin = from / page * page, coveredEnd = (from + n + page - 1) / page * page;
  EXPECT_EQ(mapping.residentPages(0, coveredBegin - 2 * kMiB), 0u);
  EXPECT_EQ(mapping.residentPages(coveredEnd + 2 * kMiB, mapping.bytes - coveredEnd - 2 * kMiB), 0u);
}

TEST(PrepareFreshMemory, LeavesSmallBuffersToTheirFirstWrite) {
  Mapping mapping(8 * kMiB);
  ASSERT_NE(mapping.data, nullptr);
  prepareFreshMemory(mapping.data + 100, 4 * kMiB - 200); // below the 4 MiB threshold
  EXPECT_EQ(mapping.residentPages(0, mapping.bytes), 0u);
}

TEST(PrepareFreshMemory, KeepsTheContentsOfTheBufferAndItsNeighbours) {
  std::vector<uint32_t> data(12 * kMiB / sizeof(uint32_t));
  for (size_t i = 0; i < data.size(); i++) data[i] = static_cast<uint32_t>(i * 2654435761u);
  const std::vector<uint32_t> before = data;
  // Sub-ranges at odd offsets and sizes, from outside and from inside a parallel region (where it
  // populates on the calling thread alone).
  prepareFreshMemory(reinterpret_cast<unsigned char*>(data.data()) + 5, 9 * kMiB + 3);
#pragma omp parallel num_threads(2)
  {
    prepareFreshMemory(data.data() + kMiB / 4, 6 * kMiB);
  }
  prepareFreshMemory(data.data(), data.size() * sizeof(uint32_t));
  EXPECT_EQ(std::memcmp(data.data(), before.data(), data.size() * sizeof(uint32_t)), 0);
}

TEST(PrepareFreshMemory, AcceptsNullAndEmptyBuffers) {
  prepareFreshMemory(nullptr, 0);
  prepareFreshMemory(nullptr, 64 * kMiB);
  unsigned char byte = 7;
  prepareFreshMemory(&byte, 0);
  EXPECT_EQ(byte, 7);
}

} // namespace
