#pragma once
// Huge-page advice for large fresh buffers (an implementation detail of meshq's containers).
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

} // namespace geometrycentral
