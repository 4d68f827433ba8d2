// FreshBuffer's recycling pool: large buffers come back to requests that fit, and never stack up.

#include "utilities/fresh_buffer.h"

#include <gtest/gtest.h>

#include <cstdint>

using namespace geometrycentral;

namespace {

const size_t kMiB = size_t(1) << 20;

TEST(FreshBuffer, ALargeFreedBufferServesTheNextRequestThatFits) {
  releasePooledFreshMemory();
  const void* first = nullptr;
  {
    FreshBuffer<double> buffer = allocateFresh<double>(8 * kMiB / sizeof(double));
    buffer[0] = 1.;
    buffer[8 * kMiB / sizeof(double) - 1] = 2.;
    first = buffer.get();
  }
  FreshBuffer<uint32_t> again = allocateFresh<uint32_t>(6 * kMiB / sizeof(uint32_t));
  EXPECT_EQ(static_cast<const void*>(again.get()), first);
  EXPECT_EQ(again.get_deleter().bytes, 8 * kMiB); // the whole capacity goes back with it
  releasePooledFreshMemory();
}

TEST(FreshBuffer, RequestsMuchSmallerOrLargerThanThePooledBuffersGetNewMemory) {
  releasePooledFreshMemory();
  { FreshBuffer<char> buffer = allocateFresh<char>(16 * kMiB); }
  FreshBuffer<char> small = allocateFresh<char>(5 * kMiB); // 16 MiB is more than twice 5 MiB
  EXPECT_EQ(small.get_deleter().bytes, 5 * kMiB);
  FreshBuffer<char> large = allocateFresh<char>(40 * kMiB);
  EXPECT_EQ(large.get_deleter().bytes, 40 * kMiB);
  FreshBuffer<char> tiny = allocateFresh<char>(100); // below the recycling size: plain malloc
  EXPECT_EQ(tiny.get_deleter().bytes, 100u);
  FreshBuffer<char> empty = allocateFresh<char>(0);
  EXPECT_NE(empty.get(), nullptr);
  releasePooledFreshMemory();
}

} // namespace
