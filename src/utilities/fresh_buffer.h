#pragma once
// FreshBuffer<T>: n uninitialised elements for a kernel that writes every one before reading it.
//
// std::vector would first zero the whole buffer in one serial pass, page-faulting every page of
// it; here the first touch is the kernel's own (parallel) write, after huge pages were advised
// (see memory_advice.h).

#include "geometrycentral/utilities/memory_advice.h"

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace geometrycentral {

struct FreeDeleter {
  void operator()(void* p) const { std::free(p); }
};

template <typename T>
using FreshBuffer = std::unique_ptr<T[], FreeDeleter>;

template <typename T>
FreshBuffer<T> allocateFresh(size_t n) {
  static_assert(std::is_trivially_copyable<T>::value && std::is_trivially_destructible<T>::value,
                "FreshBuffer holds plain values only");
  T* data = static_cast<T*>(std::malloc(n * sizeof(T)));
  if (data == nullptr && n > 0) throw std::bad_alloc();
  adviseHugePages(data, n * sizeof(T));
  return FreshBuffer<T>(data);
}

} // namespace geometrycentral
