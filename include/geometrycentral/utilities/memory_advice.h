#pragma once
// Fresh-memory policy: huge-page advice for large fresh buffers (an implementation detail of
// meshq's containers) and the pool of recycled scratch buffers.
//
// A new multi-megabyte buffer comes from the kernel untouched, and its first write page-faults
// once per 4 KiB page (about 5 µs each here), which costs as much as the arithmetic of a cheap
// per-element kernel. Advising transparent huge pages before the first write makes that one fault
// per 2 MiB. The advice is only a hint: where the kernel does not honour it (THP disabled, not
// Linux), or the memory was already touched, nothing changes but the speed.

#include <cstddef>

namespace geometrycentral {

// Advises huge pages for the 2 MiB-aligned part of [data, data + bytes) when bytes ≥ 4 MiB.
void adviseHugePages(void* data, size_t bytes);

// adviseHugePages, then, when bytes ≥ 4 MiB, faults the buffer's pages in from all threads
// (madvise MADV_POPULATE_WRITE on pieces of whole huge pages, contents unchanged), for a fresh
// result buffer that a kernel writes next. The kernel zeroes every fresh page on its first fault;
// left to the first write of a parallel loop, whose threads take neighbouring chunks, both threads
// fault the same huge page and one waits for (or repeats) the other's zeroing, and a serial
// loop zeroes on one core. Here each huge page is zeroed once, the threads on different ones.
void prepareFreshMemory(void* data, size_t bytes);

// meshq keeps up to 256 MiB of large freed scratch buffers (those of the polygon operators) for
// reuse, since fresh pages cost a page fault and zeroing on first touch. This returns them to the
// system at once; they are otherwise reused or freed when a larger buffer is needed
// (src/utilities/fresh_buffer.cpp).
void releasePooledFreshMemory();

} // namespace geometrycentral
