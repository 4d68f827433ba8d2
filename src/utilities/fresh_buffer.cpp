// The recycling pool behind FreshBuffer (see fresh_buffer.h).

#include "utilities/fresh_buffer.h"

#include "geometrycentral/utilities/memory_advice.h"

#include <cstdlib>
#include <mutex>
#include <new>
#include <utility>
#include <vector>

namespace geometrycentral {

namespace {

struct RecycledMemory {
  std::mutex mutex;
  std::vector<std::pair<void*, size_t>> blocks; // (data, capacity), oldest first
  size_t totalBytes = 0;
};

RecycledMemory& pool() {
  static RecycledMemory* instance = new RecycledMemory(); // never destroyed: usable during exit
  return *instance;
}

void freeAll(RecycledMemory& recycled) {
  for (const std::pair<void*, size_t>& block : recycled.blocks) std::free(block.first);
  recycled.blocks.clear();
  recycled.totalBytes = 0;
}

} // namespace

void* acquireFreshMemory(size_t& bytes) {
  if (bytes >= kMinRecycledBytes) {
    RecycledMemory& recycled = pool();
    std::lock_guard<std::mutex> lock(recycled.mutex);
    size_t best = recycled.blocks.size();
    for (size_t i = 0; i < recycled.blocks.size(); i++) {
      const size_t capacity = recycled.blocks[i].second;
      const bool fits = capacity >= bytes && capacity <= 2 * bytes; // no more than twice the request
      if (fits && (best == recycled.blocks.size() || capacity < recycled.blocks[best].second)) best = i;
    }
    if (best < recycled.blocks.size()) {
      void* data = recycled.blocks[best].first;
      bytes = recycled.blocks[best].second;
      recycled.totalBytes -= bytes;
      recycled.blocks.erase(recycled.blocks.begin() + best);
      return data;
    }
    freeAll(recycled);
  }
  void* data = std::malloc(bytes > 0 ? bytes : 1);
  if (data == nullptr) throw std::bad_alloc();
  prepareFreshMemory(data, bytes);
  return data;
}

void releaseFreshMemory(void* data, size_t bytes) {
  if (data == nullptr) return;
  if (bytes < kMinRecycledBytes || bytes > kMaxRecycledBytes) {
    std::free(data);
    return;
  }
  RecycledMemory& recycled = pool();
  std::lock_guard<std::mutex> lock(recycled.mutex);
  recycled.blocks.emplace_back(data, bytes);
  recycled.totalBytes += bytes;
  while (recycled.totalBytes > kMaxRecycledBytes) {
    std::free(recycled.blocks.front().first);
    recycled.totalBytes -= recycled.blocks.front().second;
    recycled.blocks.erase(recycled.blocks.begin());
  }
}

void releasePooledFreshMemory() {
  RecycledMemory& recycled = pool();
  std::lock_guard<std::mutex> lock(recycled.mutex);
  freeAll(recycled);
}

} // namespace geometrycentral
