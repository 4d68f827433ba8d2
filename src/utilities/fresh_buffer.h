#pragma once
// FreshBuffer<T>: n uninitialised elements for a kernel that writes every one before reading it.
//
// std::vector would first zero the whole buffer in one serial pass; here the first write is the
// kernel's own (parallel) one. Large transient buffers are recycled: when one of at least
// kMinRecycledBytes is freed it is kept in a small process-wide pool (at most kMaxRecycledBytes in
// all), and a later request that fits (at most half its size smaller) takes it back instead of new pages from the kernel, whose
// first touch costs about 5 µs per 4 KiB here (page zeroing: a third of the time of the largest
// polygon operators). A request that no pooled buffer fits first frees the whole pool, so pooled
// memory never adds to a new peak. New large buffers are advised for huge pages (memory_advice.h).

#include "geometrycentral/utilities/memory_advice.h"

#include <cstddef>
#include <memory>
#include <type_traits>

namespace geometrycentral {

constexpr size_t kMinRecycledBytes = size_t(4) << 20;
constexpr size_t kMaxRecycledBytes = size_t(256) << 20;

// Raw storage behind FreshBuffer: `bytes` is updated to the capacity actually handed out.
void* acquireFreshMemory(size_t& bytes);
void releaseFreshMemory(void* data, size_t bytes);

struct FreshMemoryDeleter {
  size_t bytes = 0;
  void operator()(void* data) const { releaseFreshMemory(data, bytes); }
};

template <typename T>
using FreshBuffer = std::unique_ptr<T[], FreshMemoryDeleter>;

template <typename T>
FreshBuffer<T> allocateFresh(size_t n) {
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                "FreshBuffer holds plain values only");
  size_t bytes = n * sizeof(T);
  T* data = static_cast<T*>(acquireFreshMemory(bytes));
  return FreshBuffer<T>(data, FreshMemoryDeleter{bytes});
}

} // namespace geometrycentral
